// The disassembler's inverse: readable bytecode to a StageCode, so that VM and
// verifier tests can be written as text. It reads what disassemble() writes:
// the header, the interface tables, the sampler slots, the constants, the
// preshader and the code with their line marks; comments it does not know
// are skipped, an instruction may have one after it, and instruction
// offsets may be left out. The layout comes
// from the "; ... registers: ..." line, which must come before the code.
// A jump target written "@" alone is linked from the nesting
// (vm/CodeStructure.h); a number is taken as written. The program is not
// verified: vm::verify is the caller's next step (and what a verifier test
// wants to see refuse it).
#pragma once

#include <string>
#include <string_view>

#include "vm/StageCode.h"

namespace lanevm::vm {

// False, with the line and the reason in `error`, for text it cannot read.
bool assemble(std::string_view text, StageCode& program, std::string& error);

}  // namespace lanevm::vm
