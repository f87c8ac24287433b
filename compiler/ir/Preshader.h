// Pass: splits off the preshader. Every uniform value (UniformityAnalysis)
// is computed once per draw by the preshader, into a derived uniform
// register appended to the uniform region, and the per-invocation code reads
// that register instead: cos(radians(light.spot_cutoff_angle)) or a product
// of two uniform matrices costs nothing per vertex, and a branch on such a
// value is a uniform branch, a plain jump on every backend.
#pragma once

#include "compiler/ir/Ir.h"

namespace lanevm::compiler {

void splitPreshader(IrCode& program);

}  // namespace lanevm::compiler
