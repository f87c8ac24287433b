#include "vm/inspect/Tracer.h"

namespace lanevm::vm {

Tracer::Tracer(const StageCode& program, size_t invocation, Sink sink)
    : program_(program), invocation_(invocation), sink_(std::move(sink)) {}

void Tracer::batchEnd(const simd::BatchEvent&) {
  if (inBatch_) flush();
  inBatch_ = false;
}

void Tracer::batchStart(const simd::BatchEvent& batch) {
  inBatch_ = invocation_ >= batch.first && invocation_ < batch.first + batch.count;
  if (!inBatch_) return;
  lane_ = uint32_t(invocation_ - batch.first);
  lanes_ = batch.lanes;
  // The batch starts with its outputs and temporaries 0 (the interpreter clears them).
  shadow_.assign(program_.layout.total(), 0);
  written_.assign(program_.layout.total(), 0);
  writtenList_.clear();
  openLoops_.clear();
  visiting_ = false;
}

void Tracer::step(const simd::StepEvent& s) {
  if (!inBatch_) return;
  const Op op = static_cast<Op>(code_[s.pc]);
  const uint16_t* o = code_ + s.pc + 1;
  const bool active = (s.activeBefore >> lane_) & 1;
  const uint32_t line = StageCode::lineAt(program_.lines, originOf(s.pc));
  if (visiting_ && line != visit_.line) flush();
  if (!visiting_) {
    visit_ = TraceLine{};
    visit_.line = line;
    visit_.iteration = openLoops_.empty() ? 0 : openLoops_.back().second;
    visiting_ = true;
  }
  visit_.active |= active;
  auto lane = [&](uint32_t reg) { return s.file[size_t(reg) * lanes_ + lane_]; };
  if (active) {
    if (op == Op::IF) visit_.branch = lane(o[0]) != 0;
    // What the step wrote, as the lane now holds it.
    auto wrote = [&](uint32_t reg) {
      if (reg >= shadow_.size()) return;
      shadow_[reg] = lane(reg);
      if (!written_[reg]) {
        written_[reg] = 1;
        writtenList_.push_back(reg);
      }
    };
    const uint16_t* operand = o;
    for (const char* sig = info(op).signature; *sig; operand += operandUnits(*sig), ++sig) {
      if (*sig == 'd') wrote(*operand);
      if (*sig == 'w')  // an stx: anywhere in its array (count n, stride k follow)
        for (uint32_t r = 0; r < uint32_t(operand[3]) * operand[4]; ++r) wrote(*operand + r);
    }
  }
  if (op == Op::LOOP) openLoops_.push_back({s.pc, active ? 1u : 0u});
  if (op == Op::ENDLOOP && active && s.next < s.pc && !openLoops_.empty()) ++openLoops_.back().second;
  while (!openLoops_.empty() && loops_.left(openLoops_.back().first, s.next)) openLoops_.pop_back();
}

void Tracer::flush() {
  visiting_ = false;
  const RegisterLayout& l = program_.layout;
  auto report = [&](const std::vector<Binding>& list, uint32_t base) {
    for (const Binding& b : list) {
      const uint32_t first = base + b.first, end = first + b.registers();
      bool touched = false;
      for (uint32_t r = first; r < end && !touched; ++r) touched = r < written_.size() && written_[r];
      if (touched) visit_.values.push_back({&b, std::vector<uint32_t>(shadow_.begin() + first, shadow_.begin() + end)});
    }
  };
  report(program_.locals, l.temporaryBase());
  report(program_.outputs, l.outputBase());
  for (uint32_t r : writtenList_) written_[r] = 0;
  writtenList_.clear();
  sink_(visit_);
}

}  // namespace lanevm::vm
