// The native baselines by hand in AVX2 with FMA, eight vertices at a time
// over SoA: compiled alone with -mavx2 -mfma (bench/CMakeLists.txt). pow
// comes from the VM's own lane math (vm/LaneMath.h over AVX2 lanes), so
// that native and VM differ in how they run, not in the maths they call.
#include <immintrin.h>

#include "bench/Native.h"
#include "vm/LaneMath.h"
#include "vm/simd/Avx2Lanes.h"

namespace lanevm::bench {

namespace {

// Four consecutive floats at each of eight addresses, to four registers of
// eight lanes: two 4x4 transposes side by side.
void columnsOf(const float* const at[8], __m256 out[4]) {
  __m256 a[4];
  for (int l = 0; l < 4; ++l)
    a[l] = _mm256_insertf128_ps(_mm256_castps128_ps256(_mm_loadu_ps(at[l])), _mm_loadu_ps(at[l + 4]), 1);
  const __m256 t0 = _mm256_unpacklo_ps(a[0], a[1]), t1 = _mm256_unpackhi_ps(a[0], a[1]);
  const __m256 t2 = _mm256_unpacklo_ps(a[2], a[3]), t3 = _mm256_unpackhi_ps(a[2], a[3]);
  out[0] = _mm256_shuffle_ps(t0, t2, 0x44);
  out[1] = _mm256_shuffle_ps(t0, t2, 0xee);
  out[2] = _mm256_shuffle_ps(t1, t3, 0x44);
  out[3] = _mm256_shuffle_ps(t1, t3, 0xee);
}

// Components 0..3 of one variable in eight consecutive rows. A vec3 reads
// one float past itself, which is why the loops below leave the last
// vertex (at least) to the scalar version.
void gather(const Rows& r, size_t v, int k, __m256 out[4]) {
  const float* at[8];
  for (int l = 0; l < 8; ++l) at[l] = r.in + (v + size_t(l)) * r.inStride + r.inputs[k];
  columnsOf(at, out);
}

// The way back, writing `components` (3 or 4) floats a row.
void scatter(const Rows& r, size_t v, int k, const __m256 in[4], int components) {
  float* p = r.out + v * r.outStride + r.outputs[k];
  const __m256 t0 = _mm256_unpacklo_ps(in[0], in[1]), t1 = _mm256_unpackhi_ps(in[0], in[1]);
  const __m256 t2 = _mm256_unpacklo_ps(in[2], in[3]), t3 = _mm256_unpackhi_ps(in[2], in[3]);
  const __m256 a[4] = {_mm256_shuffle_ps(t0, t2, 0x44), _mm256_shuffle_ps(t0, t2, 0xee),
                       _mm256_shuffle_ps(t1, t3, 0x44), _mm256_shuffle_ps(t1, t3, 0xee)};
  const __m128i three = _mm_setr_epi32(-1, -1, -1, 0);
  for (int l = 0; l < 4; ++l) {
    const __m128 lo = _mm256_castps256_ps128(a[l]), hi = _mm256_extractf128_ps(a[l], 1);
    if (components == 4) {
      _mm_storeu_ps(p + l * r.outStride, lo);
      _mm_storeu_ps(p + (l + 4) * r.outStride, hi);
    } else {
      _mm_maskstore_ps(p + l * r.outStride, three, lo);
      _mm_maskstore_ps(p + (l + 4) * r.outStride, three, hi);
    }
  }
}

__m256 splat(float f) { return _mm256_set1_ps(f); }

// out = m * p for a column-major 4x4 m whose columns are splatted in `m`.
void transform4(const __m256 m[16], const __m256 p[4], __m256 out[4]) {
  for (int row = 0; row < 4; ++row)
    out[row] = _mm256_fmadd_ps(m[12 + row], p[3],
                               _mm256_fmadd_ps(m[8 + row], p[2], _mm256_fmadd_ps(m[4 + row], p[1], _mm256_mul_ps(m[row], p[0]))));
}

__m256 dot3(const __m256 a[3], __m256 x, __m256 y, __m256 z) {
  return _mm256_fmadd_ps(a[2], z, _mm256_fmadd_ps(a[1], y, _mm256_mul_ps(a[0], x)));
}

void normalize3(__m256 n[3]) {
  const __m256 scale = _mm256_div_ps(splat(1.0f), _mm256_sqrt_ps(dot3(n, n[0], n[1], n[2])));
  for (int c = 0; c < 3; ++c) n[c] = _mm256_mul_ps(n[c], scale);
}

struct Splatted {
  __m256 mvp[16];
  explicit Splatted(const float* m) {
    for (int i = 0; i < 16; ++i) mvp[i] = splat(m[i]);
  }
};

// Eight-vertex batches while a full batch and one more vertex remain.
size_t vectorVertices(size_t count) { return count == 0 ? 0 : (count - 1) / 8 * 8; }

Rows tail(const Rows& r, size_t done) {
  Rows t = r;
  t.in += done * r.inStride;
  t.out += done * r.outStride;
  t.count -= done;
  return t;
}

// `batch(v)` on every eight vertices from v while the loads stay inside the
// rows, then the scalar version on the rest.
template <class Uniforms, class Batch>
void inBatches(const Uniforms& u, const Rows& r, void (*scalar)(const Uniforms&, const Rows&), Batch batch) {
  const size_t n = vectorVertices(r.count);
  for (size_t v = 0; v < n; v += 8) batch(v);
  scalar(u, tail(r, n));
}

}  // namespace

void transformAvx2(const TransformUniforms& u, const Rows& r) {
  const Splatted m(u.mvp);
  inBatches(u, r, transformScalar, [&](size_t v) {
    __m256 p[4], color[4], o[4];
    gather(r, v, 0, p);
    gather(r, v, 1, color);
    transform4(m.mvp, p, o);
    scatter(r, v, 0, o, 4);
    scatter(r, v, 1, color, 4);
  });
}

void directionalLightAvx2(const DirectionalLightUniforms& u, const Rows& r) {
  const Splatted m(u.mvp);
  __m256 normalMatrix[9], direction[3], halfplane[3], ambient[4], diffuse[4], specular[4];
  for (int i = 0; i < 9; ++i) normalMatrix[i] = splat(u.normalMatrix[i]);
  for (int c = 0; c < 3; ++c) {
    direction[c] = splat(u.direction[c]);
    halfplane[c] = splat(u.halfplane[c]);
  }
  for (int c = 0; c < 4; ++c) {
    ambient[c] = splat(u.ambient[c]);
    diffuse[c] = splat(u.diffuse[c]);
    specular[c] = splat(u.specular[c]);
  }
  const vm::avx2::F8 exponent(u.specularExponent);
  inBatches(u, r, directionalLightScalar, [&](size_t v) {
    __m256 p[4], a[4], o[4], n[3], color[4];
    gather(r, v, 0, p);
    gather(r, v, 1, a);
    for (int row = 0; row < 3; ++row) {
      const __m256 column[3] = {normalMatrix[row], normalMatrix[3 + row], normalMatrix[6 + row]};
      n[row] = dot3(column, a[0], a[1], a[2]);
    }
    normalize3(n);
    const __m256 ndotl = _mm256_max_ps(_mm256_setzero_ps(), dot3(n, direction[0], direction[1], direction[2]));
    const __m256 ndoth = _mm256_max_ps(_mm256_setzero_ps(), dot3(n, halfplane[0], halfplane[1], halfplane[2]));
    const __m256 lit = _mm256_cmp_ps(ndoth, _mm256_setzero_ps(), _CMP_GT_OQ);
    const __m256 spec = _mm256_and_ps(lit, vm::math::pow(vm::avx2::F8(ndoth), exponent).v);
    for (int c = 0; c < 4; ++c)
      color[c] = _mm256_fmadd_ps(spec, specular[c], _mm256_fmadd_ps(ndotl, diffuse[c], ambient[c]));
    transform4(m.mvp, p, o);
    scatter(r, v, 0, o, 4);
    scatter(r, v, 1, color, 4);
  });
}

// Each lane's palette rows are loaded whole, four floats at a time, and
// transposed: cheaper than a gather per component.
void skinningAvx2(const SkinningUniforms& u, const Rows& r) {
  const Splatted m(u.mvp);
  const __m256i lastBone = _mm256_set1_epi32(SkinningUniforms::kBones - 1);
  inBatches(u, r, skinningScalar, [&](size_t v) {
    __m256 p[4], a[4], indices[4], weights[4], o[4];
    gather(r, v, 0, p);
    gather(r, v, 1, a);
    gather(r, v, 2, indices);
    gather(r, v, 3, weights);
    __m256 position[4] = {}, normal[4] = {};
    for (int k = 0; k < 4; ++k) {
      const __m256i bone = _mm256_min_epi32(_mm256_max_epi32(_mm256_cvttps_epi32(indices[k]), _mm256_setzero_si256()), lastBone);
      alignas(32) int32_t first[8];
      _mm256_store_si256(reinterpret_cast<__m256i*>(first), _mm256_mullo_epi32(bone, _mm256_set1_epi32(12)));
      for (int row = 0; row < 3; ++row) {
        const float* at[8];
        for (int l = 0; l < 8; ++l) at[l] = u.palette + first[l] + row * 4;
        __m256 e[4];
        columnsOf(at, e);
        const __m256 pr = _mm256_fmadd_ps(e[3], p[3], dot3(e, p[0], p[1], p[2]));
        position[row] = _mm256_fmadd_ps(weights[k], pr, position[row]);
        normal[row] = _mm256_fmadd_ps(weights[k], dot3(e, a[0], a[1], a[2]), normal[row]);
      }
      position[3] = _mm256_fmadd_ps(weights[k], p[3], position[3]);
    }
    normalize3(normal);
    transform4(m.mvp, position, o);
    scatter(r, v, 0, o, 4);
    scatter(r, v, 1, normal, 3);
  });
}

}  // namespace lanevm::bench
