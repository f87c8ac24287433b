// libFuzzer driver for lanevm::fuzz::compileSource (fuzz/FuzzTargets.h).
#include "fuzz/FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lanevm::fuzz::compileSource(data, size);
  return 0;
}
