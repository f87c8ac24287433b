#include "compiler/ir/IrValidator.h"

#include "compiler/ir/IrText.h"
#include "vm/CodeStructure.h"

namespace lanevm::compiler {

namespace {

class Validator {
 public:
  explicit Validator(const IrCode& p) : p_(p), written_(p.virtualRegisters, false) {}

  std::string run() {
    if (p_.derivedUniforms > p_.uniformRegisters) return "more derived uniforms than uniform registers";
    if (std::string e = code(p_.preshader, true); !e.empty()) return "preshader: " + e;
    return code(p_.code, false);
  }

 private:
  uint32_t sizeOf(Space s) const {
    switch (s) {
      case Space::Constant: return uint32_t(p_.constants.size());
      case Space::Uniform: return p_.uniformRegisters;
      case Space::Input: return p_.inputRegisters;
      case Space::Output: return p_.outputRegisters;
      case Space::Local: return p_.localRegisters;
      case Space::Virtual: return p_.virtualRegisters;
    }
    return 0;
  }

  std::string code(const std::vector<IrInst>& list, bool preshader) {
    // The bytecode's nesting rules; the IR has no targets to check yet.
    vm::CodeStructure nesting([](uint32_t, uint32_t, std::string&) { return true; });
    std::vector<uint32_t> reads;
    for (size_t i = 0; i < list.size(); ++i) {
      const IrInst& inst = list[i];
      std::string e = instruction(inst, preshader, reads);
      if (e.empty()) nesting.step(uint32_t(i), inst.op, 1, e);
      if (!e.empty()) return "instruction " + std::to_string(i) + " (" + vm::info(inst.op).mnemonic + "): " + e;
    }
    if (std::string e; !nesting.finish(e)) return e;
    for (uint32_t v : reads)
      if (!written_[v]) return "%" + std::to_string(v) + " is read but never written";
    return "";
  }

  std::string instruction(const IrInst& inst, bool preshader, std::vector<uint32_t>& reads) {
    const char* sig = vm::info(inst.op).signature;
    size_t regs = 0, imms = 0;
    for (const char* s = sig; *s; ++s) {
      if (vm::isRegisterOperand(*s)) ++regs;
      else if (*s != 't') ++imms;
    }
    if (inst.regs.size() != regs || inst.imms.size() != imms)
      return "takes " + std::to_string(regs) + " registers and " + std::to_string(imms) + " immediates, has " +
             std::to_string(inst.regs.size()) + " and " + std::to_string(inst.imms.size());
    if (preshader && !vm::isPure(inst.op)) return "not pure, so not allowed in the preshader";
    if ((inst.precision == Precision::Low || inst.precision == Precision::Medium) && (sig[0] != 'd' || regs < 1 || vm::isControl(inst.op)))
      return "marked with a precision, but has no one result to round";
    if (vm::has(inst.op, vm::kFragmentOnly) && p_.stage != Stage::Fragment) return "only in a fragment shader";
    size_t r = 0, k = 0;
    for (const char* s = sig; *s; ++s) {
      if (*s == 't') continue;
      if (*s == 'n' || *s == 'k' || *s == 'p') {
        if (*s == 'p' && inst.imms[k] >= p_.samplers.size())
          return "sampler slot " + std::to_string(inst.imms[k]) + " does not exist";
        ++k;
        continue;
      }
      const IrReg& reg = inst.regs[r++];
      const bool write = *s == 'd' || *s == 'w';
      // An indexed operand is an array: n elements, k apart, each as wide as the load.
      uint32_t last = reg.index;
      if (*s == 'r' || *s == 'w') {
        const uint16_t n = inst.imms[k], stride = inst.imms[k + 1];
        if (n == 0 || stride == 0) return "an indexed access needs a count and a stride of at least 1";
        last = reg.index + (n - 1u) * stride + vm::indexedWidth(inst.op) - 1;
      }
      if (last >= sizeOf(reg.space))
        return "register " + printIrRegister(reg) + (last != reg.index ? " (to index " + std::to_string(last) + ")" : "") +
               " is outside its space of " + std::to_string(sizeOf(reg.space));
      if (write) {
        const bool derived = reg.space == Space::Uniform && reg.index >= p_.uniformRegisters - p_.derivedUniforms;
        if (preshader ? !derived : !(reg.space == Space::Output || reg.space == Space::Local || reg.space == Space::Virtual))
          return "writes " + printIrRegister(reg) + (preshader ? ", not a derived uniform" : ", which is read-only");
        if (reg.space == Space::Virtual) written_[reg.index] = true;
      } else {
        if (preshader && reg.space != Space::Constant && reg.space != Space::Uniform)
          return "reads " + printIrRegister(reg) + ", not a constant or a uniform";
        if (reg.space == Space::Virtual) reads.push_back(reg.index);
      }
    }
    return "";
  }

  const IrCode& p_;
  std::vector<bool> written_;
};

}  // namespace

std::string validateIr(const IrCode& program) { return Validator(program).run(); }

}  // namespace lanevm::compiler
