// What each ALU row of the opcode table computes, one function per row with
// the row's name, on one lane. The scalar reference interpreter calls these
// directly; the SIMD backends instantiate the same code (vm/LaneMath.h) on
// their vector types, so no backend has its own idea of an operation.
//
// Nothing here traps or is undefined behaviour in C++: integer arithmetic
// wraps, division by zero and INT_MIN / -1 have defined answers (Opcodes.h),
// float-to-int conversion saturates and maps NaN to 0.
#pragma once

#include <bit>
#include <cstdint>

#include "vm/LaneMath.h"

namespace lanevm::vm::ops {

inline uint32_t mask(bool b) { return b ? 0xffffffffu : 0u; }

inline uint32_t MOV(uint32_t a) { return a; }
inline float FNEG(float a) { return -a; }
inline float FABS(float a) { return math::absF(a); }
inline float FSIGN(float a) { return a > 0.0f ? 1.0f : a < 0.0f ? -1.0f : a; }
inline float FLOOR(float a) { return math::floorF(a); }
inline float CEIL(float a) { return -math::floorF(-a); }
inline float FRACT(float a) { return a - math::floorF(a); }
inline float TRUNC(float a) { return math::truncF(a); }
inline float ROUNDEVEN(float a) { return math::roundEvenF(a); }
inline float SQRT(float a) { return math::sqrtF(a); }
inline float RSQ(float a) { return 1.0f / math::sqrtF(a); }
inline float EXP(float a) { return math::exp(a); }
inline float EXP2(float a) { return math::exp2(a); }
inline float LOG(float a) { return math::log(a); }
inline float LOG2(float a) { return math::log2(a); }
inline float SIN(float a) { return math::sin(a); }
inline float COS(float a) { return math::cos(a); }
inline float TAN(float a) { return math::tan(a); }
inline float ASIN(float a) { return math::asin(a); }
inline float ACOS(float a) { return math::acos(a); }
inline float ATAN(float a) { return math::atan(a); }
inline float SINH(float a) { return math::sinh(a); }
inline float COSH(float a) { return math::cosh(a); }
inline float TANH(float a) { return math::tanh(a); }
inline float ASINH(float a) { return math::asinh(a); }
inline float ACOSH(float a) { return math::acosh(a); }
inline float ATANH(float a) { return math::atanh(a); }
inline uint32_t ISNAN(float a) { return mask(a != a); }
inline uint32_t ISINF(float a) { return mask(math::absF(a) == __builtin_inff()); }
inline int32_t F2I(float a) {
  if (a != a) return 0;
  if (a >= 2147483648.0f) return INT32_MAX;
  if (a < -2147483648.0f) return INT32_MIN;
  return static_cast<int32_t>(a);
}
inline uint32_t F2U(float a) {
  if (!(a > 0.0f)) return 0;  // also NaN
  if (a >= 4294967296.0f) return UINT32_MAX;
  return static_cast<uint32_t>(a);
}
inline float I2F(int32_t a) { return static_cast<float>(a); }
inline float U2F(uint32_t a) { return static_cast<float>(a); }
uint32_t F2H(float a);
float H2F(uint32_t a);
inline int32_t INEG(int32_t a) { return static_cast<int32_t>(0u - static_cast<uint32_t>(a)); }
inline int32_t IABS(int32_t a) { return a < 0 ? INEG(a) : a; }
inline int32_t ISIGN(int32_t a) { return (a > 0) - (a < 0); }
inline uint32_t NOT(uint32_t a) { return ~a; }

inline float FADD(float a, float b) { return a + b; }
inline float FSUB(float a, float b) { return a - b; }
inline float FMUL(float a, float b) { return a * b; }
inline float FDIV(float a, float b) { return a / b; }
inline float FMOD(float a, float b) { return a - b * math::floorF(a / b); }
inline float FMIN(float a, float b) { return math::fmin(a, b); }
inline float FMAX(float a, float b) { return math::fmax(a, b); }
inline float POW(float a, float b) { return math::pow(a, b); }
inline float ATAN2(float a, float b) { return math::atan2(a, b); }
inline float STEP(float a, float b) { return b < a ? 0.0f : 1.0f; }
inline uint32_t FEQ(float a, float b) { return mask(a == b); }
inline uint32_t FNE(float a, float b) { return mask(!(a == b)); }
inline uint32_t FLT(float a, float b) { return mask(a < b); }
inline uint32_t FLE(float a, float b) { return mask(a <= b); }
inline int32_t wrap(uint32_t v) { return static_cast<int32_t>(v); }
inline int32_t IADD(int32_t a, int32_t b) { return wrap(uint32_t(a) + uint32_t(b)); }
inline int32_t ISUB(int32_t a, int32_t b) { return wrap(uint32_t(a) - uint32_t(b)); }
inline int32_t IMUL(int32_t a, int32_t b) { return wrap(uint32_t(a) * uint32_t(b)); }
inline int32_t IDIV(int32_t a, int32_t b) {
  if (b == 0) return 0;
  if (b == -1) return INEG(a);
  return a / b;
}
inline int32_t IREM(int32_t a, int32_t b) {
  if (b == 0) return a;
  if (b == -1) return 0;
  return a % b;
}
inline int32_t IMOD(int32_t a, int32_t b) {
  int32_t r = IREM(a, b);
  return (b != 0 && r != 0 && ((r < 0) != (b < 0))) ? IADD(r, b) : r;
}
inline uint32_t UDIV(uint32_t a, uint32_t b) { return b == 0 ? 0 : a / b; }
inline uint32_t UMOD(uint32_t a, uint32_t b) { return b == 0 ? a : a % b; }
inline int32_t IMIN(int32_t a, int32_t b) { return a < b ? a : b; }
inline int32_t IMAX(int32_t a, int32_t b) { return a > b ? a : b; }
inline uint32_t UMIN(uint32_t a, uint32_t b) { return a < b ? a : b; }
inline uint32_t UMAX(uint32_t a, uint32_t b) { return a > b ? a : b; }
inline uint32_t IEQ(uint32_t a, uint32_t b) { return mask(a == b); }
inline uint32_t INE(uint32_t a, uint32_t b) { return mask(a != b); }
inline uint32_t ILT(int32_t a, int32_t b) { return mask(a < b); }
inline uint32_t ILE(int32_t a, int32_t b) { return mask(a <= b); }
inline uint32_t ULT(uint32_t a, uint32_t b) { return mask(a < b); }
inline uint32_t ULE(uint32_t a, uint32_t b) { return mask(a <= b); }
inline uint32_t AND(uint32_t a, uint32_t b) { return a & b; }
inline uint32_t OR(uint32_t a, uint32_t b) { return a | b; }
inline uint32_t XOR(uint32_t a, uint32_t b) { return a ^ b; }
inline uint32_t SHL(uint32_t a, uint32_t b) { return a << (b & 31); }
inline int32_t SHR(int32_t a, uint32_t b) { return a >> (b & 31); }
inline uint32_t USHR(uint32_t a, uint32_t b) { return a >> (b & 31); }

inline float MAD(float a, float b, float c) { return a * b + c; }
inline float MIX(float a, float b, float c) { return a * (1.0f - c) + b * c; }
inline float CLAMP(float a, float b, float c) { return math::fmin(math::fmax(a, b), c); }
inline float SMOOTHSTEP(float a, float b, float c) {
  float t = CLAMP((c - a) / (b - a), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}
inline uint32_t SELECT(uint32_t a, uint32_t b, uint32_t c) { return (b & a) | (c & ~a); }

// The superinstructions, as sums in a fixed order.
inline float DP3(const float* a, const float* b) { return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]; }
inline float DP4(const float* a, const float* b) {
  return ((a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]) + a[3] * b[3];
}

}  // namespace lanevm::vm::ops
