// Pass: removes the copies lowering leaves behind. `v = op ...; mov x, v`
// becomes `x = op ...` when v has no other use, both sit in one straight
// run of code, and nothing in between touches x. This is what puts a
// matrix product straight into gl_Position and a phi's value straight into
// the phi's register. And a phi copied into an output (a lit colour merged
// from both sides of an if) is written into the output on both sides.
#pragma once

#include "compiler/Ir.h"

namespace lanevm::compiler {

void coalesceCopies(IrProgram& program);

// After allocation, a copy whose source and destination got the same
// register does nothing; drops those.
void dropSelfCopies(IrProgram& program, const Allocation& allocation);

}  // namespace lanevm::compiler
