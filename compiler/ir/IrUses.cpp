#include "compiler/ir/IrUses.h"

#include <algorithm>

namespace lanevm::compiler {

bool writes(const IrInst& inst, const IrReg& r) {
  bool found = false;
  forEachRegister(inst, [&](const IrReg& x, char letter) { found = found || (isWrite(letter) && x == r); });
  return found;
}

bool mentions(const IrInst& inst, const IrReg& r) {
  return std::find(inst.regs.begin(), inst.regs.end(), r) != inst.regs.end();
}

DefsAndUses countDefsAndUses(const IrCode& p) {
  DefsAndUses du{std::vector<uint32_t>(p.virtualRegisters, 0), std::vector<uint32_t>(p.virtualRegisters, 0),
                 std::vector<size_t>(p.virtualRegisters, 0), std::vector<size_t>(p.virtualRegisters, 0)};
  for (size_t i = 0; i < p.code.size(); ++i)
    forEachRegister(p.code[i], [&](const IrReg& r, char letter) {
      if (r.space != Space::Virtual) return;
      const bool written = isWrite(letter);
      if (written && du.defs[r.index]++ == 0) du.firstDef[r.index] = i;
      if (written) du.lastDef[r.index] = i;
      else ++du.uses[r.index];
    });
  return du;
}

}  // namespace lanevm::compiler
