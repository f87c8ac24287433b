// Overflow-checked arithmetic for sizes and counts. Every product or sum of
// sizes that a hostile shader or file controls goes through these, so that
// a size can never wrap around to a small number and slip past a limit.
#pragma once

#include <cstdint>
#include <limits>

namespace lanevm {

// a * b and a + b, or the type's maximum when the true value does not fit:
// a count that saturates is over every limit, and stays over it.
template <class T>
constexpr T saturatingMul(T a, T b) {
  T r{};
  return __builtin_mul_overflow(a, b, &r) ? std::numeric_limits<T>::max() : r;
}

template <class T>
constexpr T saturatingAdd(T a, T b) {
  T r{};
  return __builtin_add_overflow(a, b, &r) ? std::numeric_limits<T>::max() : r;
}

}  // namespace lanevm
