#include "runtime/TextureStorage.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "runtime/ApiError.h"
#include "vm/LaneOps.h"
#include "vm/CheckedMath.h"

namespace lanevm::runtime {

namespace {

// An integer format's shape: components, bytes each, signed.
struct IntegerFormat {
  lvm_texture_format format;
  uint8_t components, bytes;
  bool isSigned;
};
constexpr IntegerFormat kIntegerFormats[] = {
    {LVM_R8I, 1, 1, true},     {LVM_R8UI, 1, 1, false},    {LVM_R16I, 1, 2, true},     {LVM_R16UI, 1, 2, false},
    {LVM_R32I, 1, 4, true},    {LVM_R32UI, 1, 4, false},   {LVM_RG8I, 2, 1, true},     {LVM_RG8UI, 2, 1, false},
    {LVM_RG16I, 2, 2, true},   {LVM_RG16UI, 2, 2, false},  {LVM_RG32I, 2, 4, true},    {LVM_RG32UI, 2, 4, false},
    {LVM_RGB8I, 3, 1, true},   {LVM_RGB8UI, 3, 1, false},  {LVM_RGB16I, 3, 2, true},   {LVM_RGB16UI, 3, 2, false},
    {LVM_RGB32I, 3, 4, true},  {LVM_RGB32UI, 3, 4, false}, {LVM_RGBA8I, 4, 1, true},   {LVM_RGBA8UI, 4, 1, false},
    {LVM_RGBA16I, 4, 2, true}, {LVM_RGBA16UI, 4, 2, false}, {LVM_RGBA32I, 4, 4, true}, {LVM_RGBA32UI, 4, 4, false}};

const IntegerFormat* integerFormat(lvm_texture_format f) {
  for (const IntegerFormat& i : kIntegerFormats)
    if (i.format == f) return &i;
  return nullptr;
}

size_t texelBytes(lvm_texture_format f) {
  if (const IntegerFormat* i = integerFormat(f)) return size_t(i->components) * i->bytes;
  switch (f) {
    case LVM_RGBA8: return 4;
    case LVM_RGB8: return 3;
    case LVM_RGB565: case LVM_RGBA4: case LVM_RGB5_A1: case LVM_LUMINANCE_ALPHA: return 2;
    case LVM_LUMINANCE: case LVM_ALPHA: return 1;
    case LVM_RGBA16F: return 8;
    case LVM_RGBA32F: return 16;
    case LVM_SRGB8: return 3;
    case LVM_SRGB8_ALPHA8: return 4;
    case LVM_DEPTH_COMPONENT16: return 2;
    case LVM_DEPTH_COMPONENT24: case LVM_DEPTH_COMPONENT32F: return 4;
    default: break;  // an unknown format (the integer ones are above)
  }
  return 0;
}

bool depthFormat(lvm_texture_format f) {
  return f == LVM_DEPTH_COMPONENT16 || f == LVM_DEPTH_COMPONENT24 || f == LVM_DEPTH_COMPONENT32F;
}

// An unsigned normalised value: c / (2^bits - 1), correctly rounded.
float unorm(uint32_t c, uint32_t max) { return float(c) / float(max); }

// GL ES 3.0 3.8.15's decoding of an sRGB byte to linear, computed once in
// double and rounded: the same floats on every CPU's backends.
float srgbToLinear(uint8_t byte) {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      t[size_t(i)] = float(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return table[byte];
}

void convertTexel(lvm_texture_format f, const uint8_t* p, float* rgba) {
  if (const IntegerFormat* i = integerFormat(f)) {  // the ints' bits, sign-extended, and (0, 0, 0, 1)
    uint32_t words[4] = {0, 0, 0, 1};
    for (uint32_t c = 0; c < i->components; ++c) {
      uint32_t v = 0;
      std::memcpy(&v, p + c * i->bytes, i->bytes);  // little-endian: the low bytes
      const uint32_t bits = 8u * i->bytes;
      if (i->isSigned && bits < 32 && (v >> (bits - 1)) & 1) v |= ~0u << bits;
      words[c] = v;
    }
    std::memcpy(rgba, words, sizeof words);
    return;
  }
  uint16_t packed = 0;
  if (texelBytes(f) == 2) std::memcpy(&packed, p, 2);
  switch (f) {
    case LVM_RGBA8: for (int c = 0; c < 4; ++c) rgba[c] = unorm(p[c], 255); break;
    case LVM_RGB8: for (int c = 0; c < 3; ++c) rgba[c] = unorm(p[c], 255); rgba[3] = 1; break;
    case LVM_RGB565:
      rgba[0] = unorm(packed >> 11, 31);
      rgba[1] = unorm((packed >> 5) & 63, 63);
      rgba[2] = unorm(packed & 31, 31);
      rgba[3] = 1;
      break;
    case LVM_RGBA4: for (int c = 0; c < 4; ++c) rgba[c] = unorm((packed >> (12 - 4 * c)) & 15, 15); break;
    case LVM_RGB5_A1:
      for (int c = 0; c < 3; ++c) rgba[c] = unorm((packed >> (11 - 5 * c)) & 31, 31);
      rgba[3] = float(packed & 1);
      break;
    case LVM_LUMINANCE:
      rgba[0] = rgba[1] = rgba[2] = unorm(p[0], 255);
      rgba[3] = 1;
      break;
    case LVM_LUMINANCE_ALPHA:
      rgba[0] = rgba[1] = rgba[2] = unorm(p[0], 255);
      rgba[3] = unorm(p[1], 255);
      break;
    case LVM_ALPHA:
      rgba[0] = rgba[1] = rgba[2] = 0;
      rgba[3] = unorm(p[0], 255);
      break;
    case LVM_RGBA16F:
      for (int c = 0; c < 4; ++c) {
        uint16_t h;
        std::memcpy(&h, p + 2 * c, 2);
        const uint32_t bits = vm::lanes::h2f(h);
        std::memcpy(&rgba[c], &bits, 4);
      }
      break;
    case LVM_RGBA32F: std::memcpy(rgba, p, 16); break;
    case LVM_SRGB8: case LVM_SRGB8_ALPHA8:
      for (int c = 0; c < 3; ++c) rgba[c] = srgbToLinear(p[c]);
      rgba[3] = f == LVM_SRGB8 ? 1.0f : unorm(p[3], 255);
      break;
    // Depth as GL ES 3.0 samples it without comparison: (d, 0, 0, 1).
    case LVM_DEPTH_COMPONENT16: rgba[0] = unorm(packed, 65535); rgba[3] = 1; break;
    case LVM_DEPTH_COMPONENT24: {
      uint32_t d;
      std::memcpy(&d, p, 4);
      rgba[0] = float(double(d >> 8) / double((1u << 24) - 1));
      rgba[3] = 1;
      break;
    }
    case LVM_DEPTH_COMPONENT32F: std::memcpy(&rgba[0], p, 4); rgba[3] = 1; break;
    default: break;  // the integer formats took the branch above
  }
}

// The formats whose values are bytes exactly: a packed word a texel, R lowest.
bool bytesExact(lvm_texture_format f) {
  return f == LVM_RGBA8 || f == LVM_RGB8 || f == LVM_LUMINANCE || f == LVM_LUMINANCE_ALPHA || f == LVM_ALPHA;
}

uint32_t packTexel(lvm_texture_format f, const uint8_t* p) {
  auto pack = [](uint32_t r, uint32_t g, uint32_t b, uint32_t a) { return r | g << 8 | b << 16 | a << 24; };
  switch (f) {
    case LVM_RGBA8: return pack(p[0], p[1], p[2], p[3]);
    case LVM_RGB8: return pack(p[0], p[1], p[2], 255);
    case LVM_LUMINANCE: return pack(p[0], p[0], p[0], 255);
    case LVM_LUMINANCE_ALPHA: return pack(p[0], p[0], p[0], p[1]);
    default: return pack(0, 0, 0, p[0]);  // LVM_ALPHA
  }
}

// A level's texels as RGBA floats, whichever form it keeps them in.
std::vector<uint32_t> asFloats(const std::vector<uint32_t>& words, vm::TexelFormat format) {
  if (format == vm::TexelFormat::Rgba32F) return words;
  std::vector<uint32_t> floats(words.size() * 4);
  for (size_t t = 0; t < words.size(); ++t)
    for (int c = 0; c < 4; ++c) floats[t * 4 + size_t(c)] = std::bit_cast<uint32_t>(unorm((words[t] >> (8 * c)) & 255, 255));
  return floats;
}

vm::Filter filterOf(int32_t f) {
  return f == LVM_LINEAR || f == LVM_LINEAR_MIPMAP_NEAREST || f == LVM_LINEAR_MIPMAP_LINEAR ? vm::Filter::Linear
                                                                                            : vm::Filter::Nearest;
}

vm::Wrap wrapOf(int32_t w) {
  return w == LVM_CLAMP_TO_EDGE ? vm::Wrap::ClampToEdge : w == LVM_MIRRORED_REPEAT ? vm::Wrap::MirroredRepeat : vm::Wrap::Repeat;
}

uint32_t levelsOf(uint32_t width, uint32_t height, uint32_t depth = 1) {
  uint32_t levels = 1;
  for (uint32_t size = std::max({width, height, depth}); size > 1; size >>= 1) ++levels;
  return levels;
}

SamplerDim dimOf(lvm_texture_target target) {
  switch (target) {
    case LVM_TEXTURE_CUBE_MAP: return SamplerDim::Cube;
    case LVM_TEXTURE_3D: return SamplerDim::Tex3D;
    case LVM_TEXTURE_2D_ARRAY: return SamplerDim::Tex2DArray;
    default: return SamplerDim::Tex2D;
  }
}

}  // namespace

TextureStorage::TextureStorage(lvm_texture_target target) : target_(target) {
  faces_.resize(target == LVM_TEXTURE_CUBE_MAP ? 6 : 1);
  view_.dim = dimOf(target);
  rebuild();
}

size_t TextureStorage::faceIndex(lvm_face face) const {
  if (target_ == LVM_TEXTURE_3D || target_ == LVM_TEXTURE_2D_ARRAY)
    fail(LVM_ERROR_INVALID_OPERATION, "a 3D or 2D array texture takes its images from lvm_texture_image_3d");
  if (target_ == LVM_TEXTURE_2D) {
    if (face != LVM_FACE_2D) fail(LVM_ERROR_INVALID_ARGUMENT, "a 2D texture has no cube faces: give LVM_FACE_2D");
    return 0;
  }
  if (face < LVM_FACE_POSITIVE_X || face > LVM_FACE_NEGATIVE_Z)
    fail(LVM_ERROR_INVALID_ARGUMENT, "a cube map's face is one of LVM_FACE_POSITIVE_X to LVM_FACE_NEGATIVE_Z");
  return size_t(face - LVM_FACE_POSITIVE_X);
}

void TextureStorage::image(lvm_face face, uint32_t level, lvm_texture_format format, uint32_t width, uint32_t height,
                          const void* data, size_t size) {
  const size_t f = faceIndex(face);
  if (texelBytes(format) == 0) fail(LVM_ERROR_INVALID_ARGUMENT, "unknown texture format " + std::to_string(int(format)));
  const uint32_t maxSize = target_ == LVM_TEXTURE_CUBE_MAP ? kMaxCubeSize : kMaxSize;
  if (width > maxSize || height > maxSize)
    fail(LVM_ERROR_OUT_OF_RANGE, std::string(target_ == LVM_TEXTURE_CUBE_MAP ? "a cube map's" : "a texture") +
                                     " level is 0 to " + std::to_string(maxSize) + " texels on a side, not " +
                                     std::to_string(width) + " x " + std::to_string(height));
  if (level >= levelsOf(kMaxSize, kMaxSize))
    fail(LVM_ERROR_OUT_OF_RANGE, "level " + std::to_string(level) + " is past the last a texture can have");
  if (target_ == LVM_TEXTURE_CUBE_MAP && width != height)
    fail(LVM_ERROR_INVALID_OPERATION, "a cube map's faces are square, not " + std::to_string(width) + " x " +
                                          std::to_string(height));
  store(f, level, format, width, height, 1, data, size);
}

void TextureStorage::image3D(uint32_t level, lvm_texture_format format, uint32_t width, uint32_t height, uint32_t depth,
                             const void* data, size_t size) {
  if (target_ != LVM_TEXTURE_3D && target_ != LVM_TEXTURE_2D_ARRAY)
    fail(LVM_ERROR_INVALID_OPERATION, "lvm_texture_image_3d is for 3D and 2D array textures; use lvm_texture_image");
  if (texelBytes(format) == 0) fail(LVM_ERROR_INVALID_ARGUMENT, "unknown texture format " + std::to_string(int(format)));
  const bool volume = target_ == LVM_TEXTURE_3D;
  const uint32_t maxSide = volume ? kMax3DSize : kMaxSize, maxDepth = volume ? kMax3DSize : kMaxLayers;
  if (width > maxSide || height > maxSide || depth > maxDepth)
    fail(LVM_ERROR_OUT_OF_RANGE, std::string(volume ? "a 3D texture's level is 0 to " : "a 2D array's level is 0 to ") +
                                     std::to_string(maxSide) + " texels on a side and 0 to " + std::to_string(maxDepth) +
                                     (volume ? " deep" : " layers") + ", not " + std::to_string(width) + " x " +
                                     std::to_string(height) + " x " + std::to_string(depth));
  if (uint64_t(width) * height * depth > vm::kMaxTexels / 2)
    fail(LVM_ERROR_OUT_OF_RANGE, std::to_string(width) + " x " + std::to_string(height) + " x " + std::to_string(depth) +
                                     " texels are more than a level may hold (" + std::to_string(vm::kMaxTexels / 2) + ")");
  if (level >= levelsOf(maxSide, maxSide, volume ? maxDepth : 1))
    fail(LVM_ERROR_OUT_OF_RANGE, "level " + std::to_string(level) + " is past the last a texture can have");
  store(0, level, format, width, height, depth, data, size);
}

void TextureStorage::store(size_t f, uint32_t level, lvm_texture_format format, uint32_t width, uint32_t height,
                           uint32_t depth, const void* data, size_t size) {
  const size_t texels = size_t(width) * height * depth, bytes = texels * texelBytes(format);
  // An empty level, as GL allows one (its texture is incomplete), needs no texels.
  if (data == nullptr && bytes > 0) fail(LVM_ERROR_INVALID_ARGUMENT, "the texels are NULL");
  const std::string shape = std::to_string(width) + " x " + std::to_string(height) +
                            (depth > 1 || target_ == LVM_TEXTURE_3D || target_ == LVM_TEXTURE_2D_ARRAY
                                 ? " x " + std::to_string(depth) : "");
  if (size < bytes)
    fail(LVM_ERROR_OUT_OF_RANGE, shape + " texels take " + std::to_string(bytes) + " bytes; the buffer has " +
                                     std::to_string(size));
  Level converted;
  converted.width = width;
  converted.height = height;
  converted.depth = depth;
  converted.source = format;
  const auto* p = static_cast<const uint8_t*>(data);
  if (bytesExact(format)) {
    converted.format = vm::TexelFormat::Rgba8;
    converted.words.resize(texels);
    for (size_t t = 0; t < texels; ++t) converted.words[t] = packTexel(format, p + t * texelBytes(format));
  } else {
    converted.words.resize(texels * 4);
    for (size_t t = 0; t < texels; ++t) {
      float rgba[4] = {};
      convertTexel(format, p + t * texelBytes(format), rgba);
      std::memcpy(&converted.words[t * 4], rgba, sizeof rgba);
    }
  }
  auto& levels = faces_[f];
  if (levels.size() <= level) levels.resize(level + 1);
  levels[level] = std::move(converted);
  levelsChanged_ = true;
  rebuild();
}

// From TEXTURE_BASE_LEVEL to MAX_LEVEL, or to 1 x 1 before it (GL ES 3.0 3.8.11).
void TextureStorage::generateMipmap() {
  const uint32_t b = baseLevel_;
  if (baseLevel() && integerFormat(baseLevel()->source))
    fail(LVM_ERROR_INVALID_OPERATION, "an integer texture's mipmaps cannot be generated (GL ES 3.0 3.8.11)");
  for (auto& levels : faces_) {
    if (levels.size() <= b || levels[b].width == 0 || levels[b].height == 0 || levels[b].depth == 0)
      fail(LVM_ERROR_INVALID_OPERATION, "generating mipmaps needs a base level of at least 1 x 1 on every face");
    if (target_ == LVM_TEXTURE_CUBE_MAP && levels[b].width != faces_[0][b].width)
      fail(LVM_ERROR_INVALID_OPERATION, "generating a cube map's mipmaps needs faces of one size");
  }
  // A 3D texture halves in depth too (a 2x2x2 box); a 2D array's layers
  // are boxed each alone.
  const bool volume = target_ == LVM_TEXTURE_3D;
  for (auto& levels : faces_) {
    const uint32_t count =
        b + std::min(levelsOf(levels[b].width, levels[b].height, volume ? levels[b].depth : 1), maxLevel_ - b + 1);
    if (levels.size() < count) levels.resize(count);
    for (uint32_t l = b + 1; l < count; ++l) {
      const Level& src = levels[l - 1];
      Level dst;
      dst.width = std::max(1u, src.width / 2);
      dst.height = std::max(1u, src.height / 2);
      dst.depth = volume ? std::max(1u, src.depth / 2) : src.depth;
      dst.format = levels[b].format;
      dst.source = levels[b].source;
      const bool bytes = dst.format == vm::TexelFormat::Rgba8;
      const std::vector<uint32_t> above = asFloats(src.words, src.format);
      dst.words.assign(size_t(dst.width) * dst.height * dst.depth * (bytes ? 1 : 4), 0);
      // A 2x2 box (2x1 or 1x2 where the level above has one texel on a side);
      // a byte level's mean rounded to the nearest byte, as an RGBA8 level holds it.
      for (uint32_t z = 0; z < dst.depth; ++z)
        for (uint32_t y = 0; y < dst.height; ++y)
          for (uint32_t x = 0; x < dst.width; ++x)
            for (int c = 0; c < 4; ++c) {
              float sum = 0;
              uint32_t n = 0;
              for (uint32_t dz = 0; dz < (volume ? 2u : 1u); ++dz)
                for (uint32_t dy = 0; dy < 2; ++dy)
                  for (uint32_t dx = 0; dx < 2; ++dx) {
                    const uint32_t sx = 2 * x + dx, sy = 2 * y + dy, sz = volume ? 2 * z + dz : z;
                    if (sx < src.width && sy < src.height && sz < src.depth) {
                      sum += std::bit_cast<float>(above[((size_t(sz) * src.height + sy) * src.width + sx) * 4 + size_t(c)]);
                      ++n;
                    }
                  }
              const size_t texel = (size_t(z) * dst.height + y) * dst.width + x;
              if (bytes) dst.words[texel] |= uint32_t(std::lround(sum / float(n) * 255.0f)) << (8 * c);
              else dst.words[texel * 4 + size_t(c)] = std::bit_cast<uint32_t>(sum / float(n));
            }
      levels[l] = std::move(dst);
    }
  }
  levelsChanged_ = true;
  rebuild();
}

void TextureStorage::parameter(lvm_texture_param parameter, int32_t value) {
  auto oneOf = [&](std::initializer_list<int32_t> allowed) {
    if (std::find(allowed.begin(), allowed.end(), value) == allowed.end())
      fail(LVM_ERROR_INVALID_ARGUMENT, "value " + std::to_string(value) + " is not allowed for this parameter");
  };
  switch (parameter) {
    case LVM_TEXTURE_MIN_FILTER:
      oneOf({LVM_NEAREST, LVM_LINEAR, LVM_NEAREST_MIPMAP_NEAREST, LVM_LINEAR_MIPMAP_NEAREST, LVM_NEAREST_MIPMAP_LINEAR,
             LVM_LINEAR_MIPMAP_LINEAR});
      minFilter_ = value;
      break;
    case LVM_TEXTURE_MAG_FILTER:
      oneOf({LVM_NEAREST, LVM_LINEAR});
      magFilter_ = value;
      break;
    case LVM_TEXTURE_WRAP_S: case LVM_TEXTURE_WRAP_T: case LVM_TEXTURE_WRAP_R:
      oneOf({LVM_REPEAT, LVM_CLAMP_TO_EDGE, LVM_MIRRORED_REPEAT});
      wrap_[parameter == LVM_TEXTURE_WRAP_S ? 0 : parameter == LVM_TEXTURE_WRAP_T ? 1 : 2] = value;
      break;
    case LVM_TEXTURE_COMPARE_MODE:
      oneOf({LVM_NONE, LVM_COMPARE_REF_TO_TEXTURE});
      compareMode_ = value;
      break;
    case LVM_TEXTURE_COMPARE_FUNC:
      oneOf({LVM_NEVER, LVM_LESS, LVM_EQUAL, LVM_LEQUAL, LVM_GREATER, LVM_NOTEQUAL, LVM_GEQUAL, LVM_ALWAYS});
      compareFunc_ = value;
      break;
    case LVM_TEXTURE_CUBE_MAP_SEAMLESS:
      oneOf({0, 1});
      view_.seamless = value != 0;
      break;
    case LVM_TEXTURE_BASE_LEVEL: case LVM_TEXTURE_MAX_LEVEL:
      if (value < 0) fail(LVM_ERROR_INVALID_ARGUMENT, "a texture's base and max levels are 0 or more, not " + std::to_string(value));
      (parameter == LVM_TEXTURE_BASE_LEVEL ? baseLevel_ : maxLevel_) = uint32_t(value);
      levelsChanged_ = true;
      break;
    case LVM_TEXTURE_MIN_LOD: view_.minLod = float(value); break;
    case LVM_TEXTURE_MAX_LOD: view_.maxLod = float(value); break;
    case LVM_TEXTURE_SWIZZLE_R: case LVM_TEXTURE_SWIZZLE_G: case LVM_TEXTURE_SWIZZLE_B: case LVM_TEXTURE_SWIZZLE_A:
      oneOf({LVM_RED, LVM_GREEN, LVM_BLUE, LVM_ALPHA, LVM_ZERO, LVM_ONE});
      view_.swizzle[size_t(parameter - LVM_TEXTURE_SWIZZLE_R)] =
          uint8_t(value == LVM_ZERO ? 4 : value == LVM_ONE ? 5 : value - LVM_RED);
      break;
    default: fail(LVM_ERROR_INVALID_ARGUMENT, "unknown texture parameter " + std::to_string(int(parameter)));
  }
  rebuild();
}

bool TextureStorage::mipmapFilter() const { return minFilter_ != LVM_NEAREST && minFilter_ != LVM_LINEAR; }

uint32_t TextureStorage::completeLevels() const {
  const Level* base = baseLevel();
  if (!base || base->width == 0 || base->height == 0 || base->depth == 0 || baseLevel_ > maxLevel_) return 0;
  // GL ES 3.0 3.8.13: an integer texture, and a depth texture without
  // comparison, filter NEAREST only.
  if ((integerFormat(base->source) || (depthFormat(base->source) && compareMode_ == LVM_NONE)) &&
      (magFilter_ != LVM_NEAREST || (minFilter_ != LVM_NEAREST && minFilter_ != LVM_NEAREST_MIPMAP_NEAREST)))
    return 0;
  const bool volume = target_ == LVM_TEXTURE_3D;
  const uint32_t w = base->width, h = base->height, d = base->depth;
  // The chain from the base to MAX_LEVEL, or to 1 x 1 before it.
  const uint32_t needed = mipmapFilter() ? std::min(levelsOf(w, h, volume ? d : 1), maxLevel_ - baseLevel_ + 1) : 1;
  for (const auto& levels : faces_) {
    if (levels.size() < baseLevel_ + needed) return 0;
    for (uint32_t l = 0; l < needed; ++l) {
      const Level& at = levels[baseLevel_ + l];
      if (at.width != std::max(1u, w >> l) || at.height != std::max(1u, h >> l) ||
          at.depth != (volume ? std::max(1u, d >> l) : d))
        return 0;
    }
  }
  return needed;
}

const TextureStorage::Level* TextureStorage::baseLevel() const {
  return baseLevel_ < faces_[0].size() ? &faces_[0][baseLevel_] : nullptr;
}

void TextureStorage::rebuild() {
  const uint32_t levels = completeLevels();
  if (levelsChanged_ || levels != sampledLevels_) {
    // Bytes when every level sampled keeps bytes; else every level as floats.
    bool bytes = true;
    for (const auto& face : faces_)
      for (uint32_t l = 0; l < levels; ++l) bytes = bytes && face[baseLevel_ + l].format == vm::TexelFormat::Rgba8;
    sampled_ = {};
    sampled_.format = bytes ? vm::TexelFormat::Rgba8 : vm::TexelFormat::Rgba32F;
    // The view's order: each face's levels, a 2D array's layers each with
    // its levels, a 3D level whole.
    const bool array = target_ == LVM_TEXTURE_2D_ARRAY;
    const uint32_t layers = array && levels ? baseLevel()->depth : 1;
    for (const auto& face : faces_)
      for (uint32_t layer = 0; layer < layers; ++layer)
        for (uint32_t l = 0; l < levels; ++l) {
          const Level& level = face[baseLevel_ + l];
          const size_t perTexel = bytes ? 1 : 4, sliceTexels = size_t(level.width) * level.height;
          const uint32_t depth = array ? 1 : level.depth;
          std::vector<uint32_t> words = bytes ? level.words : asFloats(level.words, level.format);
          if (array)
            words = std::vector<uint32_t>(words.begin() + std::ptrdiff_t(layer * sliceTexels * perTexel),
                                          words.begin() + std::ptrdiff_t((layer + 1) * sliceTexels * perTexel));
          if (bytes) {
            sampled_.addLevel(level.width, level.height, words.data(), depth);
          } else {
            std::vector<float> rgba(words.size());
            std::memcpy(rgba.data(), words.data(), words.size() * 4);
            sampled_.addLevel(level.width, level.height, rgba.data(), depth);
          }
        }
    view_.layers = target_ == LVM_TEXTURE_CUBE_MAP ? 6 : layers;
    sampledLevels_ = levels;
    levelsChanged_ = false;
  }
  sampled_.point(view_, levels);
  view_.wrapS = wrapOf(wrap_[0]);
  view_.wrapT = wrapOf(wrap_[1]);
  view_.wrapR = wrapOf(wrap_[2]);
  static constexpr vm::CompareFunc kCompare[] = {vm::CompareFunc::Never,   vm::CompareFunc::Less,
                                                 vm::CompareFunc::Equal,   vm::CompareFunc::LessEqual,
                                                 vm::CompareFunc::Greater, vm::CompareFunc::NotEqual,
                                                 vm::CompareFunc::GreaterEqual, vm::CompareFunc::Always};
  view_.compare = compareMode_ == LVM_COMPARE_REF_TO_TEXTURE ? kCompare[compareFunc_ - LVM_NEVER] : vm::CompareFunc::None;
  // A floating-point depth level 0 keeps the reference as it is; the fixed-point ones clamp it.
  view_.clampReference = !baseLevel() || baseLevel()->source != LVM_DEPTH_COMPONENT32F;
  view_.integer = baseLevel() && integerFormat(baseLevel()->source);
  view_.magFilter = filterOf(magFilter_);
  view_.minFilter = filterOf(minFilter_);
  view_.mipmapped = mipmapFilter();
  view_.mipFilter = minFilter_ == LVM_NEAREST_MIPMAP_LINEAR || minFilter_ == LVM_LINEAR_MIPMAP_LINEAR ? vm::Filter::Linear
                                                                                                    : vm::Filter::Nearest;
}

}  // namespace lanevm::runtime
