#include "compiler/CopyCoalescing.h"

#include <algorithm>

#include "compiler/IrUses.h"

namespace lanevm::compiler {

namespace {

// A value merged from the sides of an if (a phi, one definition per side)
// whose one use is a copy into an output: the sides write the output
// themselves. Sound when the copy is the first instruction to touch the
// output (so no one needs the output's old value, 0, which is also what an
// unwritten value reads), no ret or kill comes first (which would make the
// output visible early), and no loop runs between the first definition and
// the copy (whose back edge could carry the value around).
void mergeIntoOutputs(IrProgram& p) {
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

}  // namespace

void coalesceCopies(IrProgram& p) {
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
}

void dropSelfCopies(IrProgram& p, const Allocation& a) {
  auto same = [&](const IrReg& x, const IrReg& y) {
    return x.space == Space::Virtual && y.space == Space::Virtual && a.physical[x.index] == a.physical[y.index];
  };
  std::erase_if(p.code, [&](const IrInst& inst) { return inst.op == vm::Op::MOV && same(inst.regs[0], inst.regs[1]); });
}

}  // namespace lanevm::compiler
