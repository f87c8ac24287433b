#include "compiler/Limits.h"

#include <cstdint>

#include "vm/StageCode.h"

namespace lanevm::compiler {

const std::vector<LimitField>& limitFields() {
  static const std::vector<LimitField> fields = {
      {"gl_MaxVertexAttribs", &Limits::maxVertexAttribs, nullptr, 8},
      {"gl_MaxVertexUniformVectors", &Limits::maxVertexUniformVectors, nullptr, 128},
      {"gl_MaxVaryingVectors", &Limits::maxVaryingVectors, nullptr, 8},
      {"gl_MaxVertexTextureImageUnits", &Limits::maxVertexTextureImageUnits, nullptr, 0},
      {"gl_MaxCombinedTextureImageUnits", &Limits::maxCombinedTextureImageUnits, nullptr, 8},
      {"gl_MaxTextureImageUnits", &Limits::maxTextureImageUnits, nullptr, 8},
      {"gl_MaxFragmentUniformVectors", &Limits::maxFragmentUniformVectors, nullptr, 16},
      {"gl_MaxDrawBuffers", &Limits::maxDrawBuffers, nullptr, 1},
      {"maxSourceBytes", nullptr, &Limits::maxSourceBytes},
      {"maxNestingDepth", nullptr, &Limits::maxNestingDepth},
      {"maxStatementOperators", nullptr, &Limits::maxStatementOperators},
      {"maxPreprocessorTokens", nullptr, &Limits::maxPreprocessorTokens},
      {"maxReflectionEntries", nullptr, &Limits::maxReflectionEntries},
      {"maxStructMembers", nullptr, &Limits::maxStructMembers},
      {"maxInlinedWords", nullptr, &Limits::maxInlinedWords},
      {"maxInlinedCalls", nullptr, &Limits::maxInlinedCalls},
      {"maxIrInstructions", nullptr, &Limits::maxIrInstructions},
      {"maxUnrolledWords", nullptr, &Limits::maxUnrolledWords},
      {"maxInstructions", nullptr, &Limits::maxInstructions},
      {"maxTemporaryRegisters", nullptr, &Limits::maxTemporaryRegisters},
  };
  return fields;
}

bool setLimit(Limits& limits, std::string_view name, int64_t value, std::string& error) {
  for (const LimitField& f : limitFields()) {
    if (name != f.name) continue;
    // A GLSL limit past the register file could never be used, and its
    // component counts (x 4) must still fit glslang's ints.
    const int64_t max = f.glsl ? int64_t(vm::kRegisterFileSize) : int64_t(UINT32_MAX);
    if (value < 0 || value > max) {
      error = "limit " + std::string(name) + " takes 0 to " + std::to_string(max) + ", not " + std::to_string(value);
      return false;
    }
    if (f.glsl) limits.*f.glsl = int(value);
    else limits.*f.own = uint32_t(value);
    return true;
  }
  error = "no limit named '" + std::string(name) + "'";
  return false;
}

bool getLimit(const Limits& limits, std::string_view name, int64_t& value) {
  for (const LimitField& f : limitFields()) {
    if (name == f.name) {
      value = f.glsl ? limits.*f.glsl : limits.*f.own;
      return true;
    }
  }
  return false;
}

Limits Limits::es2Minimum() {
  Limits l;
  for (const LimitField& f : limitFields())
    if (f.glsl) l.*f.glsl = f.es2Minimum;
  return l;
}

std::string Limits::validate() const {
  for (const LimitField& f : limitFields())
    if (f.glsl && this->*f.glsl < f.es2Minimum)
      return std::string(f.name) + " is " + std::to_string(this->*f.glsl) + ", below the OpenGL ES 2.0 minimum of " +
             std::to_string(f.es2Minimum);
  return {};
}

}  // namespace lanevm::compiler
