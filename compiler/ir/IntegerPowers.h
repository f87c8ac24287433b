// Pass: pow(x, n) for a constant whole n from 1 to 16 becomes multiplies,
// squaring and multiplying in (x^5 = (x*x)*(x*x)*x). It is faster than
// exp2(n * log2(x)), within the bound GLSL gives pow (it inherits
// exp2(y * log2(x))'s, §4.5.1 of ES 3.00), and it is what GPUs give for a
// negative x, where exp2(n * log2(x)) is NaN: a shader that squares a
// signed value with pow(x, 2.0) draws as its author saw it. The multiplies
// round the same on every backend, so the backends stay bit-identical.
#pragma once

#include "compiler/ir/Ir.h"

namespace lanevm::compiler {

// The largest exponent written as multiplies: x^16 is four squarings.
inline constexpr uint32_t kLargestMultipliedPower = 16;

void expandIntegerPowers(IrCode& program);

}  // namespace lanevm::compiler
