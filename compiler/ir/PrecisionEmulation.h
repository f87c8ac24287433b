// Pass: each instruction marked mediump or lowp gets its result rounded as
// a conservative mobile GPU keeps it. mediump is IEEE binary16 (range,
// precision and subnormals: f2h then h2f); lowp is the least GLSL ES 1.00
// §4.5.2 allows, steps of 2^-8 within [-2, 2]. A marked mov rounds its
// source into its destination; any other marked instruction writes a new
// register, rounded into its destination. The marks are then cleared.
// Which values are mediump or lowp is the lowering's to say: it reads
// SPIR-V's RelaxedPrecision and the variables the source declares lowp.
#pragma once

#include "compiler/ir/Ir.h"

namespace lanevm::compiler {

void emulatePrecision(IrCode& program);

}  // namespace lanevm::compiler
