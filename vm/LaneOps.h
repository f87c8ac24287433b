// What each ALU row of the opcode table computes: one function per row, with
// the row's name, written once over a lane type and instantiated by every
// interpreter. The scalar reference runs Ops<float>; each SIMD backend runs
// Ops<its float vector>. So no backend has its own idea of an operation, and
// all of them give the same bits.
//
// A lane type F comes with an integer type I = LaneTraits<F>::I that carries
// ints, uints, bools (0 or all ones) and raw words alike, and with the
// primitives listed in vm/LaneMath.h plus these:
//   maskBits(M) -> I                 a comparison's result as 0 / all ones
//   notBits, iadd, isub, imul        wrapping integer arithmetic
//   imin, imax, umin, umax, ult      signed and unsigned min, max, compare
//   shlv, sarv, shrv                 shifts by per-lane amounts (taken mod 32)
//   mapLanes(a, f), mapLanes(a, b, f) apply a scalar word function lane by lane
// Operations no vector instruction set has (integer division, half floats)
// are mapLanes over the one scalar definition in namespace lanes below.
//
// Nothing here traps or is undefined behaviour in C++: integer arithmetic
// wraps, division by zero and INT_MIN / -1 have defined answers (Opcodes.h),
// float-to-int conversion saturates and maps NaN to 0.
#pragma once

#include <bit>
#include <cstdint>

#include "vm/LaneMath.h"

