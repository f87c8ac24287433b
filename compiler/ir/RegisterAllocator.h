// Pass: places virtual registers in the temporary region so that as few
// registers as possible are live at once (each is 4 bytes times the lane
// count of a batch). Linear scan over live intervals of the structured
// code: a value that lives across a loop's back edge, or into or out of a
// loop, is kept for the whole loop.
#pragma once

#include <string>

#include "compiler/ir/Ir.h"

namespace lanevm::compiler {

Allocation allocateRegisters(const IrCode& program);

}  // namespace lanevm::compiler
