// The AVX2 backend: this file alone is compiled with -mavx2 -mfma (vm/CMakeLists.txt).
#include "vm/simd/Avx2Lanes.h"
#include "vm/simd/LanePair.h"
#include "vm/simd/SimdInterpreter.h"

// Wider batches: 16 lanes as a pair of 8-lane registers, so that each
// instruction's dispatch and operand decoding serve twice the vertices
// (1.05 to 1.4 times faster on the seed shaders, best of 5 side by side;
// a dependent chain 1.8 times). The price is coarser divergence: a branch
// splits if any of 16 vertices disagrees.
LANEVM_SIMD_BACKEND(kAvx2, simd::Pair<avx2::F8>)
