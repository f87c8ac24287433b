// A texture as the VM samples it: RGBA float texels, a mipmap chain, GL's
// wrap and filter modes. The runtime converts uploaded formats to this; the
// VM only reads it. Sampling is one function per lane, shared by every
// backend, so they cannot disagree.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "vm/Reflection.h"

namespace lanevm::vm {

enum class Wrap : uint8_t { Repeat, ClampToEdge, MirroredRepeat };
enum class Filter : uint8_t { Nearest, Linear };

struct TextureLevel {
  uint32_t width = 0, height = 0;
  const float* texels = nullptr;  // width * height RGBA, row after row from t = 0
};

struct Texture {
  SamplerDim dim = SamplerDim::Tex2D;
  // Tex2D: levels[0..]. Cube: faces in GL order (+X, -X, +Y, -Y, +Z, -Z), each
  // with the same number of levels: level l of face f is levels[f * levelCount + l].
  std::vector<TextureLevel> levels;
  uint32_t levelCount = 1;
  Wrap wrapS = Wrap::Repeat, wrapT = Wrap::Repeat;
  Filter magFilter = Filter::Linear;
  Filter minFilter = Filter::Linear;
  bool mipmapped = false;             // minification uses the mip chain
  Filter mipFilter = Filter::Nearest; // between levels, when mipmapped
};

using Texel = std::array<float, 4>;

// lod is the level of detail: the explicit one (texture2DLod), or a bias to
// level 0, or 0. A null or incomplete texture samples as (0, 0, 0, 1), as GL
// says.
Texel sample2D(const Texture* texture, float s, float t, float lod);
Texel sampleCube(const Texture* texture, float s, float t, float r, float lod);

// With the level of detail from the coordinates' screen-space gradients, as
// GLES 3.0 3.8.10 gives it: log2 of the larger of the two scale factors
// (the gradients' lengths in level 0's texels), plus the bias. A cube map
// takes the gradients of the face's (s, t), from the major axis at the
// coordinate. The fragment stage's implicit lookups come here with the
// quad's derivatives.
Texel sample2DGrad(const Texture* texture, float s, float t, float dsdx, float dtdx, float dsdy, float dtdy,
                   float bias);
Texel sampleCubeGrad(const Texture* texture, const float r[3], const float drdx[3], const float drdy[3], float bias);

// textureSize: a level's width and height, (0, 0) for a level or texture that is not there.
std::array<int32_t, 2> levelSize(const Texture* texture, int32_t lod);
// texelFetch: one texel of a 2D level, unfiltered; (0, 0, 0, 0) outside it.
Texel fetchTexel(const Texture* texture, int32_t x, int32_t y, int32_t lod);

}  // namespace lanevm::vm
