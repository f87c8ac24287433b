// Pass: which values are uniform, the same for every invocation of a draw.
// A value is uniform when its one definition is a pure operation (no side
// effect, no texture, no trap: every ALU opcode, dp3, dp4, and an ldx from
// the constant or uniform region) whose operands are constants, uniforms or
// uniform values. Because nothing traps, such a value can be computed
// before the shader runs whatever the control flow around it, so the
// Preshader pass moves every one of them out of the per-invocation code.
#pragma once

#include <vector>

#include "compiler/ir/Ir.h"

namespace lanevm::compiler {

// One flag per virtual register.
std::vector<bool> findUniformValues(const IrCode& program);

}  // namespace lanevm::compiler
