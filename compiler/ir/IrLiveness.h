// Analysis: which virtual registers are live after each instruction, over
// the IR's structured control flow as one invocation runs it. The sides of
// an if exclude each other, endloop goes back to the loop's start, break and
// continue jump, ret ends the invocation. A SIMD batch runs both sides of a
// divergent if, but under masks that keep the other lanes' values, so one
// invocation's view is what a register has to honour.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "compiler/ir/Ir.h"

namespace lanevm::compiler {

// Where an invocation can go after each instruction: indices into `code`,
// code.size() being the end of the program.
std::vector<std::vector<uint32_t>> successorsOf(const std::vector<IrInst>& code);

// Liveness of a chosen set of virtual registers (the analysis costs
// instructions times tracked registers, so a pass tracks only those it asks
// about). Registers are named by their position in `tracked`.
class Liveness {
 public:
  Liveness(const IrCode& program, const std::vector<uint32_t>& tracked);

  // Live after instruction i: some path from there reads it before writing it.
  bool liveAfter(size_t i, uint32_t k) const { return test(out_, i * words_, k); }
  // Live where the program starts: read, on some path, before any write (the
  // 0 every register starts with).
  bool liveAtEntry(uint32_t k) const { return test(entry_, 0, k); }
  // Register `to` now also holds register `from`'s value wherever that was
  // live (the two were made one).
  void merge(uint32_t from, uint32_t to);

 private:
  static bool test(const std::vector<uint64_t>& bits, size_t base, uint32_t k) {
    return (bits[base + k / 64] >> (k % 64)) & 1;
  }
  size_t words_ = 0;
  std::vector<uint64_t> out_;    // per instruction, words_ words
  std::vector<uint64_t> entry_;  // words_ words
};

}  // namespace lanevm::compiler
