// libFuzzer driver for lanevm::fuzz::callApi (fuzz/FuzzTargets.h).
#include "fuzz/FuzzTargets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lanevm::fuzz::callApi(data, size);
  return 0;
}
