// The per-fragment operations, GL ES 2.0 4.1, in their order: (scissor,
// applied in Rasterize) stencil test, depth test (unless Rasterize ran it
// early), blending, colour mask, and the writes. The shaded colours arrive
// as RGBA8 (lanevm clamped and rounded them), as the colour buffer keeps
// them; blending works on them as the fractions c / 255 and rounds back to
// nearest. The depth buffer keeps floats.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "Stages.h"

namespace raster {

namespace {

template <class T> bool passes(CompareFunc f, T value, T stored) {
  switch (f) {
    case CompareFunc::Never: return false;
    case CompareFunc::Less: return value < stored;
    case CompareFunc::Equal: return value == stored;
    case CompareFunc::LessEqual: return value <= stored;
    case CompareFunc::Greater: return value > stored;
    case CompareFunc::NotEqual: return value != stored;
    case CompareFunc::GreaterEqual: return value >= stored;
    case CompareFunc::Always: break;
  }
  return true;
}

uint8_t stencilResult(StencilOp op, uint8_t value, uint8_t ref) {
  switch (op) {
    case StencilOp::Keep: return value;
    case StencilOp::Zero: return 0;
    case StencilOp::Replace: return ref;
    case StencilOp::Increment: return value == 255 ? 255 : uint8_t(value + 1);
    case StencilOp::Decrement: return value == 0 ? 0 : uint8_t(value - 1);
    case StencilOp::Invert: return uint8_t(~value);
    case StencilOp::IncrementWrap: return uint8_t(value + 1);
    case StencilOp::DecrementWrap: return uint8_t(value - 1);
  }
  return value;
}

void updateStencil(const RenderState& r, StencilOp op, uint8_t& stored) {
  stored = uint8_t((stored & ~r.stencilWriteMask) | (stencilResult(op, stored, r.stencilRef) & r.stencilWriteMask));
}

// Factor for channel c (3: alpha) of source s and destination d.
float factor(BlendFactor f, int c, const float* s, const float* d, const float* k) {
  switch (f) {
    case BlendFactor::Zero: return 0;
    case BlendFactor::One: return 1;
    case BlendFactor::SrcColor: return s[c];
    case BlendFactor::OneMinusSrcColor: return 1 - s[c];
    case BlendFactor::DstColor: return d[c];
    case BlendFactor::OneMinusDstColor: return 1 - d[c];
    case BlendFactor::SrcAlpha: return s[3];
    case BlendFactor::OneMinusSrcAlpha: return 1 - s[3];
    case BlendFactor::DstAlpha: return d[3];
    case BlendFactor::OneMinusDstAlpha: return 1 - d[3];
    case BlendFactor::ConstantColor: return k[c];
    case BlendFactor::OneMinusConstantColor: return 1 - k[c];
    case BlendFactor::ConstantAlpha: return k[3];
    case BlendFactor::OneMinusConstantAlpha: return 1 - k[3];
    case BlendFactor::SrcAlphaSaturate: return c == 3 ? 1 : std::min(s[3], 1 - d[3]);
  }
  return 1;
}

float combine(BlendEquation e, float s, float d) {
  switch (e) {
    case BlendEquation::Add: return s + d;
    case BlendEquation::Subtract: return s - d;
    case BlendEquation::ReverseSubtract: return d - s;
  }
  return s;
}

uint8_t toByte(float c) { return uint8_t(std::floor(std::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f)); }

// The tests of one fragment, in GL's order, with the stencil and depth
// updates they make: whether its colour goes on.
bool testFragment(const RenderState& r, int x, int y, float depth, bool depthDone, Framebuffer& fb) {
  uint8_t& stencil = fb.stencil(x, y);
  if (r.stencilTest) {
    const uint8_t masked = uint8_t(stencil & r.stencilReadMask), ref = uint8_t(r.stencilRef & r.stencilReadMask);
    if (!passes(r.stencilFunc, ref, masked)) {
      updateStencil(r, r.stencilFail, stencil);
      return false;
    }
  }
  if (r.depthTest && !depthDone) {
    float& stored = fb.depth(x, y);
    if (!passes(r.depthFunc, depth, stored)) {
      if (r.stencilTest) updateStencil(r, r.depthFail, stencil);
      return false;
    }
    if (r.depthWrite) stored = depth;
  }
  if (r.stencilTest) updateStencil(r, r.depthPass, stencil);
  return true;
}

// Blending and the colour mask, then the write, of one colour into one
// colour buffer's pixel.
void writeColor(const RenderState& r, const uint8_t* color, uint8_t* pixel) {
  if (!r.blend) {
    for (int c = 0; c < 4; ++c)
      if (r.colorMask[c]) pixel[c] = color[c];
    return;
  }
  float src[4], dst[4], out[4];
  for (int c = 0; c < 4; ++c) {
    src[c] = float(color[c]) / 255.0f;
    dst[c] = float(pixel[c]) / 255.0f;
  }
  for (int c = 0; c < 4; ++c) {
    const bool alpha = c == 3;
    const float sf = factor(alpha ? r.srcAlpha : r.srcRgb, c, src, dst, r.blendColor);
    const float df = factor(alpha ? r.dstAlpha : r.dstRgb, c, src, dst, r.blendColor);
    out[c] = combine(alpha ? r.blendAlpha : r.blendRgb, src[c] * sf, dst[c] * df);
  }
  for (int c = 0; c < 4; ++c)
    if (r.colorMask[c]) pixel[c] = toByte(out[c]);
}

// The common case, nothing to test or blend: each kept lane's colour
// stored, a quad row's two pixels with one store when both are kept. The
// buffers are held in locals, which byte stores cannot change.
void storeColors(const std::vector<lvm_quad>& quads, const uint8_t* kept, const uint32_t* colors, uint8_t* pixels,
                 size_t stride) {
  const lvm_quad* quad = quads.data();
  for (size_t q = 0; q < quads.size(); ++q) {
    if (!kept[q]) continue;
    uint8_t* row = pixels + size_t(quad[q].y) * stride + size_t(quad[q].x) * 4;
    for (uint32_t r = 0; r < 2; ++r, row += stride) {
      const uint32_t two = (kept[q] >> (2 * r)) & 3u;
      const uint32_t* color = colors + 4 * q + 2 * r;
      if (two == 3) std::memcpy(row, color, 8);
      else if (two == 1) std::memcpy(row, color, 4);
      else if (two == 2) std::memcpy(row + 4, color + 1, 4);
    }
  }
}

}  // namespace

void fragmentOps(const std::vector<lvm_quad>& quads, const ShadedQuads& shaded, uint32_t written, const Setup& setup,
                 const RenderState& render, bool depthDone, Framebuffer& target) {
  // Most fragments need nothing but their colour stored: no stencil, the
  // depth test done early or off, no blending, every channel written.
  if (!render.stencilTest && (!render.depthTest || depthDone) && !render.blend && render.colorMask[0] &&
      render.colorMask[1] && render.colorMask[2] && render.colorMask[3]) {
    for (int b = 0; b < target.colorBuffers(); ++b)
      if ((written >> b) & 1)
        storeColors(quads, shaded.coverage.data(), shaded.plane(uint32_t(b)), target.pixel(0, 0, b),
                    size_t(target.width()) * 4);
    return;
  }
  for (size_t q = 0; q < quads.size(); ++q) {
    const lvm_quad& quad = quads[q];
    const uint32_t kept = shaded.coverage[q];
    if (!kept) continue;
    const lvm_primitive& prim = setup.primitives[quad.primitive];
    for (uint32_t l = 0; l < 4; ++l) {
      if (!((kept >> l) & 1)) continue;
      const int x = quad.x + int(l & 1), y = quad.y + int(l >> 1);
      const float depth = depthDone ? 0.0f : depthAt(prim, float(x) + 0.5f, float(y) + 0.5f);
      if (!testFragment(render, x, y, depth, depthDone, target)) continue;
      for (int b = 0; b < target.colorBuffers(); ++b)
        if ((written >> b) & 1)
          writeColor(render, reinterpret_cast<const uint8_t*>(shaded.plane(uint32_t(b)) + 4 * q + l),
                     target.pixel(x, y, b));
    }
  }
}

}  // namespace raster
