#include "compiler/CopyCoalescing.h"

#include <algorithm>

#include "compiler/IrUses.h"

namespace lanevm::compiler {

void coalesceCopies(IrProgram& p) {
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
      clear = dropped[i] || (!isMarker(p.code[i].op) && !mentions(p.code[i], dst));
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
