// Lowering, precision emulation: with LoweringOptions::emulatePrecision,
// each float value SPIR-V marks RelaxedPrecision is marked mediump or lowp
// where it is made and where it is stored (a mov that carries the mark;
// the precision-emulation pass, ir/PrecisionEmulation, rounds it). An
// operation is lowp when its float operands are (constants have no
// precision), as the spec's rule that an operation has the precision of
// its highest-precision operand says; a load, when its variable is lowp;
// a texture lookup, when its sampler is. The rest of RelaxedPrecision is
// mediump.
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
  it->second.comps = atPrecision(lowp_.count(inst.result) ? Precision::Low : Precision::Medium, it->second.comps);
  return true;
}

// A new register for each component: what else shares the old ones keeps them.
std::vector<IrReg> LoweringContext::atPrecision(Precision precision, std::vector<IrReg> comps) {
  for (IrReg& c : comps) {
    const IrReg kept = fresh();
    emit(Op::MOV, {kept, c}, {}, precision);
    c = kept;
  }
  return comps;
}

std::vector<IrReg> LoweringContext::storedAtPrecision(const Pointer& p, std::vector<IrReg> comps) {
  if (!options_.emulatePrecision || !m_.relaxedPrecision.count(p.variable) ||
      types_.scalarKind(p.type) != ScalarKind::Float)
    return comps;
  return atPrecision(lowp_.count(p.variable) ? Precision::Low : Precision::Medium, std::move(comps));
}

}  // namespace lanevm::compiler
