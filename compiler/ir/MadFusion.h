// Pass: `t = a * b; d = t + c` becomes `d = mad(a, b, c)` when t has no
// other use and both sit in one straight run of code with a and b unchanged
// in between. The VM's mad rounds the product and then the sum, as the two
// instructions do, so the result is the same bits; one dispatch fewer.
// (Lowering writes `x += w * v` and a matrix palette's blends this way.)
#pragma once

#include "compiler/ir/Ir.h"

namespace lanevm::compiler {

void fuseMultiplyAdds(IrCode& program);

}  // namespace lanevm::compiler
