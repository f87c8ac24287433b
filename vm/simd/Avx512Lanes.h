// Sixteen lanes in one 512-bit register: the AVX-512 backend's lane types.
// Masks stay vectors (all bits of a lane set or clear) like the other
// backends', converted to mask registers where an instruction wants one.
// Include only from a file compiled with -mavx512f -mavx512dq.
#pragma once

#include <immintrin.h>

#include <cstdint>

#include "vm/LaneOps.h"
#include "vm/simd/LaneCommon.h"
#include "vm/simd/X86Transposes.h"

namespace lanevm::vm::avx512 {

struct F16 {
  __m512 v;
  F16() = default;
  explicit F16(__m512 x) : v(x) {}
  explicit F16(float f) : v(_mm512_set1_ps(f)) {}
  static F16 load(const void* p) { return F16(_mm512_load_ps(p)); }
  void store(void* p) const { _mm512_store_ps(p, v); }
};

struct I16 {
  __m512i v;
  I16() = default;
  explicit I16(__m512i x) : v(x) {}
  explicit I16(int32_t i) : v(_mm512_set1_epi32(i)) {}
  static I16 load(const void* p) { return I16(_mm512_load_si512(p)); }
  void store(void* p) const { _mm512_store_si512(p, v); }
};

inline F16 operator+(F16 a, F16 b) { return F16(_mm512_add_ps(a.v, b.v)); }
inline F16 operator-(F16 a, F16 b) { return F16(_mm512_sub_ps(a.v, b.v)); }
inline F16 operator*(F16 a, F16 b) { return F16(_mm512_mul_ps(a.v, b.v)); }
inline F16 operator/(F16 a, F16 b) { return F16(_mm512_div_ps(a.v, b.v)); }
inline F16 operator-(F16 a) { return F16(_mm512_castsi512_ps(_mm512_xor_si512(_mm512_castps_si512(a.v), _mm512_set1_epi32(INT32_MIN)))); }
inline I16 operator+(I16 a, I16 b) { return I16(_mm512_add_epi32(a.v, b.v)); }
inline I16 operator-(I16 a, I16 b) { return I16(_mm512_sub_epi32(a.v, b.v)); }
inline I16 operator&(I16 a, I16 b) { return I16(_mm512_and_si512(a.v, b.v)); }
inline I16 operator|(I16 a, I16 b) { return I16(_mm512_or_si512(a.v, b.v)); }
inline I16 operator^(I16 a, I16 b) { return I16(_mm512_xor_si512(a.v, b.v)); }

inline I16 fromMask(__mmask16 k) { return I16(_mm512_movm_epi32(k)); }
inline __mmask16 toMask(I16 m) { return _mm512_movepi32_mask(m.v); }
inline I16 bitsOf(F16 a) { return I16(_mm512_castps_si512(a.v)); }
inline F16 floatOf(I16 a) { return F16(_mm512_castsi512_ps(a.v)); }
inline I16 lt(F16 a, F16 b) { return fromMask(_mm512_cmp_ps_mask(a.v, b.v, _CMP_LT_OQ)); }
inline I16 le(F16 a, F16 b) { return fromMask(_mm512_cmp_ps_mask(a.v, b.v, _CMP_LE_OQ)); }
inline I16 eq(F16 a, F16 b) { return fromMask(_mm512_cmp_ps_mask(a.v, b.v, _CMP_EQ_OQ)); }
inline I16 isNaN(F16 a) { return fromMask(_mm512_cmp_ps_mask(a.v, a.v, _CMP_UNORD_Q)); }
inline I16 ilt(I16 a, I16 b) { return fromMask(_mm512_cmplt_epi32_mask(a.v, b.v)); }
inline I16 ieq(I16 a, I16 b) { return fromMask(_mm512_cmpeq_epi32_mask(a.v, b.v)); }
inline F16 select(I16 m, F16 a, F16 b) { return F16(_mm512_mask_blend_ps(toMask(m), b.v, a.v)); }
inline I16 select(I16 m, I16 a, I16 b) { return I16(_mm512_mask_blend_epi32(toMask(m), b.v, a.v)); }
inline F16 floorF(F16 a) { return F16(_mm512_roundscale_ps(a.v, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC)); }
inline F16 truncF(F16 a) { return F16(_mm512_roundscale_ps(a.v, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC)); }
inline F16 roundEvenF(F16 a) { return F16(_mm512_roundscale_ps(a.v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC)); }
inline F16 sqrtF(F16 a) { return F16(_mm512_sqrt_ps(a.v)); }
inline F16 absF(F16 a) { return floatOf(bitsOf(a) & I16(INT32_MAX)); }
inline I16 toInt(F16 a) { return I16(_mm512_cvttps_epi32(a.v)); }
inline F16 toFloat(I16 a) { return F16(_mm512_cvtepi32_ps(a.v)); }
inline I16 shiftRight(I16 a, int s) { return I16(_mm512_srai_epi32(a.v, unsigned(s))); }
inline I16 shiftLeft(I16 a, int s) { return I16(_mm512_slli_epi32(a.v, unsigned(s))); }
inline I16 imul(I16 a, I16 b) { return I16(_mm512_mullo_epi32(a.v, b.v)); }
inline I16 imin(I16 a, I16 b) { return I16(_mm512_min_epi32(a.v, b.v)); }
inline I16 imax(I16 a, I16 b) { return I16(_mm512_max_epi32(a.v, b.v)); }
inline I16 umin(I16 a, I16 b) { return I16(_mm512_min_epu32(a.v, b.v)); }
inline I16 umax(I16 a, I16 b) { return I16(_mm512_max_epu32(a.v, b.v)); }
inline I16 ult(I16 a, I16 b) { return fromMask(_mm512_cmplt_epu32_mask(a.v, b.v)); }
inline I16 countMask(I16 s) { return s & I16(31); }
inline I16 shlv(I16 a, I16 s) { return I16(_mm512_sllv_epi32(a.v, countMask(s).v)); }
inline I16 sarv(I16 a, I16 s) { return I16(_mm512_srav_epi32(a.v, countMask(s).v)); }
inline I16 shrv(I16 a, I16 s) { return I16(_mm512_srlv_epi32(a.v, countMask(s).v)); }
inline I16 gatherWords(const uint32_t* base, I16 offsets) {
  return I16(_mm512_i32gather_epi32(offsets.v, base, 4));
}

LANEVM_COMMON_LANE_HELPERS

inline uint32_t laneBits(I16 m) { return uint32_t(toMask(m)); }

}  // namespace lanevm::vm::avx512

template <> struct lanevm::vm::math::LaneTraits<lanevm::vm::avx512::F16> {
  using I = lanevm::vm::avx512::I16;
  static constexpr int kLanes = 16;
};
