// The NEON backend's lane types (AArch64 Advanced SIMD): four lanes in a
// 128-bit register, the primitives vm/LaneOps.h and vm/LaneMath.h build
// every operation from, and the vertex I/O transposes. Include only from
// vm/simd/BackendNeon.cpp.
//
// Bit for bit with the x86 backends: AArch64's vector arithmetic, square
// root, rounding and conversions are IEEE single precision with round to
// nearest even, denormals kept (Linux leaves FPCR.FZ clear); the VM's
// masks are all ones or all zeros, so a bitwise select is the same as x86's
// sign-bit blend; and float-to-int conversions are only asked for values
// already clamped into range (LaneMath.h), where NEON's saturating
// conversion and x86's agree.
#pragma once

#include <arm_neon.h>

#include <cstddef>
#include <cstdint>

#include "vm/LaneOps.h"
#include "vm/simd/LaneCommon.h"
#include "vm/simd/LanePair.h"

namespace lanevm::vm::neon {

struct F4 {
  float32x4_t v;
  F4() = default;
  explicit F4(float32x4_t x) : v(x) {}
  explicit F4(float f) : v(vdupq_n_f32(f)) {}
  static F4 load(const void* p) { return F4(vld1q_f32(static_cast<const float*>(p))); }
  void store(void* p) const { vst1q_f32(static_cast<float*>(p), v); }
};

struct I4 {
  int32x4_t v;
  I4() = default;
  explicit I4(int32x4_t x) : v(x) {}
  explicit I4(int32_t i) : v(vdupq_n_s32(i)) {}
  static I4 load(const void* p) { return I4(vld1q_s32(static_cast<const int32_t*>(p))); }
  void store(void* p) const { vst1q_s32(static_cast<int32_t*>(p), v); }
};

inline F4 operator+(F4 a, F4 b) { return F4(vaddq_f32(a.v, b.v)); }
inline F4 operator-(F4 a, F4 b) { return F4(vsubq_f32(a.v, b.v)); }
inline F4 operator*(F4 a, F4 b) { return F4(vmulq_f32(a.v, b.v)); }
inline F4 operator/(F4 a, F4 b) { return F4(vdivq_f32(a.v, b.v)); }
inline F4 operator-(F4 a) { return F4(vnegq_f32(a.v)); }
inline I4 operator+(I4 a, I4 b) { return I4(vaddq_s32(a.v, b.v)); }
inline I4 operator-(I4 a, I4 b) { return I4(vsubq_s32(a.v, b.v)); }
inline I4 operator&(I4 a, I4 b) { return I4(vandq_s32(a.v, b.v)); }
inline I4 operator|(I4 a, I4 b) { return I4(vorrq_s32(a.v, b.v)); }
inline I4 operator^(I4 a, I4 b) { return I4(veorq_s32(a.v, b.v)); }

inline I4 bitsOf(F4 a) { return I4(vreinterpretq_s32_f32(a.v)); }
inline F4 floatOf(I4 a) { return F4(vreinterpretq_f32_s32(a.v)); }
inline I4 mask(uint32x4_t m) { return I4(vreinterpretq_s32_u32(m)); }
inline uint32x4_t unsignedOf(I4 a) { return vreinterpretq_u32_s32(a.v); }
inline I4 lt(F4 a, F4 b) { return mask(vcltq_f32(a.v, b.v)); }
inline I4 le(F4 a, F4 b) { return mask(vcleq_f32(a.v, b.v)); }
inline I4 eq(F4 a, F4 b) { return mask(vceqq_f32(a.v, b.v)); }
inline I4 isNaN(F4 a) { return mask(vmvnq_u32(vceqq_f32(a.v, a.v))); }
inline I4 ilt(I4 a, I4 b) { return mask(vcltq_s32(a.v, b.v)); }
inline I4 ieq(I4 a, I4 b) { return mask(vceqq_s32(a.v, b.v)); }
inline I4 ult(I4 a, I4 b) { return mask(vcltq_u32(unsignedOf(a), unsignedOf(b))); }
inline F4 select(I4 m, F4 a, F4 b) { return F4(vbslq_f32(unsignedOf(m), a.v, b.v)); }
inline I4 select(I4 m, I4 a, I4 b) { return I4(vbslq_s32(unsignedOf(m), a.v, b.v)); }
inline F4 floorF(F4 a) { return F4(vrndmq_f32(a.v)); }
inline F4 truncF(F4 a) { return F4(vrndq_f32(a.v)); }
inline F4 roundEvenF(F4 a) { return F4(vrndnq_f32(a.v)); }
inline F4 sqrtF(F4 a) { return F4(vsqrtq_f32(a.v)); }
inline F4 absF(F4 a) { return F4(vabsq_f32(a.v)); }
inline I4 toInt(F4 a) { return I4(vcvtq_s32_f32(a.v)); }
inline F4 toFloat(I4 a) { return F4(vcvtq_f32_s32(a.v)); }
// A negative count shifts right: NEON's shift by a register, arithmetic for signed lanes.
inline I4 shiftRight(I4 a, int s) { return I4(vshlq_s32(a.v, vdupq_n_s32(-s))); }
inline I4 shiftLeft(I4 a, int s) { return I4(vshlq_s32(a.v, vdupq_n_s32(s))); }
inline I4 imul(I4 a, I4 b) { return I4(vmulq_s32(a.v, b.v)); }
inline I4 imin(I4 a, I4 b) { return I4(vminq_s32(a.v, b.v)); }
inline I4 imax(I4 a, I4 b) { return I4(vmaxq_s32(a.v, b.v)); }
inline I4 umin(I4 a, I4 b) { return mask(vminq_u32(unsignedOf(a), unsignedOf(b))); }
inline I4 umax(I4 a, I4 b) { return mask(vmaxq_u32(unsignedOf(a), unsignedOf(b))); }

LANEVM_COMMON_LANE_HELPERS
using simd::gatherWords;
// Per-lane shift counts, taken mod 32 as the scalar definition says.
inline I4 shlv(I4 a, I4 s) { return I4(vshlq_s32(a.v, (s & I4(31)).v)); }
inline I4 sarv(I4 a, I4 s) { return I4(vshlq_s32(a.v, vnegq_s32((s & I4(31)).v))); }
inline I4 shrv(I4 a, I4 s) { return mask(vshlq_u32(unsignedOf(a), vnegq_s32((s & I4(31)).v))); }

// A batch of eight: two registers, each operation on both (vm/simd/LanePair.h).
using F8 = simd::Pair<F4>;
using I8 = simd::Pair<I4>;

// Each lane's sign bit, lane l at bit l.
inline uint32_t laneBits(I4 m) {
  const int32x4_t position = {0, 1, 2, 3};
  return vaddvq_u32(vshlq_u32(vshrq_n_u32(unsignedOf(m), 31), position));
}

}  // namespace lanevm::vm::neon

