#include "compiler/spirv/SpirvModule.h"

#define SPV_ENABLE_UTILITY_CODE
#include <spirv/unified1/spirv.hpp>

#include "compiler/spirv/SpirvWords.h"

namespace lanevm::compiler {

const SpvType* SpvModule::type(uint32_t id) const {
  auto it = types.find(id);
  return it == types.end() ? nullptr : &it->second;
}

std::string SpvModule::name(uint32_t id) const {
  auto it = names.find(id);
  return it == names.end() ? std::string() : it->second;
}

namespace {

std::string literalString(const uint32_t* words, size_t count) {
  std::string s;
  for (size_t i = 0; i < count; ++i)
    for (int b = 0; b < 4; ++b) {
      const char c = char((words[i] >> (8 * b)) & 0xff);
      if (!c) return s;
      s += c;
    }
  return s;
}

bool isTerminator(spv::Op op) {
  switch (op) {
    case spv::OpBranch: case spv::OpBranchConditional: case spv::OpSwitch: case spv::OpReturn:
    case spv::OpReturnValue: case spv::OpKill: case spv::OpUnreachable: case spv::OpTerminateInvocation:
      return true;
    default: return false;
  }
}

}  // namespace

bool readSpirv(const std::vector<uint32_t>& words, SpvModule& m, std::string& error) {
  if (words.size() < kSpirvHeaderWords || words[0] != spv::MagicNumber) {
    error = "not a SPIR-V module";
    return false;
  }
  SpvFunction* function = nullptr;
  SpvBlock* block = nullptr;
  uint32_t line = 0;
  bool malformed = false;
  forEachInstruction(words, [&](size_t at, uint32_t opcode, uint32_t count) {
    const uint32_t* w = &words[at + 1];
    const uint32_t n = count - 1;
    const auto op = static_cast<spv::Op>(opcode);
    bool hasResult = false, hasType = false;
    spv::HasResultAndType(op, &hasResult, &hasType);
    SpvInstruction inst;
    inst.opcode = opcode;
    inst.line = line;
    uint32_t i = 0;
    if (hasType) inst.type = i < n ? w[i++] : 0;
    if (hasResult) inst.result = i < n ? w[i++] : 0;
    if (i > n) {
      malformed = true;
      return;
    }
    inst.operands.assign(w + i, w + n);
    const auto& o = inst.operands;
    auto need = [&](size_t k) {
      if (o.size() < k) malformed = true;
      return o.size() >= k;
    };
    switch (op) {
      case spv::OpLine: line = n >= 2 ? w[1] : 0; return;
      case spv::OpNoLine: line = 0; return;
      case spv::OpExtInstImport:
        if (literalString(o.data(), o.size()) == "GLSL.std.450") m.glslStd450 = inst.result;
        return;
      case spv::OpEntryPoint:
        if (need(2) && !m.entryPoint) m.entryPoint = o[1];
        return;
      case spv::OpSource:
        if (n >= 2) {
          m.sourceEs = w[0] == spv::SourceLanguageESSL;
          m.sourceVersion = int(w[1]);
        }
        return;
      case spv::OpName:
        if (n >= 1) m.names[w[0]] = literalString(w + 1, n - 1);
        return;
      case spv::OpMemberName:
        if (n >= 2) m.memberNames[{w[0], w[1]}] = literalString(w + 2, n - 2);
        return;
      case spv::OpDecorate:
        if (n >= 3 && w[1] == spv::DecorationBuiltIn) m.builtins[w[0]] = w[2];
        if (n >= 3 && w[1] == spv::DecorationArrayStride) m.arrayStrides[w[0]] = w[2];
        if (n >= 2 && w[1] == spv::DecorationRelaxedPrecision) m.relaxedPrecision.insert(w[0]);
        return;
      case spv::OpMemberDecorate:
        if (n < 3) return;
        if (n >= 4 && w[2] == spv::DecorationBuiltIn) m.memberBuiltins[{w[0], w[1]}] = w[3];
        if (n >= 4 && w[2] == spv::DecorationOffset) m.memberOffsets[{w[0], w[1]}] = w[3];
        if (n >= 4 && w[2] == spv::DecorationMatrixStride) m.memberMatrixStrides[{w[0], w[1]}] = w[3];
        if (w[2] == spv::DecorationRowMajor) m.memberRowMajor[{w[0], w[1]}] = true;
        return;
      case spv::OpTypeVoid: case spv::OpTypeBool: case spv::OpTypeFloat: case spv::OpTypeSampler:
        m.types[inst.result] = {opcode, 0, 0, 0, {}};
        return;
      case spv::OpTypeInt:
        if (need(2)) m.types[inst.result] = {opcode, 0, o[1], 0, {}};
        return;
      case spv::OpTypeVector: case spv::OpTypeMatrix:
        // members: Depth, Arrayed, MS, Sampled (and Format), as OpTypeImage lists them.
        if (need(2)) m.types[inst.result] = {opcode, o[0], o[1], 0, std::vector<uint32_t>(o.begin() + 2, o.end())};
        return;
      case spv::OpTypeArray:
        // members: Depth, Arrayed, MS, Sampled (and Format), as OpTypeImage lists them.
        if (need(2)) m.types[inst.result] = {opcode, o[0], o[1], 0, std::vector<uint32_t>(o.begin() + 2, o.end())};  // count: a constant id, resolved later
        return;
      case spv::OpTypeRuntimeArray: case spv::OpTypeSampledImage:
        if (need(1)) m.types[inst.result] = {opcode, o[0], 0, 0, {}};
        return;
      case spv::OpTypeImage:
        // members: Depth, Arrayed, MS, Sampled (and Format), as OpTypeImage lists them.
        if (need(2)) m.types[inst.result] = {opcode, o[0], o[1], 0, std::vector<uint32_t>(o.begin() + 2, o.end())};
        return;
      case spv::OpTypeStruct: m.types[inst.result] = {opcode, 0, 0, 0, o}; return;
      case spv::OpTypePointer:
        if (need(2)) m.types[inst.result] = {opcode, o[1], 0, o[0], {}};
        return;
      case spv::OpTypeFunction: m.types[inst.result] = {opcode, 0, 0, 0, {}}; return;
      case spv::OpConstant: case spv::OpConstantTrue: case spv::OpConstantFalse: case spv::OpConstantComposite:
      case spv::OpConstantNull: case spv::OpUndef: case spv::OpSpecConstant: case spv::OpSpecConstantTrue:
      case spv::OpSpecConstantFalse: case spv::OpSpecConstantComposite:
        if (!function) {
          m.constants[inst.result] = std::move(inst);
          return;
        }
        break;
      case spv::OpVariable:
        if (!function) {
          m.globals.push_back(std::move(inst));
          return;
        }
        if (block && block == &function->blocks.front() && block->body.empty()) {
          function->variables.push_back(std::move(inst));
          return;
        }
        break;
      case spv::OpFunction:
        function = &m.functions[inst.result];
        function->id = inst.result;
        block = nullptr;
        return;
      case spv::OpFunctionEnd:
        function = nullptr;
        block = nullptr;
        return;
      case spv::OpLabel:
        if (!function) {
          malformed = true;
          return;
        }
        function->blocks.push_back({});
        block = &function->blocks.back();
        block->label = inst.result;
        return;
      case spv::OpSelectionMerge: case spv::OpLoopMerge:
        if (block) block->merge = std::move(inst);
        return;
      default: break;
    }
    if (!function || !block) return;  // debug, annotation and other module-level instructions
    if (isTerminator(op)) {
      block->terminator = std::move(inst);
      block = nullptr;
    } else {
      block->body.push_back(std::move(inst));
    }
  });
  // OpUndef inside a function is a value like a constant.
  for (auto& [id, f] : m.functions)
    for (auto& b : f.blocks)
      for (auto it = b.body.begin(); it != b.body.end();)
        if (it->opcode == spv::OpUndef) {
          m.constants[it->result] = *it;
          it = b.body.erase(it);
        } else {
          ++it;
        }
  if (malformed) {
    error = "malformed SPIR-V instruction";
    return false;
  }
  if (!m.entryPoint || !m.functions.count(m.entryPoint)) {
    error = "the module has no entry point";
    return false;
  }
  return true;
}

}  // namespace lanevm::compiler
