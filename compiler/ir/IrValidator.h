// The IR's invariants, checked after every pass when CompileOptions asks
// (Debug builds, the tests): what a pass may assume of its input and must
// keep for the next, so that a broken pass is caught where it breaks and
// not as a wrong result three passes later.
#pragma once

#include <string>

#include "compiler/ir/Ir.h"

namespace lanevm::compiler {

// "" when the program keeps every invariant, else the first broken one:
//   - operands match the signature (register and immediate counts);
//   - every register lies in its space (indexed arrays and the four
//     registers of a vec4 load included); sampler slots exist;
//   - writes go to outputs, locals and virtual registers only, and the
//     preshader's go to the derived uniforms only;
//   - the preshader is pure and reads constants and uniforms only;
//   - if/else/endif and loop/loopcont/endloop nest, jumps sit in a loop,
//     kill only in a fragment shader;
//   - every virtual register read is written somewhere.
std::string validateIr(const IrCode& program);

}  // namespace lanevm::compiler
