// Two lane vectors run as one batch twice as wide, every operation on both
// halves: SSE4.1's batch of eight is a pair of four-lane registers, and
// AVX2's batch of 16 a pair of eight-lane ones. Include after the half's
// own lane header.
#pragma once

#include <cstdint>

#include "vm/LaneMath.h"
#include "vm/simd/LaneCommon.h"

namespace lanevm::vm::simd {

template <class V> struct Pair {
  V lo, hi;
  Pair() = default;
  Pair(V a, V b) : lo(a), hi(b) {}
  explicit Pair(float f) : lo(f), hi(f) {}
  explicit Pair(int32_t i) : lo(i), hi(i) {}
  static Pair load(const void* p) {
    const char* b = static_cast<const char*>(p);
    return {V::load(b), V::load(b + sizeof(V))};
  }
  void store(void* p) const {
    char* b = static_cast<char*>(p);
    lo.store(b);
    hi.store(b + sizeof(V));
  }
};

template <class V> Pair<V> makePair(V a, V b) { return {a, b}; }

#define LANEVM_PAIR1(name) \
  template <class A> auto name(const Pair<A>& a) { return makePair(name(a.lo), name(a.hi)); }
#define LANEVM_PAIR2(name)                                  \
  template <class A, class B> auto name(const Pair<A>& a, const Pair<B>& b) { \
    return makePair(name(a.lo, b.lo), name(a.hi, b.hi));    \
  }
LANEVM_PAIR2(operator+) LANEVM_PAIR2(operator-) LANEVM_PAIR2(operator*) LANEVM_PAIR2(operator/)
LANEVM_PAIR1(operator-) LANEVM_PAIR2(operator&) LANEVM_PAIR2(operator|) LANEVM_PAIR2(operator^)
LANEVM_PAIR1(bitsOf) LANEVM_PAIR1(floatOf) LANEVM_PAIR2(lt) LANEVM_PAIR2(le) LANEVM_PAIR2(eq) LANEVM_PAIR1(isNaN)
LANEVM_PAIR2(ilt) LANEVM_PAIR2(ieq) LANEVM_PAIR2(ult) LANEVM_PAIR1(floorF) LANEVM_PAIR1(truncF)
LANEVM_PAIR1(roundEvenF) LANEVM_PAIR1(sqrtF) LANEVM_PAIR1(absF) LANEVM_PAIR1(toInt) LANEVM_PAIR1(toFloat)
LANEVM_PAIR2(imul) LANEVM_PAIR2(imin) LANEVM_PAIR2(imax) LANEVM_PAIR2(umin) LANEVM_PAIR2(umax)
LANEVM_PAIR2(shlv) LANEVM_PAIR2(sarv) LANEVM_PAIR2(shrv)
#undef LANEVM_PAIR1
#undef LANEVM_PAIR2

template <class M, class V> Pair<V> select(const Pair<M>& m, const Pair<V>& a, const Pair<V>& b) {
  return {select(m.lo, a.lo, b.lo), select(m.hi, a.hi, b.hi)};
}
template <class V> Pair<V> shiftRight(const Pair<V>& a, int s) { return {shiftRight(a.lo, s), shiftRight(a.hi, s)}; }
template <class V> Pair<V> shiftLeft(const Pair<V>& a, int s) { return {shiftLeft(a.lo, s), shiftLeft(a.hi, s)}; }
template <class V> Pair<V> gatherWords(const uint32_t* base, const Pair<V>& offsets) {
  return {gatherWords(base, offsets.lo), gatherWords(base, offsets.hi)};
}
template <class V> uint32_t laneBits(const Pair<V>& m) { return laneBits(m.lo) | laneBits(m.hi) << kWordsOf<V>; }

}  // namespace lanevm::vm::simd

template <class V> struct lanevm::vm::math::LaneTraits<lanevm::vm::simd::Pair<V>> {
  using I = lanevm::vm::simd::Pair<typename LaneTraits<V>::I>;
  static constexpr int kLanes = 2 * LaneTraits<V>::kLanes;
};
