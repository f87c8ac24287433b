#include "vm/inspect/Profiler.h"

#include <algorithm>
#include <bit>

namespace lanevm::vm {

Profiler::Profiler(const StageCode& program, ProfileCounts& counts) : counts_(counts) {
  counts_.instructions.resize(std::max(counts_.instructions.size(), program.code.size()));
}

void Profiler::began() {
  ++counts_.draws;
  for (const DecidedOrigins::Branch& b : decidedBranches())
    ++(b.taken ? counts_.branches[b.pc].uniformTaken : counts_.branches[b.pc].uniformNotTaken);
}

void Profiler::batchStart(const simd::BatchEvent& batch) {
  counts_.lanes = batch.lanes;
  ++counts_.batches;
  counts_.invocations += batch.count;
  open_.clear();
}

void Profiler::step(const simd::StepEvent& s) {
  const Op op = static_cast<Op>(code_[s.pc]);
  const uint32_t origin = originOf(s.pc);
  ProfileCounts::Instruction& counted = counts_.instructions[origin];
  ++counted.executed;
  counted.activeLanes += uint32_t(std::popcount(s.activeBefore));
  const bool jumped = s.next != s.pc + instructionUnits(op);

  if (has(op, kConditional) && s.activeBefore != 0) {
    ProfileCounts::Branch& b = counts_.branches[origin];
    // An if that jumps had no lane take it; a break that jumps took the
    // loop's last lanes out with it, and one that leaves none active took
    // every active lane.
    const bool taken = op == Op::IF ? !jumped && s.activeAfter == s.activeBefore : jumped || s.activeAfter == 0;
    const bool none = op == Op::IF ? jumped : s.activeAfter == s.activeBefore;
    ++(taken ? b.coherentTaken : none ? b.coherentNotTaken : b.divergent);
  }
  if (op == Op::LOOP) {
    OpenLoop loop;
    loop.pc = s.pc;
    loop.entered = s.activeBefore;
    open_.push_back(loop);
  } else if (op == Op::LOOPCONT && !open_.empty()) {
    // An iteration is done for each lane that reaches the continue part.
    for (uint32_t bits = s.activeAfter & open_.back().entered; bits; bits &= bits - 1)
      ++open_.back().trips[std::countr_zero(bits)];
  } else if (op == Op::ENDLOOP && s.stopped != 0 && !open_.empty()) {
    ++counts_.loops[originOf(open_.back().pc)].overBudget;
  }
  while (!open_.empty() && loops_.left(open_.back().pc, s.next)) closeLoop();
}

void Profiler::batchEnd(const simd::BatchEvent&) {
  while (!open_.empty()) closeLoop();
}

void Profiler::closeLoop() {
  const OpenLoop& open = open_.back();
  ProfileCounts::Loop& loop = counts_.loops[originOf(open.pc)];
  ++loop.batchEntries;
  for (uint32_t bits = open.entered; bits; bits &= bits - 1) {
    const uint64_t trips = open.trips[std::countr_zero(bits)];
    ++loop.invocations;
    loop.tripSum += trips;
    loop.tripMin = std::min(loop.tripMin, trips);
    loop.tripMax = std::max(loop.tripMax, trips);
  }
  open_.pop_back();
}

}  // namespace lanevm::vm
