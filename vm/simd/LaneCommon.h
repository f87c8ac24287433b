// What every SIMD lane type builds the same way from its own operators,
// loads and stores: masks that are already vectors, wrapping add and
// subtract, applying a scalar word function lane by lane (integer
// division, half floats: what no vector instruction set has), and gathers. Each lane
// header brings these into its namespace with a using-declaration, for
// argument-dependent lookup.
#pragma once

#include <cstdint>

namespace lanevm::vm::simd {

template <class I> constexpr int kWordsOf = sizeof(I) / 4;

template <class I> I notBits(I a) { return a ^ I(-1); }
template <class I> I iadd(I a, I b) { return a + b; }
template <class I> I isub(I a, I b) { return a - b; }
template <class I> I andMask(I a, I b) { return a & b; }
template <class I> I maskBits(I m) { return m; }

template <class I> I mapLanes(I a, uint32_t (*f)(uint32_t)) {
  alignas(64) uint32_t x[kWordsOf<I>];
  a.store(x);
  for (uint32_t& e : x) e = f(e);
  return I::load(x);
}

template <class I> I mapLanes(I a, I b, uint32_t (*f)(uint32_t, uint32_t)) {
  alignas(64) uint32_t x[kWordsOf<I>], y[kWordsOf<I>];
  a.store(x);
  b.store(y);
  for (int i = 0; i < kWordsOf<I>; ++i) x[i] = f(x[i], y[i]);
  return I::load(x);
}

// Lane l's word from base[offsets[l]]; AVX2 and AVX-512 have an instruction
// for this and overload it.
template <class I> I gatherWords(const uint32_t* base, I offsets) {
  alignas(64) uint32_t x[kWordsOf<I>];
  offsets.store(x);
  for (uint32_t& e : x) e = base[e];
  return I::load(x);
}

}  // namespace lanevm::vm::simd

// The using-declarations a lane header makes for the helpers above (but
// gatherWords, which a backend with a gather instruction overloads).
#define LANEVM_COMMON_LANE_HELPERS \
  using simd::andMask;             \
  using simd::iadd;                \
  using simd::isub;                \
  using simd::mapLanes;            \
  using simd::maskBits;            \
  using simd::notBits;
