#include "vm/LaneOps.h"

namespace lanevm::vm::lanes {

namespace {
int32_t s(uint32_t v) { return static_cast<int32_t>(v); }
}  // namespace

uint32_t idiv(uint32_t a, uint32_t b) {
  if (b == 0) return 0;
  if (s(b) == -1) return 0u - a;  // also INT_MIN / -1 = INT_MIN
  return uint32_t(s(a) / s(b));
}

uint32_t irem(uint32_t a, uint32_t b) {
  if (b == 0) return a;
  if (s(b) == -1) return 0;
  return uint32_t(s(a) % s(b));
}

uint32_t imod(uint32_t a, uint32_t b) {
  const uint32_t r = irem(a, b);
  return (b != 0 && r != 0 && ((s(r) < 0) != (s(b) < 0))) ? r + b : r;
}

uint32_t udiv(uint32_t a, uint32_t b) { return b == 0 ? 0 : a / b; }
uint32_t umod(uint32_t a, uint32_t b) { return b == 0 ? a : a % b; }

uint32_t f2u(uint32_t bits) {
  const float a = std::bit_cast<float>(bits);
  if (!(a > 0.0f)) return 0;  // also NaN
  if (a >= 4294967296.0f) return UINT32_MAX;
  return static_cast<uint32_t>(a);
}

uint32_t u2f(uint32_t a) { return std::bit_cast<uint32_t>(static_cast<float>(a)); }

// IEEE binary16, round to nearest even; overflow to infinity, NaN stays NaN.
uint32_t f2h(uint32_t x) {
  const uint32_t sign = (x >> 16) & 0x8000u;
  const uint32_t absx = x & 0x7fffffffu;
  if (absx > 0x7f800000u) return sign | 0x7e00u;             // NaN
  if (absx >= 0x477ff000u) return sign | 0x7c00u;            // rounds to infinity
  if (absx < 0x38800000u) {                                  // half subnormal or zero
    if (absx < 0x33000000u) return sign;                     // below half the smallest subnormal
    const uint32_t shift = 126 - (absx >> 23);               // 14..24
    const uint32_t mant = (absx & 0x7fffffu) | 0x800000u;
    uint32_t h = mant >> shift;
    const uint32_t rest = mant & ((1u << shift) - 1), halfway = 1u << (shift - 1);
    if (rest > halfway || (rest == halfway && (h & 1))) ++h;
    return sign | h;
  }
  uint32_t h = ((absx >> 13) - (112u << 10));
  const uint32_t rest = absx & 0x1fffu;
  if (rest > 0x1000u || (rest == 0x1000u && (h & 1))) ++h;
  return sign | h;
}

uint32_t h2f(uint32_t a) {
  const uint32_t sign = (a & 0x8000u) << 16;
  const uint32_t exp = (a >> 10) & 0x1fu, mant = a & 0x3ffu;
  if (exp == 0x1f) return sign | 0x7f800000u | (mant << 13);
  if (exp == 0) {
    const float v = static_cast<float>(mant) * (1.0f / 16777216.0f);  // mant * 2^-24
    return std::bit_cast<uint32_t>(sign ? -v : v);
  }
  return sign | ((exp + 112) << 23) | (mant << 13);
}

}  // namespace lanevm::vm::lanes
