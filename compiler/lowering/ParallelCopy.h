// The copies on one control-flow edge into a block's OpPhi nodes happen all
// at once: a loop that swaps two values reads both before writing either.
// This turns such a parallel copy into moves in an order that reads every
// source before it is overwritten, breaking each cycle with one scratch
// register.
#pragma once

#include <functional>
#include <vector>

#include "compiler/ir/Ir.h"

namespace lanevm::compiler {

struct Copy {
  IrReg dst, src;
};

std::vector<Copy> sequentializeCopies(std::vector<Copy> copies, const std::function<IrReg()>& scratch);

}  // namespace lanevm::compiler
