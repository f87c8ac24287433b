// The loops of a plan's code, for observers that follow which loops a batch
// is inside: a loop is left when the batch goes on past its endloop (it
// fell through, or a break jumped out) or to the end (every lane returned,
// or the loop budget stopped it).
#pragma once

#include <cstdint>
#include <vector>

#include "vm/Opcodes.h"

namespace lanevm::vm {

class PlanLoops {
 public:
  // `code` is verified code ending in a word of kOpCount.
  void read(const uint16_t* code) {
    endOf_.clear();
    std::vector<uint32_t> open;
    uint32_t pc = 0;
    for (; code[pc] != kOpCount; pc += instructionUnits(static_cast<Op>(code[pc]))) {
      const Op op = static_cast<Op>(code[pc]);
      if (opensLoop(op)) open.push_back(pc);
      if (closesLoop(op) && !open.empty()) {
        if (endOf_.size() <= open.back()) endOf_.resize(open.back() + 1);
        endOf_[open.back()] = pc;
        open.pop_back();
      }
    }
    end_ = pc;
  }
  uint32_t end() const { return end_; }  // the terminating word's offset
  // Whether a batch in the loop at `loopPc` that goes on to `next` has left it.
  bool left(uint32_t loopPc, uint32_t next) const {
    return next >= end_ || loopPc >= endOf_.size() || next > endOf_[loopPc];
  }

 private:
  std::vector<uint32_t> endOf_;  // at a loop's offset: its endloop's
  uint32_t end_ = 0;
};

}  // namespace lanevm::vm
