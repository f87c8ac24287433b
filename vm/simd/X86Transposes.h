// The x86 backends' vertex I/O primitives, with SSE (VEX-encoded where the
// including file is compiled for AVX): rows to registers and back, four
// lanes by four registers at a time. Four unaligned 16-byte loads from four
// rows, a 4x4 transpose, four stores of four lanes `toStride` words apart;
// storing is the same with the roles swapped.
//
// Every lane header provides these two, with internal linkage, so that no
// copy compiled for one instruction set can be picked for another backend's
// file (vm/simd/SimdJob.h).
#pragma once

#include <xmmintrin.h>

#include <cstddef>
#include <cstdint>

namespace lanevm::vm::simd {
namespace {

inline void rowsToLanes(const uint8_t* const rows[4], uint32_t* to, size_t toStride) {
  __m128 r0 = _mm_loadu_ps(reinterpret_cast<const float*>(rows[0]));
  __m128 r1 = _mm_loadu_ps(reinterpret_cast<const float*>(rows[1]));
  __m128 r2 = _mm_loadu_ps(reinterpret_cast<const float*>(rows[2]));
  __m128 r3 = _mm_loadu_ps(reinterpret_cast<const float*>(rows[3]));
  _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
  _mm_storeu_ps(reinterpret_cast<float*>(to), r0);
  _mm_storeu_ps(reinterpret_cast<float*>(to + toStride), r1);
  _mm_storeu_ps(reinterpret_cast<float*>(to + 2 * toStride), r2);
  _mm_storeu_ps(reinterpret_cast<float*>(to + 3 * toStride), r3);
}

inline void lanesToRows(const uint32_t* from, size_t fromStride, uint8_t* const rows[4]) {
  __m128 r0 = _mm_loadu_ps(reinterpret_cast<const float*>(from));
  __m128 r1 = _mm_loadu_ps(reinterpret_cast<const float*>(from + fromStride));
  __m128 r2 = _mm_loadu_ps(reinterpret_cast<const float*>(from + 2 * fromStride));
  __m128 r3 = _mm_loadu_ps(reinterpret_cast<const float*>(from + 3 * fromStride));
  _MM_TRANSPOSE4_PS(r0, r1, r2, r3);
  _mm_storeu_ps(reinterpret_cast<float*>(rows[0]), r0);
  _mm_storeu_ps(reinterpret_cast<float*>(rows[1]), r1);
  _mm_storeu_ps(reinterpret_cast<float*>(rows[2]), r2);
  _mm_storeu_ps(reinterpret_cast<float*>(rows[3]), r3);
}

}  // namespace
}  // namespace lanevm::vm::simd
