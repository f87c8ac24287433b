#include "compiler/spirv/SpirvEmitter.h"

#include <algorithm>
#include <string>
#include <unordered_set>

#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/SPIRV/spirv.hpp>
#include <spirv-tools/libspirv.hpp>

#include "compiler/spirv/SpirvWords.h"

namespace lanevm::compiler {

namespace {

bool isOpaqueTypeOp(uint32_t op) {
  return op == spv::OpTypeImage || op == spv::OpTypeSampler || op == spv::OpTypeSampledImage;
}

// The validation copy: pointers to non-opaque UniformConstant data become
// Private pointers, and uniform blocks lose their Block decoration (lanevm
// lays blocks out itself, so the explicit-layout rules do not apply). A
// name that repeats (glslang calls every copy of a parameter "param") keeps
// only its first OpName: the validator's name mapper takes time quadratic in
// the copies of one name (2,000 calls took 2.5 s).
std::vector<uint32_t> asValidationCopy(const std::vector<uint32_t>& words) {
  std::unordered_set<uint32_t> opaqueTypes, privatePointers, uniformBlocks;
  std::unordered_set<std::string> names;
  forEachInstruction(words, [&](size_t i, uint32_t op, uint32_t) {
    if (op == spv::OpTypePointer && words[i + 2] == spv::StorageClassUniform) uniformBlocks.insert(words[i + 3]);
  });
  std::vector<uint32_t> out(words.begin(), words.begin() + std::min<size_t>(kSpirvHeaderWords, words.size()));
  forEachInstruction(words, [&](size_t i, uint32_t op, uint32_t count) {
    if (op == spv::OpDecorate && count == 3 && words[i + 2] == spv::DecorationBlock &&
        uniformBlocks.count(words[i + 1]))
      return;
    if (op == spv::OpName && count >= 3 &&
        !names.insert(std::string(reinterpret_cast<const char*>(&words[i + 2]), (count - 2) * 4).c_str()).second)
      return;
    const size_t at = out.size();
    out.insert(out.end(), words.begin() + i, words.begin() + i + count);
    if (isOpaqueTypeOp(op)) opaqueTypes.insert(words[i + 1]);
    // Arrays of opaque types are opaque too.
    if ((op == spv::OpTypeArray || op == spv::OpTypeRuntimeArray) && opaqueTypes.count(words[i + 2]))
      opaqueTypes.insert(words[i + 1]);
    if (op == spv::OpTypePointer && words[i + 2] == spv::StorageClassUniformConstant &&
        !opaqueTypes.count(words[i + 3])) {
      out[at + 2] = spv::StorageClassPrivate;
      privatePointers.insert(words[i + 1]);
    }
    if (op == spv::OpVariable && words[i + 3] == spv::StorageClassUniformConstant &&
        privatePointers.count(words[i + 1]))
      out[at + 3] = spv::StorageClassPrivate;
  });
  return out;
}

// glslang puts the whole GLSL source into OpSource when it emits line
// information; the lines are what lanevm needs, so the text goes.
std::vector<uint32_t> withoutSourceText(const std::vector<uint32_t>& words) {
  std::vector<uint32_t> out(words.begin(), words.begin() + std::min<size_t>(kSpirvHeaderWords, words.size()));
  forEachInstruction(words, [&](size_t i, uint32_t op, uint32_t count) {
    if (op == spv::OpSourceContinued) return;
    if (op == spv::OpSource && count > 4) {
      out.push_back((4u << 16) | op);
      out.insert(out.end(), words.begin() + i + 1, words.begin() + i + 4);
      return;
    }
    out.insert(out.end(), words.begin() + i, words.begin() + i + count);
  });
  return out;
}

}  // namespace

std::vector<uint32_t> emitSpirv(glslang::TIntermediate& ast, std::string& error) {
  glslang::SpvVersion version = ast.getSpv();
  version.spv = glslang::EShTargetSpv_1_0;
  ast.setSpv(version);
  glslang::SpvOptions options;
  options.generateDebugInfo = true;  // OpLine: source lines for lowering errors and disassembly
  options.disableOptimizer = true;
  options.validate = false;
  std::vector<uint32_t> spirv;
  spv::SpvBuildLogger logger;
  glslang::GlslangToSpv(ast, spirv, &logger, &options);
  const std::string messages = logger.getAllMessages();
  if (spirv.empty()) {
    error = messages.empty() ? "SPIR-V generation failed" : messages;
    return spirv;
  }
  return withoutSourceText(spirv);
}

std::string validateSpirv(const std::vector<uint32_t>& spirv) {
  spvtools::SpirvTools tools(SPV_ENV_UNIVERSAL_1_0);
  std::string message;
  tools.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&,
                               const char* text) {
    if (level <= SPV_MSG_ERROR && message.empty()) message = text;
  });
  if (tools.Validate(asValidationCopy(spirv))) return {};
  return message.empty() ? "invalid SPIR-V" : message;
}

}  // namespace lanevm::compiler
