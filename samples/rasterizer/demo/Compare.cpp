#include "Compare.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace demo {

Difference compare(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, int threshold) {
  Difference d;
  const size_t pixels = std::min(a.size(), b.size()) / 4;
  double squares = 0;
  size_t off = 0;
  d.image.assign(pixels * 4, 255);
  for (size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int e = std::abs(int(a[p * 4 + c]) - int(b[p * 4 + c]));
      squares += double(e) * double(e);
      worst = std::max(worst, e);
      d.image[p * 4 + c] = uint8_t(std::min(255, e * 8));
    }
    off += worst > threshold;
  }
  const double mse = squares / double(std::max<size_t>(pixels * 3, 1));
  d.psnr = mse == 0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
  d.fractionOff = double(off) / double(std::max<size_t>(pixels, 1));
  return d;
}

}  // namespace demo
