// Lowering, control flow: SPIR-V's structured blocks to the IR's nested
// if/else/endif and loop/loopcont/endloop, with each edge's phi values
// moved as parallel copies (compiler/ParallelCopy.h).
#include "compiler/lowering/LoweringContext.h"

#include <map>

#include <spirv/unified1/spirv.hpp>

#include "compiler/lowering/ParallelCopy.h"

namespace lanevm::compiler {

using vm::Op;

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
      if (t.operands.size() < 3) {
        fail("malformed OpBranchConditional");
        return 0;
      }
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
      if (stage_ != Stage::Fragment) {
        fail("discard outside a fragment shader");
        return 0;
      }
      emit(Op::KILL, {});
      return 0;
    case spv::OpUnreachable: return 0;
    default:
      fail("unsupported terminator (function return value?)");
      return 0;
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
      // The loop row takes its header's line (the loop merge's), not the line before the loop.
      if (b->merge->line) line_ = b->merge->line;
      emit(Op::LOOP, {});
      constructs_.push_back({true, cur, merge, cont, std::nullopt});
      for (const SpvInstruction& inst : b->body)
        if (!lower(inst)) return false;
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
      if (!lower(inst)) return false;
    cur = emitTerminator(*b, stop);
  }
  return !failed_;
}

}  // namespace lanevm::compiler
