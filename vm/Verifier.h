// The verifier: the only way to get a program the interpreters will run.
// It checks everything an interpreter relies on, so that hostile or corrupt
// bytecode is rejected here with a reason and never executes: opcodes and
// reserved bits, operand counts, register numbers and the region each
// operand may name, array bounds of indexed loads and stores, sampler slots,
// the nesting of if/else/endif and loop/loopcont/endloop, every jump target,
// the nesting depth, and the interface tables.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "vm/Program.h"

namespace lanevm::vm {

// Deepest if/loop nesting a program may have; the SIMD backends size their
// mask stacks by it.
constexpr uint32_t kMaxNesting = 64;

class VerifiedProgram {
 public:
  const Program& program() const { return *program_; }
  uint32_t maxNesting() const { return maxNesting_; }

 private:
  friend std::optional<VerifiedProgram> verify(Program program, std::string& error);
  std::shared_ptr<const Program> program_;
  uint32_t maxNesting_ = 0;
};

// On failure, returns nothing and says why in `error` ("code offset 12:
// register 70000 is outside the register file (1024 registers)").
std::optional<VerifiedProgram> verify(Program program, std::string& error);

}  // namespace lanevm::vm
