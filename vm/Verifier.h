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

#include "vm/StageCode.h"

namespace lanevm::vm {

class VerifiedCode {
 public:
  const StageCode& program() const { return *program_; }
  // The code followed by one word of kOpCount, which no instruction uses: the
  // SIMD interpreters dispatch on it to stop, with no bounds check per step.
  const uint16_t* terminatedCode() const { return terminated_->data(); }

 private:
  friend std::optional<VerifiedCode> verify(StageCode program, std::string& error);
  std::shared_ptr<const StageCode> program_;
  std::shared_ptr<const std::vector<uint16_t>> terminated_;
};

// On failure, returns nothing and says why in `error` ("code offset 12:
// register 70000 is outside the register file (1024 registers)").
std::optional<VerifiedCode> verify(StageCode program, std::string& error);

}  // namespace lanevm::vm
