// The native baselines by hand in AVX2 with FMA, eight vertices at a time
// over SoA: compiled alone with -mavx2 -mfma (bench/CMakeLists.txt).
#include <immintrin.h>

#include <cstring>

#include "bench/Native.h"

namespace lanevm::bench {

namespace {

// Four consecutive floats of eight vertices (`stride` floats apart) to four
// registers of eight lanes, and back: two 4x4 transposes side by side.
void gather4(const float* p, size_t stride, __m256 r[4]) {
  __m256 a[4];
  for (int k = 0; k < 4; ++k)
    a[k] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(p + k * stride)), _mm_loadu_ps(p + (k + 4) * stride), 1);
  const __m256 t0 = _mm256_unpacklo_ps(a[0], a[1]), t1 = _mm256_unpackhi_ps(a[0], a[1]);
  const __m256 t2 = _mm256_unpacklo_ps(a[2], a[3]), t3 = _mm256_unpackhi_ps(a[2], a[3]);
  r[0] = _mm256_shuffle_ps(t0, t2, 0x44), r[1] = _mm256_shuffle_ps(t0, t2, 0xee);
  r[2] = _mm256_shuffle_ps(t1, t3, 0x44), r[3] = _mm256_shuffle_ps(t1, t3, 0xee);
}

void scatter4(const __m256 r[4], float* p, size_t stride) {
  const __m256 t0 = _mm256_unpacklo_ps(r[0], r[1]), t1 = _mm256_unpackhi_ps(r[0], r[1]);
  const __m256 t2 = _mm256_unpacklo_ps(r[2], r[3]), t3 = _mm256_unpackhi_ps(r[2], r[3]);
  const __m256 a[4] = {_mm256_shuffle_ps(t0, t2, 0x44), _mm256_shuffle_ps(t0, t2, 0xee),
                       _mm256_shuffle_ps(t1, t3, 0x44), _mm256_shuffle_ps(t1, t3, 0xee)};
  for (int k = 0; k < 4; ++k) {
    _mm_storeu_ps(p + k * stride, _mm256_castps256_ps128(a[k]));
    _mm_storeu_ps(p + (k + 4) * stride, _mm256_extractf128_ps(a[k], 1));
  }
}

}  // namespace

void transformAvx2(const float* mvp, const float* in, float* out, size_t count) {
  __m256 m[16];
  for (int i = 0; i < 16; ++i) m[i] = _mm256_set1_ps(mvp[i]);
  size_t v = 0;
  for (; v + 8 <= count; v += 8, in += 64, out += 64) {
    for (int l = 0; l < 8; ++l) std::memcpy(out + l * 8, in + l * 8, 16);  // v_color = a_color
    __m256 p[4], o[4];
    gather4(in + 4, 8, p);
    for (int r = 0; r < 4; ++r)
      o[r] = _mm256_fmadd_ps(m[12 + r], p[3],
                             _mm256_fmadd_ps(m[8 + r], p[2], _mm256_fmadd_ps(m[4 + r], p[1], _mm256_mul_ps(m[r], p[0]))));
    scatter4(o, out + 4, 8);
  }
  transformScalar(mvp, in, out, count - v);
}

}  // namespace lanevm::bench
