// A texture as the API has it (2D, cube map, 3D or 2D array): uploaded
// levels in their GL formats, converted once into the RGBA floats the VM
// samples, GL's filters and wrap modes, and the view (vm::TextureView) the
// VM reads. An incomplete texture's
// view has no levels, so it samples (0, 0, 0, 1) as GLES says.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "lanevm/lanevm.h"
#include "vm/TextureView.h"

namespace lanevm::runtime {

// The texels of a square level and its mip chain.
constexpr uint64_t chainTexels(uint64_t size) { return size ? size * size + chainTexels(size / 2) : 0; }

class TextureStorage {
 public:
  // GL_MAX_TEXTURE_SIZE and GL_MAX_CUBE_MAP_TEXTURE_SIZE: a texture with its
  // mipmaps stays within vm::kMaxTexels.
  static constexpr uint32_t kMaxSize = 16384, kMaxCubeSize = 8192;
  // GL_MAX_3D_TEXTURE_SIZE and GL_MAX_ARRAY_TEXTURE_LAYERS (GLES 3.0 asks
  // at least 256 of each); a 3D or array level also holds at most
  // kMaxTexels / 2 texels, so that its mipmaps fit too.
  static constexpr uint32_t kMax3DSize = 512, kMaxLayers = 256;

  explicit TextureStorage(lvm_texture_target target);

  // Each throws ApiError for arguments GL would reject.
  void image(lvm_face face, uint32_t level, lvm_texture_format format, uint32_t width, uint32_t height,
             const void* data, size_t size);
  void image3D(uint32_t level, lvm_texture_format format, uint32_t width, uint32_t height, uint32_t depth,
               const void* data, size_t size);
  void generateMipmap();
  void parameter(lvm_texture_param parameter, int32_t value);

  bool complete() const { return view_.levelCount > 0; }
  SamplerDim dim() const { return view_.dim; }
  const vm::TextureView& view() const { return view_; }

 private:
  // A level as uploaded, in the form the VM samples: bytes packed a word a
  // texel for the formats bytes hold exactly, else RGBA floats.
  // A 3D level's slices, or a 2D array level's layers, one after another.
  struct Level {
    uint32_t width = 0, height = 0, depth = 1;
    lvm_texture_format source = LVM_RGBA8;  // the upload's format
    vm::TexelFormat format = vm::TexelFormat::Rgba32F;
    std::vector<uint32_t> words;
  };
  size_t faceIndex(lvm_face face) const;
  void store(size_t face, uint32_t level, lvm_texture_format format, uint32_t width, uint32_t height, uint32_t depth,
             const void* data, size_t size);
  bool mipmapFilter() const;
  // Levels the filter needs from the base level, if all are there as GLES
  // 3.0 §3.8.13 wants them; else 0.
  uint32_t completeLevels() const;
  const Level* baseLevel() const;  // TEXTURE_BASE_LEVEL's level of face 0, if it is there
  void rebuild();

  lvm_texture_target target_;
  std::vector<std::vector<Level>> faces_;  // six for a cube map, else one
  int32_t minFilter_ = LVM_NEAREST_MIPMAP_LINEAR, magFilter_ = LVM_LINEAR;
  std::array<int32_t, 3> wrap_ = {LVM_REPEAT, LVM_REPEAT, LVM_REPEAT};  // S, T, R
  int32_t compareMode_ = LVM_NONE, compareFunc_ = LVM_LEQUAL;
  uint32_t baseLevel_ = 0, maxLevel_ = 1000;
  // The levels the view samples, in one array; remade when the levels or
  // the filter's need of them change, not for a wrap mode.
  vm::TextureData sampled_;
  uint32_t sampledLevels_ = 0;
  bool levelsChanged_ = true;
  vm::TextureView view_;
};
static_assert(chainTexels(TextureStorage::kMaxSize) <= vm::kMaxTexels &&
              6 * chainTexels(TextureStorage::kMaxCubeSize) <= vm::kMaxTexels);

}  // namespace lanevm::runtime
