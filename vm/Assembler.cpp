#include "vm/Assembler.h"

#include "vm/AsmSyntax.h"
#include "vm/CodeStructure.h"

namespace lanevm::vm {

namespace {

using asmtext::trim;

class Reader {
 public:
  explicit Reader(StageCode& p) : p_(p) {}

  bool line(std::string_view text, std::string& why) {
    text = trim(text);
    if (text.empty()) return true;
    if (text[0] == ';') return comment(trim(text.substr(1)), why);
    return instruction(trim(text.substr(0, text.find(';'))), why);  // a comment may follow
  }

  bool finish(std::string& why) {
    // Targets written "@": from the nesting, where it is whole (a verifier
    // test may assemble broken nesting on purpose; those stay 0).
    std::vector<uint16_t> linked = p_.code;
    std::string ignored;
    if (!unlinked_.empty() && linkJumps(linked, ignored))
      for (uint32_t at : unlinked_) {
        p_.code[at] = linked[at];
        p_.code[at + 1] = linked[at + 1];
      }
    if (!haveLayout_ && !p_.code.empty()) {
      why = "no registers line before the code";
      return false;
    }
    return true;
  }

 private:
  bool comment(std::string_view c, std::string& why) {
    if (c.substr(0, 17) == "lanevm bytecode: ") {
      p_.stage = c.substr(17, 6) == "vertex" ? Stage::Vertex : Stage::Fragment;
      if (const size_t from = c.find(" from "); from != std::string_view::npos) p_.sourceName = c.substr(from + 6);
      return true;
    }
    if (const size_t at = c.find("registers: "); at != std::string_view::npos) return layout(c.substr(at + 11), why);
    if (c == "uniforms:") {
      table_ = &p_.uniforms;
      prefix_ = "u";
      return true;
    }
    if (c == "inputs:") {
      table_ = &p_.inputs;
      prefix_ = "in";
      return true;
    }
    if (c == "outputs:") {
      table_ = &p_.outputs;
      prefix_ = "out";
      return true;
    }
    if (c.substr(0, 13) == "sampler slot ") return sampler(c.substr(13), why);
    if (c.substr(0, 10) == "preshader:") {
      const size_t dots = c.rfind("..u"), u = c.rfind(" u", dots);
      uint32_t first = 0, last = 0;
      std::string_view prefix;
      if (dots == std::string_view::npos || u == std::string_view::npos ||
          !asmtext::splitRegister(c.substr(u + 1, dots - u - 1), prefix, first) ||
          !asmtext::splitRegister(c.substr(dots + 2), prefix, last) || last < first) {
        why = "a preshader line needs its registers: into uA..uB";
        return false;
      }
      p_.derivedUniforms = uint16_t(last - first + 1);
      code_ = &p_.preshader;
      lines_ = &p_.preshaderLines;
      return true;
    }
    if (c == "per-invocation code") {
      code_ = &p_.code;
      lines_ = &p_.lines;
      return true;
    }
    if (c.substr(0, 5) == "line ") {
      uint32_t line = 0;
      std::string_view prefix;
      if (!asmtext::splitRegister(c.substr(0, c.find(':')), prefix, line)) {
        why = "a line mark needs a number";
        return false;
      }
      lines_->push_back({uint32_t(code_->size()), line});
      return true;
    }
    if (c.size() > 1 && c[0] == 'c' && c.find(" = ") != std::string_view::npos) return constant(c, why);
    if (table_ && c.substr(0, prefix_.size()) == prefix_) return binding(c, why);
    return true;  // any other comment
  }

  bool layout(std::string_view text, std::string& why) {
    uint16_t* fields[] = {&l().constants, &l().uniforms, &l().inputs, &l().outputs, &l().temporaries};
    const char* names[] = {"constant", "uniform", "input", "output", "temporary"};
    for (size_t k = 0; k < 5; ++k) {
      const size_t space = text.find(' ');
      uint32_t n = 0;
      std::string_view unused;
      if (space == std::string_view::npos || !asmtext::splitRegister("r" + std::string(text.substr(0, space)), unused, n) ||
          trim(text.substr(space)).substr(0, std::char_traits<char>::length(names[k])) != names[k] || n > 0xffff) {
        why = std::string("the registers line needs five counts: ... ") + names[k];
        return false;
      }
      *fields[k] = uint16_t(n);
      const size_t comma = text.find(',');
      text = comma == std::string_view::npos ? std::string_view() : trim(text.substr(comma + 1));
    }
    haveLayout_ = true;
    return true;
  }

