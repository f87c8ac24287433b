// What a SIMD backend is given: plain pointers and counts only. The backends
// are compiled with their own instruction-set flags, and any inline function
// they emitted (a std::vector member, say) could be picked by the linker for
// code that must run on every x86-64; so nothing but this struct, the lane
// headers and the out-of-line texture sampling crosses into them.
#pragma once

#include <cstddef>
#include <cstdint>

#include "vm/Texture.h"

namespace lanevm::vm::simd {

struct SimdJob {
  // The verified program: its code with a terminating word of kOpCount.
  const uint16_t* code = nullptr;
  const uint32_t* constants = nullptr;
  uint32_t constantRegisters = 0, uniformRegisters = 0, inputRegisters = 0, outputRegisters = 0;
  uint32_t temporaryRegisters = 0;
  bool fragment = false;
  // The draw.
  const uint32_t* uniforms = nullptr;  // after the preshader
  const Texture* const* textures = nullptr;
  size_t textureCount = 0;
  uint64_t maxLoopIterations = 0;
  const uint32_t* inputs = nullptr;  // inputRegisters words per invocation
  uint32_t* outputs = nullptr;       // outputRegisters words per invocation
  uint8_t* killed = nullptr;         // may be null
  size_t count = 0;
  bool threaded = true;  // computed-goto dispatch; false: a plain switch (for the benchmark)
};

// The invocation whose batch ran past the loop budget, or SIZE_MAX when all ran.
using SimdRun = size_t (*)(const SimdJob& job);

size_t runSse4(const SimdJob& job);
size_t runAvx2(const SimdJob& job);
size_t runAvx512(const SimdJob& job);

}  // namespace lanevm::vm::simd
