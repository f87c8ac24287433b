#include "compiler/ir/UniformityAnalysis.h"

namespace lanevm::compiler {

std::vector<bool> findUniformValues(const IrCode& p) {
  std::vector<uint32_t> defs(p.virtualRegisters, 0);
  for (const IrInst& inst : p.code)
    if (vm::info(inst.op).signature[0] == 'd')
      for (size_t k = 0; inst.regs.size() > k && vm::info(inst.op).signature[k] == 'd'; ++k)
        if (inst.regs[k].space == Space::Virtual) ++defs[inst.regs[k].index];
  std::vector<bool> uniform(p.virtualRegisters, false);
  auto isUniform = [&](const IrReg& r) {
    return r.space == Space::Constant || r.space == Space::Uniform || (r.space == Space::Virtual && uniform[r.index]);
  };
  // Definitions come before their uses in the structured code, except the
  // copies into phi registers, which have several definitions and are never uniform.
  for (const IrInst& inst : p.code) {
    if (!vm::isPure(inst.op) || inst.regs.empty()) continue;
    const IrReg& d = inst.regs[0];
    if (d.space != Space::Virtual || defs[d.index] != 1) continue;
    bool all = true;
    for (size_t k = 1; k < inst.regs.size(); ++k) all = all && isUniform(inst.regs[k]);
    uniform[d.index] = all;
  }
  return uniform;
}

}  // namespace lanevm::compiler
