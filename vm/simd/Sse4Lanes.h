// The SSE4.1 backend's lane types: four lanes in a 128-bit register, and a
// batch of eight as a pair of them (F8, I8), so that every backend runs
// batches of at least eight. Include only from a file compiled with -msse4.1.
#pragma once

#include <smmintrin.h>

#include <cstdint>

#include "vm/LaneOps.h"
#include "vm/simd/LaneCommon.h"
#include "vm/simd/X86Transposes.h"
#include "vm/simd/LanePair.h"

namespace lanevm::vm::sse4 {

struct F4 {
  __m128 v;
  F4() = default;
  explicit F4(__m128 x) : v(x) {}
  explicit F4(float f) : v(_mm_set1_ps(f)) {}
  static F4 load(const void* p) { return F4(_mm_load_ps(static_cast<const float*>(p))); }
  void store(void* p) const { _mm_store_ps(static_cast<float*>(p), v); }
};

struct I4 {
  __m128i v;
  I4() = default;
  explicit I4(__m128i x) : v(x) {}
  explicit I4(int32_t i) : v(_mm_set1_epi32(i)) {}
  static I4 load(const void* p) { return I4(_mm_load_si128(static_cast<const __m128i*>(p))); }
  void store(void* p) const { _mm_store_si128(static_cast<__m128i*>(p), v); }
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

inline I4 ult(I4 a, I4 b) { return ilt(a ^ I4(INT32_MIN), b ^ I4(INT32_MIN)); }

LANEVM_COMMON_LANE_HELPERS
using simd::gatherWords;
// SSE4.1 has no per-lane shift counts; the scalar definition, lane by lane.
inline I4 shlv(I4 a, I4 s) {
  return mapLanes(a, s, [](uint32_t x, uint32_t n) { return uint32_t(math::shlv(int32_t(x), int32_t(n))); });
}
inline I4 sarv(I4 a, I4 s) {
  return mapLanes(a, s, [](uint32_t x, uint32_t n) { return uint32_t(math::sarv(int32_t(x), int32_t(n))); });
}
inline I4 shrv(I4 a, I4 s) {
  return mapLanes(a, s, [](uint32_t x, uint32_t n) { return uint32_t(math::shrv(int32_t(x), int32_t(n))); });
}

inline uint32_t laneBits(I4 m) { return uint32_t(_mm_movemask_ps(_mm_castsi128_ps(m.v))); }

// A batch of eight: two registers, each operation on both (vm/simd/LanePair.h).
using F8 = simd::Pair<F4>;
using I8 = simd::Pair<I4>;

}  // namespace lanevm::vm::sse4

template <> struct lanevm::vm::math::LaneTraits<lanevm::vm::sse4::F4> {
  using I = lanevm::vm::sse4::I4;
  static constexpr int kLanes = 4;
};
