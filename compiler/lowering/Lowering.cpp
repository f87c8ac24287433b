// Lowering, the core: SPIR-V (read into tables by SpirvModule) to the IR of
// Ir.h. This file holds the shared state's helpers (values, constants,
// emission) and the walk over main; the concerns live beside it:
// LowerControlFlow (structurizer, phi copies), LowerMemory (access chains,
// ldx, stx), LowerInstructions (instruction selection), LowerImages
// (textures) and LowerGlslStd450 (the extended instruction set).
#include "compiler/lowering/Lowering.h"

#include <algorithm>
#include <bit>

#include <spirv/unified1/spirv.hpp>

#include "compiler/lowering/LoweringContext.h"

namespace lanevm::compiler {

using vm::Op;

bool lowerToIr(const SpvModule& module, Stage stage, const Limits& limits, const std::string& fileName,
               IrCode& program, Diagnostics& diagnostics, const LoweringOptions& options) {
  program = IrCode{};
  program.stage = stage;
  LoweringContext context(module, stage, limits, fileName, program, diagnostics, options);
  return context.run();
}

// Values, registers, emission.

bool LoweringContext::fail(const std::string& message) {
  if (!failed_) diagnostics_.push_back({Diagnostic::Severity::Error, file_, int(line_), 0, message});
  failed_ = true;
  return false;
}

IrReg LoweringContext::constant(uint32_t bits) {
  auto [it, added] = constantIndex_.try_emplace(bits, uint32_t(out_.constants.size()));
  if (added) out_.constants.push_back(bits);
  return {Space::Constant, it->second};
}

IrReg LoweringContext::constantF(float f) { return constant(std::bit_cast<uint32_t>(f)); }

uint32_t LoweringContext::typeOf(uint32_t id) const {
  auto it = valueTypes_.find(id);
  if (it != valueTypes_.end()) return it->second;
  auto c = m_.constants.find(id);
  return c == m_.constants.end() ? 0 : c->second.type;
}

const Value& LoweringContext::value(uint32_t id) {
  if (auto it = values_.find(id); it != values_.end()) return it->second;
  Value v;
  auto c = m_.constants.find(id);
  if (c == m_.constants.end()) {
    fail("internal: SPIR-V value %" + std::to_string(id) + " is used before it is defined");
    v.comps.assign(64, constant(0));
    return values_[id] = v;
  }
  const SpvInstruction& k = c->second;
  switch (k.opcode) {
    case spv::OpConstant: case spv::OpSpecConstant:
      v.comps = {constant(k.operands.empty() ? 0 : k.operands[0])};
      break;
    case spv::OpConstantTrue: case spv::OpSpecConstantTrue: v.comps = {constant(vm::kTrue)}; break;
    case spv::OpConstantFalse: case spv::OpSpecConstantFalse: v.comps = {constant(0)}; break;
    case spv::OpConstantComposite: case spv::OpSpecConstantComposite:
      for (uint32_t part : k.operands) {
        const auto& p = comps(part);
        v.comps.insert(v.comps.end(), p.begin(), p.end());
      }
      break;
    default:  // OpConstantNull, OpUndef: zero, so that results are reproducible
      if (types_.components(k.type) > vm::kRegisterFileSize) {
        fail("a constant takes more registers than the register file has");
        break;
      }
      v.comps.assign(types_.components(k.type), constant(0));
      break;
  }
  return values_[id] = v;
}

void LoweringContext::emit(Op op, std::vector<IrReg> regs, std::vector<uint16_t> imms, Precision precision) {
  if (failed_) return;
  if (out_.code.size() >= limits_.maxIrInstructions) {
    fail("the shader lowers to more than maxIrInstructions = " + std::to_string(limits_.maxIrInstructions) +
         " instructions");
    return;
  }
  out_.code.push_back({op, std::move(regs), std::move(imms), line_, precision});
}

IrReg LoweringContext::op1(Op op, IrReg a) {
  IrReg d = fresh();
  emit(op, {d, a});
  return d;
}

IrReg LoweringContext::op2(Op op, IrReg a, IrReg b) {
  IrReg d = fresh();
  emit(op, {d, a, b});
  return d;
}

IrReg LoweringContext::op3(Op op, IrReg a, IrReg b, IrReg c) {
  IrReg d = fresh();
  emit(op, {d, a, b, c});
  return d;
}

// dp3 and dp4 for three and four components; a multiply and mads otherwise.
IrReg LoweringContext::dot(const std::vector<IrReg>& a, const std::vector<IrReg>& b) {
  const size_t n = std::min(a.size(), b.size());
  if (n == 3 || n == 4) {
    IrReg d = fresh();
    std::vector<IrReg> regs{d};
    regs.insert(regs.end(), a.begin(), a.begin() + n);
    regs.insert(regs.end(), b.begin(), b.begin() + n);
    emit(n == 3 ? Op::DP3 : Op::DP4, regs);
    return d;
  }
  IrReg sum = op2(Op::FMUL, a[0], b[0]);
  for (size_t i = 1; i < n; ++i) sum = op3(Op::MAD, a[i], b[i], sum);
  return sum;
}

std::vector<IrReg> LoweringContext::componentwise(Op op, const std::vector<uint32_t>& args) {
  std::vector<const std::vector<IrReg>*> in;
  size_t n = 0;
  for (uint32_t a : args) {
    in.push_back(&comps(a));
    n = std::max(n, in.back()->size());
  }
  std::vector<IrReg> result;
  const uint32_t arity = uint32_t(args.size());
  for (size_t c = 0; c < n; ++c) {
    // A scalar operand applies to every component.
    auto at = [&](uint32_t k) { return (*in[k])[in[k]->size() == 1 ? 0 : std::min(c, in[k]->size() - 1)]; };
    if (arity == 1) result.push_back(op1(op, at(0)));
    else if (arity == 2) result.push_back(op2(op, at(0), at(1)));
    else result.push_back(op3(op, at(0), at(1), at(2)));
  }
  return result;
}

// Column-major m (columns of `rows` components) times v.
std::vector<IrReg> LoweringContext::matrixTimesVector(const std::vector<IrReg>& m, uint32_t rows,
                                                      const std::vector<IrReg>& v) {
  std::vector<IrReg> result;
  const size_t columns = v.size();
  for (uint32_t r = 0; r < rows; ++r) {
    std::vector<IrReg> row;
    for (size_t c = 0; c < columns; ++c) row.push_back(m[c * rows + r]);
    result.push_back(dot(row, v));
  }
  return result;
}

bool LoweringContext::run() {
  std::string error;
  if (!layoutInterface(m_, types_, out_, places_, error)) return fail(error);
  function_ = &m_.functions.at(m_.entryPoint);
  if (function_->blocks.empty()) return fail("main has no code");
  for (size_t i = 0; i < function_->blocks.size(); ++i) blockIndex_[function_->blocks[i].label] = i;

  // Module-scope variables: pointers to their places.
  for (const SpvInstruction& v : m_.globals) {
    const VariablePlace& place = places_.at(v.result);
    const uint32_t type = types_.pointee(v.type);
    values_[v.result].pointer =
        Pointer{.space = place.space, .base = place.base, .type = type, .samplerSlot = place.samplerSlot, .variable = v.result};
  }
  // Private variables start at their initialiser or zero (GLSL leaves them
  // undefined; zero makes every run reproducible). Locals of main too.
  auto initialise = [&](const SpvInstruction& v) {
    const Pointer& p = *values_[v.result].pointer;
    if (p.samplerSlot >= 0) return;
    if (v.operands.size() > 1) store(p, comps(v.operands[1]));
  };
  // glslang copies each call's arguments into variables it names "param":
  // not the source's names, so a trace leaves them out.
  auto name = [&](const SpvInstruction& v, uint32_t base) {
    const std::string& n = m_.name(v.result);
    if (options_.nameLocals && !n.empty() && n != "param") nameLocal(m_, types_, out_, n, types_.pointee(v.type), base);
  };
  for (const SpvInstruction& v : m_.globals) {
    if (types_.storage(v.type) == spv::StorageClassPrivate) {
      initialise(v);
      name(v, places_.at(v.result).base);
    }
  }
  for (const SpvInstruction& v : function_->variables) {
    const uint32_t type = types_.pointee(v.type);
    line_ = v.line;
    if (types_.components(type) > limits_.maxTemporaryRegisters)
      return fail("local variable '" + m_.name(v.result) + "' needs " + std::to_string(types_.components(type)) +
                  " temporary registers, over the limit maxTemporaryRegisters = " +
                  std::to_string(limits_.maxTemporaryRegisters));
    values_[v.result].pointer =
        Pointer{.space = Space::Local, .base = out_.localRegisters, .type = type, .variable = v.result};
    name(v, out_.localRegisters);
    out_.localRegisters += types_.components(type);
    initialise(v);
  }
  // Every OpPhi gets its registers before any edge copies into them.
  for (const SpvBlock& b : function_->blocks)
    for (const SpvInstruction& inst : b.body) {
      if (inst.opcode != spv::OpPhi) break;
      valueTypes_[inst.result] = inst.type;
      Value v;
      for (uint32_t c = 0; c < types_.components(inst.type); ++c) v.comps.push_back(fresh());
      values_[inst.result] = v;
    }
  if (options_.emulatePrecision) markLowpVariables();
  emitRegion(function_->blocks.front().label, 0);
  // A return at the very end says nothing.
  if (!out_.code.empty() && out_.code.back().op == Op::RET) out_.code.pop_back();
  return !failed_;
}

}  // namespace lanevm::compiler
