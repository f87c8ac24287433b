// Setup, GL ES 2.0 2.12 and 3.3-3.5: the perspective divide, the viewport
// and depth-range transform, then each primitive as triangles in fixed
// point (8 subpixel bits), counter-clockwise, with its facing decided and
// back faces culled. A line is a rectangle one pixel across its minor axis
// (GL's aliased line of width 1 covers the same pixel centres); a point is
// a square of gl_PointSize pixels around its centre.
//
// Each triangle becomes an lvm_primitive for lanevm's plane path: a plane
// over the window for 1/w, for depth (with the polygon offset, GL ES 2.0
// 3.5.2) and for every smooth fragment input over w; a flat input takes its
// provoking vertex's words. The planes are through the snapped corners, the
// same the coverage is decided by, from the first corner.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "Stages.h"

namespace raster {

FragmentLayout fragmentLayout(const lanevm::Program& program, const VertexRows& rows) {
  FragmentLayout layout;
  layout.planes = program.planeCount();
  for (const lvm_variable_info& in : program.inputs(LVM_STAGE_FRAGMENT)) {
    if (in.plane < 0) continue;  // gl_FragCoord, gl_FrontFacing, gl_PointCoord: lanevm's
    // A varying the vertex shader does not write keeps the planes' zeros.
    const VertexRows::Slot* slot = rows.find(in.name);
    if (!slot) continue;
    layout.inputs.push_back({in.plane, slot->components, slot->offset, in.interpolation == LVM_INTERPOLATION_FLAT});
  }
  return layout;
}

namespace {

struct WindowVertex {
  float x, y, z, invW;
  uint32_t row;
};

struct SetupContext {
  const RenderState& render;
  const VertexRows& rows;
  const FragmentLayout& layout;
  int minX, minY, maxX, maxY;  // pixel bounds: the viewport within the framebuffer
  Setup& out;
};

// A window vertex moved by (dx, dy): the corners of a wide line or a point.
WindowVertex moved(WindowVertex w, float dx, float dy) {
  w.x += dx;
  w.y += dy;
  return w;
}

WindowVertex toWindow(const VertexRows& rows, uint32_t v, const Rect& viewport, float n, float f) {
  const float* p = rows.row(v) + rows.position;
  const float invW = 1.0f / p[3];
  const float xd = p[0] * invW, yd = p[1] * invW, zd = p[2] * invW;
  return {float(viewport.width) * 0.5f * xd + (float(viewport.x) + float(viewport.width) * 0.5f),
          float(viewport.height) * 0.5f * yd + (float(viewport.y) + float(viewport.height) * 0.5f),
          (f - n) * 0.5f * zd + (n + f) * 0.5f, invW, v};
}

int64_t fixedPoint(float window) { return std::llround(double(window) * double(kSubpixel)); }

// The plane through three values at the corners, from the first:
// (a0 + dadx (x - x0)) + dady (y - y0).
struct Corners {
  double x[3], y[3], det;
};
lvm_plane planeThrough(const Corners& c, const double v[3]) {
  const double ex1 = c.x[1] - c.x[0], ey1 = c.y[1] - c.y[0], ex2 = c.x[2] - c.x[0], ey2 = c.y[2] - c.y[0];
  const double dv1 = v[1] - v[0], dv2 = v[2] - v[0];
  return {float(v[0]), float((dv1 * ey2 - dv2 * ey1) / c.det), float((dv2 * ex1 - dv1 * ex2) / c.det)};
}

// What a primitive shares with its triangles beyond its corners.
struct PrimitiveInfo {
  uint32_t provoking;
  bool isTriangle;  // facing and culling apply, and the polygon offset
  bool point;
  float pointX, pointY, pointSize;
};

void addTriangle(SetupContext& c, const WindowVertex (&corners)[3], const PrimitiveInfo& info) {
  // Clipping leaves only finite positions within the viewport, but a NaN
  // compares false everywhere and slips through: such a triangle is dropped.
  for (const WindowVertex& w : corners)
    if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z) || !std::isfinite(w.invW)) return;
  SetupTriangle t{};
  WindowVertex v[3] = {corners[0], corners[1], corners[2]};
  for (int i = 0; i < 3; ++i) {
    t.x[i] = fixedPoint(v[i].x);
    t.y[i] = fixedPoint(v[i].y);
  }
  const int64_t area = (t.x[1] - t.x[0]) * (t.y[2] - t.y[0]) - (t.x[2] - t.x[0]) * (t.y[1] - t.y[0]);
  if (area == 0) return;
  const bool counterClockwise = area > 0;
  bool frontFacing = true;
  if (info.isTriangle) {
    frontFacing = counterClockwise == c.render.frontFaceCounterClockwise;
    if (c.render.cull && (c.render.cullFace == CullFace::FrontAndBack ||
                          (c.render.cullFace == CullFace::Front) == frontFacing))
      return;
  }
  if (!counterClockwise) {
    std::swap(t.x[1], t.x[2]);
    std::swap(t.y[1], t.y[2]);
    std::swap(v[1], v[2]);
  }
  // Pixels whose centres (x + 0.5, y + 0.5) may be inside.
  const int64_t half = kSubpixel / 2;
  auto lowest = [&](const int64_t* a) { return int((*std::min_element(a, a + 3) - half + kSubpixel - 1) >> kSubpixelBits); };
  auto highest = [&](const int64_t* a) { return int((*std::max_element(a, a + 3) - half) >> kSubpixelBits); };
  t.minX = std::max(lowest(t.x), c.minX);
  t.maxX = std::min(highest(t.x), c.maxX);
  t.minY = std::max(lowest(t.y), c.minY);
  t.maxY = std::min(highest(t.y), c.maxY);
  if (t.minX > t.maxX || t.minY > t.maxY) return;

