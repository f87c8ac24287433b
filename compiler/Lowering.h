// Pass: optimised SPIR-V to IR. Every value becomes one virtual register per
// component; composites, swizzles and loads of uniforms and inputs cost no
// instructions (they only rename registers). Structured control flow
// (selection and loop merges, switches) becomes if/else/endif and
// loop/loopcont/endloop markers; OpPhi nodes become parallel copies on each
// incoming edge. The GLSL ES 1.00 Appendix A rule that samplers and
// attributes are indexed by constants only is enforced here, on the
// optimised code, with the source line.
#pragma once

#include <string>

#include "compiler/Diagnostics.h"
#include "compiler/Ir.h"
#include "compiler/Limits.h"
#include "compiler/SpirvModule.h"

namespace lanevm::compiler {

// Stops with an error past limits.maxIrInstructions, and for a local
// variable larger than limits.maxTemporaryRegisters. With
// `emulatePrecision`, every float value SPIR-V marks RelaxedPrecision
// (mediump and lowp alike: SPIR-V does not tell them apart) is rounded to
// IEEE half precision where it is made, range, precision and subnormals as
// binary16.
bool lowerToIr(const SpvModule& module, Stage stage, const Limits& limits, const std::string& fileName,
               IrProgram& program, Diagnostics& diagnostics, bool emulatePrecision = false);

}  // namespace lanevm::compiler
