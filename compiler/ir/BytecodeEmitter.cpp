#include "compiler/ir/BytecodeEmitter.h"

#include "vm/CodeStructure.h"

namespace lanevm::compiler {

namespace {

std::string over(const char* what, uint32_t needed, uint32_t limit) {
  return std::string("the program needs ") + std::to_string(needed) + " " + what + ", over the limit of " +
         std::to_string(limit) + " by " + std::to_string(needed - limit);
}

// The instructions with their operands; jump targets are left 0, for
// vm::linkJumps to write from the nesting.
template <class Physical>
void encode(const std::vector<IrInst>& ir, const Physical& physical, std::vector<uint16_t>& code,
            std::vector<vm::LineEntry>& lines) {
  uint32_t lastLine = 0;
  for (size_t i = 0; i < ir.size(); ++i) {
    const IrInst& inst = ir[i];
    if (inst.line && inst.line != lastLine) {
      lines.push_back({uint32_t(code.size()), inst.line});
      lastLine = inst.line;
    }
    code.push_back(uint16_t(inst.op));
    size_t r = 0, k = 0;
    for (const char* s = vm::info(inst.op).signature; *s; ++s) {
      switch (*s) {
        case 'd': case 's': case 'r': case 'w': code.push_back(physical(inst.regs[r++])); break;
        case 'n': case 'k': case 'p': code.push_back(inst.imms[k++]); break;
        case 't': code.insert(code.end(), {0, 0}); break;
      }
    }
  }
}

}  // namespace

std::optional<vm::VerifiedCode> emitBytecode(const IrCode& ir, const Allocation& allocation,
                                                const Limits& limits, const ProgramInfo& info, std::string& error) {
  if (ir.code.size() + ir.preshader.size() > limits.maxInstructions) {
    error = over("instructions", uint32_t(ir.code.size() + ir.preshader.size()), limits.maxInstructions);
    return std::nullopt;
  }
  if (allocation.temporaries > limits.maxTemporaryRegisters) {
    error = over("temporary registers", allocation.temporaries, limits.maxTemporaryRegisters);
    return std::nullopt;
  }
  vm::StageCode p;
  p.stage = ir.stage;
  auto& l = p.layout;
  const uint64_t total = uint64_t(ir.constants.size()) + ir.uniformRegisters + ir.inputRegisters +
                         ir.outputRegisters + allocation.temporaries;
  if (total > vm::kRegisterFileSize) {
    error = over("registers in all", uint32_t(std::min<uint64_t>(total, UINT32_MAX)), vm::kRegisterFileSize);
    return std::nullopt;
  }
  l.constants = uint16_t(ir.constants.size());
  l.uniforms = uint16_t(ir.uniformRegisters);
  l.inputs = uint16_t(ir.inputRegisters);
  l.outputs = uint16_t(ir.outputRegisters);
  l.temporaries = uint16_t(allocation.temporaries);
  p.constants = ir.constants;
  p.uniforms = ir.uniforms;
  p.inputs = ir.inputs;
  p.outputs = ir.outputs;
  p.samplers = ir.samplers;
  p.locals = ir.locals;
  p.uniformBlocks = ir.uniformBlocks;
  p.blockMembers = ir.blockMembers;

  auto physical = [&](const IrReg& r) -> uint16_t {
    switch (r.space) {
      case Space::Constant: return uint16_t(r.index);
      case Space::Uniform: return uint16_t(l.uniformBase() + r.index);
      case Space::Input: return uint16_t(l.inputBase() + r.index);
      case Space::Output: return uint16_t(l.outputBase() + r.index);
      case Space::Local: return uint16_t(l.temporaryBase() + r.index);
      case Space::Virtual: break;
    }
    return uint16_t(l.temporaryBase() + allocation.physical[r.index]);
  };

  encode(ir.code, physical, p.code, p.lines);
  encode(ir.preshader, physical, p.preshader, p.preshaderLines);
  p.derivedUniforms = uint16_t(ir.derivedUniforms);
  std::string why;
  if (!vm::linkJumps(p.code, why)) {
    error = "internal compiler error: the code's nesting is broken: " + why;
    return std::nullopt;
  }

  p.reflection = info.reflection;
  p.sourceName = info.sourceName;
  p.source = info.source;
  auto verified = vm::verify(std::move(p), why);
  if (!verified) error = "internal compiler error: the verifier rejects the bytecode: " + why;
  return verified;
}

}  // namespace lanevm::compiler
