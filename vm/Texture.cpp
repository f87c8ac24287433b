#include "vm/Texture.h"

#include <algorithm>
#include <cmath>

#include "vm/LaneOps.h"

namespace lanevm::vm {

namespace {

constexpr Texel kIncomplete = {0.0f, 0.0f, 0.0f, 1.0f};

int wrapCoordinate(int i, int size, Wrap wrap) {
  switch (wrap) {
    case Wrap::ClampToEdge: return std::clamp(i, 0, size - 1);
    case Wrap::MirroredRepeat: {
      int period = 2 * size;
      int m = ((i % period) + period) % period;
      return m < size ? m : period - 1 - m;
    }
    case Wrap::Repeat: break;
  }
  return ((i % size) + size) % size;
}

// Texel coordinates, kept finite and small so the int conversion is defined.
float texelSpace(float coordinate, uint32_t size) {
  float u = coordinate * static_cast<float>(size);
  if (!(u == u)) return 0.0f;
  return std::clamp(u, -1.0e6f, 1.0e6f);
}

// Exact when x == y, so filtering a uniform area returns its texel unchanged.
float lerp(float x, float y, float t) { return x + t * (y - x); }

Texel fetch(const TextureLevel& level, int x, int y) {
  const float* p = level.texels + (size_t(y) * level.width + size_t(x)) * 4;
  return {p[0], p[1], p[2], p[3]};
}

Texel filterLevel(const TextureLevel& level, float s, float t, Filter filter, Wrap ws, Wrap wt) {
  const int w = int(level.width), h = int(level.height);
  const float u = texelSpace(s, level.width), v = texelSpace(t, level.height);
  if (filter == Filter::Nearest)
    return fetch(level, wrapCoordinate(int(std::floor(u)), w, ws), wrapCoordinate(int(std::floor(v)), h, wt));
  const float uf = u - 0.5f, vf = v - 0.5f;
  const float i0f = std::floor(uf), j0f = std::floor(vf);
  const float a = uf - i0f, b = vf - j0f;
  const int i0 = int(i0f), j0 = int(j0f);
  const int x0 = wrapCoordinate(i0, w, ws), x1 = wrapCoordinate(i0 + 1, w, ws);
  const int y0 = wrapCoordinate(j0, h, wt), y1 = wrapCoordinate(j0 + 1, h, wt);
  Texel t00 = fetch(level, x0, y0), t10 = fetch(level, x1, y0);
  Texel t01 = fetch(level, x0, y1), t11 = fetch(level, x1, y1);
  Texel out;
  for (int c = 0; c < 4; ++c) out[c] = lerp(lerp(t00[c], t10[c], a), lerp(t01[c], t11[c], a), b);
  return out;
}

bool usable(const TextureLevel& level) { return level.texels && level.width && level.height; }

// GL ES 2.0 3.7.7: magnify at lod <= 0, otherwise minify, through the mip
// chain when the texture has one.
Texel sampleLevels(const Texture& tex, const TextureLevel* levels, float s, float t, float lod, Wrap ws,
                   Wrap wt) {
  if (!usable(levels[0])) return kIncomplete;
  if (!(lod > 0.0f)) return filterLevel(levels[0], s, t, tex.magFilter, ws, wt);
  if (!tex.mipmapped) return filterLevel(levels[0], s, t, tex.minFilter, ws, wt);
  const float maxLevel = float(tex.levelCount - 1);
  const float d = std::min(lod, maxLevel);
  if (tex.mipFilter == Filter::Nearest) {
    const uint32_t l = d <= 0.5f ? 0 : uint32_t(std::min(std::ceil(d + 0.5f) - 1.0f, maxLevel));
    if (!usable(levels[l])) return kIncomplete;
    return filterLevel(levels[l], s, t, tex.minFilter, ws, wt);
  }
  const uint32_t l0 = uint32_t(std::floor(d));
  const uint32_t l1 = std::min(l0 + 1, tex.levelCount - 1);
  if (!usable(levels[l0]) || !usable(levels[l1])) return kIncomplete;
  const float f = d - std::floor(d);
  Texel a = filterLevel(levels[l0], s, t, tex.minFilter, ws, wt);
  Texel b = filterLevel(levels[l1], s, t, tex.minFilter, ws, wt);
  for (int c = 0; c < 4; ++c) a[c] = lerp(a[c], b[c], f);
  return a;
}

// log2 of the larger scale factor. The VM's own log2, not the C library's,
// so that the level is the same bits on every CPU; a zero gradient gives
// -infinity, which magnifies.
float gradientLod(float width, float height, float dsdx, float dtdx, float dsdy, float dtdy) {
  const float ux = dsdx * width, vx = dtdx * height, uy = dsdy * width, vy = dtdy * height;
  const float rho = std::max(std::sqrt(ux * ux + vx * vx), std::sqrt(uy * uy + vy * vy));
  return Ops<float>::LOG2(rho);
}

// The major axis at r: the face, and which components give its sc, tc, ma
// (each with its sign), GL ES 2.0 table 3.21.
struct CubeFace {
  int face;
  int sAxis, tAxis, mAxis;
  float sSign, tSign;
};
CubeFace majorAxis(const float r[3]) {
  const float ax = std::fabs(r[0]), ay = std::fabs(r[1]), az = std::fabs(r[2]);
  if (ax >= ay && ax >= az) return r[0] >= 0 ? CubeFace{0, 2, 1, 0, -1, -1} : CubeFace{1, 2, 1, 0, 1, -1};
  if (ay >= az) return r[1] >= 0 ? CubeFace{2, 0, 2, 1, 1, 1} : CubeFace{3, 0, 2, 1, 1, -1};
  return r[2] >= 0 ? CubeFace{4, 0, 1, 2, 1, -1} : CubeFace{5, 0, 1, 2, -1, -1};
}

// GL ES 2.0 table 3.21: the major axis picks the face, the other two give s,
// t. False for r = 0, which samples as incomplete.
bool faceAt(const float r[3], CubeFace& f, float& sc, float& tc, float& ma) {
  f = majorAxis(r);
  sc = f.sSign * r[f.sAxis], tc = f.tSign * r[f.tAxis], ma = std::fabs(r[f.mAxis]);
  return ma > 0.0f;
}

Texel sampleFace(const Texture& tex, const CubeFace& f, float sc, float tc, float ma, float lod) {
  const float s = 0.5f * (sc / ma + 1.0f), t = 0.5f * (tc / ma + 1.0f);
  return sampleLevels(tex, tex.levels.data() + size_t(f.face) * tex.levelCount, s, t, lod, Wrap::ClampToEdge,
                      Wrap::ClampToEdge);
}

bool wellFormed(const Texture* tex, SamplerDim dim) {
  if (!tex || tex->dim != dim || tex->levelCount == 0) return false;
  const size_t faces = dim == SamplerDim::Cube ? 6 : 1;
  return tex->levels.size() >= faces * tex->levelCount;
}

}  // namespace

Texel sample2D(const Texture* tex, float s, float t, float lod) {
  if (!wellFormed(tex, SamplerDim::Tex2D)) return kIncomplete;
  return sampleLevels(*tex, tex->levels.data(), s, t, lod, tex->wrapS, tex->wrapT);
}

std::array<int32_t, 2> levelSize(const Texture* tex, int32_t lod) {
  const bool cube = tex && tex->dim == SamplerDim::Cube;
  if (!wellFormed(tex, cube ? SamplerDim::Cube : SamplerDim::Tex2D) || lod < 0 || uint32_t(lod) >= tex->levelCount)
    return {0, 0};
  const TextureLevel& level = tex->levels[size_t(lod)];
  return {int32_t(level.width), int32_t(level.height)};
}

Texel fetchTexel(const Texture* tex, int32_t x, int32_t y, int32_t lod) {
  const auto [w, h] = levelSize(tex, lod);
  if (x < 0 || y < 0 || x >= w || y >= h || !usable(tex->levels[size_t(lod)])) return {0, 0, 0, 0};
  return fetch(tex->levels[size_t(lod)], x, y);
}

Texel sample2DGrad(const Texture* tex, float s, float t, float dsdx, float dtdx, float dsdy, float dtdy, float bias) {
  if (!wellFormed(tex, SamplerDim::Tex2D)) return kIncomplete;
  const TextureLevel& base = tex->levels[0];
  const float lod = gradientLod(float(base.width), float(base.height), dsdx, dtdx, dsdy, dtdy) + bias;
  return sampleLevels(*tex, tex->levels.data(), s, t, lod, tex->wrapS, tex->wrapT);
}

Texel sampleCube(const Texture* tex, float rx, float ry, float rz, float lod) {
  const float r[3] = {rx, ry, rz};
  CubeFace f;
  float sc, tc, ma;
  if (!wellFormed(tex, SamplerDim::Cube) || !faceAt(r, f, sc, tc, ma)) return kIncomplete;
  return sampleFace(*tex, f, sc, tc, ma, lod);
}

Texel sampleCubeGrad(const Texture* tex, const float r[3], const float drdx[3], const float drdy[3], float bias) {
  CubeFace f;
  float sc, tc, ma;
  if (!wellFormed(tex, SamplerDim::Cube) || !faceAt(r, f, sc, tc, ma)) return kIncomplete;
  // d(sc / ma) = (dsc * ma - sc * dma) / ma^2, halved for the [0, 1] face coordinate.
  const float maSign = r[f.mAxis] >= 0 ? 1.0f : -1.0f;
  auto faceGradient = [&](const float* d, float& ds, float& dt) {
    const float dma = maSign * d[f.mAxis];
    ds = 0.5f * (f.sSign * d[f.sAxis] * ma - sc * dma) / (ma * ma);
    dt = 0.5f * (f.tSign * d[f.tAxis] * ma - tc * dma) / (ma * ma);
  };
  float dsdx, dtdx, dsdy, dtdy;
  faceGradient(drdx, dsdx, dtdx), faceGradient(drdy, dsdy, dtdy);
  const TextureLevel& base = tex->levels[size_t(f.face) * tex->levelCount];
  return sampleFace(*tex, f, sc, tc, ma,
                    gradientLod(float(base.width), float(base.height), dsdx, dtdx, dsdy, dtdy) + bias);
}

}  // namespace lanevm::vm
