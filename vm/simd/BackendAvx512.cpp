// The AVX-512 backend, 32 lanes a batch: this file alone is compiled with -mavx512f
// -mavx512dq (vm/CMakeLists.txt).
#include "vm/simd/Avx512Lanes.h"
#include "vm/simd/LanePair.h"
#include "vm/simd/SimdInterpreter.h"

// Wider batches: 32 lanes as a pair of 16-lane registers, for the reason
// BackendAvx2.cpp gives (1.0 to 1.3 times faster than 16 on the seed shaders).
LANEVM_SIMD_BACKEND(kAvx512, simd::Pair<avx512::F16>)
