// Pass: preprocessed GLSL to glslang's linked AST. In strict mode glslang's own
// GLSL ES 1.00 Appendix A checks run (loop form, while/do-while, constant-index
// sampler and attribute access); its line-only messages get columns from the
// DiagnosticLocator.
#pragma once

#include <memory>
#include <string_view>

#include <glslang/Public/ShaderLang.h>

#include "compiler/CompileOptions.h"
#include "compiler/Diagnostics.h"
#include "compiler/preprocess/Preprocessor.h"

namespace glslang {
class TIntermediate;
}

namespace lanevm::compiler {

struct ParsedShader {
  std::unique_ptr<glslang::TShader> shader;    // declared first: the program refers to it
  std::unique_ptr<glslang::TProgram> program;
  GlslVersion version;
  bool strict = false;

  glslang::TIntermediate* intermediate() const;
};

// Whether Appendix A applies: Strict, or Auto on a #version 100 shader, or the WebGL 1.0 profile.
bool isStrict(const CompileOptions& options, const GlslVersion& version);

// `text` is the preprocessor's output; `source` the original, where
// diagnostics find their columns.
bool parseGlsl(const PreprocessedSource& text, std::string_view source, const CompileOptions& options,
               ParsedShader& parsed, Diagnostics& diagnostics);

// The #define lines of what glslang predefines for a version and stage:
// GL_ES, GL_FRAGMENT_PRECISION_HIGH, GL_core_profile and a macro for each
// extension it knows, so that lanevm's preprocessor agrees with glslang's.
std::string predefinedMacros(const GlslVersion& version, Stage stage);

}  // namespace lanevm::compiler
