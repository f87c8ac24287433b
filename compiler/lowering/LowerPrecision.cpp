// Lowering, precision emulation: with LoweringOptions::emulatePrecision,
// each float value SPIR-V marks RelaxedPrecision is rounded where it is
// made and where it is stored, as a conservative mobile GPU computes it.
// mediump is IEEE binary16: range, precision and subnormals. lowp is the
// least GLSL ES 1.00 §4.5.2 allows: steps of 2^-8 within [-2, 2]. An
// operation is lowp when its float operands are (constants have no
// precision), as the spec's rule that an operation has the precision of
// its highest-precision operand says; a load, when its variable is lowp;
// a texture lookup, when its sampler is.
#include "compiler/lowering/LoweringContext.h"

#include <spirv/unified1/spirv.hpp>

namespace lanevm::compiler {

using vm::Op;

namespace {

bool isImageLookup(uint32_t op) {
  return op >= spv::OpImageSampleImplicitLod && op <= spv::OpImageFetch;
}

// The operands of an instruction that are ids (literals left out).
std::vector<uint32_t> idOperands(const SpvInstruction& inst) {
  const auto& o = inst.operands;
  size_t first = 0, end = o.size();
  switch (inst.opcode) {
    case spv::OpExtInst: first = 2; break;  // the set and the instruction number
    case spv::OpVectorShuffle: end = std::min<size_t>(end, 2); break;
    case spv::OpCompositeExtract: end = std::min<size_t>(end, 1); break;
    case spv::OpCompositeInsert: end = std::min<size_t>(end, 2); break;
    default: break;
  }
  return first < end ? std::vector<uint32_t>(o.begin() + ptrdiff_t(first), o.begin() + ptrdiff_t(end))
                     : std::vector<uint32_t>{};
}

}  // namespace

void LoweringContext::markLowpVariables() {
  auto mark = [&](const SpvInstruction& v) {
    if (m_.relaxedPrecision.count(v.result) && options_.lowpVariables.count(m_.name(v.result))) lowp_.insert(v.result);
  };
  for (const SpvInstruction& v : m_.globals) mark(v);
  for (const SpvInstruction& v : function_->variables) mark(v);
}

// Instructions are lowered in structured order, so each operand is lowered
// (and its precision known) before its uses, but for a loop's phis, whose
// later operands are left out.
bool LoweringContext::isLowp(const SpvInstruction& inst) {
  const auto& o = inst.operands;
  if (inst.opcode == spv::OpLoad) {
    const Value& from = value(o[0]);
    return from.pointer && lowp_.count(from.pointer->variable);
  }
  if (!m_.relaxedPrecision.count(inst.result)) return false;
  if (isImageLookup(inst.opcode)) return !o.empty() && lowp_.count(o[0]);
  bool anyFloat = false;
  for (uint32_t id : idOperands(inst)) {
    const uint32_t type = typeOf(id);
    if (m_.constants.count(id) || type == 0 || types_.scalarKind(type) != ScalarKind::Float) continue;
    if (!lowp_.count(id)) return false;
    anyFloat = true;
  }
  return anyFloat;
}

bool LoweringContext::lower(const SpvInstruction& inst) {
  if (!lowerInstruction(inst)) return false;
  if (!options_.emulatePrecision || !inst.result) return true;
  if (isLowp(inst)) lowp_.insert(inst.result);
  if (!m_.relaxedPrecision.count(inst.result)) return true;
  auto it = values_.find(inst.result);
  if (it == values_.end() || it->second.comps.empty() || types_.scalarKind(typeOf(inst.result)) != ScalarKind::Float)
    return true;
  it->second.comps = lowp_.count(inst.result) ? toLowp(it->second.comps) : toHalf(it->second.comps);
  return true;
}

// A new register for each component: what else shares the old ones keeps them.
std::vector<IrReg> LoweringContext::toHalf(std::vector<IrReg> comps) {
  for (IrReg& c : comps) c = op1(Op::H2F, op1(Op::F2H, c));
  return comps;
}

std::vector<IrReg> LoweringContext::toLowp(std::vector<IrReg> comps) {
  for (IrReg& c : comps) {
    const IrReg steps = op1(Op::ROUNDEVEN, op2(Op::FMUL, c, constantF(256.0f)));
    c = op3(Op::CLAMP, op2(Op::FMUL, steps, constantF(1.0f / 256.0f)), constantF(-2.0f), constantF(2.0f));
  }
  return comps;
}

std::vector<IrReg> LoweringContext::storedAtPrecision(const Pointer& p, std::vector<IrReg> comps) {
  if (!options_.emulatePrecision || !m_.relaxedPrecision.count(p.variable) ||
      types_.scalarKind(p.type) != ScalarKind::Float)
    return comps;
  return lowp_.count(p.variable) ? toLowp(std::move(comps)) : toHalf(std::move(comps));
}

}  // namespace lanevm::compiler
