// Pass: allocated IR to a vm::Program. Lays out the register file, encodes
// each instruction, fills in jump targets from the structure, builds the
// line table, checks the program-length and register limits, and runs the
// verifier, so a program the compiler returns is one the VM will run.
#pragma once

#include <optional>
#include <string>

#include "compiler/Ir.h"
#include "compiler/Limits.h"
#include "vm/Verifier.h"

namespace lanevm::compiler {

// On a limit or verifier failure returns nothing and sets `error`.
std::optional<vm::Program> emitBytecode(const IrProgram& ir, const Allocation& allocation,
                                        const Limits& limits, std::string& error);

}  // namespace lanevm::compiler
