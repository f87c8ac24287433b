#include "compiler/ir/IntegerPowers.h"

#include <bit>
#include <cmath>

namespace lanevm::compiler {

namespace {

// The exponent's whole value, if the operand is a constant in 1..16.
uint32_t wholeExponent(const IrCode& p, const IrReg& r) {
  if (r.space != Space::Constant || r.index >= p.constants.size()) return 0;
  const float n = std::bit_cast<float>(p.constants[r.index]);
  if (!(n >= 1.0f && n <= float(kLargestMultipliedPower)) || n != std::floor(n)) return 0;
  return uint32_t(n);
}

// dest = x^n, from the highest bit down: square for each bit after the
// first, and multiply by x for each set one. Only the last writes dest.
void multiplyOut(IrCode& p, std::vector<IrInst>& out, IrReg dest, IrReg x, uint32_t n, uint32_t line) {
  if (n == 1) {
    out.push_back({vm::Op::MOV, {dest, x}, {}, line});
    return;
  }
  std::vector<bool> timesX;  // per multiply: by x, or a squaring
  for (int bit = std::bit_width(n) - 2; bit >= 0; --bit) {
    timesX.push_back(false);
    if (n >> bit & 1) timesX.push_back(true);
  }
  IrReg result = x;
  for (size_t k = 0; k < timesX.size(); ++k) {
    const IrReg product = k + 1 == timesX.size() ? dest : IrReg{Space::Virtual, p.virtualRegisters++};
    out.push_back({vm::Op::FMUL, {product, result, timesX[k] ? x : result}, {}, line});
    result = product;
  }
}

void expand(IrCode& p, std::vector<IrInst>& code) {
  std::vector<IrInst> out;
  out.reserve(code.size());
  for (IrInst& inst : code) {
    const uint32_t n = inst.op == vm::Op::POW ? wholeExponent(p, inst.regs[2]) : 0;
    if (n == 0) {
      out.push_back(std::move(inst));
      continue;
    }
    multiplyOut(p, out, inst.regs[0], inst.regs[1], n, inst.line);
  }
  code = std::move(out);
}

}  // namespace

void expandIntegerPowers(IrCode& program) {
  expand(program, program.preshader);
  expand(program, program.code);
}

}  // namespace lanevm::compiler