namespace lanevm::vm {

// The scalar definitions of the operations done lane by lane, on raw words.
namespace lanes {
uint32_t idiv(uint32_t a, uint32_t b);
uint32_t irem(uint32_t a, uint32_t b);
uint32_t imod(uint32_t a, uint32_t b);
uint32_t udiv(uint32_t a, uint32_t b);
uint32_t umod(uint32_t a, uint32_t b);
uint32_t f2u(uint32_t a);
uint32_t u2f(uint32_t a);
uint32_t f2h(uint32_t a);
uint32_t h2f(uint32_t a);
}  // namespace lanes

// The scalar lane type's own primitives.
namespace math {
inline int32_t maskBits(bool m) { return m ? -1 : 0; }
inline int32_t wrap(uint32_t v) { return static_cast<int32_t>(v); }
inline int32_t notBits(int32_t a) { return ~a; }
inline int32_t iadd(int32_t a, int32_t b) { return wrap(uint32_t(a) + uint32_t(b)); }
inline int32_t isub(int32_t a, int32_t b) { return wrap(uint32_t(a) - uint32_t(b)); }
inline int32_t imul(int32_t a, int32_t b) { return wrap(uint32_t(a) * uint32_t(b)); }
inline int32_t imin(int32_t a, int32_t b) { return a < b ? a : b; }
inline int32_t imax(int32_t a, int32_t b) { return a > b ? a : b; }
inline int32_t umin(int32_t a, int32_t b) { return uint32_t(a) < uint32_t(b) ? a : b; }
inline int32_t umax(int32_t a, int32_t b) { return uint32_t(a) > uint32_t(b) ? a : b; }
inline bool ult(int32_t a, int32_t b) { return uint32_t(a) < uint32_t(b); }
inline int32_t shlv(int32_t a, int32_t s) { return wrap(uint32_t(a) << (s & 31)); }
inline int32_t sarv(int32_t a, int32_t s) { return a >> (s & 31); }
inline int32_t shrv(int32_t a, int32_t s) { return wrap(uint32_t(a) >> (s & 31)); }
inline int32_t mapLanes(int32_t a, uint32_t (*f)(uint32_t)) { return wrap(f(uint32_t(a))); }
inline int32_t mapLanes(int32_t a, int32_t b, uint32_t (*f)(uint32_t, uint32_t)) {
  return wrap(f(uint32_t(a), uint32_t(b)));
}
}  // namespace math

namespace math {

// Calls inside are unqualified so that a SIMD lane type's primitives, which
// live in its own namespace, are found by argument-dependent lookup.
template <class F> struct Ops {
  using I = typename LaneTraits<F>::I;

  static I MOV(I a) { return a; }
  static F FNEG(F a) { return -a; }
  static F FABS(F a) { return absF(a); }
  static F FSIGN(F a) {
    return select(lt(F(0.0f), a), F(1.0f), select(lt(a, F(0.0f)), F(-1.0f), a));
  }
  static F FLOOR(F a) { return floorF(a); }
  static F CEIL(F a) { return -floorF(-a); }
  static F FRACT(F a) { return a - floorF(a); }
  static F TRUNC(F a) { return truncF(a); }
  static F ROUNDEVEN(F a) { return roundEvenF(a); }
  static F SQRT(F a) { return sqrtF(a); }
  static F RSQ(F a) { return F(1.0f) / sqrtF(a); }
  static F EXP(F a) { return exp(a); }
  static F EXP2(F a) { return exp2(a); }
  static F LOG(F a) { return log(a); }
  static F LOG2(F a) { return log2(a); }
  static F SIN(F a) { return sin(a); }
  static F COS(F a) { return cos(a); }
  static F TAN(F a) { return tan(a); }
  static F ASIN(F a) { return asin(a); }
  static F ACOS(F a) { return acos(a); }
  static F ATAN(F a) { return atan(a); }
  static F SINH(F a) { return sinh(a); }
  static F COSH(F a) { return cosh(a); }
  static F TANH(F a) { return tanh(a); }
  static F ASINH(F a) { return asinh(a); }
  static F ACOSH(F a) { return acosh(a); }
  static F ATANH(F a) { return atanh(a); }
  static I ISNAN(F a) { return maskBits(isNaN(a)); }
  static I ISINF(F a) { return maskBits(eq(absF(a), F(__builtin_inff()))); }
  static I F2I(F a) {
    // In range, truncate; at or past 2^31 (and +inf) INT_MAX; below -2^31 INT_MIN; NaN 0.
    const F t = truncF(fmin(fmax(a, F(-2147483648.0f)), F(2147483520.0f)));
    I r = select(le(F(2147483648.0f), a), I(INT32_MAX), toInt(t));
    return select(isNaN(a), I(0), r);
  }
  static I F2U(F a) { return mapLanes(bitsOf(a), lanes::f2u); }
  static F I2F(I a) { return toFloat(a); }
  static F U2F(I a) { return floatOf(mapLanes(a, lanes::u2f)); }
  static I F2H(F a) { return mapLanes(bitsOf(a), lanes::f2h); }
  static F H2F(I a) { return floatOf(mapLanes(a, lanes::h2f)); }
  static I INEG(I a) { return isub(I(0), a); }
  static I IABS(I a) { return select(ilt(a, I(0)), INEG(a), a); }
  static I ISIGN(I a) {
    return select(ilt(I(0), a), I(1), select(ilt(a, I(0)), I(-1), I(0)));
  }
  static I NOT(I a) { return notBits(a); }

  static F FADD(F a, F b) { return a + b; }
  static F FSUB(F a, F b) { return a - b; }
  static F FMUL(F a, F b) { return a * b; }
  static F FDIV(F a, F b) { return a / b; }
  static F FMOD(F a, F b) { return a - b * floorF(a / b); }
  static F FMIN(F a, F b) { return fmin(a, b); }
  static F FMAX(F a, F b) { return fmax(a, b); }
  static F POW(F a, F b) { return pow(a, b); }
  static F ATAN2(F a, F b) { return atan2(a, b); }
  static F STEP(F a, F b) { return select(lt(b, a), F(0.0f), F(1.0f)); }
  static I FEQ(F a, F b) { return maskBits(eq(a, b)); }
  static I FNE(F a, F b) { return notBits(FEQ(a, b)); }
  static I FLT(F a, F b) { return maskBits(lt(a, b)); }
  static I FLE(F a, F b) { return maskBits(le(a, b)); }
  static I IADD(I a, I b) { return iadd(a, b); }
  static I ISUB(I a, I b) { return isub(a, b); }
  static I IMUL(I a, I b) { return imul(a, b); }
  static I IDIV(I a, I b) { return mapLanes(a, b, lanes::idiv); }
  static I IREM(I a, I b) { return mapLanes(a, b, lanes::irem); }
  static I IMOD(I a, I b) { return mapLanes(a, b, lanes::imod); }
  static I UDIV(I a, I b) { return mapLanes(a, b, lanes::udiv); }
  static I UMOD(I a, I b) { return mapLanes(a, b, lanes::umod); }
  static I IMIN(I a, I b) { return imin(a, b); }
  static I IMAX(I a, I b) { return imax(a, b); }
  static I UMIN(I a, I b) { return umin(a, b); }
  static I UMAX(I a, I b) { return umax(a, b); }
  static I IEQ(I a, I b) { return maskBits(ieq(a, b)); }
  static I INE(I a, I b) { return notBits(IEQ(a, b)); }
  static I ILT(I a, I b) { return maskBits(ilt(a, b)); }
  static I ILE(I a, I b) { return notBits(ILT(b, a)); }
  static I ULT(I a, I b) { return maskBits(ult(a, b)); }
  static I ULE(I a, I b) { return notBits(ULT(b, a)); }
  static I AND(I a, I b) { return a & b; }
  static I OR(I a, I b) { return a | b; }
  static I XOR(I a, I b) { return a ^ b; }
  static I SHL(I a, I b) { return shlv(a, b); }
  static I SHR(I a, I b) { return sarv(a, b); }
  static I USHR(I a, I b) { return shrv(a, b); }

  static F MAD(F a, F b, F c) { return a * b + c; }
  static F MIX(F a, F b, F c) { return a * (F(1.0f) - c) + b * c; }
  static F CLAMP(F a, F b, F c) { return fmin(fmax(a, b), c); }
  static F SMOOTHSTEP(F a, F b, F c) {
    const F t = CLAMP((c - a) / (b - a), F(0.0f), F(1.0f));
    return t * t * (F(3.0f) - F(2.0f) * t);
  }
  static I SELECT(I a, I b, I c) { return (b & a) | (c & notBits(a)); }

  // The superinstructions, as sums in a fixed order.
  static F DP3(const F* a, const F* b) { return (a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]; }
  static F DP4(const F* a, const F* b) { return ((a[0] * b[0] + a[1] * b[1]) + a[2] * b[2]) + a[3] * b[3]; }
  // normalize(a), exactly as DP3, RSQ and three FMULs would compute it.
  static void NRM3(const F* a, F* d) {
    const F scale = RSQ(DP3(a, a));
    for (int c = 0; c < 3; ++c) d[c] = FMUL(a[c], scale);
  }
};

}  // namespace math

using math::Ops;

}  // namespace lanevm::vm
