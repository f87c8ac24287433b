// Pass: the linked AST's interface, as GL reflection presents it (struct
// members and elements of struct arrays flattened to their GL names), with
// precision, static use and which built-ins the shader writes or reads.
#pragma once

#include "vm/Reflection.h"

namespace glslang {
class TIntermediate;
}

namespace lanevm::compiler {

Reflection buildReflection(const glslang::TIntermediate& ast, Stage stage);

}  // namespace lanevm::compiler
