#include "compiler/lowering/ParallelCopy.h"

#include <algorithm>

namespace lanevm::compiler {

std::vector<Copy> sequentializeCopies(std::vector<Copy> pending, const std::function<IrReg()>& scratch) {
  std::erase_if(pending, [](const Copy& c) { return c.dst == c.src; });
  std::vector<Copy> moves;
  auto isSource = [&](const IrReg& r) {
    return std::any_of(pending.begin(), pending.end(), [&](const Copy& c) { return c.src == r; });
  };
  while (!pending.empty()) {
    auto ready = std::find_if(pending.begin(), pending.end(), [&](const Copy& c) { return !isSource(c.dst); });
    if (ready != pending.end()) {
      moves.push_back(*ready);
      pending.erase(ready);
      continue;
    }
    // Every destination is still to be read: all copies left are cycles.
    // Save one destination's value and read it from the scratch instead.
    const IrReg saved = pending.front().dst, temp = scratch();
    moves.push_back({temp, saved});
    for (Copy& c : pending)
      if (c.src == saved) c.src = temp;
  }
  return moves;
}

}  // namespace lanevm::compiler
