// The generic-vector backend: compiled with the target's default flags on
// every architecture, so that a CPU with no backend of its own still runs
// batches rather than the scalar reference one lane at a time.
#include "vm/simd/GenericLanes.h"
#include "vm/simd/SimdInterpreter.h"

LANEVM_SIMD_BACKEND(kGeneric, generic::F8)
