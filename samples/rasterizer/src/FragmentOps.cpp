// The per-fragment operations, GL ES 2.0 4.1, in their order: (scissor,
// applied in Rasterize) stencil test, depth test, blending, colour mask,
// and the writes. Colours are stored as 8 bits a channel, rounded to
// nearest; the depth buffer keeps floats.
#include <algorithm>
#include <cmath>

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

void writeFragment(const RenderState& r, const float* color, int x, int y, float depth, Framebuffer& fb) {
  uint8_t& stencil = fb.stencil(x, y);
  if (r.stencilTest) {
    const uint8_t masked = uint8_t(stencil & r.stencilReadMask), ref = uint8_t(r.stencilRef & r.stencilReadMask);
    if (!passes(r.stencilFunc, ref, masked)) return updateStencil(r, r.stencilFail, stencil);
  }
  if (r.depthTest) {
    float& stored = fb.depth(x, y);
    if (!passes(r.depthFunc, depth, stored)) {
      if (r.stencilTest) updateStencil(r, r.depthFail, stencil);
      return;
    }
    if (r.depthWrite) stored = depth;
  }
  if (r.stencilTest) updateStencil(r, r.depthPass, stencil);
  uint8_t* pixel = fb.pixel(x, y);
  float src[4], dst[4], out[4];
  for (int c = 0; c < 4; ++c) src[c] = std::clamp(color[c], 0.0f, 1.0f), dst[c] = float(pixel[c]) / 255.0f;
  for (int c = 0; c < 4; ++c) {
    if (!r.blend) {
      out[c] = src[c];
      continue;
    }
    const bool alpha = c == 3;
    const float sf = factor(alpha ? r.srcAlpha : r.srcRgb, c, src, dst, r.blendColor);
    const float df = factor(alpha ? r.dstAlpha : r.dstRgb, c, src, dst, r.blendColor);
    out[c] = combine(alpha ? r.blendAlpha : r.blendRgb, src[c] * sf, dst[c] * df);
  }
  for (int c = 0; c < 4; ++c)
    if (r.colorMask[c]) pixel[c] = toByte(out[c]);
}

}  // namespace

void fragmentOps(const std::vector<Quad>& quads, const ShadedFragments& shaded, size_t first,
                 const RenderState& render, Framebuffer& target) {
  for (size_t q = 0; q < quads.size(); ++q) {
    const Quad& quad = quads[q];
    for (int l = 0; l < 4; ++l) {
      const size_t f = first + 4 * q + size_t(l);
      if (!((quad.coverage >> l) & 1) || shaded.discarded[f]) continue;
      writeFragment(render, shaded.colors.data() + f * shaded.colorStride, quad.x + (l & 1), quad.y + (l >> 1),
                    quad.depth[l], target);
    }
  }
}

}  // namespace raster
