// The resource limits a shader is compiled against. Shaders see them as the
// built-in constants (gl_MaxVertexAttribs, ...); the compiler enforces them
// and names the limit, the count and the maximum when one is exceeded.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace lanevm::compiler {

struct Limits {
  // GLSL ES built-in constants. The defaults are what the VM affords (Mesa
  // offers 4,096 uniform vectors too; raylib's skinning example needs 260);
  // none may be set below the OpenGL ES 2.0 minimum (see validate()), and
  // es2Minimum() sets each to it.
  int maxVertexAttribs = 16;
  int maxVertexUniformVectors = 4096;
  int maxVaryingVectors = 32;
  int maxVertexTextureImageUnits = 16;
  int maxCombinedTextureImageUnits = 32;
  int maxTextureImageUnits = 16;
  int maxFragmentUniformVectors = 4096;
  int maxDrawBuffers = 4;

  // lanevm's own limits on the input, so that no source can exhaust the
  // compiler.
  uint32_t maxSourceBytes = 1u << 20; // GLSL source text
  uint32_t maxNestingDepth = 256;     // brackets, parentheses and braces
  // Operators in one statement. It bounds the depth of the expression tree
  // that glslang walks recursively; the compiler runs on a thread with a
  // stack sized for this bound (kCompilerStackBytes).
  uint32_t maxStatementOperators = 8192;

  // The compile budget: bounds on the work a hostile source can ask of the
  // compiler, each counted before (or while) the work is done, so that no
  // source makes a compile hang or exhaust memory. Exceeding one is a compile
  // error that names it, with the shader's line and the figure.
  // Tokens the preprocessor writes for glslang, and tokens macro substitution
  // makes along the way (all expansions together): 2^17. glslang's parse and
  // SPIR-V generation take about 7 us a token, so no source, however its
  // megabyte is spent, keeps glslang busy for more than a second.
  uint32_t maxPreprocessorTokens = 1u << 17;
  uint32_t maxReflectionEntries = 65536;      // interface entries once structs and arrays of structs are flattened
  uint32_t maxStructMembers = 65536;          // members of a struct, every nested struct's members counted
  // SPIR-V words of the shader once every call is inlined (and the module
  // after unrolling): 2^17. SPIRV-Tools' passes take about 6 us a word.
  uint32_t maxInlinedWords = 1u << 17;
  // Function calls once every call is inlined: SPIRV-Tools' inliner takes
  // time quadratic in them (2,000 calls take 2.6 s, 4,000 take 8 s).
  uint32_t maxInlinedCalls = 1024;
  uint32_t maxIrInstructions = 1u << 18;      // instructions the lowering may emit
  // Not an error: a constant-trip loop nest is fully unrolled only while the
  // copies stay under this many SPIR-V words (the product over the nest);
  // longer nests stay loops.
  uint32_t maxUnrolledWords = 32768;

  // Limits on the bytecode: a shader over either does not compile, and the
  // error names the limit and by how much it is exceeded.
  uint32_t maxInstructions = 65536;       // bytecode instructions
  uint32_t maxTemporaryRegisters = 4096;  // registers for values and locals, after allocation

  // Empty when the limits are usable; otherwise which one is below the
  // OpenGL ES 2.0 minimum.
  std::string validate() const;

  // Every GLSL constant at the OpenGL ES 2.0 minimum, for portability checks.
  static Limits es2Minimum();
};

// Every limit by name: the GLSL built-in constant's for those a shader sees
// (gl_MaxVertexUniformVectors), the field's for lanevm's own
// (maxTemporaryRegisters). The names `lanevm --limit NAME=VALUE` and the
// API take.
struct LimitField {
  const char* name;
  int Limits::*glsl = nullptr;      // one of the two
  uint32_t Limits::*own = nullptr;
  int es2Minimum = 0;               // GLSL constants: the OpenGL ES 2.0 minimum
};
const std::vector<LimitField>& limitFields();
// False, with the reason, for an unknown name or a value out of the field's range.
bool setLimit(Limits& limits, std::string_view name, int64_t value, std::string& error);
bool getLimit(const Limits& limits, std::string_view name, int64_t& value);

}  // namespace lanevm::compiler
