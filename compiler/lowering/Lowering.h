// Pass: optimised SPIR-V to IR. Every value becomes one virtual register per
// component; composites, swizzles and loads of uniforms and inputs cost no
// instructions (they only rename registers). Structured control flow
// (selection and loop merges, switches) becomes if/else/endif and
// loop/loopcont/endloop markers; OpPhi nodes become parallel copies on each
// incoming edge. The GLSL ES 1.00 Appendix A rule that samplers and
// attributes are indexed by constants only is enforced here, on the
// optimised code, with the source line.
#pragma once

#include <set>
#include <string>

#include "compiler/Diagnostics.h"
#include "compiler/ir/Ir.h"
#include "compiler/Limits.h"
#include "compiler/spirv/SpirvModule.h"

namespace lanevm::compiler {

struct LoweringOptions {
  // Every float value SPIR-V marks RelaxedPrecision (mediump and lowp
  // alike: SPIR-V does not tell them apart) is marked mediump where it is
  // made and stored, for the precision-emulation pass to round.
  bool emulatePrecision = false;
  // With it, the variables the source declares lowp (LowpVariables.h):
  // they and the values computed from lowp operands alone are marked lowp.
  std::set<std::string> lowpVariables;
  // The function's variables are listed by name in IrCode::locals, for
  // traces (useful on unoptimised SPIR-V, where variables are still there).
  bool nameLocals = false;
};

// Stops with an error past limits.maxIrInstructions, and for a local
// variable larger than limits.maxTemporaryRegisters.
bool lowerToIr(const SpvModule& module, Stage stage, const Limits& limits, const std::string& fileName,
               IrCode& program, Diagnostics& diagnostics, const LoweringOptions& options = {});

}  // namespace lanevm::compiler
