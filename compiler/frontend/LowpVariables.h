// Pass: the variables the source declares lowp, for precision emulation.
// SPIR-V marks lowp and mediump alike (RelaxedPrecision), so the lowering
// learns which are lowp from the AST, by name: a float (scalar, vector,
// matrix, array of them) or sampler variable whose every declaration of that
// name is lowp, after the precision statements' defaults. A name declared
// at two precisions is left out (mediump, the closer of the two).
#pragma once

#include <set>
#include <string>

namespace glslang {
class TIntermediate;
}

namespace lanevm::compiler {

std::set<std::string> lowpVariables(const glslang::TIntermediate& ast);

}  // namespace lanevm::compiler
