// How a run's invocations read their inputs and write their outputs:
// plain structs with no dependency, shared by the scalar machine and the
// SIMD backends (which may include nothing that has inline functions).
#pragma once

#include <cstddef>
#include <cstdint>

namespace lanevm::vm {

// Where a run reads a run of input registers from, or writes output
// registers to: `components` consecutive registers from `firstRegister`
// (counted from the start of the region), invocation i's at
// base + (ids ? ids[i] : i) * stride bytes, one 32-bit word a component. A
// stride of 0 gives every invocation the same words (a constant input).
// Input registers no stream covers read 0. An output's components are
// `componentStride` bytes apart: 4 for an invocation's words together, or a
// plane's size for planar (SoA) outputs, component c of invocation i at
// base + c * componentStride + i * stride.
struct InputStream {
  const void* base = nullptr;
  size_t stride = 0;
  const uint32_t* ids = nullptr;
  uint32_t firstRegister = 0, components = 0;
};
struct OutputStream {
  void* base = nullptr;
  size_t stride = 0;
  const uint32_t* ids = nullptr;
  uint32_t firstRegister = 0, components = 0;
  size_t componentStride = 4;
};

// One call's invocations: `count` of them, read and written through
// streams; `killed` (may be null) receives 1 for invocation i when it was
// discarded and 0 otherwise.
struct Invocations {
  size_t count = 0;
  const InputStream* inputs = nullptr;
  size_t inputCount = 0;
  const OutputStream* outputs = nullptr;
  size_t outputCount = 0;
  uint8_t* killed = nullptr;
};

}  // namespace lanevm::vm
