// What a SIMD backend is given: plain pointers and counts only. The backends
// are compiled with their own instruction-set flags, and any inline function
// they emitted (a std::vector member, say) could be picked by the linker for
// code that must run on every x86-64; so nothing but these structs, the lane
// headers and the out-of-line texture sampling crosses into them.
#pragma once

#include <cstddef>
#include <cstdint>

#include "vm/Streams.h"
#include "vm/TextureView.h"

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
  const TextureView* const* textures = nullptr;
  size_t textureCount = 0;
  uint64_t maxLoopIterations = 0;
  Invocations calls;
};

// An observed run (the profiler, the tracer) reports each batch and each
// instruction a batch runs. Only an observed run pays for it: it is its
// own instantiation of the interpreter's loop, and the plain run's code
// does not change.
struct BatchEvent {
  size_t first = 0;    // the call's invocation in lane 0
  uint32_t count = 0;  // invocations in the batch (the last may be partial)
  uint32_t lanes = 0;  // the backend's batch width
};
struct StepEvent {
  uint32_t pc = 0, next = 0;                   // the instruction's offset in the plan's code; where it went on
  uint32_t activeBefore = 0, activeAfter = 0;  // the execution mask as lane bits
  uint32_t stopped = 0;                        // the lanes the loop budget stopped here
  const uint32_t* file = nullptr;              // register r of lane l, after the step: file[r * lanes + l]
};
struct SimdObserver {
  void* context = nullptr;
  void (*batchStart)(void* context, const BatchEvent& batch) = nullptr;
  void (*step)(void* context, const StepEvent& step) = nullptr;
  void (*batchEnd)(void* context, const BatchEvent& batch) = nullptr;
};

// A backend's machine: an interpreter with its register file and mask
// stacks, made and run only by the backend's own file.
struct SimdBackend {
  void* (*create)();
  void (*destroy)(void* machine);
  // The first invocation of the batch that ran past the loop budget, or SIZE_MAX.
  size_t (*run)(void* machine, const SimdPlan& plan, const SimdBatch& batch);
  // The same, reporting to the observer as it goes.
  size_t (*runObserved)(void* machine, const SimdPlan& plan, const SimdBatch& batch, const SimdObserver& observer);
};

// Each defined only where vm/CMakeLists.txt builds it: the x86 three on
// x86-64, NEON on AArch64, generic everywhere.
extern const SimdBackend kSse4, kAvx2, kAvx512, kNeon, kGeneric;

}  // namespace lanevm::vm::simd
