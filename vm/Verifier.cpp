#include "vm/Verifier.h"

#include "vm/CodeStructure.h"

#include <algorithm>
#include <optional>
#include <vector>

namespace lanevm::vm {

namespace {

// The sampler a texture row's slot must be, by its flags (kAnySampler rows take any).
SamplerDim slotDim(Op op) {
  if (has(op, kShadow))
    return has(op, kCube) ? SamplerDim::CubeShadow : has(op, kArray) ? SamplerDim::Tex2DArrayShadow : SamplerDim::Tex2DShadow;
  return has(op, kCube) ? SamplerDim::Cube : has(op, k3D) ? SamplerDim::Tex3D : has(op, kArray) ? SamplerDim::Tex2DArray
                                                                                                 : SamplerDim::Tex2D;
}


class Checker {
 public:
  Checker(const StageCode& p, std::string& error)
      : p_(p), error_(error), structure_([this](uint32_t pc, uint32_t target, std::string& why) {
          if (targetAt(pc) == target) return true;
          jumpAt_ = pc;
          why = static_cast<Op>(p_.code[pc]) == Op::ENDLOOP
                    ? "endloop does not jump back to its loop"
                    : "jump target " + std::to_string(targetAt(pc)) + " should be " + std::to_string(target);
          return false;
        }) {}

  bool run() {
    if (!checkLayout() || !checkBindings() || !checkPreshader()) return false;
    const auto& code = p_.code;
    uint32_t pc = 0;
    while (pc < code.size()) {
      const uint16_t word = code[pc];
      if (word >> 8) return fail(pc, "reserved bits of the opcode word are set (" + std::to_string(word) + ")");
      if (word >= kOpCount) return fail(pc, "unknown opcode " + std::to_string(word));
      const Op op = static_cast<Op>(word);
      const uint32_t units = instructionUnits(op);
      if (pc + units > code.size()) return fail(pc, std::string(info(op).mnemonic) + " is cut off by the end of the code");
      if (!checkOperands(pc, op) || !checkStructure(pc, op, units)) return false;
      pc += units;
    }
    if (std::string why; !structure_.finish(why)) return fail(uint32_t(code.size()), why);
    for (size_t i = 0; i < p_.lines.size(); ++i)
      if (p_.lines[i].offset > code.size() || (i && p_.lines[i].offset < p_.lines[i - 1].offset))
        return fail(0, "the line table is not sorted within the code");
    return true;
  }

 private:
  bool fail(uint32_t pc, const std::string& why) {
    error_ = "code offset " + std::to_string(pc) + ": " + why;
    return false;
  }
  bool failTable(const std::string& why) {
    error_ = why;
    return false;
  }

  bool checkLayout() {
    const RegisterLayout& l = p_.layout;
    if (l.total() > kRegisterFileSize)
      return failTable("the register file has " + std::to_string(l.total()) + " registers, more than " +
                       std::to_string(kRegisterFileSize));
    if (p_.constants.size() != l.constants)
      return failTable("the constant pool has " + std::to_string(p_.constants.size()) + " values for " +
                       std::to_string(l.constants) + " constant registers");
    if (p_.stage != Stage::Vertex && p_.stage != Stage::Fragment) return failTable("unknown stage");
    return true;
  }

  bool checkList(const std::vector<Binding>& list, uint32_t regionSize, const char* what) {
    for (const auto& b : list) {
      const uint32_t comps = b.type.components();
      // A GLSL type: a scalar or vector of any kind, or a float matrix of 2 to 4 rows.
      if (b.type.rows < 1 || b.type.rows > 4 || b.type.columns < 1 || b.type.columns > 4 ||
          b.type.kind > ScalarKind::Bool || (b.type.columns > 1 && (b.type.kind != ScalarKind::Float || b.type.rows < 2)))
        return failTable(std::string(what) + " '" + b.name + "' has an invalid type");
      if (b.stride != comps) return failTable(std::string(what) + " '" + b.name + "' has a stride that is not its size");
      if (uint64_t(b.first) + uint64_t(b.arraySize ? b.arraySize : 1) * b.stride > regionSize)
        return failTable(std::string(what) + " '" + b.name + "' lies outside its register region");
    }
    return true;
  }

  bool checkBindings() {
    const RegisterLayout& l = p_.layout;
    if (!checkList(p_.uniforms, l.uniforms, "uniform") || !checkList(p_.inputs, l.inputs, "input") ||
        !checkList(p_.outputs, l.outputs, "output") || !checkList(p_.locals, l.temporaries, "local variable"))
      return false;
    for (const auto& s : p_.samplers)
      if (s.dim == SamplerDim::None)
        return failTable("sampler '" + s.name + "' has a dimension the VM cannot sample");
    // A block member reads the caller's buffer of the block's size, never past it.
    for (const auto& m : p_.blockMembers) {
      if (m.block >= p_.uniformBlocks.size() || m.uniform >= p_.uniforms.size())
        return failTable("a uniform block member names a block or uniform that does not exist");
      const Binding& b = p_.uniforms[m.uniform];
      if (blockMemberEnd(m, b) > p_.uniformBlocks[m.block].size)
        return failTable("uniform '" + b.name + "' lies outside its block's " +
                         std::to_string(p_.uniformBlocks[m.block].size) + " bytes");
    }
    return true;
  }

