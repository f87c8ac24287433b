// The lowering's output and the register allocator's input: bytecode
// instructions whose temporaries are still virtual, with structured control
// flow as marker instructions (if/else/endif, loop/loopcont/endloop) and no
// jump targets yet. One virtual register holds one component of one value.
#pragma once

#include <cstdint>
#include <vector>

#include "vm/StageCode.h"

namespace lanevm::compiler {

// Where an operand lives before allocation. Local: a variable kept in
// memory (an array indexed dynamically, say), at a fixed place at the start
// of the temporary region. Virtual: a value's component, placed by the
// register allocator.
enum class Space : uint8_t { Constant, Uniform, Input, Output, Local, Virtual };

struct IrReg {
  Space space = Space::Virtual;
  uint32_t index = 0;
  bool operator==(const IrReg&) const = default;
};

struct IrInst {
  vm::Op op;
  std::vector<IrReg> regs;     // the d, s, r and w operands, in signature order
  std::vector<uint16_t> imms;  // the n, k and p operands, in signature order
  uint32_t line = 0;           // source line, 0 if unknown
  // The precision the result is kept at (GLSL ES §4.5). Lowering marks
  // mediump and lowp values when emulating precision; the
  // precision-emulation pass rounds them and leaves every mark High.
  Precision precision = Precision::High;
};

struct IrCode {
  Stage stage = Stage::Vertex;
  std::vector<IrInst> code;
  std::vector<IrInst> preshader;  // run once per draw; writes the derived uniforms
  uint32_t derivedUniforms = 0;   // the last registers of the uniform region
  std::vector<uint32_t> constants;  // the pool; Space::Constant indexes it
  uint32_t uniformRegisters = 0, inputRegisters = 0, outputRegisters = 0, localRegisters = 0;
  uint32_t virtualRegisters = 0;
  std::vector<vm::Binding> uniforms, inputs, outputs;
  std::vector<vm::Binding> locals;  // named local variables (LoweringOptions::nameLocals), within the locals
  std::vector<vm::SamplerBinding> samplers;
  std::vector<vm::UniformBlock> uniformBlocks;
  std::vector<vm::BlockMember> blockMembers;
};

// After allocation: each virtual register's place in the temporary region,
// after the locals.
struct Allocation {
  std::vector<uint32_t> physical;  // per virtual register
  uint32_t temporaries = 0;        // registers used, locals included
};

}  // namespace lanevm::compiler
