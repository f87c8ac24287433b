#include "compiler/ir/IrLiveness.h"

#include "compiler/ir/IrUses.h"
#include "vm/CodeStructure.h"

namespace lanevm::compiler {

std::vector<std::vector<uint32_t>> successorsOf(const std::vector<IrInst>& code) {
  const uint32_t n = uint32_t(code.size());
  std::vector<std::vector<uint32_t>> next(n);
  // The bytecode's nesting rules give each jump its target. Every IR
  // instruction counts as one unit here, so targets are indices (a loop
  // marker is one unit in the bytecode too: it has no operands).
  static_assert(vm::instructionUnits(vm::Op::LOOP) == 1);
  vm::CodeStructure nesting([&](uint32_t pc, uint32_t target, std::string&) {
    next[pc].push_back(target);
    return true;
  });
  std::string unused;
  for (uint32_t i = 0; i < n; ++i) {
    nesting.step(i, code[i].op, 1, unused);
    if (vm::fallsThrough(code[i].op)) next[i].push_back(i + 1);
  }
  return next;
}

Liveness::Liveness(const IrCode& p, const std::vector<uint32_t>& tracked) {
  const size_t n = p.code.size();
  words_ = (tracked.size() + 63) / 64;
  std::vector<int32_t> slot(p.virtualRegisters, -1);
  for (uint32_t k = 0; k < tracked.size(); ++k) slot[tracked[k]] = int32_t(k);
  // Each instruction's tracked reads and whole writes.
  std::vector<std::vector<uint32_t>> reads(n), kills(n);
  for (size_t i = 0; i < n; ++i)
    forEachRegister(p.code[i], [&](const IrReg& r, char letter) {
      if (r.space != Space::Virtual || slot[r.index] < 0) return;
      (letter == 'd' ? kills[i] : reads[i]).push_back(uint32_t(slot[r.index]));
    });
  const auto next = successorsOf(p.code);
  out_.assign(n * words_, 0);
  std::vector<uint64_t> in((n + 1) * words_, 0), live(words_);  // in of the end: nothing
  // Backwards to a fixed point: each round carries liveness once more
  // around every loop's back edge.
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = n; i-- > 0;) {
      std::fill(live.begin(), live.end(), 0);
      for (uint32_t s : next[i])
        for (size_t w = 0; w < words_; ++w) live[w] |= in[s * words_ + w];
      std::copy(live.begin(), live.end(), out_.begin() + i * words_);
      for (uint32_t k : kills[i]) live[k / 64] &= ~(uint64_t(1) << (k % 64));
      for (uint32_t k : reads[i]) live[k / 64] |= uint64_t(1) << (k % 64);
      for (size_t w = 0; w < words_; ++w) {
        changed = changed || in[i * words_ + w] != live[w];
        in[i * words_ + w] = live[w];
      }
    }
  }
  entry_.assign(in.begin(), in.begin() + words_);
}

void Liveness::merge(uint32_t from, uint32_t to) {
  if (words_ == 0) return;
  auto mergeIn = [&](std::vector<uint64_t>& bits, size_t base) {
    if (test(bits, base, from)) bits[base + to / 64] |= uint64_t(1) << (to % 64);
  };
  for (size_t base = 0; base < out_.size(); base += words_) mergeIn(out_, base);
  mergeIn(entry_, 0);
}

}  // namespace lanevm::compiler
