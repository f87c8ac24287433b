// The AVX2 backend: this file alone is compiled with -mavx2 -mfma (vm/CMakeLists.txt).
#include "vm/simd/Avx2Lanes.h"
#include "vm/simd/SimdInterpreter.h"

LANEVM_SIMD_BACKEND(runAvx2, avx2::F8)
