// libFuzzer driver for lanevm::fuzz::preprocessSource (fuzz/FuzzTargets.h).
#include "fuzz/FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lanevm::fuzz::preprocessSource(data, size);
  return 0;
}
