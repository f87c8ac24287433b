#include "vm/Texture.h"

#include <cstring>

namespace lanevm::vm {

void TextureData::addLevel(uint32_t width, uint32_t height, const float* rgba) {
  const size_t first = texels.size() / 4, words = size_t(width) * height * 4;
  levels.insert(levels.end(), {width, height, uint32_t(first)});
  texels.resize(texels.size() + words);
  std::memcpy(texels.data() + first * 4, rgba, words * 4);
}

void TextureData::point(Texture& view, uint32_t levelCount) const {
  view.texels = texels.data();
  view.levels = levels.data();
  view.levelCount = levelCount;
}

std::array<int32_t, 2> levelSize(const Texture* tex, int32_t lod) {
  if (!tex || tex->levelCount == 0 || !tex->levels || lod < 0 || uint32_t(lod) >= tex->levelCount) return {0, 0};
  return {int32_t(tex->levels[size_t(lod) * 3]), int32_t(tex->levels[size_t(lod) * 3 + 1])};
}

}  // namespace lanevm::vm
