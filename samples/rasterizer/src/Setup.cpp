// Setup, GL ES 2.0 2.12 and 3.3-3.5: the perspective divide, the viewport
// and depth-range transform, then each primitive as triangles in fixed
// point (8 subpixel bits), counter-clockwise, with its facing decided and
// back faces culled. A line is a rectangle one pixel across its minor axis
// (GL's aliased line of width 1 covers the same pixel centres); a point is
// a square of gl_PointSize pixels around its centre.
#include <algorithm>
#include <cmath>

#include "Stages.h"

namespace raster {

namespace {

struct WindowVertex {
  float x, y, z, invW;
  uint32_t row;
};

struct SetupContext {
  const RenderState& render;
  int minX, minY, maxX, maxY;  // pixel bounds: the viewport within the framebuffer
  std::vector<SetupTriangle>& out;
};

WindowVertex toWindow(const VertexRows& rows, uint32_t v, const Rect& viewport, float n, float f) {
  const float* p = rows.row(v) + rows.position;
  const float invW = 1.0f / p[3];
  const float xd = p[0] * invW, yd = p[1] * invW, zd = p[2] * invW;
  return {float(viewport.width) * 0.5f * xd + (float(viewport.x) + float(viewport.width) * 0.5f),
          float(viewport.height) * 0.5f * yd + (float(viewport.y) + float(viewport.height) * 0.5f),
          (f - n) * 0.5f * zd + (n + f) * 0.5f, invW, v};
}

int64_t fixedPoint(float window) { return std::llround(double(window) * double(kSubpixel)); }

// A triangle from three window-space corners; `facing` decides culling
// (triangles) or is given (lines and points, always front-facing).
void addTriangle(SetupContext& c, const WindowVertex (&v)[3], bool isTriangle, SetupTriangle base) {
  // Clipping leaves only finite positions within the viewport, but a NaN
  // compares false everywhere and slips through: such a triangle is dropped.
  for (const WindowVertex& w : v)
    if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z) || !std::isfinite(w.invW)) return;
  SetupTriangle t = base;
  for (int i = 0; i < 3; ++i) {
    t.x[i] = fixedPoint(v[i].x), t.y[i] = fixedPoint(v[i].y);
    t.z[i] = std::clamp(v[i].z, 0.0f, 1.0f), t.invW[i] = v[i].invW, t.row[i] = v[i].row;
  }
  const int64_t area = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.x[2] - t.x[0]) * (t.y[1] - t.y[0]);
  if (area == 0) return;
  const bool counterClockwise = area > 0;
  if (isTriangle) {
    t.frontFacing = counterClockwise == c.render.frontFaceCounterClockwise;
    if (c.render.cull && (c.render.cullFace == CullFace::FrontAndBack ||
                          (c.render.cullFace == CullFace::Front) == t.frontFacing))
      return;
  }
  if (!counterClockwise) {
    std::swap(t.x[1], t.x[2]), std::swap(t.y[1], t.y[2]), std::swap(t.z[1], t.z[2]);
    std::swap(t.invW[1], t.invW[2]), std::swap(t.row[1], t.row[2]);
  }
  // Pixels whose centres (x + 0.5, y + 0.5) may be inside.
  const int64_t half = kSubpixel / 2;
  auto lowest = [&](const int64_t* a) { return int((*std::min_element(a, a + 3) - half + kSubpixel - 1) >> kSubpixelBits); };
  auto highest = [&](const int64_t* a) { return int((*std::max_element(a, a + 3) - half) >> kSubpixelBits); };
  t.minX = std::max(lowest(t.x), c.minX), t.maxX = std::min(highest(t.x), c.maxX);
  t.minY = std::max(lowest(t.y), c.minY), t.maxY = std::min(highest(t.y), c.maxY);
  if (t.minX > t.maxX || t.minY > t.maxY) return;
  c.out.push_back(t);
}

void addQuad(SetupContext& c, const WindowVertex (&corner)[4], SetupTriangle base) {
  addTriangle(c, {corner[0], corner[1], corner[2]}, false, base);
  addTriangle(c, {corner[0], corner[2], corner[3]}, false, base);
}

}  // namespace

std::vector<SetupTriangle> setup(const PrimitiveList& primitives, const VertexRows& rows, const RenderState& render,
                                 int width, int height) {
  std::vector<SetupTriangle> out;
  const Rect& vp = render.viewport;
  SetupContext c{render, std::max(vp.x, 0), std::max(vp.y, 0), std::min(vp.x + vp.width, width) - 1,
                 std::min(vp.y + vp.height, height) - 1, out};
  const float n = std::clamp(render.depthNear, 0.0f, 1.0f), f = std::clamp(render.depthFar, 0.0f, 1.0f);
  const size_t k = size_t(primitives.kind);
  for (size_t p = 0; p < primitives.count(); ++p) {
    const uint32_t* v = primitives.vertices.data() + p * k;
    SetupTriangle base{};
    base.primitive = uint32_t(p);
    base.frontFacing = true;
    switch (primitives.kind) {
      case PrimitiveKind::Triangle:
        addTriangle(c, {toWindow(rows, v[0], vp, n, f), toWindow(rows, v[1], vp, n, f), toWindow(rows, v[2], vp, n, f)},
                    true, base);
        break;
      case PrimitiveKind::Line: {
        const WindowVertex a = toWindow(rows, v[0], vp, n, f), b = toWindow(rows, v[1], vp, n, f);
        const bool xMajor = std::fabs(b.x - a.x) >= std::fabs(b.y - a.y);
        const float ox = xMajor ? 0.0f : 0.5f, oy = xMajor ? 0.5f : 0.0f;
        auto offset = [](WindowVertex w, float dx, float dy) { return w.x += dx, w.y += dy, w; };
        addQuad(c, {offset(a, ox, oy), offset(a, -ox, -oy), offset(b, -ox, -oy), offset(b, ox, oy)}, base);
        break;
      }
      case PrimitiveKind::Point: {
        const WindowVertex centre = toWindow(rows, v[0], vp, n, f);
        const float size = rows.pointSize >= 0 ? std::clamp(rows.row(v[0])[rows.pointSize], 1.0f, 256.0f) : 1.0f;
        base.point = true, base.pointX = centre.x, base.pointY = centre.y, base.pointSize = size;
        const float h = size * 0.5f;
        auto corner = [&](float dx, float dy) { WindowVertex w = centre; return w.x += dx, w.y += dy, w; };
        addQuad(c, {corner(-h, -h), corner(h, -h), corner(h, h), corner(-h, h)}, base);
        break;
      }
    }
  }
  return out;
}

}  // namespace raster
