#include "compiler/ir/IrText.h"

#include <algorithm>
#include <sstream>

#include "vm/AsmSyntax.h"

namespace lanevm::compiler {

namespace {

using vm::asmtext::trim;

constexpr const char* kPrefixes[] = {"c", "u", "in", "out", "l", "%"};  // by Space

std::string regName(const IrReg& r, const Allocation* allocation) {
  if (allocation && r.space == Space::Virtual) return "r" + std::to_string(allocation->physical[r.index]);
  if (allocation && r.space == Space::Local) return "r" + std::to_string(r.index);
  return kPrefixes[size_t(r.space)] + std::to_string(r.index);
}

// A precision mark, before the mnemonic as GLSL writes its qualifiers.
// Precision::None and High print nothing: neither is rounded.
constexpr const char* kPrecisionPrefixes[] = {"", "lowp ", "mediump ", ""};  // by Precision

const char* precisionPrefix(Precision p) { return kPrecisionPrefixes[size_t(p)]; }

void printCode(std::ostringstream& out, const std::vector<IrInst>& code, const Allocation* allocation) {
  uint32_t line = 0;
  int depth = 0;
  for (const IrInst& inst : code) {
    if (inst.line && inst.line != line) out << "; line " << (line = inst.line) << "\n";
    if (vm::has(inst.op, vm::kCloses)) --depth;
    out << std::string(size_t(std::max(depth, 0)) * 2, ' ') << precisionPrefix(inst.precision)
        << vm::info(inst.op).mnemonic;
    size_t r = 0, k = 0;
    bool first = true;
    for (const char* s = vm::info(inst.op).signature; *s; ++s) {
      if (*s == 't') continue;  // the IR has no jump targets
      out << (first ? " " : ", ");
      first = false;
      if (vm::isRegisterOperand(*s)) {
        out << (r < inst.regs.size() ? regName(inst.regs[r], allocation) : "?");
        ++r;
      } else {
        out << (k < inst.imms.size() ? vm::asmtext::immediate(*s, inst.imms[k]) : "?");
        ++k;
      }
    }
    out << "\n";
    if (vm::has(inst.op, vm::kOpens)) ++depth;
  }
}

std::string print(const IrCode& p, const Allocation* allocation) {
  std::ostringstream out;
  out << "; registers: " << p.constants.size() << " constant, " << p.uniformRegisters << " uniform, "
      << p.inputRegisters << " input, " << p.outputRegisters << " output, " << p.localRegisters << " local, "
      << p.virtualRegisters << " virtual; " << p.derivedUniforms << " derived\n";
  for (size_t i = 0; i < p.constants.size(); ++i)
    out << "; c" << i << " = " << vm::asmtext::constantText(p.constants[i]) << "\n";
  for (size_t i = 0; i < p.samplers.size(); ++i)
    out << "; sampler slot " << i << ": " << glslName({ScalarKind::Sampler, 1, 1, p.samplers[i].dim}) << " "
        << p.samplers[i].name << "\n";
  if (!p.preshader.empty()) {
    out << "; preshader\n";
    printCode(out, p.preshader, allocation);
  }
  out << "; code\n";
  printCode(out, p.code, allocation);
  return out.str();
}

class Parser {
 public:
  explicit Parser(IrCode& p) : p_(p) {}

  bool line(std::string_view text, std::string& why) {
    text = trim(text);
    if (text.empty()) return true;
    if (text[0] == ';') return comment(trim(text.substr(1)), why);
    return instruction(trim(text.substr(0, text.find(';'))), why);
  }

  void finish() {
    if (sized_) return;
    // Without a registers line: each space as large as its largest index.
    auto grow = [](uint32_t& size, const IrReg& r) { size = std::max(size, r.index + 1); };
    uint32_t constants = uint32_t(p_.constants.size());
    for (const auto* code : {&p_.preshader, &p_.code})
      for (const IrInst& inst : *code)
        for (const IrReg& r : inst.regs) {
          switch (r.space) {
            case Space::Constant: grow(constants, r); break;
            case Space::Uniform: grow(p_.uniformRegisters, r); break;
            case Space::Input: grow(p_.inputRegisters, r); break;
            case Space::Output: grow(p_.outputRegisters, r); break;
            case Space::Local: grow(p_.localRegisters, r); break;
            case Space::Virtual: grow(p_.virtualRegisters, r); break;
          }
        }
    p_.constants.resize(constants, 0);
  }