template <> struct lanevm::vm::math::LaneTraits<lanevm::vm::neon::F4> {
  using I = lanevm::vm::neon::I4;
  static constexpr int kLanes = 4;
};

namespace lanevm::vm::simd {
namespace {

// Vertex I/O (vm/simd/SimdInterpreter.h): a 4x4 transpose of words by two
// rounds of interleaving.
inline void transpose(float32x4_t r[4]) {
  const float32x4x2_t low = vtrnq_f32(r[0], r[1]), high = vtrnq_f32(r[2], r[3]);
  r[0] = vcombine_f32(vget_low_f32(low.val[0]), vget_low_f32(high.val[0]));
  r[1] = vcombine_f32(vget_low_f32(low.val[1]), vget_low_f32(high.val[1]));
  r[2] = vcombine_f32(vget_high_f32(low.val[0]), vget_high_f32(high.val[0]));
  r[3] = vcombine_f32(vget_high_f32(low.val[1]), vget_high_f32(high.val[1]));
}

inline void rowsToLanes(const uint8_t* const rows[4], uint32_t* to, size_t toStride) {
  float32x4_t r[4];
  for (int i = 0; i < 4; ++i) r[i] = vld1q_f32(reinterpret_cast<const float*>(rows[i]));
  transpose(r);
  for (int i = 0; i < 4; ++i) vst1q_f32(reinterpret_cast<float*>(to + size_t(i) * toStride), r[i]);
}

inline void lanesToRows(const uint32_t* from, size_t fromStride, uint8_t* const rows[4]) {
  float32x4_t r[4];
  for (int i = 0; i < 4; ++i) r[i] = vld1q_f32(reinterpret_cast<const float*>(from + size_t(i) * fromStride));
  transpose(r);
  for (int i = 0; i < 4; ++i) vst1q_f32(reinterpret_cast<float*>(rows[i]), r[i]);
}

}  // namespace
}  // namespace lanevm::vm::simd
