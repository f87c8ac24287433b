// libFuzzer driver for lanevm::fuzz::setRunData (fuzz/FuzzTargets.h).
#include "fuzz/FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lanevm::fuzz::setRunData(data, size);
  return 0;
}
