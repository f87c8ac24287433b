// The NEON backend, for AArch64, where Advanced SIMD is always present.
#include "vm/simd/NeonLanes.h"
#include "vm/simd/SimdInterpreter.h"

// 16 lanes as two pairs of four-lane registers, the width AVX2 measured
// best at (vm/simd/BackendAvx2.cpp): AArch64's 32 vector registers hold a
// batch's operands with room to spare. Not measured on ARM hardware yet;
// emulated timings mean nothing.
LANEVM_SIMD_BACKEND(kNeon, simd::Pair<neon::F8>)
