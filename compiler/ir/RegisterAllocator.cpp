#include "compiler/ir/RegisterAllocator.h"

#include <algorithm>
#include <functional>
#include <queue>

#include "compiler/ir/IrUses.h"

namespace lanevm::compiler {

namespace {

constexpr uint32_t kNone = UINT32_MAX;

// Positions: instruction i reads at 2i and writes at 2i + 1, so a register
// whose last read is at i can be written again by i itself (every handler
// reads all its sources before it writes).
struct Interval {
  uint32_t start = kNone, end = 0;
  bool readFirst = false;  // read before any write: live into the code where it starts
};

std::vector<std::pair<uint32_t, uint32_t>> loopSpans(const std::vector<IrInst>& code) {
  std::vector<std::pair<uint32_t, uint32_t>> spans;
  std::vector<uint32_t> open;
  for (uint32_t i = 0; i < code.size(); ++i) {
    if (vm::opensLoop(code[i].op)) open.push_back(i);
    if (vm::closesLoop(code[i].op) && !open.empty()) {
      spans.push_back({2 * open.back(), 2 * i + 1});
      open.pop_back();
    }
  }
  return spans;
}

}  // namespace

Allocation allocateRegisters(const IrCode& p) {
  std::vector<Interval> live(p.virtualRegisters);
  for (uint32_t i = 0; i < p.code.size(); ++i) {
    forEachRegister(p.code[i], [&](const IrReg& reg, char letter) {
      if (reg.space != Space::Virtual) return;
      Interval& v = live[reg.index];
      const uint32_t at = letter == 'd' ? 2 * i + 1 : 2 * i;
      if (v.start == kNone) v.readFirst = letter != 'd';
      v.start = std::min(v.start, at);
      v.end = std::max(v.end, at);
    });
  }
  // Stretch intervals over the loops they cross, until nothing changes
  // (stretching over an inner loop can make one cross an outer loop).
  const auto loops = loopSpans(p.code);
  for (bool changed = true; changed;) {
    changed = false;
    for (Interval& v : live) {
      if (v.start == kNone) continue;
      for (const auto& [begin, end] : loops) {
        const bool overlaps = v.start <= end && v.end >= begin;
        const bool inside = v.start >= begin && v.end <= end;
        if (!overlaps || (inside && !v.readFirst)) continue;
        if (v.start > begin || v.end < end) {
          v.start = std::min(v.start, begin);
          v.end = std::max(v.end, end);
          changed = true;
        }
      }
    }
  }

  Allocation a;
  a.physical.assign(p.virtualRegisters, 0);
  std::vector<uint32_t> order;
  for (uint32_t v = 0; v < live.size(); ++v)
    if (live[v].start != kNone) order.push_back(v);
  std::sort(order.begin(), order.end(), [&](uint32_t x, uint32_t y) { return live[x].start < live[y].start; });
  using Active = std::pair<uint32_t, uint32_t>;  // (end, physical)
  std::priority_queue<Active, std::vector<Active>, std::greater<>> active;
  std::priority_queue<uint32_t, std::vector<uint32_t>, std::greater<>> free;
  uint32_t used = 0;
  for (uint32_t v : order) {
    while (!active.empty() && active.top().first < live[v].start) {
      free.push(active.top().second);
      active.pop();
    }
    uint32_t reg;
    if (free.empty()) {
      reg = used++;
    } else {
      reg = free.top();
      free.pop();
    }
    a.physical[v] = p.localRegisters + reg;
    active.push({live[v].end, reg});
  }
  a.temporaries = p.localRegisters + used;
  return a;
}

}  // namespace lanevm::compiler
