// The SSE4.1 backend: this file alone is compiled with -msse4.1 (vm/CMakeLists.txt).
#include "vm/simd/Sse4Lanes.h"
#include "vm/simd/SimdInterpreter.h"

LANEVM_SIMD_BACKEND(kSse4, sse4::F8)
