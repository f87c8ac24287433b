// The SSE4.1 backend's lane types: four lanes in a 128-bit register, and a
// batch of eight as two of them (F8, I8), so that every backend runs batches
// of at least eight. Include only from a file compiled with -msse4.1.
#pragma once

#include <smmintrin.h>

#include <cstdint>

#include "vm/LaneOps.h"
#include "vm/simd/LaneCommon.h"

namespace lanevm::vm::sse4 {

struct F4 {
  __m128 v;
  F4() = default;
  explicit F4(__m128 x) : v(x) {}
  explicit F4(float f) : v(_mm_set1_ps(f)) {}
};

struct I4 {
  __m128i v;
  I4() = default;
  explicit I4(__m128i x) : v(x) {}
  explicit I4(int32_t i) : v(_mm_set1_epi32(i)) {}
};

inline F4 operator+(F4 a, F4 b) { return F4(_mm_add_ps(a.v, b.v)); }
inline F4 operator-(F4 a, F4 b) { return F4(_mm_sub_ps(a.v, b.v)); }
inline F4 operator*(F4 a, F4 b) { return F4(_mm_mul_ps(a.v, b.v)); }
inline F4 operator/(F4 a, F4 b) { return F4(_mm_div_ps(a.v, b.v)); }
inline F4 operator-(F4 a) { return F4(_mm_xor_ps(a.v, _mm_set1_ps(-0.0f))); }
inline I4 operator+(I4 a, I4 b) { return I4(_mm_add_epi32(a.v, b.v)); }
inline I4 operator-(I4 a, I4 b) { return I4(_mm_sub_epi32(a.v, b.v)); }
inline I4 operator&(I4 a, I4 b) { return I4(_mm_and_si128(a.v, b.v)); }
inline I4 operator|(I4 a, I4 b) { return I4(_mm_or_si128(a.v, b.v)); }
inline I4 operator^(I4 a, I4 b) { return I4(_mm_xor_si128(a.v, b.v)); }

inline I4 bitsOf(F4 a) { return I4(_mm_castps_si128(a.v)); }
inline F4 floatOf(I4 a) { return F4(_mm_castsi128_ps(a.v)); }
inline I4 lt(F4 a, F4 b) { return bitsOf(F4(_mm_cmplt_ps(a.v, b.v))); }
inline I4 le(F4 a, F4 b) { return bitsOf(F4(_mm_cmple_ps(a.v, b.v))); }
inline I4 eq(F4 a, F4 b) { return bitsOf(F4(_mm_cmpeq_ps(a.v, b.v))); }
inline I4 isNaN(F4 a) { return bitsOf(F4(_mm_cmpunord_ps(a.v, a.v))); }
inline I4 ilt(I4 a, I4 b) { return I4(_mm_cmplt_epi32(a.v, b.v)); }
inline I4 ieq(I4 a, I4 b) { return I4(_mm_cmpeq_epi32(a.v, b.v)); }
inline F4 select(I4 m, F4 a, F4 b) { return F4(_mm_blendv_ps(b.v, a.v, _mm_castsi128_ps(m.v))); }
inline I4 select(I4 m, I4 a, I4 b) { return I4(_mm_blendv_epi8(b.v, a.v, m.v)); }
inline F4 floorF(F4 a) { return F4(_mm_round_ps(a.v, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)); }
inline F4 truncF(F4 a) { return F4(_mm_round_ps(a.v, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC)); }
inline F4 roundEvenF(F4 a) { return F4(_mm_round_ps(a.v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC)); }
inline F4 sqrtF(F4 a) { return F4(_mm_sqrt_ps(a.v)); }
inline F4 absF(F4 a) { return F4(_mm_andnot_ps(_mm_set1_ps(-0.0f), a.v)); }
inline I4 toInt(F4 a) { return I4(_mm_cvttps_epi32(a.v)); }
inline F4 toFloat(I4 a) { return F4(_mm_cvtepi32_ps(a.v)); }
inline I4 shiftRight(I4 a, int s) { return I4(_mm_srai_epi32(a.v, s)); }
inline I4 shiftLeft(I4 a, int s) { return I4(_mm_slli_epi32(a.v, s)); }
inline I4 imul(I4 a, I4 b) { return I4(_mm_mullo_epi32(a.v, b.v)); }
inline I4 imin(I4 a, I4 b) { return I4(_mm_min_epi32(a.v, b.v)); }
inline I4 imax(I4 a, I4 b) { return I4(_mm_max_epi32(a.v, b.v)); }
inline I4 umin(I4 a, I4 b) { return I4(_mm_min_epu32(a.v, b.v)); }
inline I4 umax(I4 a, I4 b) { return I4(_mm_max_epu32(a.v, b.v)); }

// A batch of eight: each operation on both halves.
struct F8 {
  F4 lo, hi;
  F8() = default;
  F8(F4 a, F4 b) : lo(a), hi(b) {}
  explicit F8(float f) : lo(f), hi(f) {}
  static F8 load(const void* p) {
    const float* f = static_cast<const float*>(p);
    return {F4(_mm_load_ps(f)), F4(_mm_load_ps(f + 4))};
  }
  void store(void* p) const {
    float* f = static_cast<float*>(p);
    _mm_store_ps(f, lo.v), _mm_store_ps(f + 4, hi.v);
  }
};

struct I8 {
  I4 lo, hi;
  I8() = default;
  I8(I4 a, I4 b) : lo(a), hi(b) {}
  explicit I8(int32_t i) : lo(i), hi(i) {}
  static I8 load(const void* p) {
    const __m128i* q = static_cast<const __m128i*>(p);
    return {I4(_mm_load_si128(q)), I4(_mm_load_si128(q + 1))};
  }
  void store(void* p) const {
    __m128i* q = static_cast<__m128i*>(p);
    _mm_store_si128(q, lo.v), _mm_store_si128(q + 1, hi.v);
  }
};

#define LANEVM_BOTH1(R, name, A) \
  inline R name(A a) { return {name(a.lo), name(a.hi)}; }
#define LANEVM_BOTH2(R, name, A, B) \
  inline R name(A a, B b) { return {name(a.lo, b.lo), name(a.hi, b.hi)}; }
LANEVM_BOTH2(F8, operator+, F8, F8)
LANEVM_BOTH2(F8, operator-, F8, F8)
LANEVM_BOTH2(F8, operator*, F8, F8)
LANEVM_BOTH2(F8, operator/, F8, F8)
LANEVM_BOTH1(F8, operator-, F8)
LANEVM_BOTH2(I8, operator+, I8, I8)
LANEVM_BOTH2(I8, operator-, I8, I8)
LANEVM_BOTH2(I8, operator&, I8, I8)
LANEVM_BOTH2(I8, operator|, I8, I8)
LANEVM_BOTH2(I8, operator^, I8, I8)
LANEVM_BOTH1(I8, bitsOf, F8)
LANEVM_BOTH1(F8, floatOf, I8)
LANEVM_BOTH2(I8, lt, F8, F8)
LANEVM_BOTH2(I8, le, F8, F8)
LANEVM_BOTH2(I8, eq, F8, F8)
LANEVM_BOTH1(I8, isNaN, F8)
LANEVM_BOTH2(I8, ilt, I8, I8)
LANEVM_BOTH2(I8, ieq, I8, I8)
LANEVM_BOTH1(F8, floorF, F8)
LANEVM_BOTH1(F8, truncF, F8)
LANEVM_BOTH1(F8, roundEvenF, F8)
LANEVM_BOTH1(F8, sqrtF, F8)
LANEVM_BOTH1(F8, absF, F8)
LANEVM_BOTH1(I8, toInt, F8)
LANEVM_BOTH1(F8, toFloat, I8)
LANEVM_BOTH2(I8, imul, I8, I8)
LANEVM_BOTH2(I8, imin, I8, I8)
LANEVM_BOTH2(I8, imax, I8, I8)
LANEVM_BOTH2(I8, umin, I8, I8)
LANEVM_BOTH2(I8, umax, I8, I8)
#undef LANEVM_BOTH1
#undef LANEVM_BOTH2

inline F8 select(I8 m, F8 a, F8 b) { return {select(m.lo, a.lo, b.lo), select(m.hi, a.hi, b.hi)}; }
inline I8 select(I8 m, I8 a, I8 b) { return {select(m.lo, a.lo, b.lo), select(m.hi, a.hi, b.hi)}; }
inline I8 shiftRight(I8 a, int s) { return {shiftRight(a.lo, s), shiftRight(a.hi, s)}; }
inline I8 shiftLeft(I8 a, int s) { return {shiftLeft(a.lo, s), shiftLeft(a.hi, s)}; }
inline I8 ult(I8 a, I8 b) { return ilt(a ^ I8(INT32_MIN), b ^ I8(INT32_MIN)); }

using simd::andMask;
using simd::gatherWords;
using simd::iadd;
using simd::isub;
using simd::mapLanes;
using simd::maskBits;
using simd::notBits;
// SSE4.1 has no per-lane shift counts; the scalar definition, lane by lane.
inline I8 shlv(I8 a, I8 s) {
  return mapLanes(a, s, [](uint32_t x, uint32_t n) { return uint32_t(math::shlv(int32_t(x), int32_t(n))); });
}
inline I8 sarv(I8 a, I8 s) {
  return mapLanes(a, s, [](uint32_t x, uint32_t n) { return uint32_t(math::sarv(int32_t(x), int32_t(n))); });
}
inline I8 shrv(I8 a, I8 s) {
  return mapLanes(a, s, [](uint32_t x, uint32_t n) { return uint32_t(math::shrv(int32_t(x), int32_t(n))); });
}

inline uint32_t laneBits(I8 m) {
  return uint32_t(_mm_movemask_ps(_mm_castsi128_ps(m.lo.v))) |
         uint32_t(_mm_movemask_ps(_mm_castsi128_ps(m.hi.v))) << 4;
}

}  // namespace lanevm::vm::sse4

template <> struct lanevm::vm::math::LaneTraits<lanevm::vm::sse4::F8> {
  using I = lanevm::vm::sse4::I8;
  using M = lanevm::vm::sse4::I8;
  static constexpr int kLanes = 8;
};
