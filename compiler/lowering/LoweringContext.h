// What the lowering's files share: the values lowered so far and the helpers
// that emit IR. Each concern has its file: Lowering.cpp the helpers and the
// walk, LowerControlFlow.cpp the structured control flow, LowerMemory.cpp
// access chains, loads and stores, LowerInstructions.cpp instruction
// selection, LowerImages.cpp textures, LowerGlslStd450.cpp the extended
// instruction set.
#pragma once

#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "compiler/Diagnostics.h"
#include "compiler/lowering/InterfaceLayout.h"
#include "compiler/ir/Ir.h"
#include "compiler/Limits.h"
#include "compiler/lowering/Lowering.h"
#include "compiler/spirv/SpirvModule.h"
#include "compiler/spirv/SpirvTypes.h"

namespace lanevm::compiler {

// Where a pointer points: register `base` of `space`, plus at most one
// dynamic element index (clamped to `count` elements of `stride` registers).
struct Pointer {
  Space space = Space::Local;
  uint32_t base = 0;
  uint32_t type = 0;  // pointee type
  std::optional<IrReg> index{};
  uint32_t stride = 0, count = 0;
  int32_t samplerSlot = -1;  // pointers to samplers
  // A sampler array's element chosen at run time: slot samplerSlot +
  // samplerIndex (clamped), of samplerCount.
  std::optional<IrReg> samplerIndex{};
  uint32_t samplerCount = 1;
  uint32_t variable = 0;  // the OpVariable it points into
};

struct Value {
  std::vector<IrReg> comps;        // one register per component
  std::optional<Pointer> pointer;  // OpVariable and access chains
  int32_t samplerSlot = -1;        // a loaded sampler, as Pointer's
  std::optional<IrReg> samplerIndex{};
  uint32_t samplerCount = 1;
};

class LoweringContext {
 public:
  LoweringContext(const SpvModule& m, Stage stage, const Limits& limits, const std::string& file, IrCode& out,
                  Diagnostics& d, const LoweringOptions& options)
      : m_(m), types_(m), stage_(stage), options_(options), limits_(limits), file_(file), out_(out), diagnostics_(d) {}

  bool run();

 private:
  // Values and registers.
  const Value& value(uint32_t id);
  const std::vector<IrReg>& comps(uint32_t id) { return value(id).comps; }
  IrReg reg(uint32_t id, size_t component = 0) { return comps(id)[component]; }
  uint32_t typeOf(uint32_t id) const;
  IrReg fresh() { return {Space::Virtual, out_.virtualRegisters++}; }
  IrReg constant(uint32_t bits);
  IrReg constantF(float f);
  IrReg constantI(int32_t i) { return constant(uint32_t(i)); }

  // Emission.
  void emit(vm::Op op, std::vector<IrReg> regs, std::vector<uint16_t> imms = {},
            Precision precision = Precision::High);
  IrReg op1(vm::Op op, IrReg a);
  IrReg op2(vm::Op op, IrReg a, IrReg b);
  IrReg op3(vm::Op op, IrReg a, IrReg b, IrReg c);
  IrReg dot(const std::vector<IrReg>& a, const std::vector<IrReg>& b);
  bool fail(const std::string& message);

  // Control flow.
  enum class EdgeKind { Stop, Break, Continue, Forward };
  struct Construct {
    bool isLoop = false;
    uint32_t header = 0, merge = 0, cont = 0;
    std::optional<IrReg> continueFlag;  // switches inside a loop: a continue leaves the switch first
  };
  const SpvBlock* block(uint32_t label) const;
  EdgeKind classify(uint32_t to, uint32_t stop) const;
  std::vector<struct Copy> phiCopies(uint32_t from, uint32_t to);
  void emitCopies(uint32_t from, uint32_t to);
  void emitEdge(uint32_t from, uint32_t to, uint32_t stop);
  void emitContinue();
  bool emitRegion(uint32_t label, uint32_t stop);
  uint32_t emitTerminator(const SpvBlock& b, uint32_t stop);
  void emitConditional(const SpvBlock& b, uint32_t stop);
  void emitSwitch(const SpvBlock& b);

  // Precision emulation (LowerPrecision.cpp).
  // lowerInstruction, then a RelaxedPrecision float result marked with its
  // precision when emulating.
  bool lower(const SpvInstruction& inst);
  // The variables declared lowp, before anything is lowered; then, as each
  // instruction is, whether its result is lowp (the rest of
  // RelaxedPrecision is mediump).
  void markLowpVariables();
  bool isLowp(const SpvInstruction& inst);
  // Each component copied into a new register marked with the precision.
  std::vector<IrReg> atPrecision(Precision precision, std::vector<IrReg> comps);
  // A value as a store into the pointer's variable keeps it: at the variable's precision.
  std::vector<IrReg> storedAtPrecision(const Pointer& p, std::vector<IrReg> comps);

  // Instructions.
  bool lowerInstruction(const SpvInstruction& inst);
  bool lowerExtInst(const SpvInstruction& inst);
  bool lowerImage(const SpvInstruction& inst);
  bool lowerLookupWithOffsets(const SpvInstruction& inst, const std::vector<IrReg>& coord, uint32_t mask, bool implicit);
  bool lowerShadowLookup(const SpvInstruction& inst);
  bool appendGradients(const SpvInstruction& inst, uint32_t mask, size_t first, const std::vector<IrReg>& coord,
                       uint32_t axes, std::vector<IrReg>& regs);
  // A texture row of `results` destinations and these sources on the
  // sampler `sampler` names: one row, or, for an element of a sampler array
  // chosen at run time, one row a slot and a select of the right results.
  std::vector<IrReg> emitOnSampler(const Value& sampler, vm::Op op, const std::vector<IrReg>& sources, uint32_t results);
  // dFdx or dFdy (the opcode) of every component of a value.
  std::vector<IrReg> derivatives(vm::Op op, uint32_t id);
  bool lowerImageQuery(const SpvInstruction& inst);
  bool lowerAccessChain(const SpvInstruction& inst);
  void load(const SpvInstruction& inst);
  std::vector<IrReg> loadFrom(const Pointer& p);
  void store(const Pointer& p, const std::vector<IrReg>& v);
  std::vector<IrReg> componentwise(vm::Op op, const std::vector<uint32_t>& args);
  std::vector<IrReg> matrixTimesVector(const std::vector<IrReg>& m, uint32_t rows, const std::vector<IrReg>& v);

  const SpvModule& m_;
  SpirvTypes types_;
  Stage stage_;
  const LoweringOptions options_;
  std::unordered_set<uint32_t> lowp_;  // ids of lowp variables and values, when emulating
  const Limits& limits_;
  const std::string& file_;
  IrCode& out_;
  Diagnostics& diagnostics_;
  VariablePlaces places_;
  const SpvFunction* function_ = nullptr;
  std::unordered_map<uint32_t, size_t> blockIndex_;
  std::unordered_map<uint32_t, Value> values_;
  std::unordered_map<uint32_t, uint32_t> valueTypes_;
  std::unordered_map<uint32_t, uint32_t> constantIndex_;
  std::vector<Construct> constructs_;
  uint32_t line_ = 0;
  size_t blocksEmitted_ = 0;
  bool failed_ = false;
};

}  // namespace lanevm::compiler
