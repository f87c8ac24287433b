// The generic-vector backend's lane types: four lanes as a GCC/Clang vector
// (`vector_size(16)`), for a CPU or compiler with no SIMD backend of its
// own. The compiler maps the arithmetic onto whatever vector unit the
// target has, or onto scalar code. What no portable vector operation does
// (rounding to an integer, square roots) runs lane by lane through the
// same C++ functions as the scalar reference. Include only from
// vm/simd/BackendGeneric.cpp.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "vm/LaneOps.h"
#include "vm/simd/LaneCommon.h"
#include "vm/simd/LanePair.h"

namespace lanevm::vm::generic {

using FloatVector = float __attribute__((vector_size(16)));
using IntVector = int32_t __attribute__((vector_size(16)));
// Integer arithmetic in unsigned vectors: it wraps, as the VM's does, with
// no signed overflow for a sanitizer to flag.
using WordVector = uint32_t __attribute__((vector_size(16)));

struct F4 {
  FloatVector v;
  F4() = default;
  explicit F4(FloatVector x) : v(x) {}
  explicit F4(float f) : v(FloatVector{f, f, f, f}) {}
  static F4 load(const void* p) {
    F4 r;
    std::memcpy(&r.v, p, sizeof r.v);
    return r;
  }
  void store(void* p) const { std::memcpy(p, &v, sizeof v); }
};

struct I4 {
  IntVector v;
  I4() = default;
  explicit I4(IntVector x) : v(x) {}
  explicit I4(int32_t i) : v(IntVector{i, i, i, i}) {}
  static I4 load(const void* p) {
    I4 r;
    std::memcpy(&r.v, p, sizeof r.v);
    return r;
  }
  void store(void* p) const { std::memcpy(p, &v, sizeof v); }
};

inline WordVector words(I4 a) { return reinterpret_cast<WordVector>(a.v); }
inline I4 fromWords(WordVector w) { return I4(reinterpret_cast<IntVector>(w)); }

inline F4 operator+(F4 a, F4 b) { return F4(a.v + b.v); }
inline F4 operator-(F4 a, F4 b) { return F4(a.v - b.v); }
inline F4 operator*(F4 a, F4 b) { return F4(a.v * b.v); }
inline F4 operator/(F4 a, F4 b) { return F4(a.v / b.v); }
inline F4 operator-(F4 a) { return F4(-a.v); }
inline I4 operator+(I4 a, I4 b) { return fromWords(words(a) + words(b)); }
inline I4 operator-(I4 a, I4 b) { return fromWords(words(a) - words(b)); }
inline I4 operator&(I4 a, I4 b) { return I4(a.v & b.v); }
inline I4 operator|(I4 a, I4 b) { return I4(a.v | b.v); }
inline I4 operator^(I4 a, I4 b) { return I4(a.v ^ b.v); }

inline I4 bitsOf(F4 a) { return I4(reinterpret_cast<IntVector>(a.v)); }
inline F4 floatOf(I4 a) { return F4(reinterpret_cast<FloatVector>(a.v)); }
// Vector comparisons give each lane all ones (true) or zeros.
inline I4 lt(F4 a, F4 b) { return I4(a.v < b.v); }
inline I4 le(F4 a, F4 b) { return I4(a.v <= b.v); }
inline I4 eq(F4 a, F4 b) { return I4(a.v == b.v); }
inline I4 isNaN(F4 a) { return I4(a.v != a.v); }
inline I4 ilt(I4 a, I4 b) { return I4(a.v < b.v); }
inline I4 ieq(I4 a, I4 b) { return I4(a.v == b.v); }
inline I4 ult(I4 a, I4 b) { return I4(words(a) < words(b)); }
inline I4 select(I4 m, I4 a, I4 b) { return I4((m.v & a.v) | (~m.v & b.v)); }
inline F4 select(I4 m, F4 a, F4 b) { return floatOf(select(m, bitsOf(a), bitsOf(b))); }

// One lane at a time, through the scalar reference's own definitions.
template <class Lane> F4 eachLane(F4 a, Lane f) {
  for (int l = 0; l < 4; ++l) a.v[l] = f(a.v[l]);
  return a;
}
inline F4 floorF(F4 a) { return eachLane(a, [](float x) { return math::floorF(x); }); }
inline F4 truncF(F4 a) { return eachLane(a, [](float x) { return math::truncF(x); }); }
inline F4 roundEvenF(F4 a) { return eachLane(a, [](float x) { return math::roundEvenF(x); }); }
inline F4 sqrtF(F4 a) { return eachLane(a, [](float x) { return math::sqrtF(x); }); }
inline F4 absF(F4 a) { return floatOf(bitsOf(a) & I4(INT32_MAX)); }
// For integral values in range only, as LaneMath.h asks.
inline I4 toInt(F4 a) { return I4(__builtin_convertvector(a.v, IntVector)); }
inline F4 toFloat(I4 a) { return F4(__builtin_convertvector(a.v, FloatVector)); }
inline I4 shiftRight(I4 a, int s) { return I4(a.v >> s); }
inline I4 shiftLeft(I4 a, int s) { return fromWords(words(a) << uint32_t(s)); }
inline I4 imul(I4 a, I4 b) { return fromWords(words(a) * words(b)); }
inline I4 imin(I4 a, I4 b) { return select(ilt(a, b), a, b); }
inline I4 imax(I4 a, I4 b) { return select(ilt(b, a), a, b); }
inline I4 umin(I4 a, I4 b) { return select(ult(a, b), a, b); }
inline I4 umax(I4 a, I4 b) { return select(ult(b, a), a, b); }
inline I4 shlv(I4 a, I4 s) { return fromWords(words(a) << (words(s) & 31u)); }
inline I4 sarv(I4 a, I4 s) { return I4(a.v >> (s.v & 31)); }
inline I4 shrv(I4 a, I4 s) { return fromWords(words(a) >> (words(s) & 31u)); }

LANEVM_COMMON_LANE_HELPERS
using simd::gatherWords;

// A batch of eight: two registers, each operation on both (vm/simd/LanePair.h).
using F8 = simd::Pair<F4>;
using I8 = simd::Pair<I4>;

// Each lane's sign bit, lane l at bit l.
inline uint32_t laneBits(I4 m) {
  uint32_t bits = 0;
  for (int l = 0; l < 4; ++l) bits |= (uint32_t(m.v[l]) >> 31) << l;
  return bits;
}

}  // namespace lanevm::vm::generic

template <> struct lanevm::vm::math::LaneTraits<lanevm::vm::generic::F4> {
  using I = lanevm::vm::generic::I4;
  static constexpr int kLanes = 4;
};

namespace lanevm::vm::simd {
namespace {

// Vertex I/O (vm/simd/SimdInterpreter.h), word by word.
inline void rowsToLanes(const uint8_t* const rows[4], uint32_t* to, size_t toStride) {
  for (size_t c = 0; c < 4; ++c)
    for (size_t l = 0; l < 4; ++l) std::memcpy(to + c * toStride + l, rows[l] + 4 * c, 4);
}

inline void lanesToRows(const uint32_t* from, size_t fromStride, uint8_t* const rows[4]) {
  for (size_t c = 0; c < 4; ++c)
    for (size_t l = 0; l < 4; ++l) std::memcpy(rows[l] + 4 * c, from + c * fromStride + l, 4);
}

}  // namespace
}  // namespace lanevm::vm::simd