 private:
  bool comment(std::string_view c, std::string& why) {
    if (c.substr(0, 11) == "registers: ") return registers(c.substr(11), why);
    if (c == "preshader") {
      code_ = &p_.preshader;
      return true;
    }
    if (c == "code") {
      code_ = &p_.code;
      return true;
    }
    if (c.substr(0, 5) == "line ") {
      std::string_view prefix;
      if (!vm::asmtext::splitRegister(c, prefix, line_)) {
        why = "a line mark needs a number";
        return false;
      }
      return true;
    }
    if (c.substr(0, 13) == "sampler slot ") {
      const size_t colon = c.find(": ");
      const std::string_view rest = colon == std::string_view::npos ? std::string_view() : c.substr(colon + 2);
      BasicType type;
      if (!vm::asmtext::readBasicType(rest.substr(0, rest.find(' ')), type) || type.kind != ScalarKind::Sampler) {
        why = "a sampler slot is 'sampler slot N: TYPE NAME'";
        return false;
      }
      const size_t space = rest.find(' ');
      p_.samplers.push_back({space == std::string_view::npos ? "" : std::string(rest.substr(space + 1)), type.sampler});
      return true;
    }
    if (c.size() > 1 && c[0] == 'c' && c.find(" = ") != std::string_view::npos) {
      uint32_t index = 0, bits = 0;
      std::string_view prefix;
      const size_t eq = c.find(" = ");
      if (!vm::asmtext::splitRegister(c.substr(0, eq), prefix, index) || prefix != "c" ||
          index > p_.constants.size() || !vm::asmtext::readConstant(c.substr(eq + 3), bits)) {
        why = "constants are '; cN = VALUE', in order from c0";
        return false;
      }
      if (index == p_.constants.size()) p_.constants.push_back(bits);
      else p_.constants[index] = bits;  // sized by the registers line
    }
    return true;
  }

  // "1 constant, 0 uniform, 4 input, 4 output, 0 local, 2 virtual; 0 derived"
  bool registers(std::string_view text, std::string& why) {
    std::istringstream in{std::string(text)};
    uint32_t constants = 0;
    std::string word[7];
    if (!(in >> constants >> word[0] >> p_.uniformRegisters >> word[1] >> p_.inputRegisters >> word[2] >>
          p_.outputRegisters >> word[3] >> p_.localRegisters >> word[4] >> p_.virtualRegisters >> word[5] >>
          p_.derivedUniforms >> word[6]) ||
        word[0] != "constant," || word[5] != "virtual;" || word[6] != "derived") {
      why = "the registers line is '; registers: N constant, N uniform, N input, N output, N local, "
            "N virtual; N derived'";
      return false;
    }
    p_.constants.resize(constants, 0);
    sized_ = true;
    return true;
  }

  bool reg(std::string_view text, IrReg& r, std::string& why) {
    std::string_view prefix;
    uint32_t n = 0;
    if (vm::asmtext::splitRegister(text, prefix, n)) {
      for (size_t s = 0; s < std::size(kPrefixes); ++s) {
        if (prefix == kPrefixes[s]) {
          r = {Space(s), n};
          return true;
        }
      }
    }
    why = "'" + std::string(text) + "' is not a register (c, u, in, out, l or % and a number)";
    return false;
  }

  bool instruction(std::string_view text, std::string& why) {
    Precision precision = Precision::High;
    for (Precision p : {Precision::Low, Precision::Medium}) {
      if (text.starts_with(kPrecisionPrefixes[size_t(p)])) {
        precision = p;
        text.remove_prefix(std::string_view(kPrecisionPrefixes[size_t(p)]).size());
      }
    }
    std::string_view mnemonic;
    std::vector<std::string_view> operands;
    vm::asmtext::splitInstruction(text, mnemonic, operands);
    const std::optional<vm::Op> op = vm::asmtext::opcodeNamed(mnemonic);
    if (!op) {
      why = "unknown instruction '" + std::string(mnemonic) + "'";
      return false;
    }
    IrInst inst{*op, {}, {}, line_, precision};
    size_t k = 0;
    for (const char* s = vm::info(*op).signature; *s; ++s) {
      if (*s == 't') continue;
      if (k >= operands.size()) {
        why = std::string(mnemonic) + " needs more operands than " + std::to_string(operands.size());
        return false;
      }
      if (vm::isRegisterOperand(*s)) {
        if (!reg(operands[k++], inst.regs.emplace_back(), why)) return false;
        continue;
      }
      uint32_t value = 0;
      if (!vm::asmtext::readImmediate(*s, operands[k], value) || value > 0xffff) {
        why = "'" + std::string(operands[k]) + "' should read like '" + vm::asmtext::immediate(*s, 1) + "'";
        return false;
      }
      inst.imms.push_back(uint16_t(value));
      ++k;
    }
    if (k != operands.size()) {
      why = std::string(mnemonic) + " has " + std::to_string(operands.size() - k) + " operands too many";
      return false;
    }
    code_->push_back(std::move(inst));
    return true;
  }

  IrCode& p_;
  std::vector<IrInst>* code_ = &p_.code;
  uint32_t line_ = 0;
  bool sized_ = false;
};

}  // namespace

std::string printIr(const IrCode& program) { return print(program, nullptr); }
std::string printIrRegister(const IrReg& reg) { return regName(reg, nullptr); }
std::string printIr(const IrCode& program, const Allocation& allocation) { return print(program, &allocation); }

bool parseIr(std::string_view text, IrCode& program, std::string& error) {
  program = IrCode{};
  Parser parser(program);
  if (!vm::asmtext::readLines(text, [&](std::string_view line, std::string& why) { return parser.line(line, why); },
                              error))
    return false;
  parser.finish();
  return true;
}

}  // namespace lanevm::compiler
