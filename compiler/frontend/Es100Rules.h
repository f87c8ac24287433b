// Pass, GLSL ES 1.00 only: the rules where glslang reads the spec
// otherwise than the rest of the world does. On the preprocessed text,
// before glslang parses it:
//   - strict mode accepts `++i` and `--i` as a for loop's update, as ANGLE
//     (and so every WebGL browser) does, reading their absence from
//     Appendix A's list as an oversight: they are rewritten `i++` and `i--`,
//     the same length, so that columns stay right;
//   - `invariant gl_FrontFacing` is an error (ES 1.00 §4.6.4), which
//     glslang accepts;
//   - a struct declared in a parameter list is the function's (§4.2.2);
//   - the sequence operator on constant expressions is a constant
//     expression (§4.3.3), in a const initializer and as an array's size:
//     its constant left operands are blanked, so columns stay.
// On glslang's AST, after it parses:
//   - `?:` selecting arrays is an error (ES 1.00 §5.7: the second and third
//     expressions cannot be arrays), which glslang accepts.
#pragma once

#include <string>

#include "compiler/CompileOptions.h"
#include "compiler/Diagnostics.h"
#include "compiler/Diagnostics.h"
#include "compiler/preprocess/Preprocessor.h"

namespace glslang {
class TIntermediate;
}

namespace lanevm::compiler {

// False, with the error in `diagnostics`, when the text breaks a rule above.
bool applyEs100TextRules(PreprocessedSource& preprocessed, std::string_view source, Stage stage, bool strict,
                         const std::string& file, Diagnostics& diagnostics);

bool checkEs100Ast(glslang::TIntermediate& ast, const std::string& file, Diagnostics& diagnostics);

}  // namespace lanevm::compiler