  Corners k;
  for (int i = 0; i < 3; ++i) {
    k.x[i] = double(t.x[i]) / double(kSubpixel);
    k.y[i] = double(t.y[i]) / double(kSubpixel);
  }
  k.det = (k.x[1] - k.x[0]) * (k.y[2] - k.y[0]) - (k.x[2] - k.x[0]) * (k.y[1] - k.y[0]);
  lvm_primitive p{};
  p.origin_x = float(k.x[0]);
  p.origin_y = float(k.y[0]);
  const double invW[3] = {v[0].invW, v[1].invW, v[2].invW};
  p.inv_w = planeThrough(k, invW);
  const double z[3] = {std::clamp(v[0].z, 0.0f, 1.0f), std::clamp(v[1].z, 0.0f, 1.0f), std::clamp(v[2].z, 0.0f, 1.0f)};
  p.z = planeThrough(k, z);
  if (info.isTriangle && c.render.polygonOffsetFill) {
    // factor times the steepest depth slope, plus units of the smallest
    // difference a float depth resolves at this primitive's largest depth.
    const double slope = std::max(std::fabs(double(p.z.dadx)), std::fabs(double(p.z.dady)));
    int exponent = 0;
    std::frexp(std::max({z[0], z[1], z[2]}), &exponent);
    p.z.a0 += float(double(c.render.polygonOffsetFactor) * slope + double(c.render.polygonOffsetUnits) * std::ldexp(1.0, exponent - 24));
  }
  p.front_facing = frontFacing;
  if (info.point) {
    p.point_x = info.pointX;
    p.point_y = info.pointY;
    p.point_size = info.pointSize;
  }
  const size_t first = c.out.planes.size();
  c.out.planes.resize(first + c.layout.planes);
  lvm_plane* planes = c.out.planes.data() + first;
  const float* provoking = c.rows.row(info.provoking);
  for (const FragmentLayout::Input& in : c.layout.inputs)
    for (uint32_t comp = 0; comp < in.components; ++comp) {
      lvm_plane& plane = planes[size_t(in.plane) + comp];
      if (in.flat) {
        std::memcpy(&plane.a0, provoking + in.vertexOffset + comp, 4);  // the word, whatever its type
        continue;
      }
      double value[3];
      for (int i = 0; i < 3; ++i) value[i] = double(c.rows.row(v[i].row)[in.vertexOffset + comp]) * invW[i];
      plane = planeThrough(k, value);
    }
  c.out.triangles.push_back(t);
  c.out.primitives.push_back(p);
}

void addQuad(SetupContext& c, const WindowVertex (&corner)[4], const PrimitiveInfo& info) {
  addTriangle(c, {corner[0], corner[1], corner[2]}, info);
  addTriangle(c, {corner[0], corner[2], corner[3]}, info);
}

}  // namespace

void setup(const PrimitiveList& primitives, const VertexRows& rows, const FragmentLayout& layout,
           const RenderState& render, int width, int height, Setup& out) {
  out.clear();
  const Rect& vp = render.viewport;
  SetupContext c{render, rows, layout, std::max(vp.x, 0), std::max(vp.y, 0), std::min(vp.x + vp.width, width) - 1,
                 std::min(vp.y + vp.height, height) - 1, out};
  const float n = std::clamp(render.depthNear, 0.0f, 1.0f), f = std::clamp(render.depthFar, 0.0f, 1.0f);
  const size_t k = size_t(primitives.kind);
  for (size_t p = 0; p < primitives.count(); ++p) {
    const uint32_t* v = primitives.vertices.data() + p * k;
    PrimitiveInfo info{primitives.provoking[p], false, false, 0, 0, 0};
    switch (primitives.kind) {
      case PrimitiveKind::Triangle:
        info.isTriangle = true;
        addTriangle(c, {toWindow(rows, v[0], vp, n, f), toWindow(rows, v[1], vp, n, f), toWindow(rows, v[2], vp, n, f)},
                    info);
        break;
      case PrimitiveKind::Line: {
        const WindowVertex a = toWindow(rows, v[0], vp, n, f), b = toWindow(rows, v[1], vp, n, f);
        const bool xMajor = std::fabs(b.x - a.x) >= std::fabs(b.y - a.y);
        const float ox = xMajor ? 0.0f : 0.5f, oy = xMajor ? 0.5f : 0.0f;
        addQuad(c, {moved(a, ox, oy), moved(a, -ox, -oy), moved(b, -ox, -oy), moved(b, ox, oy)}, info);
        break;
      }
      case PrimitiveKind::Point: {
        const WindowVertex centre = toWindow(rows, v[0], vp, n, f);
        const float size =
            rows.pointSize >= 0 ? std::clamp(rows.row(v[0])[rows.pointSize], 1.0f, kMaxPointSize) : 1.0f;
        info.point = true;
        info.pointX = centre.x;
        info.pointY = centre.y;
        info.pointSize = size;
        const float h = size * 0.5f;
        addQuad(c, {moved(centre, -h, -h), moved(centre, h, -h), moved(centre, h, h), moved(centre, -h, h)}, info);
        break;
      }
    }
  }
  for (size_t t = 0; t < out.primitives.size(); ++t) out.primitives[t].planes = out.planes.data() + t * layout.planes;
}

}  // namespace raster
