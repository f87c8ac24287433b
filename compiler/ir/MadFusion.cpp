#include "compiler/ir/MadFusion.h"

#include "compiler/ir/IrUses.h"

namespace lanevm::compiler {

namespace {

// Can `a * b`, computed at `from`, be computed at `to` instead?
bool unchangedBetween(const IrCode& p, const std::vector<bool>& dropped, size_t from, size_t to, const IrReg& a,
                      const IrReg& b) {
  auto inArray = [](const IrReg& r) { return r.space == Space::Local || r.space == Space::Output; };
  for (size_t i = from + 1; i < to; ++i) {
    if (dropped[i]) continue;
    const IrInst& inst = p.code[i];
    if (vm::isControl(inst.op) || writes(inst, a) || writes(inst, b)) return false;
    if (inst.op == vm::Op::STX && (inArray(a) || inArray(b))) return false;  // may write either
  }
  return true;
}

}  // namespace

void fuseMultiplyAdds(IrCode& p) {
  const DefsAndUses du = countDefsAndUses(p);
  std::vector<bool> dropped(p.code.size(), false);
  for (size_t i = 0; i < p.code.size(); ++i) {
    IrInst& add = p.code[i];
    if (add.op != vm::Op::FADD) continue;
    for (int side = 1; side <= 2; ++side) {
      const IrReg t = add.regs[side];
      if (t.space != Space::Virtual || du.defs[t.index] != 1 || du.uses[t.index] != 1) continue;
      const size_t m = du.lastDef[t.index];
      const IrInst& mul = p.code[m];
      if (m >= i || dropped[m] || mul.op != vm::Op::FMUL) continue;
      if (!unchangedBetween(p, dropped, m, i, mul.regs[1], mul.regs[2])) continue;
      add = IrInst{vm::Op::MAD, {add.regs[0], mul.regs[1], mul.regs[2], add.regs[3 - side]}, {}, add.line};
      dropped[m] = true;
      break;
    }
  }
  size_t i = 0;
  std::erase_if(p.code, [&](const IrInst&) { return dropped[i++]; });
}

}  // namespace lanevm::compiler
