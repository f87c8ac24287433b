// Draw-time branch resolution. Within one draw, an if on a constant or a
// uniform register (a uniform, or a value the preshader computed) goes the
// same way for every invocation. The SIMD backends run a copy of the code
// in which each such if is decided once per draw: the side not taken is cut
// out, the if, else and endif are gone, a break.if on such a register is a
// break or nothing, and every jump is relinked (vm/CodeStructure.h). So a
// uniform branch costs nothing per vertex, not even a jump.
#pragma once

#include <cstdint>
#include <vector>

namespace lanevm::vm {

// The registers of one draw below the inputs: constants, then uniforms
// (after the preshader).
struct UniformRegisters {
  const uint32_t* constants = nullptr;
  uint32_t constantCount = 0;
  const uint32_t* uniforms = nullptr;
  uint32_t uniformCount = 0;
};

// Where the decided copy came from, for tools that report on the
// program's own offsets (the profiler, the tracer).
struct DecidedOrigins {
  std::vector<uint32_t> origin;  // at each instruction's offset in the copy: its offset in `code`
  struct Branch {
    uint32_t pc = 0;     // an if, break.if or break.ifnot of `code` on a uniform register
    bool taken = false;  // the if's then side runs; the break happens
  };
  std::vector<Branch> decided;
};

// `code` is verified code. Returns the decided copy, ending in a word of
// kOpCount as the interpreters expect; or an empty vector when no branch
// is uniform, to run `code` as it is (and `origins`, when given, empty).
std::vector<uint16_t> resolveUniformBranches(const std::vector<uint16_t>& code, const UniformRegisters& registers,
                                             DecidedOrigins* origins = nullptr);

}  // namespace lanevm::vm
