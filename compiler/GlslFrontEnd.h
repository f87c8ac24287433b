// Pass 1: GLSL source to glslang's linked AST. In strict mode glslang's own
// GLSL ES 1.00 Appendix A checks run (loop form, while/do-while, constant-index
// sampler and attribute access); its line-only messages get columns from the
// DiagnosticLocator.
#pragma once

#include <memory>
#include <string_view>

#include <glslang/Public/ShaderLang.h>

#include "compiler/Compiler.h"
#include "compiler/SourceGuard.h"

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

bool parseGlsl(std::string_view source, const CompileOptions& options, ParsedShader& parsed,
               Diagnostics& diagnostics);

}  // namespace lanevm::compiler
