#include "compiler/IrUses.h"

#include <algorithm>

namespace lanevm::compiler {

namespace {

// The register operands of a signature, in order, with whether each is written.
template <class F> void forEachRegister(const IrInst& inst, F f) {
  size_t k = 0;
  for (const char* s = vm::info(inst.op).signature; *s; ++s) {
    if (*s == 'n' || *s == 'k' || *s == 'p' || *s == 't') continue;
    f(inst.regs[k++], *s == 'd' || *s == 'w');
  }
}

}  // namespace

bool writes(const IrInst& inst, const IrReg& r) {
  bool found = false;
  forEachRegister(inst, [&](const IrReg& x, bool written) { found = found || (written && x == r); });
  return found;
}

bool mentions(const IrInst& inst, const IrReg& r) {
  return std::find(inst.regs.begin(), inst.regs.end(), r) != inst.regs.end();
}

DefsAndUses countDefsAndUses(const IrProgram& p) {
  DefsAndUses du{std::vector<uint32_t>(p.virtualRegisters, 0), std::vector<uint32_t>(p.virtualRegisters, 0),
                 std::vector<size_t>(p.virtualRegisters, 0), std::vector<size_t>(p.virtualRegisters, 0)};
  for (size_t i = 0; i < p.code.size(); ++i)
    forEachRegister(p.code[i], [&](const IrReg& r, bool written) {
      if (r.space != Space::Virtual) return;
      if (written && du.defs[r.index]++ == 0) du.firstDef[r.index] = i;
      if (written) du.lastDef[r.index] = i;
      else ++du.uses[r.index];
    });
  return du;
}

}  // namespace lanevm::compiler
