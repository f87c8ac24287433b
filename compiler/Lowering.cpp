#include "compiler/Lowering.h"

#include <algorithm>
#include <bit>
#include <map>

#include <spirv/unified1/spirv.hpp>

#include "compiler/LoweringContext.h"
#include "compiler/ParallelCopy.h"

namespace lanevm::compiler {

using vm::Op;

bool lowerToIr(const SpvModule& module, Stage stage, const Limits& limits, const std::string& fileName,
               IrProgram& program, Diagnostics& diagnostics) {
  program = IrProgram{};
  program.stage = stage;
  return LoweringContext(module, stage, limits, fileName, program, diagnostics).run();
}

// ---------------------------------------------------------------------------
// Values, registers, emission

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

void LoweringContext::emit(Op op, std::vector<IrReg> regs, std::vector<uint16_t> imms) {
  if (failed_) return;
  if (out_.code.size() >= limits_.maxIrInstructions) {
    fail("the shader lowers to more than maxIrInstructions = " + std::to_string(limits_.maxIrInstructions) +
         " instructions");
    return;
  }
  out_.code.push_back({op, std::move(regs), std::move(imms), line_});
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

// ---------------------------------------------------------------------------
// Control flow

const SpvBlock* LoweringContext::block(uint32_t label) const {
  auto it = blockIndex_.find(label);
  return it == blockIndex_.end() ? nullptr : &function_->blocks[it->second];
}

LoweringContext::EdgeKind LoweringContext::classify(uint32_t to, uint32_t stop) const {
  if (to == stop) return EdgeKind::Stop;
  if (!constructs_.empty() && to == constructs_.back().merge) return EdgeKind::Break;
  for (auto it = constructs_.rbegin(); it != constructs_.rend(); ++it)
    if (it->isLoop) return to == it->cont ? EdgeKind::Continue : EdgeKind::Forward;
  return EdgeKind::Forward;
}

std::vector<Copy> LoweringContext::phiCopies(uint32_t from, uint32_t to) {
  std::vector<Copy> copies;
  const SpvBlock* target = block(to);
  if (!target) return copies;
  for (const SpvInstruction& phi : target->body) {
    if (phi.opcode != spv::OpPhi) break;
    const auto& dst = comps(phi.result);
    for (size_t k = 0; k + 1 < phi.operands.size(); k += 2) {
      if (phi.operands[k + 1] != from) continue;
      const auto& src = comps(phi.operands[k]);
      for (size_t c = 0; c < dst.size() && c < src.size(); ++c) copies.push_back({dst[c], src[c]});
    }
  }
  return copies;
}

void LoweringContext::emitCopies(uint32_t from, uint32_t to) {
  for (const Copy& c : sequentializeCopies(phiCopies(from, to), [&] { return fresh(); }))
    emit(Op::MOV, {c.dst, c.src});
}

// A continue from inside switches leaves each switch (they are one-trip
// loops) through a flag the code after the switch tests.
void LoweringContext::emitContinue() {
  Construct& inner = constructs_.back();
  if (inner.isLoop) {
    emit(Op::CONTINUE, {});
    return;
  }
  if (!inner.continueFlag) inner.continueFlag = fresh();
  emit(Op::MOV, {*inner.continueFlag, constant(vm::kTrue)});
  emit(Op::BREAK, {});
}

void LoweringContext::emitEdge(uint32_t from, uint32_t to, uint32_t stop) {
  emitCopies(from, to);
  switch (classify(to, stop)) {
    case EdgeKind::Stop: return;
    case EdgeKind::Break: emit(Op::BREAK, {}); return;
    case EdgeKind::Continue: emitContinue(); return;
    case EdgeKind::Forward: emitRegion(to, stop); return;
  }
}

void LoweringContext::emitConditional(const SpvBlock& b, uint32_t stop) {
  const auto& o = b.terminator.operands;
  const uint32_t cond = o[0], onTrue = o[1], onFalse = o[2];
  const bool selection = b.merge && b.merge->opcode == spv::OpSelectionMerge;
  const uint32_t inner = selection ? b.merge->operands[0] : stop;
  auto quiet = [&](uint32_t to) { return phiCopies(b.label, to).empty(); };
  // A side that only leaves the loop is a conditional break.
  if (!selection && classify(onTrue, inner) == EdgeKind::Break && quiet(onTrue)) {
    emit(Op::BRKIF, {reg(cond)});
    emitEdge(b.label, onFalse, inner);
    return;
  }
  if (!selection && classify(onFalse, inner) == EdgeKind::Break && quiet(onFalse)) {
    emit(Op::BRKIFNOT, {reg(cond)});
    emitEdge(b.label, onTrue, inner);
    return;
  }
  const bool trueEmpty = onTrue == inner && quiet(onTrue);
  const bool falseEmpty = onFalse == inner && quiet(onFalse);
  if (trueEmpty && falseEmpty) return;
  if (trueEmpty) {
    emit(Op::IF, {op1(Op::NOT, reg(cond))});
    emitEdge(b.label, onFalse, inner);
  } else {
    emit(Op::IF, {reg(cond)});
    emitEdge(b.label, onTrue, inner);
    if (!falseEmpty) {
      emit(Op::ELSE, {});
      emitEdge(b.label, onFalse, inner);
    }
  }
  emit(Op::ENDIF, {});
}

void LoweringContext::emitSwitch(const SpvBlock& b) {
  const auto& o = b.terminator.operands;
  if (!b.merge || b.merge->opcode != spv::OpSelectionMerge) {
    fail("OpSwitch without a selection merge");
    return;
  }
  const uint32_t merge = b.merge->operands[0], selector = o[0], defaultTarget = o[1];
  // Case targets in block order, each with its literals; fall-through
  // follows block order, as SPIR-V requires.
  std::map<size_t, std::pair<uint32_t, std::vector<uint32_t>>> cases;
  auto caseOf = [&](uint32_t target) -> std::vector<uint32_t>& {
    auto& entry = cases[blockIndex_.count(target) ? blockIndex_[target] : 0];
    entry.first = target;
    return entry.second;
  };
  std::vector<uint32_t> allLiterals;
  for (size_t k = 2; k + 1 < o.size(); k += 2) {
    caseOf(o[k + 1]).push_back(o[k]);
    allLiterals.push_back(o[k]);
  }
  if (defaultTarget != merge) caseOf(defaultTarget);
  // When no case matches and there is no default, the merge's phis take their value from here.
  if (defaultTarget == merge) emitCopies(b.label, merge);

  const size_t loopAt = out_.code.size();
  emit(Op::LOOP, {});
  constructs_.push_back({false, b.label, merge, 0, std::nullopt});
  const IrReg sel = reg(selector);
  auto anyOf = [&](const std::vector<uint32_t>& literals) -> std::optional<IrReg> {
    std::optional<IrReg> any;
    for (uint32_t lit : literals) {
      IrReg eq = op2(Op::IEQ, sel, constant(lit));
      any = any ? op2(Op::OR, *any, eq) : eq;
    }
    return any;
  };
  for (auto& [index, entry] : cases) {
    auto& [target, literals] = entry;
    if (target == merge) continue;
    std::optional<IrReg> cond = anyOf(literals);
    if (target == defaultTarget) {
      std::optional<IrReg> matched = anyOf(allLiterals);
      IrReg none = matched ? op1(Op::NOT, *matched) : constant(vm::kTrue);
      cond = cond ? op2(Op::OR, *cond, none) : none;
    }
    emit(Op::IF, {*cond});
    emitEdge(b.label, target, merge);
    emit(Op::ENDIF, {});
  }
  emit(Op::BREAK, {});
  emit(Op::LOOPCONT, {});
  emit(Op::ENDLOOP, {});
  const std::optional<IrReg> flag = constructs_.back().continueFlag;
  constructs_.pop_back();
  if (flag) {
    // Cleared before the switch: the flag's first write is inside it.
    out_.code.insert(out_.code.begin() + ptrdiff_t(loopAt), IrInst{Op::MOV, {*flag, constant(0)}, {}, line_});
    emit(Op::IF, {*flag});
    emitContinue();
    emit(Op::ENDIF, {});
  }
}

// Emits the block's terminator; returns the block the region continues
// with (a selection's merge, a forward branch), or 0 when the region ends.
uint32_t LoweringContext::emitTerminator(const SpvBlock& b, uint32_t stop) {
  const SpvInstruction& t = b.terminator;
  line_ = t.line ? t.line : line_;
  switch (t.opcode) {
    case spv::OpBranch: {
      const uint32_t to = t.operands[0];
      if (classify(to, stop) == EdgeKind::Forward) {
        emitCopies(b.label, to);
        return to;
      }
      emitEdge(b.label, to, stop);
      return 0;
    }
    case spv::OpBranchConditional:
      if (t.operands.size() < 3) return fail("malformed OpBranchConditional"), 0;
      if (t.operands[1] == t.operands[2]) {
        emitEdge(b.label, t.operands[1], stop);
        return 0;
      }
      emitConditional(b, stop);
      return b.merge && b.merge->opcode == spv::OpSelectionMerge ? b.merge->operands[0] : 0;
    case spv::OpSwitch:
      emitSwitch(b);
      return b.merge ? b.merge->operands[0] : 0;
    case spv::OpReturn: emit(Op::RET, {}); return 0;
    case spv::OpKill: case spv::OpTerminateInvocation:
      if (stage_ != Stage::Fragment) return fail("discard outside a fragment shader"), 0;
      emit(Op::KILL, {});
      return 0;
    case spv::OpUnreachable: return 0;
    default: return fail("unsupported terminator (function return value?)"), 0;
  }
}

bool LoweringContext::emitRegion(uint32_t label, uint32_t stop) {
  for (uint32_t cur = label; cur && cur != stop && !failed_;) {
    const SpvBlock* b = block(cur);
    if (!b) return fail("branch to a block that does not exist");
    // Structured code emits each block once; a malformed module could loop forever.
    if (++blocksEmitted_ > 4 * function_->blocks.size() + 64) return fail("control flow is not structured");
    const bool loop = b->merge && b->merge->opcode == spv::OpLoopMerge;
    if (loop) {
      const uint32_t merge = b->merge->operands[0], cont = b->merge->operands[1];
      emit(Op::LOOP, {});
      constructs_.push_back({true, cur, merge, cont, std::nullopt});
      for (const SpvInstruction& inst : b->body)
        if (!lowerInstruction(inst)) return false;
      const uint32_t bodyStop = cont == cur ? cur : cont;
      if (uint32_t next = emitTerminator(*b, bodyStop)) emitRegion(next, bodyStop);
      emit(Op::LOOPCONT, {});
      if (cont != cur) emitRegion(cont, cur);
      constructs_.pop_back();
      emit(Op::ENDLOOP, {});
      cur = merge;
      continue;
    }
    for (const SpvInstruction& inst : b->body)
      if (!lowerInstruction(inst)) return false;
    cur = emitTerminator(*b, stop);
  }
  return !failed_;
}

// ---------------------------------------------------------------------------
// Memory

bool LoweringContext::lowerAccessChain(const SpvInstruction& inst) {
  const Value& baseValue = value(inst.operands[0]);
  if (!baseValue.pointer) return fail("access chain on something that is not a variable");
  Pointer p = *baseValue.pointer;
  for (size_t k = 1; k < inst.operands.size(); ++k) {
    const uint32_t indexId = inst.operands[k];
    const uint32_t op = types_.opcode(p.type);
    const std::optional<int64_t> constIndex = types_.constantInt(indexId);
    if (op == spv::OpTypeStruct) {
      if (!constIndex) return fail("struct member selected by a non-constant");
      p.base += types_.memberOffset(p.type, uint32_t(*constIndex));
      p.extent -= types_.memberOffset(p.type, uint32_t(*constIndex));
      p.type = types_.memberType(p.type, uint32_t(*constIndex));
      continue;
    }
    const uint32_t element = types_.element(p.type), n = std::max(types_.arrayLength(p.type), 1u);
    const uint32_t stride = std::max(types_.components(element), 1u);
    if (p.samplerSlot >= 0) {
      if (!constIndex)
        return fail("GLSL ES 1.00 Appendix A: sampler array '" + m_.name(inst.operands[0]) +
                    "' must be indexed by a constant expression (after optimisation the index is still not constant)");
      p.samplerSlot += int32_t(std::clamp<int64_t>(*constIndex, 0, n - 1));
      p.type = element;
      continue;
    }
    if (constIndex) {
      const uint32_t i = uint32_t(std::clamp<int64_t>(*constIndex, 0, n - 1));
      p.base += i * stride, p.extent -= i * stride, p.type = element;
      continue;
    }
    if (p.space == Space::Input && stage_ == Stage::Vertex)
      return fail("GLSL ES 1.00 Appendix A: attribute '" + m_.name(inst.operands[0]) +
                  "' must be indexed by a constant expression (after optimisation the index is still not constant)");
    IrReg index = reg(indexId);
    if (p.index) {
      // A second dynamic index: fold both into one register offset, each clamped to its own range.
      auto clampTo = [&](IrReg i, uint32_t count) {
        return op2(Op::IMIN, op2(Op::IMAX, i, constantI(0)), constantI(int32_t(count) - 1));
      };
      IrReg first = op2(Op::IMUL, clampTo(*p.index, p.count), constantI(int32_t(p.stride)));
      IrReg second = op2(Op::IMUL, clampTo(index, n), constantI(int32_t(stride)));
      p.index = op2(Op::IADD, first, second);
      p.count = p.extent, p.stride = 1;
    } else {
      p.index = index, p.count = n, p.stride = stride;
    }
    // ldx and stx take the count and stride as 16-bit immediates.
    if (p.count > UINT16_MAX || p.stride > UINT16_MAX)
      return fail("an array of " + std::to_string(p.count) + " elements of " + std::to_string(p.stride) +
                  " registers is indexed dynamically; the bytecode indexes at most 65535 of at most 65535");
    p.extent = stride;  // what follows indexes within one element
    p.type = element;
  }
  values_[inst.result].pointer = p;
  return true;
}

std::vector<IrReg> LoweringContext::loadFrom(const Pointer& p) {
  std::vector<IrReg> v;
  const uint32_t n = types_.components(p.type);
  const bool readOnly = p.space == Space::Uniform || p.space == Space::Input;
  for (uint32_t c = 0; c < n; ++c) {
    IrReg at{p.space, p.base + c};
    if (p.index && c + 4 <= n) {  // four consecutive components in one instruction (a vec4, a palette row)
      const IrReg d[4] = {fresh(), fresh(), fresh(), fresh()};
      emit(Op::LDX4, {d[0], d[1], d[2], d[3], at, *p.index}, {uint16_t(p.count), uint16_t(p.stride)});
      v.insert(v.end(), d, d + 4);
      c += 3;
    } else if (p.index) {
      IrReg d = fresh();
      emit(Op::LDX, {d, at, *p.index}, {uint16_t(p.count), uint16_t(p.stride)});
      v.push_back(d);
    } else {
      // Uniforms and inputs cannot change during an invocation: read them in place.
      v.push_back(readOnly ? at : op1(Op::MOV, at));
    }
  }
  return v;
}

void LoweringContext::load(const SpvInstruction& inst) {
  const Value& src = value(inst.operands[0]);
  if (!src.pointer) {
    fail("load through something that is not a variable");
    return;
  }
  Value v;
  if (src.pointer->samplerSlot >= 0) v.samplerSlot = src.pointer->samplerSlot;
  else v.comps = loadFrom(*src.pointer);
  values_[inst.result] = v;
}

void LoweringContext::store(const Pointer& p, const std::vector<IrReg>& v) {
  if (p.space == Space::Uniform || p.space == Space::Input) {
    fail("store into a read-only variable");
    return;
  }
  for (uint32_t c = 0; c < v.size(); ++c) {
    IrReg at{p.space, p.base + c};
    if (p.index) emit(Op::STX, {at, *p.index, v[c]}, {uint16_t(p.count), uint16_t(p.stride)});
    else emit(Op::MOV, {at, v[c]});
  }
}

// ---------------------------------------------------------------------------
// Instructions

namespace {

// Per-component SPIR-V operations that are one opcode, operands in order.
std::optional<Op> directOp(uint32_t opcode) {
  switch (opcode) {
    case spv::OpFAdd: return Op::FADD;
    case spv::OpFSub: return Op::FSUB;
    case spv::OpFMul: return Op::FMUL;
    case spv::OpFDiv: return Op::FDIV;
    case spv::OpFMod: return Op::FMOD;
    case spv::OpFNegate: return Op::FNEG;
    case spv::OpIAdd: return Op::IADD;
    case spv::OpISub: return Op::ISUB;
    case spv::OpIMul: return Op::IMUL;
    case spv::OpSDiv: return Op::IDIV;
    case spv::OpUDiv: return Op::UDIV;
    case spv::OpSRem: return Op::IREM;
    case spv::OpSMod: return Op::IMOD;
    case spv::OpUMod: return Op::UMOD;
    case spv::OpSNegate: return Op::INEG;
    case spv::OpConvertFToS: return Op::F2I;
    case spv::OpConvertFToU: return Op::F2U;
    case spv::OpConvertSToF: return Op::I2F;
    case spv::OpConvertUToF: return Op::U2F;
    case spv::OpFOrdEqual: return Op::FEQ;
    case spv::OpFUnordNotEqual: return Op::FNE;
    case spv::OpFOrdLessThan: return Op::FLT;
    case spv::OpFOrdLessThanEqual: return Op::FLE;
    case spv::OpIEqual: case spv::OpLogicalEqual: return Op::IEQ;
    case spv::OpINotEqual: case spv::OpLogicalNotEqual: return Op::INE;
    case spv::OpSLessThan: return Op::ILT;
    case spv::OpSLessThanEqual: return Op::ILE;
    case spv::OpULessThan: return Op::ULT;
    case spv::OpULessThanEqual: return Op::ULE;
    case spv::OpLogicalAnd: case spv::OpBitwiseAnd: return Op::AND;
    case spv::OpLogicalOr: case spv::OpBitwiseOr: return Op::OR;
    case spv::OpBitwiseXor: return Op::XOR;
    case spv::OpLogicalNot: case spv::OpNot: return Op::NOT;
    case spv::OpShiftLeftLogical: return Op::SHL;
    case spv::OpShiftRightArithmetic: return Op::SHR;
    case spv::OpShiftRightLogical: return Op::USHR;
    case spv::OpIsNan: return Op::ISNAN;
    case spv::OpIsInf: return Op::ISINF;
    default: return std::nullopt;
  }
}

// Comparisons that are a direct one with the operands swapped, possibly negated.
struct Derived {
  Op op;
  bool swap, negate;
};

std::optional<Derived> derivedComparison(uint32_t opcode) {
  switch (opcode) {
    case spv::OpFOrdGreaterThan: return Derived{Op::FLT, true, false};
    case spv::OpFOrdGreaterThanEqual: return Derived{Op::FLE, true, false};
    case spv::OpFUnordLessThan: return Derived{Op::FLE, true, true};
    case spv::OpFUnordLessThanEqual: return Derived{Op::FLT, true, true};
    case spv::OpFUnordGreaterThan: return Derived{Op::FLE, false, true};
    case spv::OpFUnordGreaterThanEqual: return Derived{Op::FLT, false, true};
    case spv::OpSGreaterThan: return Derived{Op::ILT, true, false};
    case spv::OpSGreaterThanEqual: return Derived{Op::ILE, true, false};
    case spv::OpUGreaterThan: return Derived{Op::ULT, true, false};
    case spv::OpUGreaterThanEqual: return Derived{Op::ULE, true, false};
    default: return std::nullopt;
  }
}

}  // namespace

bool LoweringContext::lowerInstruction(const SpvInstruction& inst) {
  if (inst.line) line_ = inst.line;
  if (inst.type) valueTypes_[inst.result] = inst.type;
  const auto& o = inst.operands;
  auto set = [&](std::vector<IrReg> regs) { values_[inst.result].comps = std::move(regs); };
  const uint32_t op = inst.opcode;

  if (auto direct = directOp(op)) {
    set(componentwise(*direct, o));
    return true;
  }
  if (auto d = derivedComparison(op)) {
    std::vector<IrReg> result;
    const auto &a = comps(o[0]), &b = comps(o[1]);
    for (size_t c = 0; c < a.size(); ++c) {
      IrReg r = d->swap ? op2(d->op, b[c], a[c]) : op2(d->op, a[c], b[c]);
      result.push_back(d->negate ? op1(Op::NOT, r) : r);
    }
    set(result);
    return true;
  }
  switch (op) {
    case spv::OpPhi: return true;  // registers made when the function starts; copies on the edges
    case spv::OpNop: case spv::OpLine: case spv::OpNoLine: case spv::OpSelectionMerge: case spv::OpLoopMerge:
      return true;
    case spv::OpVariable: return fail("variable declared inside a block");
    case spv::OpLoad: load(inst); return !failed_;
    case spv::OpStore: {
      const Value& dst = value(o[0]);
      if (!dst.pointer) return fail("store through something that is not a variable");
      store(*dst.pointer, comps(o[1]));
      return !failed_;
    }
    case spv::OpCopyMemory: {
      const Value &dst = value(o[0]), &src = value(o[1]);
      if (!dst.pointer || !src.pointer) return fail("copy between things that are not variables");
      store(*dst.pointer, loadFrom(*src.pointer));
      return !failed_;
    }
    case spv::OpAccessChain: case spv::OpInBoundsAccessChain: return lowerAccessChain(inst);
    case spv::OpCopyObject: case spv::OpBitcast: case spv::OpUConvert: case spv::OpSConvert:
    case spv::OpFConvert: {
      const Value v = value(o[0]);
      values_[inst.result] = v;
      return true;
    }
    case spv::OpQuantizeToF16: {
      std::vector<IrReg> r;
      for (IrReg c : comps(o[0])) r.push_back(op1(Op::H2F, op1(Op::F2H, c)));
      set(r);
      return true;
    }
    case spv::OpFOrdNotEqual: case spv::OpFUnordEqual: {  // a < b or b < a, and its negation
      std::vector<IrReg> r;
      const auto &a = comps(o[0]), &b = comps(o[1]);
      for (size_t c = 0; c < a.size(); ++c) {
        IrReg unequal = op2(Op::OR, op2(Op::FLT, a[c], b[c]), op2(Op::FLT, b[c], a[c]));
        r.push_back(op == spv::OpFUnordEqual ? op1(Op::NOT, unequal) : unequal);
      }
      set(r);
      return true;
    }
    case spv::OpFRem: {  // sign of the dividend: a - b * trunc(a / b)
      std::vector<IrReg> r;
      const auto &a = comps(o[0]), &b = comps(o[1]);
      for (size_t c = 0; c < a.size(); ++c)
        r.push_back(op2(Op::FSUB, a[c], op2(Op::FMUL, b[c], op1(Op::TRUNC, op2(Op::FDIV, a[c], b[c])))));
      set(r);
      return true;
    }
    case spv::OpSelect: {
      const auto &cond = comps(o[0]), &a = comps(o[1]), &b = comps(o[2]);
      std::vector<IrReg> r;
      for (size_t c = 0; c < a.size(); ++c) r.push_back(op3(Op::SELECT, cond[cond.size() == 1 ? 0 : c], a[c], b[c]));
      set(r);
      return true;
    }
    case spv::OpAny: case spv::OpAll: {
      const auto& v = comps(o[0]);
      IrReg acc = v[0];
      for (size_t c = 1; c < v.size(); ++c) acc = op2(op == spv::OpAny ? Op::OR : Op::AND, acc, v[c]);
      set({acc});
      return true;
    }
    case spv::OpVectorTimesScalar: case spv::OpMatrixTimesScalar: {
      std::vector<IrReg> r;
      const IrReg s = reg(o[1]);
      for (IrReg c : comps(o[0])) r.push_back(op2(Op::FMUL, c, s));
      set(r);
      return true;
    }
    case spv::OpDot: set({dot(comps(o[0]), comps(o[1]))}); return true;
    case spv::OpMatrixTimesVector:
      set(matrixTimesVector(comps(o[0]), types_.components(inst.type), comps(o[1])));
      return true;
    case spv::OpVectorTimesMatrix: {
      const auto &v = comps(o[0]), &m = comps(o[1]);
      const size_t rows = v.size(), columns = m.size() / rows;
      std::vector<IrReg> r;
      for (size_t c = 0; c < columns; ++c)
        r.push_back(dot(v, std::vector<IrReg>(m.begin() + ptrdiff_t(c * rows), m.begin() + ptrdiff_t((c + 1) * rows))));
      set(r);
      return true;
    }
    case spv::OpMatrixTimesMatrix: {
      const auto &a = comps(o[0]), &b = comps(o[1]);
      const uint32_t rows = types_.arrayLength(types_.element(inst.type));
      const size_t inner = a.size() / rows, columns = b.size() / inner;
      std::vector<IrReg> r;
      for (size_t c = 0; c < columns; ++c) {
        auto col = matrixTimesVector(a, rows, std::vector<IrReg>(b.begin() + ptrdiff_t(c * inner),
                                                                 b.begin() + ptrdiff_t((c + 1) * inner)));
        r.insert(r.end(), col.begin(), col.end());
      }
      set(r);
      return true;
    }
    case spv::OpOuterProduct: {
      const auto &a = comps(o[0]), &b = comps(o[1]);
      std::vector<IrReg> r;
      for (IrReg bc : b)
        for (IrReg ac : a) r.push_back(op2(Op::FMUL, ac, bc));
      set(r);
      return true;
    }
    case spv::OpTranspose: {
      const auto& m = comps(o[0]);
      const uint32_t rows = types_.arrayLength(types_.element(typeOf(o[0])));
      const size_t columns = m.size() / rows;
      std::vector<IrReg> r;
      for (uint32_t i = 0; i < rows; ++i)
        for (size_t j = 0; j < columns; ++j) r.push_back(m[j * rows + i]);
      set(r);
      return true;
    }
    case spv::OpCompositeConstruct: {
      std::vector<IrReg> r;
      for (uint32_t part : o) {
        const auto& p = comps(part);
        r.insert(r.end(), p.begin(), p.end());
      }
      set(r);
      return true;
    }
    case spv::OpCompositeExtract: case spv::OpCompositeInsert: {
      const bool insert = op == spv::OpCompositeInsert;
      const uint32_t composite = insert ? o[1] : o[0];
      uint32_t type = typeOf(composite), offset = 0;
      for (size_t k = insert ? 2 : 1; k < o.size(); ++k) {
        if (types_.opcode(type) == spv::OpTypeStruct) {
          offset += types_.memberOffset(type, o[k]);
          type = types_.memberType(type, o[k]);
        } else {
          type = types_.element(type);
          offset += o[k] * types_.components(type);
        }
      }
      const uint32_t size = types_.components(type);
      std::vector<IrReg> all = comps(composite);
      if (offset + size > all.size()) return fail("composite index out of range");
      if (insert) {
        const auto& object = comps(o[0]);
        std::copy(object.begin(), object.begin() + size, all.begin() + offset);
        set(all);
      } else {
        set(std::vector<IrReg>(all.begin() + offset, all.begin() + offset + size));
      }
      return true;
    }
    case spv::OpVectorShuffle: {
      std::vector<IrReg> both = comps(o[0]);
      const auto& second = comps(o[1]);
      both.insert(both.end(), second.begin(), second.end());
      std::vector<IrReg> r;
      for (size_t k = 2; k < o.size(); ++k) r.push_back(o[k] < both.size() ? both[o[k]] : constant(0));
      set(r);
      return true;
    }
    case spv::OpVectorExtractDynamic: case spv::OpVectorInsertDynamic: {
      // Index clamped to the vector, as array indices are.
      const bool insert = op == spv::OpVectorInsertDynamic;
      const auto& v = comps(o[0]);
      const IrReg index = reg(insert ? o[2] : o[1]);
      const IrReg clamped = op2(Op::IMIN, op2(Op::IMAX, index, constantI(0)), constantI(int32_t(v.size()) - 1));
      if (!insert) {
        IrReg r = v[0];
        for (size_t c = 1; c < v.size(); ++c) r = op3(Op::SELECT, op2(Op::IEQ, clamped, constantI(int32_t(c))), v[c], r);
        set({r});
      } else {
        std::vector<IrReg> r;
        for (size_t c = 0; c < v.size(); ++c)
          r.push_back(op3(Op::SELECT, op2(Op::IEQ, clamped, constantI(int32_t(c))), reg(o[1]), v[c]));
        set(r);
      }
      return true;
    }
    case spv::OpExtInst:
      if (o.empty() || o[0] != m_.glslStd450) return fail("extended instruction set other than GLSL.std.450");
      return lowerExtInst(inst);
    case spv::OpSampledImage: case spv::OpImage:
      values_[inst.result].samplerSlot = value(o[0]).samplerSlot;
      return true;
    case spv::OpImageQuerySizeLod: case spv::OpImageFetch: return lowerImageQuery(inst);
    case spv::OpImageSampleImplicitLod: case spv::OpImageSampleExplicitLod: case spv::OpImageSampleProjImplicitLod:
    case spv::OpImageSampleProjExplicitLod:
      return lowerImage(inst);
    case spv::OpFunctionCall: return fail("internal: a function call survived inlining");
    case spv::OpDPdx: case spv::OpDPdy: case spv::OpFwidth: case spv::OpDPdxFine: case spv::OpDPdyFine:
    case spv::OpDPdxCoarse: case spv::OpDPdyCoarse: case spv::OpFwidthFine: case spv::OpFwidthCoarse:
      return fail("derivatives (dFdx, dFdy, fwidth) are not supported yet");
    default: return fail("SPIR-V instruction " + std::to_string(op) + " is not supported");
  }
}

bool LoweringContext::lowerImage(const SpvInstruction& inst) {
  const auto& o = inst.operands;
  const int32_t slot = value(o[0]).samplerSlot;
  if (slot < 0 || size_t(slot) >= out_.samplers.size()) return fail("texture lookup without a known sampler");
  const bool cube = out_.samplers[size_t(slot)].dim == SamplerDim::Cube;
  const uint32_t n = cube ? 3 : 2;
  std::vector<IrReg> coord = comps(o[1]);
  const bool proj = inst.opcode == spv::OpImageSampleProjImplicitLod || inst.opcode == spv::OpImageSampleProjExplicitLod;
  if (proj) {
    const IrReg q = coord.back();
    for (uint32_t c = 0; c < n; ++c) coord[c] = op2(Op::FDIV, coord[c], q);
  }
  if (coord.size() < n) return fail("texture coordinate has too few components");
  const uint32_t mask = o.size() > 2 ? o[2] : 0;
  if (mask & ~uint32_t(spv::ImageOperandsBiasMask | spv::ImageOperandsLodMask))
    return fail("texture lookups with offsets or gradients are not supported yet");
  std::optional<IrReg> extra;
  Op opcode = cube ? Op::TEXCUBE : Op::TEX2D;
  if (mask & spv::ImageOperandsBiasMask) {
    extra = reg(o[3]);
    opcode = cube ? Op::TEXCUBEBIAS : Op::TEX2DBIAS;
  } else if (mask & spv::ImageOperandsLodMask) {
    extra = reg(o[3]);
    opcode = cube ? Op::TEXCUBELOD : Op::TEX2DLOD;
  }
  std::vector<IrReg> dst = {fresh(), fresh(), fresh(), fresh()};
  std::vector<IrReg> regs = dst;
  regs.insert(regs.end(), coord.begin(), coord.begin() + n);
  if (extra) regs.push_back(*extra);
  emit(opcode, regs, {uint16_t(slot)});
  values_[inst.result].comps = dst;
  return true;
}

// textureSize and texelFetch: integer coordinates, an explicit level.
bool LoweringContext::lowerImageQuery(const SpvInstruction& inst) {
  const auto& o = inst.operands;
  const int32_t slot = value(o[0]).samplerSlot;
  if (slot < 0 || size_t(slot) >= out_.samplers.size()) return fail("texture query without a known sampler");
  if (inst.opcode == spv::OpImageQuerySizeLod) {
    const std::vector<IrReg> size = {fresh(), fresh()};
    emit(Op::TEXSIZE, {size[0], size[1], reg(o[1])}, {uint16_t(slot)});
    values_[inst.result].comps = size;
    return true;
  }
  if (out_.samplers[size_t(slot)].dim != SamplerDim::Tex2D) return fail("texelFetch needs a 2D sampler");
  const uint32_t mask = o.size() > 2 ? o[2] : 0;
  if (mask & ~uint32_t(spv::ImageOperandsLodMask)) return fail("texelFetch with an offset is not supported yet");
  const IrReg lod = mask ? reg(o[3]) : constantI(0);
  const std::vector<IrReg> dst = {fresh(), fresh(), fresh(), fresh()};
  emit(Op::TEXFETCH, {dst[0], dst[1], dst[2], dst[3], reg(o[1], 0), reg(o[1], 1), lod}, {uint16_t(slot)});
  values_[inst.result].comps = dst;
  return true;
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
    values_[v.result].pointer = Pointer{place.space, place.base, type, std::nullopt, 0, 0,
                                        types_.components(type), place.samplerSlot};
  }
  // Private variables start at their initialiser or zero (GLSL leaves them
  // undefined; zero makes every run reproducible). Locals of main too.
  auto initialise = [&](const SpvInstruction& v) {
    const Pointer& p = *values_[v.result].pointer;
    if (p.samplerSlot >= 0) return;
    if (v.operands.size() > 1) store(p, comps(v.operands[1]));
  };
  for (const SpvInstruction& v : m_.globals)
    if (types_.storage(v.type) == spv::StorageClassPrivate) initialise(v);
  for (const SpvInstruction& v : function_->variables) {
    const uint32_t type = types_.pointee(v.type);
    line_ = v.line;
    if (types_.components(type) > limits_.maxTemporaryRegisters)
      return fail("local variable '" + m_.name(v.result) + "' needs " + std::to_string(types_.components(type)) +
                  " temporary registers, over the limit maxTemporaryRegisters = " +
                  std::to_string(limits_.maxTemporaryRegisters));
    values_[v.result].pointer = Pointer{Space::Local, out_.localRegisters, type, std::nullopt, 0, 0,
                                        types_.components(type), -1};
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
  emitRegion(function_->blocks.front().label, 0);
  // A return at the very end says nothing.
  if (!out_.code.empty() && out_.code.back().op == Op::RET) out_.code.pop_back();
  return !failed_;
}

}  // namespace lanevm::compiler
