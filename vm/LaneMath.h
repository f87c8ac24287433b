// The transcendental functions, written once over a lane type so that every
// backend computes them with the same operations in the same order and gets
// the same bits. They use only +, -, *, /, sqrt, floor, conversions, bit
// operations and selects, never the C library, whose results differ between
// libm versions and vector libraries.
//
// The polynomials and range reductions are the classic single-precision ones
// (Moshier's Cephes library): about 1 ulp for exp/log/exp2/log2 and sin/cos
// with |x| < 8192; accuracy falls off beyond that, as on GPUs.
//
// Inlined parts: exp2, log2, the sine's reduction and their parts are
// always_inline, because GCC otherwise calls them out of line, and a call
// passes a register pair of 64 or 128 bytes through the stack both ways:
// pow-heavy shaders ran 1.10 to 1.14 times faster inlined (AVX2 and AVX-512,
// best of 5 side by side). Each opcode's handler still makes one call.
//
// A lane type F provides: arithmetic operators; its integer type via
// LaneTraits<F>::I; and the free functions listed under "primitives" below,
// which the scalar case defines here and each SIMD backend defines for its
// own types.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace lanevm::vm::math {

template <class F> struct LaneTraits;
template <> struct LaneTraits<float> {
  using I = int32_t;
};

// Primitives, scalar case.
inline bool lt(float a, float b) { return a < b; }
inline bool le(float a, float b) { return a <= b; }
inline bool eq(float a, float b) { return a == b; }
inline bool ilt(int32_t a, int32_t b) { return a < b; }
inline bool ieq(int32_t a, int32_t b) { return a == b; }
inline bool isNaN(float a) { return a != a; }
inline bool andMask(bool a, bool b) { return a && b; }
inline float select(bool m, float a, float b) { return m ? a : b; }
inline int32_t select(bool m, int32_t a, int32_t b) { return m ? a : b; }
inline float floorF(float x) { return std::floor(x); }
inline float truncF(float x) { return std::trunc(x); }
inline float roundEvenF(float x) { return std::nearbyint(x); }  // default mode: to nearest even
inline float sqrtF(float x) { return std::sqrt(x); }
inline float absF(float x) { return std::fabs(x); }
inline int32_t bitsOf(float x) { return std::bit_cast<int32_t>(x); }
inline float floatOf(int32_t b) { return std::bit_cast<float>(b); }
// For integral x with |x| < 2^31 only; callers clamp first.
inline int32_t toInt(float x) { return static_cast<int32_t>(x); }
inline float toFloat(int32_t i) { return static_cast<float>(i); }
inline int32_t shiftRight(int32_t v, int s) { return v >> s; }
inline int32_t shiftLeft(int32_t v, int s) { return static_cast<int32_t>(static_cast<uint32_t>(v) << s); }

// v with its sign flipped when x is negative (-0 included): odd functions keep -0.
template <class F, class I = typename LaneTraits<F>::I> F timesSignOf(F x, F v) {
  return floatOf(bitsOf(v) ^ (bitsOf(x) & I(INT32_MIN)));
}

template <class F> F fmin(F a, F b) { return select(lt(a, b), a, b); }
template <class F> F fmax(F a, F b) { return select(lt(b, a), a, b); }

// 2^n for n in [-126, 127], built from the exponent bits.
template <class F, class I = typename LaneTraits<F>::I> F pow2i(I n) {
  return floatOf(shiftLeft(n + I(127), 23));
}

// y * 2^n for n in [-252, 254], in two steps so each factor is a normal float.
template <class F, class I = typename LaneTraits<F>::I> [[gnu::always_inline]] inline F scaleBy2(F y, I n) {
  I half = shiftRight(n, 1);
  return y * pow2i<F>(half) * pow2i<F>(n - half);
}

// e^r for |r| <= ln(2)/2.
template <class F> [[gnu::always_inline]] inline F expReduced(F r) {
  F p = F(1.9875691500E-4f);
  p = p * r + F(1.3981999507E-3f);
  p = p * r + F(8.3334519073E-3f);
  p = p * r + F(4.1665795894E-2f);
  p = p * r + F(1.6666665459E-1f);
  p = p * r + F(5.0000001201E-1f);
  return p * (r * r) + r + F(1.0f);
}

template <class F> F exp(F x) {
  F c = fmin(fmax(x, F(-104.0f)), F(89.0f));
  F n = roundEvenF(c * F(1.44269504088896341f));
  F r = (c - n * F(0.693359375f)) - n * F(-2.12194440e-4f);
  F y = scaleBy2(expReduced(r), toInt(n));
  return select(isNaN(x), x, y);
}

template <class F> [[gnu::always_inline]] inline F exp2(F x) {
  F c = fmin(fmax(x, F(-151.0f)), F(129.0f));
  F n = roundEvenF(c);
  F y = scaleBy2(expReduced((c - n) * F(0.693147180559945309f)), toInt(n));
  return select(isNaN(x), x, y);
}

