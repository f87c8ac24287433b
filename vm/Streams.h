// How a run's invocations read their inputs and write their outputs:
// plain structs with no dependency, shared by the scalar machine and the
// SIMD backends (which may include nothing that has inline functions).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace lanevm::vm {

// How an output stream writes each invocation's components: a 32-bit word
// each, or (Rgba8) the first four as one word of four unsigned bytes, R
// lowest, each byte floor(clamp(v, 0, 1) * 255 + 0.5) with NaN as 0 and
// components past the stream's `components` (at most 4) as (0, 0, 0, 1):
// what an RGBA8 colour buffer holds, one word an invocation.
enum class OutputFormat : uint8_t { Words, Rgba8 };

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
  OutputFormat format = OutputFormat::Words;
};


// The plane path, for the fragment stage: the invocations are the lanes of
// 2x2 quads (invocation 4q + l is lane l of quad q, the pixel (x + (l & 1),
// y + (l >> 1))), and each input register is evaluated from its quad's
// primitive at the lane's pixel centre instead of being read from a row.
// With px = float(x + (l & 1)) + 0.5 and X = px - originX (likewise py, Y),
// a plane's value is (a0 + dx * X) + dy * Y in float arithmetic, in that
// order, on every backend. A smooth input is perspective-correct: its
// plane (of a/w) times 1 / w, w = 1 / (the 1/w plane's value): one division
// a lane, whatever the inputs.
struct Plane {
  float a0 = 0, dx = 0, dy = 0;
};
struct QuadPrimitive {
  float originX = 0, originY = 0;
  Plane invW{1, 0, 0};  // 1 / clip w: the divisor of smooth inputs, and gl_FragCoord.w
  Plane z;              // window depth: gl_FragCoord.z
  const void* planes = nullptr;  // Planes, by PlaneInput::plane; a flat input's a0 holds its word's bits
  int32_t frontFacing = 0;        // gl_FrontFacing: nonzero is true
  float pointX = 0, pointY = 0, pointSize = 0;  // a point's centre and size for gl_PointCoord; size 0: not a point
};
struct Quad {
  int32_t x = 0, y = 0;
  uint32_t primitive = 0;
  uint32_t coverage = 0;  // bit l: lane l is in the primitive; the others are helpers
};
// One run of input registers the plane path fills.
struct PlaneInput {
  enum class Kind : uint8_t { Smooth, Flat, FragCoord, FrontFacing, PointCoord };
  Kind kind = Kind::Smooth;
  uint32_t firstRegister = 0, components = 0;
  uint32_t plane = 0;  // Smooth, Flat: the primitive's plane of the first component
};
// A call's quads (`count` of the call's invocations is four a quad). A
// helper lane runs like the others but writes no output; an output is
// written only for a covered lane that did not discard. `coverage` (may be
// null) receives each quad's coverage less the lanes that discarded.
struct QuadInputs {
  // Quads, primitives and their planes in the layouts of Quad, QuadPrimitive
  // and Plane, read with copies (quadAt, primitiveAt, planeOf): an
  // embedder's own arrays of its own structs of those layouts serve as
  // they are.
  const void* quads = nullptr;
  const void* primitives = nullptr;
  const PlaneInput* inputs = nullptr;
  size_t inputCount = 0;
  uint8_t* coverage = nullptr;
};

// Static (one copy a file) because the SIMD backends compile these with
// their own instruction sets, which no other file may be handed.
static inline Quad quadAt(const QuadInputs& q, size_t k) {
  Quad quad;
  std::memcpy(&quad, static_cast<const uint8_t*>(q.quads) + k * sizeof quad, sizeof quad);
  return quad;
}
static inline QuadPrimitive primitiveAt(const QuadInputs& q, uint32_t k) {
  QuadPrimitive primitive;
  std::memcpy(&primitive, static_cast<const uint8_t*>(q.primitives) + size_t(k) * sizeof primitive, sizeof primitive);
  return primitive;
}
static inline Plane planeOf(const QuadPrimitive& p, uint32_t i) {
  Plane plane;
  std::memcpy(&plane, static_cast<const uint8_t*>(p.planes) + size_t(i) * sizeof plane, sizeof plane);
  return plane;
}

// One call's invocations: `count` of them, read and written through
// streams; `killed` (may be null) receives 1 for invocation i when it was
// discarded and 0 otherwise. With `quads`, the invocations are those quads'
// lanes (count a multiple of 4), the plane inputs are evaluated as above,
// and `inputs` gives the rest (a constant stream each).
struct Invocations {
  size_t count = 0;
  const InputStream* inputs = nullptr;
  size_t inputCount = 0;
  const OutputStream* outputs = nullptr;
  size_t outputCount = 0;
  uint8_t* killed = nullptr;
  const QuadInputs* quads = nullptr;
};

}  // namespace lanevm::vm
