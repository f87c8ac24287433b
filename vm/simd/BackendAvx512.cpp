// The AVX-512 backend, 16 lanes: this file alone is compiled with -mavx512f
// -mavx512dq (vm/CMakeLists.txt).
#include "vm/simd/Avx512Lanes.h"
#include "vm/simd/SimdInterpreter.h"

LANEVM_SIMD_BACKEND(runAvx512, avx512::F16)
