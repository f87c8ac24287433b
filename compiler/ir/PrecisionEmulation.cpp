#include "compiler/ir/PrecisionEmulation.h"

#include <algorithm>
#include <bit>

namespace lanevm::compiler {

using vm::Op;

namespace {

class Rounding {
 public:
  explicit Rounding(IrCode& p) : p_(p) {}

  void run(std::vector<IrInst>& code) {
    std::vector<IrInst> out;
    out.reserve(code.size());
    for (IrInst& inst : code) {
      const Precision precision = inst.precision;
      inst.precision = Precision::High;
      if (precision != Precision::Medium && precision != Precision::Low) {
        out.push_back(std::move(inst));
        continue;
      }
      const IrReg dest = inst.regs[0];
      IrReg value;
      if (inst.op == Op::MOV) {
        value = inst.regs[1];
      } else {
        value = fresh();
        inst.regs[0] = value;
        out.push_back(inst);
      }
      round(out, precision, dest, value, inst.line);
    }
    code = std::move(out);
  }

 private:
  IrReg fresh() { return {Space::Virtual, p_.virtualRegisters++}; }

  IrReg constantF(float f) {
    const uint32_t bits = std::bit_cast<uint32_t>(f);
    auto at = std::find(p_.constants.begin(), p_.constants.end(), bits);
    if (at == p_.constants.end()) at = p_.constants.insert(p_.constants.end(), bits);
    return {Space::Constant, uint32_t(at - p_.constants.begin())};
  }

  void round(std::vector<IrInst>& out, Precision precision, IrReg dest, IrReg value, uint32_t line) {
    auto op = [&](Op o, std::vector<IrReg> regs) { out.push_back({o, std::move(regs), {}, line}); };
    if (precision == Precision::Medium) {
      const IrReg half = fresh();
      op(Op::F2H, {half, value});
      op(Op::H2F, {dest, half});
      return;
    }
    const IrReg scaled = fresh(), steps = fresh(), back = fresh();
    op(Op::FMUL, {scaled, value, constantF(256.0f)});
    op(Op::ROUNDEVEN, {steps, scaled});
    op(Op::FMUL, {back, steps, constantF(1.0f / 256.0f)});
    op(Op::CLAMP, {dest, back, constantF(-2.0f), constantF(2.0f)});
  }

  IrCode& p_;
};

}  // namespace

void emulatePrecision(IrCode& program) {
  Rounding rounding(program);
  rounding.run(program.preshader);
  rounding.run(program.code);
}

}  // namespace lanevm::compiler
