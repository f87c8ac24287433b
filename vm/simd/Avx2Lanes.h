// Eight lanes in one 256-bit register: the AVX2 backend's lane types and the
// primitives vm/LaneOps.h and vm/LaneMath.h build every operation from.
// Include only from a file compiled with -mavx2 -mfma.
#pragma once

#include <immintrin.h>

#include <cstdint>

#include "vm/LaneOps.h"
#include "vm/simd/LaneCommon.h"
#include "vm/simd/X86Transposes.h"

namespace lanevm::vm::avx2 {

struct I8;

struct F8 {
  __m256 v;
  F8() = default;
  explicit F8(__m256 x) : v(x) {}
  explicit F8(float f) : v(_mm256_set1_ps(f)) {}
  static F8 load(const void* p) { return F8(_mm256_load_ps(static_cast<const float*>(p))); }
  void store(void* p) const { _mm256_store_ps(static_cast<float*>(p), v); }
};

struct I8 {
  __m256i v;
  I8() = default;
  explicit I8(__m256i x) : v(x) {}
  explicit I8(int32_t i) : v(_mm256_set1_epi32(i)) {}
  static I8 load(const void* p) { return I8(_mm256_load_si256(static_cast<const __m256i*>(p))); }
  void store(void* p) const { _mm256_store_si256(static_cast<__m256i*>(p), v); }
};

inline F8 operator+(F8 a, F8 b) { return F8(_mm256_add_ps(a.v, b.v)); }
inline F8 operator-(F8 a, F8 b) { return F8(_mm256_sub_ps(a.v, b.v)); }
inline F8 operator*(F8 a, F8 b) { return F8(_mm256_mul_ps(a.v, b.v)); }
inline F8 operator/(F8 a, F8 b) { return F8(_mm256_div_ps(a.v, b.v)); }
inline F8 operator-(F8 a) { return F8(_mm256_xor_ps(a.v, _mm256_set1_ps(-0.0f))); }
inline I8 operator+(I8 a, I8 b) { return I8(_mm256_add_epi32(a.v, b.v)); }
inline I8 operator-(I8 a, I8 b) { return I8(_mm256_sub_epi32(a.v, b.v)); }
inline I8 operator&(I8 a, I8 b) { return I8(_mm256_and_si256(a.v, b.v)); }
inline I8 operator|(I8 a, I8 b) { return I8(_mm256_or_si256(a.v, b.v)); }
inline I8 operator^(I8 a, I8 b) { return I8(_mm256_xor_si256(a.v, b.v)); }

// Masks are I8 with every bit of a lane set or clear.
inline I8 bitsOf(F8 a) { return I8(_mm256_castps_si256(a.v)); }
inline F8 floatOf(I8 a) { return F8(_mm256_castsi256_ps(a.v)); }
inline I8 lt(F8 a, F8 b) { return bitsOf(F8(_mm256_cmp_ps(a.v, b.v, _CMP_LT_OQ))); }
inline I8 le(F8 a, F8 b) { return bitsOf(F8(_mm256_cmp_ps(a.v, b.v, _CMP_LE_OQ))); }
inline I8 eq(F8 a, F8 b) { return bitsOf(F8(_mm256_cmp_ps(a.v, b.v, _CMP_EQ_OQ))); }
inline I8 isNaN(F8 a) { return bitsOf(F8(_mm256_cmp_ps(a.v, a.v, _CMP_UNORD_Q))); }
inline I8 ilt(I8 a, I8 b) { return I8(_mm256_cmpgt_epi32(b.v, a.v)); }
inline I8 ieq(I8 a, I8 b) { return I8(_mm256_cmpeq_epi32(a.v, b.v)); }
inline F8 select(I8 m, F8 a, F8 b) { return F8(_mm256_blendv_ps(b.v, a.v, _mm256_castsi256_ps(m.v))); }
inline I8 select(I8 m, I8 a, I8 b) { return I8(_mm256_blendv_epi8(b.v, a.v, m.v)); }
inline F8 floorF(F8 a) { return F8(_mm256_round_ps(a.v, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)); }
inline F8 truncF(F8 a) { return F8(_mm256_round_ps(a.v, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC)); }
inline F8 roundEvenF(F8 a) { return F8(_mm256_round_ps(a.v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC)); }
inline F8 sqrtF(F8 a) { return F8(_mm256_sqrt_ps(a.v)); }
inline F8 absF(F8 a) { return F8(_mm256_andnot_ps(_mm256_set1_ps(-0.0f), a.v)); }
inline I8 toInt(F8 a) { return I8(_mm256_cvttps_epi32(a.v)); }
inline F8 toFloat(I8 a) { return F8(_mm256_cvtepi32_ps(a.v)); }
inline I8 shiftRight(I8 a, int s) { return I8(_mm256_srai_epi32(a.v, s)); }
inline I8 shiftLeft(I8 a, int s) { return I8(_mm256_slli_epi32(a.v, s)); }
inline I8 imul(I8 a, I8 b) { return I8(_mm256_mullo_epi32(a.v, b.v)); }
inline I8 imin(I8 a, I8 b) { return I8(_mm256_min_epi32(a.v, b.v)); }
inline I8 imax(I8 a, I8 b) { return I8(_mm256_max_epi32(a.v, b.v)); }
inline I8 umin(I8 a, I8 b) { return I8(_mm256_min_epu32(a.v, b.v)); }
inline I8 umax(I8 a, I8 b) { return I8(_mm256_max_epu32(a.v, b.v)); }
inline I8 ult(I8 a, I8 b) { return ilt(a ^ I8(INT32_MIN), b ^ I8(INT32_MIN)); }
inline I8 countMask(I8 s) { return s & I8(31); }
inline I8 shlv(I8 a, I8 s) { return I8(_mm256_sllv_epi32(a.v, countMask(s).v)); }
inline I8 sarv(I8 a, I8 s) { return I8(_mm256_srav_epi32(a.v, countMask(s).v)); }
inline I8 shrv(I8 a, I8 s) { return I8(_mm256_srlv_epi32(a.v, countMask(s).v)); }
inline I8 gatherWords(const uint32_t* base, I8 offsets) {
  return I8(_mm256_i32gather_epi32(reinterpret_cast<const int*>(base), offsets.v, 4));
}

LANEVM_COMMON_LANE_HELPERS

// For the interpreter: which lanes of a mask are set, one bit each.
inline uint32_t laneBits(I8 m) { return uint32_t(_mm256_movemask_ps(_mm256_castsi256_ps(m.v))); }

}  // namespace lanevm::vm::avx2

template <> struct lanevm::vm::math::LaneTraits<lanevm::vm::avx2::F8> {
  using I = lanevm::vm::avx2::I8;
  static constexpr int kLanes = 8;
};
