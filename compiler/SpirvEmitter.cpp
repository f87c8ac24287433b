#include "compiler/SpirvEmitter.h"

#include <unordered_set>

#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/SPIRV/spirv.hpp>
#include <spirv-tools/libspirv.hpp>

namespace lanevm::compiler {

namespace {

constexpr uint32_t kHeaderWords = 5;

uint32_t opcode(uint32_t word) { return word & 0xffffu; }
uint32_t wordCount(uint32_t word) { return word >> 16; }

bool isOpaqueTypeOp(uint32_t op) {
  return op == spv::OpTypeImage || op == spv::OpTypeSampler || op == spv::OpTypeSampledImage;
}

// The validation copy: pointers to non-opaque UniformConstant data become
// Private pointers. Duplicate pointer types that this creates are legal for
// the validator (it only forbids duplicates of non-pointer, non-aggregate
// types).
std::vector<uint32_t> withLooseUniformsAsPrivate(std::vector<uint32_t> words) {
  std::unordered_set<uint32_t> opaqueTypes;
  for (size_t i = kHeaderWords; i < words.size();) {
    const uint32_t count = wordCount(words[i]);
    if (count == 0 || i + count > words.size()) break;
    const uint32_t op = opcode(words[i]);
    if (isOpaqueTypeOp(op)) opaqueTypes.insert(words[i + 1]);
    // Arrays of opaque types are opaque too.
    if ((op == spv::OpTypeArray || op == spv::OpTypeRuntimeArray) && opaqueTypes.count(words[i + 2]))
      opaqueTypes.insert(words[i + 1]);
    if (op == spv::OpTypePointer && words[i + 2] == spv::StorageClassUniformConstant &&
        !opaqueTypes.count(words[i + 3]))
      words[i + 2] = spv::StorageClassPrivate;
    i += count;
  }
  std::unordered_set<uint32_t> privatePointers;
  for (size_t i = kHeaderWords; i < words.size();) {
    const uint32_t count = wordCount(words[i]);
    if (count == 0 || i + count > words.size()) break;
    const uint32_t op = opcode(words[i]);
    if (op == spv::OpTypePointer && words[i + 2] == spv::StorageClassPrivate)
      privatePointers.insert(words[i + 1]);
    if (op == spv::OpVariable && words[i + 3] == spv::StorageClassUniformConstant &&
        privatePointers.count(words[i + 1]))
      words[i + 3] = spv::StorageClassPrivate;
    i += count;
  }
  return words;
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
  if (spirv.empty()) error = messages.empty() ? "SPIR-V generation failed" : messages;
  return spirv;
}

std::string validateSpirv(const std::vector<uint32_t>& spirv) {
  spvtools::SpirvTools tools(SPV_ENV_UNIVERSAL_1_0);
  std::string message;
  tools.SetMessageConsumer([&](spv_message_level_t level, const char*, const spv_position_t&,
                               const char* text) {
    if (level <= SPV_MSG_ERROR && message.empty()) message = text;
  });
  if (tools.Validate(withLooseUniformsAsPrivate(spirv))) return {};
  return message.empty() ? "invalid SPIR-V" : message;
}

}  // namespace lanevm::compiler
