#include "compiler/ir/CopyCoalescing.h"

#include <algorithm>

#include "compiler/ir/IrLiveness.h"
#include "compiler/ir/IrUses.h"

namespace lanevm::compiler {

namespace {

// A value merged from the sides of an if (a phi, one definition per side)
// whose one use is a copy into an output: the sides write the output
// themselves. Sound when the copy is the first instruction to touch the
// output (so no one needs the output's old value, 0, which is also what an
// unwritten value reads), no ret or kill comes first (which would make the
// output visible early), and no loop runs between the first definition and
// the copy (whose back edge could carry the value around).
void mergeIntoOutputs(IrCode& p) {
  const DefsAndUses du = countDefsAndUses(p);
  size_t firstExit = p.code.size(), firstOutputArray = p.code.size();
  std::vector<size_t> firstMention(p.outputRegisters, p.code.size());
  for (size_t i = 0; i < p.code.size(); ++i) {
    const IrInst& inst = p.code[i];
    if (vm::has(inst.op, vm::kExit)) firstExit = std::min(firstExit, i);
    const bool indexed = vm::isIndexed(inst.op);
    for (const IrReg& r : inst.regs) {
      if (r.space != Space::Output) continue;
      if (indexed) firstOutputArray = std::min(firstOutputArray, i);
      if (r.index >= firstMention.size()) firstMention.resize(r.index + 1, p.code.size());
      firstMention[r.index] = std::min(firstMention[r.index], i);
    }
  }
  std::vector<bool> dropped(p.code.size(), false);
  for (size_t m = 0; m < p.code.size(); ++m) {
    const IrInst& mov = p.code[m];
    if (mov.op != vm::Op::MOV || mov.regs[0].space != Space::Output || mov.regs[1].space != Space::Virtual) continue;
    const IrReg dst = mov.regs[0], src = mov.regs[1];
    if (du.defs[src.index] < 2 || du.uses[src.index] != 1 || du.lastDef[src.index] >= m) continue;
    if (firstMention[dst.index] != m || firstExit < m || firstOutputArray < m) continue;
    const size_t from = du.firstDef[src.index];
    bool clear = true;
    for (size_t i = from; clear && i < m; ++i) clear = !vm::has(p.code[i].op, vm::kLoop);
    if (!clear) continue;
    for (size_t i = from; i < m; ++i)
      for (IrReg& r : p.code[i].regs)
        if (r == src) r = dst;
    dropped[m] = true;
  }
  size_t i = 0;
  std::erase_if(p.code, [&](const IrInst&) { return dropped[i++]; });
}

// The analysis below costs instructions times tracked registers, in
// 64-bit words: past this (16 MiB), a program keeps its copies.
constexpr size_t kMaxLivenessWords = size_t(1) << 21;

// A copy between virtual registers whose values never need to be apart:
// the two become one register and the copy goes. These are mostly the
// copies the lowering puts on the sides of an if for a phi (`else mov %5,
// %2`), which the register allocator's linear intervals see as overlapping.
// Liveness over the structured code decides, as Chaitin's coalescing does:
// the two interfere where one is written while the other is live. A
// register read before any write (relying on the 0 it starts with) is left
// alone: the allocator keeps such a register across loops by its first
// read, which merging could hide.
void mergeNonInterfering(IrCode& p) {
  std::vector<size_t> copies;
  std::vector<uint32_t> tracked;
  std::vector<int32_t> slot(p.virtualRegisters, -1);
  auto track = [&](const IrReg& r) {
    if (slot[r.index] < 0) {
      slot[r.index] = int32_t(tracked.size());
      tracked.push_back(r.index);
    }
  };
  for (size_t i = 0; i < p.code.size(); ++i) {
    const IrInst& inst = p.code[i];
    if (inst.op != vm::Op::MOV || inst.regs[0].space != Space::Virtual || inst.regs[1].space != Space::Virtual ||
        inst.regs[0] == inst.regs[1])
      continue;
    copies.push_back(i);
    track(inst.regs[0]);
    track(inst.regs[1]);
  }
  if (copies.empty() || p.code.size() * ((tracked.size() + 63) / 64) > kMaxLivenessWords) return;
  Liveness live(p, tracked);
  std::vector<std::vector<size_t>> writers(tracked.size());
  for (size_t i = 0; i < p.code.size(); ++i)
    forEachRegister(p.code[i], [&](const IrReg& r, char letter) {
      if (r.space == Space::Virtual && slot[r.index] >= 0 && letter == 'd') writers[slot[r.index]].push_back(i);
    });
  std::vector<uint32_t> merged(tracked.size());  // each register's representative
  for (uint32_t k = 0; k < merged.size(); ++k) merged[k] = k;
  auto find = [&](uint32_t k) {
    while (merged[k] != k) k = merged[k] = merged[merged[k]];
    return k;
  };
  // `k` is written somewhere (but at `except`) where `other` is live after,
  // or is written there too (one instruction's destinations must differ).
  auto writtenWhileLive = [&](uint32_t k, uint32_t other, size_t except) {
    for (size_t i : writers[k]) {
      if (i == except) continue;
      if (live.liveAfter(i, other)) return true;
      bool both = false;
      forEachRegister(p.code[i], [&](const IrReg& r, char letter) {
        both = both || (letter == 'd' && r.space == Space::Virtual && slot[r.index] >= 0 &&
                        find(uint32_t(slot[r.index])) == other);
      });
      if (both) return true;
    }
    return false;
  };
  std::vector<bool> dropped(p.code.size(), false);
  for (size_t m : copies) {
    const uint32_t dst = find(uint32_t(slot[p.code[m].regs[0].index]));
    const uint32_t src = find(uint32_t(slot[p.code[m].regs[1].index]));
    if (dst != src) {
      if (live.liveAtEntry(dst) || live.liveAtEntry(src) || writtenWhileLive(dst, src, m) ||
          writtenWhileLive(src, dst, SIZE_MAX))
        continue;
      merged[dst] = src;
      live.merge(dst, src);
      writers[src].insert(writers[src].end(), writers[dst].begin(), writers[dst].end());
    }
    dropped[m] = true;
  }
  for (IrInst& inst : p.code)
    for (IrReg& r : inst.regs)
      if (r.space == Space::Virtual && slot[r.index] >= 0) r.index = tracked[find(uint32_t(slot[r.index]))];
  size_t i = 0;
  std::erase_if(p.code, [&](const IrInst&) { return dropped[i++]; });
}

}  // namespace

void coalesceCopies(IrCode& p) {
  mergeIntoOutputs(p);
  const DefsAndUses du = countDefsAndUses(p);
  std::vector<bool> dropped(p.code.size(), false);
  for (size_t m = 0; m < p.code.size(); ++m) {
    IrInst& mov = p.code[m];
    if (mov.op != vm::Op::MOV || mov.regs[1].space != Space::Virtual) continue;
    const IrReg src = mov.regs[1], dst = mov.regs[0];
    if (du.defs[src.index] != 1 || du.uses[src.index] != 1 || du.lastDef[src.index] >= m) continue;
    const size_t d = du.lastDef[src.index];
    bool clear = !dropped[d];
    for (size_t i = d + 1; clear && i < m; ++i)
      clear = dropped[i] || (!vm::isControl(p.code[i].op) && !mentions(p.code[i], dst));
    // The definition must not already read dst after another write of it.
    if (!clear || writes(p.code[d], dst)) continue;
    for (IrReg& r : p.code[d].regs)
      if (r == src) r = dst;
    dropped[m] = true;
  }
  size_t i = 0;
  std::erase_if(p.code, [&](const IrInst&) { return dropped[i++]; });
  mergeNonInterfering(p);
}

void dropSelfCopies(IrCode& p, const Allocation& a) {
  auto same = [&](const IrReg& x, const IrReg& y) {
    return x.space == Space::Virtual && y.space == Space::Virtual && a.physical[x.index] == a.physical[y.index];
  };
  std::erase_if(p.code, [&](const IrInst& inst) { return inst.op == vm::Op::MOV && same(inst.regs[0], inst.regs[1]); });
}

}  // namespace lanevm::compiler
