// The framebuffer, and PNG files through libpng's simplified API. Memory
// holds the bottom row first (GL's window coordinates) and a PNG the top
// row first, so both directions use a negative row stride.
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "Raster.h"

namespace raster {

Framebuffer::Framebuffer(int width, int height, int colorBuffers)
    : width_(width), height_(height),
      color_(size_t(std::clamp(colorBuffers, 1, kMaxDrawBuffers)), std::vector<uint8_t>(size_t(width) * size_t(height) * 4)),
      depth_(size_t(width) * size_t(height), 1.0f), stencil_(size_t(width) * size_t(height)) {}

void Framebuffer::clear(const float rgba[4], float depth, uint8_t stencil) {
  clear(Rect{0, 0, width_, height_}, rgba, depth, stencil);
}

void Framebuffer::clear(const Rect& area, const float rgba[4], float depth, uint8_t stencil) {
  const int x0 = std::max(area.x, 0), x1 = std::min(area.x + area.width, width_);
  const int y0 = std::max(area.y, 0), y1 = std::min(area.y + area.height, height_);
  if (x0 >= x1 || y0 >= y1) return;
  uint8_t bytes[4];
  for (int c = 0; c < 4; ++c) bytes[c] = uint8_t(std::floor(std::clamp(rgba[c], 0.0f, 1.0f) * 255.0f + 0.5f));
  const float z = std::clamp(depth, 0.0f, 1.0f);
  for (int y = y0; y < y1; ++y) {
    for (int b = 0; b < colorBuffers(); ++b) {
      uint8_t* row = pixel(x0, y, b);
      for (int x = 0; x < x1 - x0; ++x) std::memcpy(row + 4 * x, bytes, 4);
    }
    std::fill_n(&this->depth(x0, y), x1 - x0, z);
    std::fill_n(&this->stencil(x0, y), x1 - x0, stencil);
  }
}

bool Framebuffer::writePng(const std::string& path, std::string& error) const {
  return raster::writePng(path, width_, height_, color_[0], error);
}

bool writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba, std::string& error) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = png_uint_32(width);
  image.height = png_uint_32(height);
  image.format = PNG_FORMAT_RGBA;
  if (rgba.size() < size_t(width) * size_t(height) * 4) {
    error = path + ": too few pixels";
    return false;
  }
  if (!png_image_write_to_file(&image, path.c_str(), 0, rgba.data(), -png_int_32(width) * 4, nullptr)) {
    error = path + ": " + image.message;
    return false;
  }
  return true;
}

bool readPng(const std::string& path, int& width, int& height, std::vector<uint8_t>& rgba, std::string& error) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) {
    error = path + ": " + image.message;
    return false;
  }
  image.format = PNG_FORMAT_RGBA;
  width = int(image.width);
  height = int(image.height);
  rgba.assign(PNG_IMAGE_SIZE(image), 0);
  if (!png_image_finish_read(&image, nullptr, rgba.data(), -png_int_32(image.width) * 4, nullptr)) {
    error = path + ": " + image.message;
    return false;
  }
  return true;
}

}  // namespace raster