  // Straight-line pure code that reads constants and uniforms and writes
  // only the derived uniforms.
  bool checkPreshader() {
    const RegisterLayout& l = p_.layout;
    if (p_.derivedUniforms > l.uniforms) return failTable("more derived uniforms than uniform registers");
    const uint32_t first = p_.derivedUniformBase(), end = l.inputBase();
    const auto& code = p_.preshader;
    for (uint32_t pc = 0; pc < code.size();) {
      const uint16_t word = code[pc];
      if (word >= kOpCount) return failTable("preshader offset " + std::to_string(pc) + ": unknown opcode");
      const Op op = static_cast<Op>(word);
      if (!isPure(op))
        return failTable("preshader offset " + std::to_string(pc) + ": " + info(op).mnemonic + " is not allowed there");
      const uint32_t units = instructionUnits(op);
      if (pc + units > code.size()) return failTable("the preshader is cut off");
      const uint16_t* o = &code[pc + 1];
      for (const char* s = info(op).signature; *s; ++s, ++o) {
        if (*s == 'd' && (*o < first || *o >= end))
          return failTable("preshader offset " + std::to_string(pc) + ": writes register " + std::to_string(*o) +
                           ", not a derived uniform");
        if ((*s == 's' || *s == 'r') && *o >= end)
          return failTable("preshader offset " + std::to_string(pc) + ": reads register " + std::to_string(*o) +
                           ", which is not a constant or a uniform");
      }
      if (isIndexed(op)) {  // pure, so a load: ldx or ldx4
        const uint16_t* x = &code[pc + indexedWidth(op) + 1];  // r, s, n, k
        const uint64_t last = uint64_t(x[0]) + indexedWidth(op) - 1 + uint64_t(std::max<uint16_t>(x[2], 1) - 1) * x[3];
        if (x[2] == 0 || x[3] == 0 || last >= end)
          return failTable("preshader offset " + std::to_string(pc) + ": an indexed load outside the uniforms");
      }
      pc += units;
    }
    return true;
  }

  bool checkRegister(uint32_t pc, uint32_t reg, bool write) {
    const RegisterLayout& l = p_.layout;
    if (reg >= l.total())
      return fail(pc, "register " + std::to_string(reg) + " is outside the register file (" +
                          std::to_string(l.total()) + " registers)");
    if (write && reg < l.outputBase())
      return fail(pc, "register " + std::to_string(reg) + " is read-only (constant, uniform or input)");
    return true;
  }

  bool checkArray(uint32_t pc, uint32_t base, uint32_t n, uint32_t k, uint32_t width, bool write) {
    if (n == 0 || k == 0) return fail(pc, "an indexed access needs a count and a stride of at least 1");
    const uint64_t last = uint64_t(base) + width - 1 + uint64_t(n - 1) * k;
    const RegisterLayout& l = p_.layout;
    if (last >= l.total()) return fail(pc, "indexed array ends at register " + std::to_string(last) + ", outside the register file");
    if (l.regionOf(base) != l.regionOf(uint32_t(last))) return fail(pc, "indexed array spans two register regions");
    if (write && l.regionOf(base) != Region::Output && l.regionOf(base) != Region::Temporary)
      return fail(pc, "indexed store into a read-only region");
    return true;
  }

  bool checkOperands(uint32_t pc, Op op) {
    const uint16_t* o = &p_.code[pc + 1];
    const char* sig = info(op).signature;
    uint32_t arrayBase = 0;
    bool arrayWrite = false;
    std::vector<uint16_t> small;
    for (const char* s = sig; *s; ++s) {
      const uint16_t v = *o;
      switch (*s) {
        case 'd': if (!checkRegister(pc, v, true)) return false; break;
        case 's': if (!checkRegister(pc, v, false)) return false; break;
        case 'r': arrayBase = v; break;
        case 'w':
        arrayBase = v;
        arrayWrite = true;
        break;
        case 'n': case 'k': small.push_back(v); break;
        case 'p': {
          if (v >= p_.samplers.size()) return fail(pc, "sampler slot " + std::to_string(v) + " does not exist");
          if (!has(op, kAnySampler) && p_.samplers[v].dim != slotDim(op))
            return fail(pc, std::string(info(op).mnemonic) + " on sampler '" + p_.samplers[v].name + "' of the other kind");
          break;
        }
        case 't': break;  // checked with the structure
      }
      o += operandUnits(*s);
    }
    if (small.size() == 2 && !checkArray(pc, arrayBase, small[0], small[1], indexedWidth(op), arrayWrite)) return false;
    if (has(op, kFragmentOnly) && p_.stage != Stage::Fragment)
      return fail(pc, std::string(info(op).mnemonic) + " outside a fragment shader");
    return true;
  }

  uint32_t targetAt(uint32_t pc) const {
    // The target is an instruction's last operand in every row that has one.
    const uint32_t units = instructionUnits(static_cast<Op>(p_.code[pc]));
    return uint32_t(p_.code[pc + units - 2]) | uint32_t(p_.code[pc + units - 1]) << 16;
  }

  // The nesting, and every jump's target against it (vm/CodeStructure.h).
  bool checkStructure(uint32_t pc, Op op, uint32_t units) {
    std::string why;
    if (structure_.step(pc, op, units, why)) return true;
    const uint32_t at = jumpAt_.value_or(pc);
    jumpAt_.reset();
    return fail(at, why);
  }

  const StageCode& p_;
  std::string& error_;
  CodeStructure structure_;
  std::optional<uint32_t> jumpAt_;  // the jump whose target is wrong
};

}  // namespace

std::optional<VerifiedCode> verify(StageCode program, std::string& error) {
  if (!Checker(program, error).run()) return std::nullopt;
  VerifiedCode v;
  auto terminated = std::make_shared<std::vector<uint16_t>>(program.code);
  terminated->push_back(uint16_t(kOpCount));
  v.terminated_ = std::move(terminated);
  v.program_ = std::make_shared<const StageCode>(std::move(program));
  return v;
}

}  // namespace lanevm::vm
