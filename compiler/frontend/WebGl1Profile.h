// The WebGL 1.0 profile (CompileOptions::profile, `--profile webgl1`,
// LVM_PROGRAM_WEBGL1): GLSL ES 1.00 as WebGL 1.0 restricts it, the dialect
// a browser's software fallback must compile. Each rule with its section of
// the WebGL 1.0 specification's chapter 6, "Differences between WebGL and
// OpenGL ES 2.0", by title:
//   - "Supported GLSL Constructs": GLSL ES 1.00 only (no #version but 100),
//     and Appendix A always (strict mode, whatever the mode asked);
//   - "Reserved Identifiers": identifiers starting with `webgl_` or
//     `_webgl_` are errors;
//   - "Maximum GLSL Token Size": identifiers, macro names included, are at
//     most 256 characters;
//   - "Maximum Nesting of Structures": structs nest at most 4 deep;
//   - #extension names only WebGL's extensions of the language
//     (OES_standard_derivatives, EXT_frag_depth, EXT_shader_texture_lod,
//     EXT_draw_buffers): `require` of another is an error and `enable` or
//     `warn` a warning, as GLSL ES 1.00 §3.4 says for an extension the
//     implementation lacks;
//   - `\` continues a line, GLSL ES 3.00 §3.1's rule, which ANGLE applies to
//     WebGL 1.0 shaders too (the preprocessor takes it).
// And where WebGL implementations accept more than GLSL ES 1.00 does:
//   - a global initialised by a non-constant expression (`float f = c;`)
//     compiles with a warning (ES 1.00 §4.3 asks for a constant
//     expression); glslang takes it under
//     GL_EXT_shader_non_constant_global_initializers;
//   - identifiers containing `__` compile: GLSL ES 3.00 §3.8 reads the
//     reservation as "not an error by itself", and WebGL's conformance
//     tests ask the same of 1.00 shaders. glslang takes them only under
//     GL_EXT_spirv_intrinsics, which also lets a shader declare gl_ names
//     and write its spirv_ keywords, so where the shader needs it those two
//     are refused here.
#pragma once

#include <string>
#include <string_view>

#include "compiler/Diagnostics.h"

namespace glslang {
class TIntermediate;
}

namespace lanevm::compiler {

// The source's tokens, before preprocessing: what the author wrote.
bool checkWebGl1Source(std::string_view source, const std::string& file, Diagnostics& diagnostics);

// The preprocessed text: the rules above that glslang needs told, in the
// directives it is to read before the text (`preamble`); the #extension
// lines of extensions WebGL lacks are blanked, so that glslang never turns
// one on.
bool checkWebGl1Text(std::string& text, std::string_view source, const std::string& file, Diagnostics& diagnostics,
                     std::string& preamble);

// glslang's warning for a non-constant global initializer, said as WebGL's.
void explainWebGl1Warnings(Diagnostics& diagnostics);

// The AST: struct nesting.
bool checkWebGl1Ast(glslang::TIntermediate& ast, const std::string& file, Diagnostics& diagnostics);

}  // namespace lanevm::compiler
