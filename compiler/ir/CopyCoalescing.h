// Pass: removes the copies lowering leaves behind. `v = op ...; mov x, v`
// becomes `x = op ...` when v has no other use, both sit in one straight
// run of code, and nothing in between touches x. This is what puts a
// matrix product straight into gl_Position and a phi's value straight into
// the phi's register. A phi copied into an output (a lit colour merged
// from both sides of an if) is written into the output on both sides. And
// any other copy between virtual registers whose values never need to be
// apart, by liveness over the structured code (IrLiveness.h), makes the two
// one register: the phi copies on the sides of an if and around a loop's
// back edge, which the allocator's linear intervals cannot tell apart.
#pragma once

#include "compiler/ir/Ir.h"

namespace lanevm::compiler {

void coalesceCopies(IrCode& program);

// After allocation, a copy whose source and destination got the same
// register does nothing; drops those.
void dropSelfCopies(IrCode& program, const Allocation& allocation);

}  // namespace lanevm::compiler
