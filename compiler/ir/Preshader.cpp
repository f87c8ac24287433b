#include "compiler/ir/Preshader.h"

#include "compiler/ir/UniformityAnalysis.h"

namespace lanevm::compiler {

void splitPreshader(IrCode& p) {
  const std::vector<bool> uniform = findUniformValues(p);
  std::vector<int64_t> derived(p.virtualRegisters, -1);
  auto rewrite = [&](IrInst& inst) {
    for (IrReg& r : inst.regs)
      if (r.space == Space::Virtual && derived[r.index] >= 0) r = {Space::Uniform, uint32_t(derived[r.index])};
  };
  std::vector<IrInst> perInvocation;
  for (IrInst& inst : p.code) {
    // Only a value's definition moves (its first operand is the destination);
    // an if on a uniform value stays, as a uniform branch.
    const bool defines = vm::info(inst.op).signature[0] == 'd';
    const bool hoist = defines && inst.regs[0].space == Space::Virtual && uniform[inst.regs[0].index];
    if (hoist) derived[inst.regs[0].index] = p.uniformRegisters + p.derivedUniforms++;
    rewrite(inst);
    (hoist ? p.preshader : perInvocation).push_back(std::move(inst));
  }
  p.code = std::move(perInvocation);
  p.uniformRegisters += p.derivedUniforms;
}

}  // namespace lanevm::compiler