  // "u0..u3  vec4[2] name" or "in0  float name".
  bool binding(std::string_view row, std::string& why) {
    const size_t space = row.find(' ');
    const std::string_view range = row.substr(0, space);
    std::string_view rest = trim(row.substr(space == std::string_view::npos ? row.size() : space));
    const size_t typeEnd = rest.find(' ');
    std::string_view type = rest.substr(0, typeEnd);
    Binding b;
    b.name = std::string(trim(rest.substr(typeEnd == std::string_view::npos ? rest.size() : typeEnd)));
    if (const size_t bracket = type.find('['); bracket != std::string_view::npos) {
      std::string_view prefix;
      if (!asmtext::splitRegister("a" + std::string(type.substr(bracket + 1, type.size() - bracket - 2)), prefix,
                                  b.arraySize)) {
        why = "bad array size in '" + std::string(type) + "'";
        return false;
      }
      type = type.substr(0, bracket);
    }
    uint32_t first = 0;
    std::string_view prefix;
    if (!asmtext::readBasicType(type, b.type) || !asmtext::splitRegister(range.substr(0, range.find("..")), prefix, first) ||
        prefix != prefix_ || b.name.empty()) {
      why = "a table row is REGISTER TYPE NAME, not '" + std::string(row) + "'";
      return false;
    }
    b.first = uint16_t(first);
    b.stride = uint16_t(b.type.components());
    table_->push_back(std::move(b));
    return true;
  }

  bool sampler(std::string_view text, std::string& why) {
    const size_t colon = text.find(": ");
    const std::string_view rest = colon == std::string_view::npos ? std::string_view() : text.substr(colon + 2);
    const size_t space = rest.find(' ');
    BasicType type;
    if (space == std::string_view::npos || !asmtext::readBasicType(rest.substr(0, space), type) ||
        type.kind != ScalarKind::Sampler) {
      why = "a sampler slot is 'sampler slot N: TYPE NAME'";
      return false;
    }
    p_.samplers.push_back({std::string(trim(rest.substr(space))), type.sampler});
    return true;
  }

  bool constant(std::string_view c, std::string& why) {
    const size_t eq = c.find(" = ");
    uint32_t index = 0, bits = 0;
    std::string_view prefix;
    if (!asmtext::splitRegister(c.substr(0, eq), prefix, index) || prefix != "c" || index != p_.constants.size() ||
        !asmtext::readConstant(c.substr(eq + 3), bits)) {
      why = "constants are '; cN = VALUE', in order from c0";
      return false;
    }
    p_.constants.push_back(bits);
    return true;
  }

  uint16_t reg(std::string_view text, std::string& why) {
    std::string_view prefix;
    uint32_t n = 0;
    if (asmtext::splitRegister(text, prefix, n)) {
      const uint32_t base = prefix == "c" ? 0 : prefix == "u" ? l().uniformBase() : prefix == "in" ? l().inputBase()
                          : prefix == "out" ? l().outputBase() : prefix == "r" ? l().temporaryBase() : UINT32_MAX;
      if (base != UINT32_MAX && base + n <= 0xffff) return uint16_t(base + n);
    }
    why = "'" + std::string(text) + "' is not a register (c, u, in, out or r and a number)";
    return 0;
  }

  bool instruction(std::string_view text, std::string& why) {
    if (const size_t space = text.find(' '); text[0] >= '0' && text[0] <= '9')  // an offset, as disassembly has
      text = trim(text.substr(space == std::string_view::npos ? text.size() : space));
    std::string_view mnemonic;
    std::vector<std::string_view> operands;
    asmtext::splitInstruction(text, mnemonic, operands);
    const std::optional<Op> op = asmtext::opcodeNamed(mnemonic);
    if (!op) {
      why = "unknown instruction '" + std::string(mnemonic) + "'";
      return false;
    }
    const char* sig = info(*op).signature;
    if (operands.size() != std::char_traits<char>::length(sig)) {
      why = std::string(mnemonic) + " takes " + std::to_string(std::char_traits<char>::length(sig)) +
            " operands, given " + std::to_string(operands.size());
      return false;
    }
    std::vector<uint16_t>& code = *code_;
    code.push_back(uint16_t(*op));
    for (size_t k = 0; sig[k]; ++k) {
      const char letter = sig[k];
      if (isRegisterOperand(letter)) {
        why.clear();
        code.push_back(reg(operands[k], why));
        if (!why.empty()) return false;
        continue;
      }
      uint32_t value = 0;
      if (!asmtext::readImmediate(letter, operands[k], value)) {
        why = "operand " + std::to_string(k + 1) + " of " + std::string(mnemonic) + " should read like '" +
              asmtext::immediate(letter, 1) + "', not '" + std::string(operands[k]) + "'";
        return false;
      }
      if (letter == 't') {
        if (operands[k] == "@") unlinked_.push_back(uint32_t(code.size()));
        code.push_back(uint16_t(value));
        code.push_back(uint16_t(value >> 16));
      } else {
        code.push_back(uint16_t(value));
      }
    }
    return true;
  }

  RegisterLayout& l() { return p_.layout; }

  StageCode& p_;
  bool haveLayout_ = false;
  std::vector<Binding>* table_ = nullptr;
  std::string prefix_;
  std::vector<uint16_t>* code_ = &p_.code;
  std::vector<LineEntry>* lines_ = &p_.lines;
  std::vector<uint32_t> unlinked_;  // offsets in code_ of targets to link
};

}  // namespace

bool assemble(std::string_view text, StageCode& program, std::string& error) {
  program = StageCode{};
  Reader reader(program);
  if (!asmtext::readLines(text, [&](std::string_view line, std::string& why) { return reader.line(line, why); }, error))
    return false;
  if (std::string why; !reader.finish(why)) {
    error = why;
    return false;
  }
  return true;
}

}  // namespace lanevm::vm
