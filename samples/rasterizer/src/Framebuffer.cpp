// The framebuffer, and PNG files through libpng's simplified API. Memory
// holds the bottom row first (GL's window coordinates) and a PNG the top
// row first, so both directions use a negative row stride.
#include <png.h>

#include <algorithm>
#include <cmath>

#include "Raster.h"

namespace raster {

Framebuffer::Framebuffer(int width, int height)
    : width_(width), height_(height), color_(size_t(width) * size_t(height) * 4),
      depth_(size_t(width) * size_t(height), 1.0f), stencil_(size_t(width) * size_t(height)) {}

void Framebuffer::clear(const float rgba[4], float depth, uint8_t stencil) {
  uint8_t bytes[4];
  for (int c = 0; c < 4; ++c) bytes[c] = uint8_t(std::floor(std::clamp(rgba[c], 0.0f, 1.0f) * 255.0f + 0.5f));
  for (size_t p = 0; p < depth_.size(); ++p) std::copy(bytes, bytes + 4, color_.begin() + ptrdiff_t(p * 4));
  std::fill(depth_.begin(), depth_.end(), std::clamp(depth, 0.0f, 1.0f));
  std::fill(stencil_.begin(), stencil_.end(), stencil);
}

bool Framebuffer::writePng(const std::string& path, std::string& error) const {
  return raster::writePng(path, width_, height_, color_, error);
}

bool writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba, std::string& error) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = png_uint_32(width), image.height = png_uint_32(height);
  image.format = PNG_FORMAT_RGBA;
  if (rgba.size() < size_t(width) * size_t(height) * 4) return error = path + ": too few pixels", false;
  if (!png_image_write_to_file(&image, path.c_str(), 0, rgba.data(), -png_int_32(width) * 4, nullptr))
    return error = path + ": " + image.message, false;
  return true;
}

bool readPng(const std::string& path, int& width, int& height, std::vector<uint8_t>& rgba, std::string& error) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return error = path + ": " + image.message, false;
  image.format = PNG_FORMAT_RGBA;
  width = int(image.width), height = int(image.height);
  rgba.assign(PNG_IMAGE_SIZE(image), 0);
  if (!png_image_finish_read(&image, nullptr, rgba.data(), -png_int_32(image.width) * 4, nullptr))
    return error = path + ": " + image.message, false;
  return true;
}

}  // namespace raster
