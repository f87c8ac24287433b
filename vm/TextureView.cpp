#include "vm/TextureView.h"

#include <bit>
#include <cstring>

namespace lanevm::vm {

const TextureView kIncompleteIntegerTexture = [] {
  TextureView view;
  view.integer = true;
  return view;
}();

void TextureData::addLevel(uint32_t width, uint32_t height, const float* rgba, uint32_t depth) {
  const size_t first = texels.size() / 4, words = size_t(width) * height * depth * 4;
  levels.insert(levels.end(), {width, height, depth, uint32_t(first)});
  texels.resize(texels.size() + words);
  std::memcpy(texels.data() + first * 4, rgba, words * 4);
}

void TextureData::addLevel(uint32_t width, uint32_t height, const uint32_t* rgba8, uint32_t depth) {
  const size_t first = texels.size(), words = size_t(width) * height * depth;
  levels.insert(levels.end(), {width, height, depth, uint32_t(first)});
  texels.insert(texels.end(), rgba8, rgba8 + words);
}

void TextureData::point(TextureView& view, uint32_t levelCount) const {
  view.format = format;
  view.texels = texels.data();
  view.levels = levels.data();
  view.levelCount = levelCount;
  view.powerOfTwo = true;
  for (size_t k = 0; k + 2 < levels.size(); k += kLevelWords)
    view.powerOfTwo = view.powerOfTwo && std::has_single_bit(levels[k]) && std::has_single_bit(levels[k + 1]) &&
                      std::has_single_bit(levels[k + 2]);
}

std::array<int32_t, 3> levelSize(const TextureView* tex, int32_t lod) {
  if (!tex || tex->levelCount == 0 || !tex->levels || lod < 0 || uint32_t(lod) >= tex->levelCount) return {0, 0, 0};
  const uint32_t* level = tex->levels + size_t(lod) * kLevelWords;
  return {int32_t(level[0]), int32_t(level[1]),
          int32_t(tex->dim == SamplerDim::Tex2DArray ? tex->layers : level[2])};
}

}  // namespace lanevm::vm
