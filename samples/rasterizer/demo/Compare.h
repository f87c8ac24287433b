// Two pictures of the same size compared: PSNR over the RGB channels, the
// share of pixels where some channel differs by more than a threshold, and
// an image of the differences (each channel's difference times 8, on black).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace demo {

struct Difference {
  double psnr = 0;            // dB; infinite for identical pictures
  double fractionOff = 0;     // of pixels off by more than `threshold` in some channel
  std::vector<uint8_t> image; // RGBA
};

Difference compare(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, int threshold);

}  // namespace demo
