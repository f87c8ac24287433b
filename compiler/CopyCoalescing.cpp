#include "compiler/CopyCoalescing.h"

#include <algorithm>

namespace lanevm::compiler {

namespace {

bool isMarker(vm::Op op) { return vm::info(op).signature[0] != 'd' && op != vm::Op::STX; }

bool writes(const IrInst& inst, const IrReg& r) {
  size_t k = 0;
  for (const char* s = vm::info(inst.op).signature; *s; ++s) {
    if (*s == 'n' || *s == 'k' || *s == 'p' || *s == 't') continue;
    if ((*s == 'd' || *s == 'w') && inst.regs[k] == r) return true;
    ++k;
  }
  return false;
}

bool mentions(const IrInst& inst, const IrReg& r) {
  return std::find(inst.regs.begin(), inst.regs.end(), r) != inst.regs.end();
}

}  // namespace

void coalesceCopies(IrProgram& p) {
  // Definitions and uses of each virtual register.
  std::vector<uint32_t> defs(p.virtualRegisters, 0), uses(p.virtualRegisters, 0);
  std::vector<size_t> defAt(p.virtualRegisters, 0);
  for (size_t i = 0; i < p.code.size(); ++i) {
    const IrInst& inst = p.code[i];
    size_t k = 0;
    for (const char* s = vm::info(inst.op).signature; *s; ++s) {
      if (*s == 'n' || *s == 'k' || *s == 'p' || *s == 't') continue;
      const IrReg& r = inst.regs[k++];
      if (r.space != Space::Virtual) continue;
      if (*s == 'd') ++defs[r.index], defAt[r.index] = i;
      else ++uses[r.index];
    }
  }
  std::vector<bool> dropped(p.code.size(), false);
  for (size_t m = 0; m < p.code.size(); ++m) {
    IrInst& mov = p.code[m];
    if (mov.op != vm::Op::MOV || mov.regs[1].space != Space::Virtual) continue;
    const IrReg src = mov.regs[1], dst = mov.regs[0];
    if (defs[src.index] != 1 || uses[src.index] != 1 || defAt[src.index] >= m) continue;
    const size_t d = defAt[src.index];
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