// Splits a positive finite x into m - 1 with m in [sqrt(1/2), sqrt(2)) and the
// exponent e, x = m * 2^e; returns the log(m) - (m - 1) correction terms.
template <class F> struct LogParts {
  F x;  // m - 1
  F e;  // exponent, as a float
  F y;  // x^3 P(x), the polynomial tail
  F z;  // x^2
};

template <class F, class I = typename LaneTraits<F>::I> [[gnu::always_inline]] inline LogParts<F> logReduce(F v) {
  // Subnormals: scale into the normal range first.
  auto tiny = lt(v, F(1.17549435e-38f));
  F scaled = select(tiny, v * F(8388608.0f), v);
  I bits = bitsOf(scaled);
  I e = (shiftRight(bits, 23) & I(0xff)) - I(126) - select(tiny, I(23), I(0));
  F m = floatOf((bits & I(0x007fffff)) | I(0x3f000000));  // [0.5, 1)
  auto low = lt(m, F(0.707106781186547524f));
  e = e - select(low, I(1), I(0));
  F x = select(low, m + m, m) - F(1.0f);
  F z = x * x;
  F p = F(7.0376836292E-2f);
  p = p * x + F(-1.1514610310E-1f);
  p = p * x + F(1.1676998740E-1f);
  p = p * x + F(-1.2420140846E-1f);
  p = p * x + F(1.4249322787E-1f);
  p = p * x + F(-1.6668057665E-1f);
  p = p * x + F(2.0000714765E-1f);
  p = p * x + F(-2.4999993993E-1f);
  p = p * x + F(3.3333331174E-1f);
  return {x, toFloat(e), p * x * z, z};
}

// The answers for inputs outside (0, inf): NaN below 0, -inf at 0, inf at inf.
template <class F> [[gnu::always_inline]] inline F logSpecial(F v, F finite) {
  F r = select(eq(v, F(0.0f)), F(-std::numeric_limits<float>::infinity()), finite);
  r = select(lt(v, F(0.0f)), F(std::numeric_limits<float>::quiet_NaN()), r);
  r = select(eq(v, F(std::numeric_limits<float>::infinity())), v, r);
  return select(isNaN(v), v, r);
}

template <class F> F log(F v) {
  LogParts<F> l = logReduce(v);
  F y = l.y + l.e * F(-2.12194440e-4f) - F(0.5f) * l.z;
  return logSpecial(v, (l.x + y) + l.e * F(0.693359375f));
}

template <class F> [[gnu::always_inline]] inline F log2(F v) {
  LogParts<F> l = logReduce(v);
  F y = l.y - F(0.5f) * l.z;
  constexpr float kLog2eMinus1 = 0.44269504088896340736f;
  F r = y * F(kLog2eMinus1) + l.x * F(kLog2eMinus1) + y + l.x + l.e;
  return logSpecial(v, r);
}

template <class F> [[gnu::always_inline]] inline F pow(F x, F y) { return exp2(y * log2(x)); }

// log(1 + u), accurate for small u.
template <class F> F log1p(F u) {
  F w = u + F(1.0f);
  F d = w - F(1.0f);
  return select(eq(d, F(0.0f)), u, log(w) * (u / d));
}

// sin of x reduced to [-pi/4, pi/4] and the octant it came from: q counts
// quarter turns (mod 4) so that the answer is sin or cos of the remainder.
template <class F, class I = typename LaneTraits<F>::I> [[gnu::always_inline]] inline F sinQuadrant(F r, I q) {
  F z = r * r;
  F s = ((F(-1.9515295891E-4f) * z + F(8.3321608736E-3f)) * z + F(-1.6666654611E-1f)) * z * r + r;
  F c = ((F(2.443315711809948E-5f) * z + F(-1.388731625493765E-3f)) * z + F(4.166664568298827E-2f)) * z * z -
        F(0.5f) * z + F(1.0f);
  F v = select(ieq(q & I(1), I(1)), c, s);
  return select(ieq(q & I(2), I(2)), -v, v);
}

template <class F> struct Reduced {
  F r;                          // remainder in [-pi/4, pi/4]
  typename LaneTraits<F>::I q;  // quarter turns of |x|
};

template <class F, class I = typename LaneTraits<F>::I> [[gnu::always_inline]] inline Reduced<F> reduceQuarterTurns(F ax) {
  F c = fmin(ax, F(16777216.0f));
  I j = toInt(truncF(c * F(1.27323954473516f)));  // 4 / pi
  j = (j + I(1)) & I(~1);
  F y = toFloat(j);
  F r = ((c - y * F(0.78515625f)) - y * F(2.4187564849853515625e-4f)) - y * F(3.77489497744594108e-8f);
  return {r, shiftRight(j, 1) & I(3)};
}

template <class F> F finiteOrNaN(F x, F value) {
  return select(lt(absF(x), F(std::numeric_limits<float>::infinity())), value,
                F(std::numeric_limits<float>::quiet_NaN()));
}

