#include "vm/Disassembler.h"

#include <bit>
#include <cstdio>
#include <sstream>
#include <vector>

#include "vm/AsmSyntax.h"

namespace lanevm::vm {

std::string registerName(const RegisterLayout& l, uint32_t reg) {
  switch (l.regionOf(reg)) {
    case Region::Constant: return "c" + std::to_string(reg);
    case Region::Uniform: return "u" + std::to_string(reg - l.uniformBase());
    case Region::Input: return "in" + std::to_string(reg - l.inputBase());
    case Region::Output: return "out" + std::to_string(reg - l.outputBase());
    case Region::Temporary: break;
  }
  return "r" + std::to_string(reg - l.temporaryBase());
}

std::vector<std::string> sourceLines(const std::string& source) {
  std::vector<std::string> lines;
  std::istringstream in(source);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

namespace {

std::string trimmed(const std::string& line) {
  const size_t start = line.find_first_not_of(" \t");
  return start == std::string::npos ? std::string() : line.substr(start);
}

void describeTable(std::ostringstream& out, const char* title, const std::vector<Binding>& list,
                   const char* prefix) {
  if (list.empty()) return;
  out << "; " << title << ":\n";
  for (const auto& b : list) {
    out << ";   " << prefix << b.first;
    if (b.registers() > 1) out << ".." << prefix << (b.first + b.registers() - 1);
    out << "  " << glslName(b.type);
    if (b.arraySize) out << "[" << b.arraySize << "]";
    out << " " << b.name << "\n";
  }
}

// One code listing with its source lines; a branch on a constant or
// uniform register is marked uniform: every backend takes it for all lanes.
void listCode(std::ostringstream& out, const StageCode& p, const std::vector<uint16_t>& code,
              const std::vector<LineEntry>& lines, const std::vector<std::string>& src) {
  const RegisterLayout& l = p.layout;
  uint32_t lastLine = 0;
  int depth = 0;
  for (uint32_t pc = 0; pc < code.size();) {
    const uint16_t word = code[pc];
    if (word >= kOpCount) {
      out << "  ; opcode " << word << " is not an instruction\n";
      break;
    }
    const Op op = static_cast<Op>(word);
    const uint32_t units = instructionUnits(op);
    if (pc + units > code.size()) {
      out << "  ; " << info(op).mnemonic << " is cut off\n";
      break;
    }
    if (const uint32_t line = StageCode::lineAt(lines, pc); line && line != lastLine) {
      out << "; line " << line;
      if (line <= src.size()) out << ": " << trimmed(src[line - 1]);
      out << "\n";
      lastLine = line;
    }
    if (has(op, kCloses)) --depth;
    char offset[16];
    std::snprintf(offset, sizeof offset, "%5u  ", pc);
    out << offset << std::string(size_t(std::max(depth, 0)) * 2, ' ') << info(op).mnemonic;
    if (has(op, kConditional) && code[pc + 1] < l.inputBase()) out << " (uniform)";
    const uint16_t* o = &code[pc + 1];
    bool first = true;
    for (const char* s = info(op).signature; *s; ++s) {
      out << (first ? " " : ", ");
      first = false;
      switch (*s) {
        case 'd': case 's': case 'r': case 'w': out << registerName(l, *o); break;
        case 't': out << asmtext::immediate('t', uint32_t(o[0]) | uint32_t(o[1]) << 16); break;
        default: out << asmtext::immediate(*s, *o); break;
      }
      o += operandUnits(*s);
    }
    out << "\n";
    if (has(op, kOpens)) ++depth;
    pc += units;
  }
}

}  // namespace

std::string opcodeTableMarkdown() {
  static const char* const kClass[] = {"unary", "binary", "ternary", "special"};
  static const std::pair<OpFlag, const char*> kFlagNames[] = {
      {kPure, "pure"},       {kConditional, "conditional"}, {kOpens, "opens"},     {kCloses, "closes"},
      {kLoop, "loop"},       {kExit, "exit"},               {kTexture, "texture"}, {kCube, "cube"},
      {kAnySampler, "any sampler"}, {kFragmentOnly, "fragment only"}, {kLod, "lod"}, {kBias, "bias"}, {kQuad, "quad"},
      {k3D, "3D sampler"}, {kArray, "array sampler"}, {kShadow, "shadow sampler"}};
  std::ostringstream out;
  out << "| # | mnemonic | operands | kind | properties | meaning |\n|---|---|---|---|---|---|\n";
  for (uint32_t op = 0; op < kOpCount; ++op) {
    const OpInfo& i = kOpInfo[op];
    std::string flags;
    for (const auto& [flag, name] : kFlagNames)
      if (i.flags & flag) flags += (flags.empty() ? "" : ", ") + std::string(name);
    out << "| " << op << " | `" << i.mnemonic << "` | `" << (*i.signature ? i.signature : "-") << "` | "
        << kClass[uint8_t(i.opClass)] << " | " << (flags.empty() ? "-" : flags) << " | ";
    for (const char* c = i.description; *c; ++c) out << (*c == '|' ? "\\|" : std::string(1, *c));
    out << " |\n";
  }
  return out.str();
}

std::string disassemble(const StageCode& p) {
  std::ostringstream out;
  const RegisterLayout& l = p.layout;
  out << "; lanevm bytecode: " << stageName(p.stage) << " shader"
      << (p.sourceName.empty() ? "" : " from " + p.sourceName) << "\n";
  out << "; " << p.code.size() * 2 << " bytes of code, " << p.constants.size() * 4 << " bytes of constants; registers: "
      << l.constants << " constant, " << l.uniforms << " uniform, " << l.inputs << " input, " << l.outputs
      << " output, " << l.temporaries << " temporary\n";
  describeTable(out, "uniforms", p.uniforms, "u");
  describeTable(out, "inputs", p.inputs, "in");
  describeTable(out, "outputs", p.outputs, "out");
  for (size_t i = 0; i < p.samplers.size(); ++i)
    out << "; sampler slot " << i << ": " << glslName({ScalarKind::Sampler, 1, 1, p.samplers[i].dim}) << " "
        << p.samplers[i].name << "\n";
  for (size_t i = 0; i < p.constants.size(); ++i) out << "; c" << i << " = " << asmtext::constantText(p.constants[i]) << "\n";

  const std::vector<std::string> src = sourceLines(p.source);
  if (!p.preshader.empty()) {
    out << "; preshader: once per draw, into u" << (p.layout.uniforms - p.derivedUniforms) << "..u"
        << (p.layout.uniforms - 1) << "\n";
    listCode(out, p, p.preshader, p.preshaderLines, src);
    out << "; per-invocation code\n";
  }
  listCode(out, p, p.code, p.lines, src);
  return out.str();
}

}  // namespace lanevm::vm
