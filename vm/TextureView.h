// A texture as the VM samples it: RGBA float texels, a mipmap chain, GL's
// wrap and filter modes. The runtime converts uploaded formats to this; the
// VM only reads it. The view is plain pointers and numbers, so that every
// backend's code may read it (vm/simd/SimdJob.h says why nothing else
// crosses into them), and its texels are one array, so that a SIMD backend
// gathers every lane's texel from it whatever level or face the lane is on.
// Sampling is written once over a lane type (vm/TextureSampling.h).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "vm/Reflection.h"

namespace lanevm::vm {

enum class Wrap : uint8_t { Repeat, ClampToEdge, MirroredRepeat };
enum class Filter : uint8_t { Nearest, Linear };
// TEXTURE_COMPARE_MODE and TEXTURE_COMPARE_FUNC together: None is the mode
// NONE; the rest compare a shadow lookup's reference with each texel's
// depth (GL ES 3.0 3.8.16), ref <= depth for LessEqual.
enum class CompareFunc : uint8_t { None, Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };

// Texels a texture may hold, all levels and faces together: a texel's last
// word, 4 * texel + 3, is a gather's 31-bit offset.
constexpr uint32_t kMaxTexels = 1u << 29;

// How texels are stored: RGBA floats (four words a texel), or four unsigned
// normalised bytes in one word (R lowest), for the formats whose values
// bytes hold exactly (RGBA8, RGB8, luminance and alpha).
enum class TexelFormat : uint8_t { Rgba32F, Rgba8 };

struct TextureView {
  SamplerDim dim = SamplerDim::Tex2D;
  // The texels, level after level: a 2D or 3D texture's levels[0..], a cube
  // map's faces in GL order (+X, -X, +Y, -Y, +Z, -Z), each face's levels in
  // turn, a 2D array's layers likewise. A 3D level is its slices, z = 0
  // first, each rows from t = 0.
  TexelFormat format = TexelFormat::Rgba32F;
  const uint32_t* texels = nullptr;
  // kLevelWords words a level, in the same order: width, height, depth (1
  // but for 3D), and its first texel (an index into texels, in texels).
  // Level l of face or layer f is level f * levelCount + l.
  const uint32_t* levels = nullptr;
  uint32_t levelCount = 0;  // a face's; 0: incomplete, sampled as (0, 0, 0, 1)
  uint32_t layers = 1;      // a 2D array's; 6 faces for a cube map; else 1
  bool powerOfTwo = false;  // every level's sides are powers of two: wrapping is a mask
  Wrap wrapS = Wrap::Repeat, wrapT = Wrap::Repeat, wrapR = Wrap::Repeat;
  Filter magFilter = Filter::Linear;
  Filter minFilter = Filter::Linear;
  bool mipmapped = false;             // minification uses the mip chain
  Filter mipFilter = Filter::Nearest; // between levels, when mipmapped
  CompareFunc compare = CompareFunc::None;
  bool clampReference = true;  // a fixed-point depth format's: the reference clamped to [0, 1]
  // An integer format's: texels are ints or uints, unconverted (NEAREST is
  // the only filter a complete one has), and incomplete is (0, 0, 0, 1) in
  // ints. The runtime gives an integer sampler with no complete texture a
  // view with no levels and this set.
  bool integer = false;
  // A cube map's LINEAR filtering takes the texels past a face's edge from
  // the faces beside it (GL ES 3.0 3.8.9.1, TEXTURE_CUBE_MAP_SEAMLESS);
  // false samples each face alone, clamped to its edges, as GL ES 2.0 does.
  bool seamless = true;
  // TEXTURE_MIN_LOD and TEXTURE_MAX_LOD: the level of detail clamped to
  // them before magnification or minification is chosen (GL ES 3.0
  // 3.8.10.1). The levels start at TEXTURE_BASE_LEVEL: the runtime points
  // the view at the levels from the base to TEXTURE_MAX_LEVEL.
  float minLod = -1000.0f, maxLod = 1000.0f;
  // TEXTURE_SWIZZLE_R to _A: each result component is this component of
  // the texel (0 to 3), or 4 for 0 and 5 for 1 (GL ES 3.0 3.8.14).
  std::array<uint8_t, 4> swizzle = {0, 1, 2, 3};
};

// What an isampler or usampler samples when its texture is missing or incomplete.
extern const TextureView kIncompleteIntegerTexture;

constexpr uint32_t kLevelWords = 4;

// What a TextureView points into, as the runtime and the tests build it: levels
// appended in the view's order. point() makes `view` read it (its first
// levelCount levels a face or layer).
struct TextureData {
  TexelFormat format = TexelFormat::Rgba32F;
  std::vector<uint32_t> texels, levels;
  void addLevel(uint32_t width, uint32_t height, const float* rgba, uint32_t depth = 1);       // Rgba32F
  void addLevel(uint32_t width, uint32_t height, const uint32_t* rgba8, uint32_t depth = 1);  // Rgba8
  void point(TextureView& view, uint32_t levelCount) const;
};

using Texel = std::array<float, 4>;

// textureSize: a level's width, height and depth (a 2D array's layers), 0s
// for a level or texture that is not there (face 0's, for a cube map).
std::array<int32_t, 3> levelSize(const TextureView* texture, int32_t lod);

}  // namespace lanevm::vm