template <class F> F sin(F x) {
  Reduced<F> k = reduceQuarterTurns(absF(x));
  F v = sinQuadrant(k.r, k.q);
  return finiteOrNaN(x, timesSignOf(x, v));
}

template <class F, class I = typename LaneTraits<F>::I> F cos(F x) {
  Reduced<F> k = reduceQuarterTurns(absF(x));
  return finiteOrNaN(x, sinQuadrant(k.r, k.q + I(1)));
}

template <class F, class I = typename LaneTraits<F>::I> F tan(F x) {
  Reduced<F> k = reduceQuarterTurns(absF(x));
  F t = sinQuadrant(k.r, k.q) / sinQuadrant(k.r, k.q + I(1));
  return finiteOrNaN(x, timesSignOf(x, t));
}

constexpr float kPi = 3.14159265358979323846f;
constexpr float kHalfPi = 1.57079632679489661923f;

template <class F> F atan(F x) {
  F a = absF(x);
  auto big = lt(F(2.414213562373095f), a);
  auto mid = andMask(lt(F(0.4142135623730950f), a), le(a, F(2.414213562373095f)));
  F t = select(big, F(-1.0f) / a, select(mid, (a - F(1.0f)) / (a + F(1.0f)), a));
  F base = select(big, F(kHalfPi), select(mid, F(0.78539816339744830962f), F(0.0f)));
  F z = t * t;
  F r = base + (((F(8.05374449538e-2f) * z + F(-1.38776856032E-1f)) * z + F(1.99777106478E-1f)) * z +
                F(-3.33329491539E-1f)) * z * t + t;
  return timesSignOf(x, r);
}

template <class F> F atan2(F y, F x) {
  F a = atan(y / x);
  F shift = select(lt(y, F(0.0f)), F(-kPi), F(kPi));
  a = select(lt(x, F(0.0f)), a + shift, a);
  F axis = select(lt(F(0.0f), y), F(kHalfPi), select(lt(y, F(0.0f)), F(-kHalfPi), F(0.0f)));
  return select(eq(x, F(0.0f)), axis, a);
}

// asin of a in [0, 0.5].
template <class F> F asinSmall(F a) {
  F z = a * a;
  return ((((F(4.2163199048E-2f) * z + F(2.4181311049E-2f)) * z + F(4.5470025998E-2f)) * z +
           F(7.4953002686E-2f)) * z + F(1.6666752422E-1f)) * z * a + a;
}

template <class F> F asin(F x) {
  F a = absF(x);
  auto high = lt(F(0.5f), a);
  F s = sqrtF(F(0.5f) * (F(1.0f) - a));  // NaN when |x| > 1
  F r = select(high, F(kHalfPi) - F(2.0f) * asinSmall(s), asinSmall(a));
  r = select(lt(F(1.0f), a), F(std::numeric_limits<float>::quiet_NaN()), r);
  return timesSignOf(x, r);
}

template <class F> F acos(F x) {
  F a = absF(x);
  F high = F(2.0f) * asinSmall(sqrtF(F(0.5f) * (F(1.0f) - a)));
  F highSigned = select(lt(x, F(0.0f)), F(kPi) - high, high);
  F r = select(lt(F(0.5f), a), highSigned, F(kHalfPi) - asinSmall(a) * select(lt(x, F(0.0f)), F(-1.0f), F(1.0f)));
  return select(lt(F(1.0f), a), F(std::numeric_limits<float>::quiet_NaN()), r);
}

template <class F> F sinh(F x) {
  F a = absF(x);
  F z = a * a;
  F series = ((((z * F(1.0f / 362880.0f) + F(1.0f / 5040.0f)) * z + F(1.0f / 120.0f)) * z + F(1.0f / 6.0f)) * z) * a + a;
  F e = exp(a);
  F r = select(lt(a, F(1.0f)), series, F(0.5f) * e - F(0.5f) / e);
  return timesSignOf(x, r);
}

template <class F> F cosh(F x) {
  F e = exp(absF(x));
  return F(0.5f) * e + F(0.5f) / e;
}

template <class F> F tanh(F x) {
  F r = sinh(x) / cosh(x);
  F one = select(lt(x, F(0.0f)), F(-1.0f), F(1.0f));
  return select(lt(F(9.0f), absF(x)), one, r);
}

template <class F> F asinh(F x) {
  F a = absF(x);
  F z = a * a;
  F small = log1p(a + z / (F(1.0f) + sqrtF(z + F(1.0f))));
  F r = select(lt(F(1e18f), a), log(a) + F(0.693147180559945309f), small);
  return timesSignOf(x, r);
}

template <class F> F acosh(F x) {
  F r = log(x + sqrtF(x * x - F(1.0f)));
  return select(lt(F(1e18f), x), log(x) + F(0.693147180559945309f), r);
}

template <class F> F atanh(F x) { return F(0.5f) * log1p(F(2.0f) * x / (F(1.0f) - x)); }

}  // namespace lanevm::vm::math
