#include "vm/TextureView.h"

#include <bit>
#include <cstring>

namespace lanevm::vm {

void TextureData::addLevel(uint32_t width, uint32_t height, const float* rgba) {
  const size_t first = texels.size() / 4, words = size_t(width) * height * 4;
  levels.insert(levels.end(), {width, height, uint32_t(first)});
  texels.resize(texels.size() + words);
  std::memcpy(texels.data() + first * 4, rgba, words * 4);
}

void TextureData::addLevel(uint32_t width, uint32_t height, const uint32_t* rgba8) {
  const size_t first = texels.size(), words = size_t(width) * height;
  levels.insert(levels.end(), {width, height, uint32_t(first)});
  texels.insert(texels.end(), rgba8, rgba8 + words);
}

void TextureData::point(TextureView& view, uint32_t levelCount) const {
  view.format = format;
  view.texels = texels.data();
  view.levels = levels.data();
  view.levelCount = levelCount;
  view.powerOfTwo = true;
  for (size_t k = 0; k + 1 < levels.size(); k += 3)
    view.powerOfTwo = view.powerOfTwo && std::has_single_bit(levels[k]) && std::has_single_bit(levels[k + 1]);
}

std::array<int32_t, 2> levelSize(const TextureView* tex, int32_t lod) {
  if (!tex || tex->levelCount == 0 || !tex->levels || lod < 0 || uint32_t(lod) >= tex->levelCount) return {0, 0};
  return {int32_t(tex->levels[size_t(lod) * 3]), int32_t(tex->levels[size_t(lod) * 3 + 1])};
}

}  // namespace lanevm::vm
