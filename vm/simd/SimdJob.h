// What a SIMD backend is given: plain pointers and counts only. The backends
// are compiled with their own instruction-set flags, and any inline function
// they emitted (a std::vector member, say) could be picked by the linker for
// code that must run on every x86-64; so nothing but these structs, the lane
// headers and the out-of-line texture sampling crosses into them.
#pragma once

#include <cstddef>
#include <cstdint>

#include "vm/Streams.h"
#include "vm/Texture.h"

namespace lanevm::vm::simd {

// One draw's plan, the same for every batch: the code to run and the
// registers below the inputs.
struct SimdPlan {
  uint64_t id = 0;  // unique to the plan: a machine that has loaded it skips loading it again
  // The code with a terminating word of kOpCount (uniform branches decided).
  const uint16_t* code = nullptr;
  const uint32_t* constants = nullptr;
  const uint32_t* uniforms = nullptr;  // after the preshader
  uint32_t constantRegisters = 0, uniformRegisters = 0, inputRegisters = 0, outputRegisters = 0;
  uint32_t temporaryRegisters = 0;
  bool fragment = false;
  bool threaded = true;  // computed-goto dispatch; false: a plain switch (for the benchmark)
};

// The invocations of one call.
struct SimdBatch {
  const Texture* const* textures = nullptr;
  size_t textureCount = 0;
  uint64_t maxLoopIterations = 0;
  Invocations calls;
};

// A backend's machine: an interpreter with its register file and mask
// stacks, made and run only by the backend's own file.
struct SimdBackend {
  void* (*create)();
  void (*destroy)(void* machine);
  // The first invocation of the batch that ran past the loop budget, or SIZE_MAX.
  size_t (*run)(void* machine, const SimdPlan& plan, const SimdBatch& batch);
};

// Each defined only where vm/CMakeLists.txt builds it: the x86 three on
// x86-64, NEON on AArch64, generic everywhere.
extern const SimdBackend kSse4, kAvx2, kAvx512, kNeon, kGeneric;

}  // namespace lanevm::vm::simd
