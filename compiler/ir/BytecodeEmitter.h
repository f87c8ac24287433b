// Pass: allocated IR to a vm::StageCode. Lays out the register file, encodes
// each instruction, fills in jump targets from the structure, builds the
// line table, checks the program-length and register limits, and runs the
// verifier, so a program the compiler returns is one the VM will run.
#pragma once

#include <optional>
#include <string>

#include "compiler/ir/Ir.h"
#include "compiler/Limits.h"
#include "vm/Verifier.h"

namespace lanevm::compiler {

// What the program carries beside its code: for reflection and disassembly.
struct ProgramInfo {
  Reflection reflection;
  std::string sourceName;
  std::string source;
};

// On a limit or verifier failure returns nothing and sets `error`.
std::optional<vm::VerifiedCode> emitBytecode(const IrCode& ir, const Allocation& allocation,
                                                const Limits& limits, const ProgramInfo& info, std::string& error);

}  // namespace lanevm::compiler
