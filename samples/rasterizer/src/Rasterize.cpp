// Rasterisation, GL ES 2.0 3.5: which pixel centres a triangle covers,
// decided exactly by edge functions in fixed point, and what the fragment
// shader reads at each. A pixel on an edge belongs to the triangle for which
// that edge is a top or a left one (the top-left rule), so triangles that
// share an edge cover each pixel once. Pixels are taken as 2x2 quads, the
// uncovered ones of a quad (helpers) with inputs extrapolated from the same
// plane equations, so that the fragment shader's derivatives are those of
// the triangle.
#include <algorithm>

#include "Stages.h"

namespace raster {

FragmentInputs fragmentInputs(const lanevm::Program& program, const VertexRows& rows) {
  FragmentInputs layout;
  const auto inputs = program.inputs(LVM_STAGE_FRAGMENT);
  for (uint32_t i = 0; i < inputs.size(); ++i) {
    const std::string name = inputs[i].name;
    FragmentInputs::Input in{i, FragmentInputs::Source::Varying, layout.stride, 0, 0, 0};
    if (name == "gl_FragCoord") in.source = FragmentInputs::Source::FragCoord, in.components = 4;
    else if (name == "gl_FrontFacing") in.source = FragmentInputs::Source::FrontFacing, in.components = 1;
    else if (name == "gl_PointCoord") in.source = FragmentInputs::Source::PointCoord, in.components = 2;
    else if (const VertexRows::Slot* slot = rows.find(name)) in.components = slot->components, in.vertexOffset = slot->offset;
    else continue;  // not written by the vertex shader: the input keeps its constant value
    in.columnSize = in.source == FragmentInputs::Source::Varying ? int32_t(lvm_type_column_size(inputs[i].type)) : int32_t(in.components);
    layout.stride += in.components;
    layout.inputs.push_back(in);
  }
  return layout;
}

namespace {

// One edge, from corner a to corner b: E(p) = (b - a) x (p - a), positive on
// its left, where a counter-clockwise triangle's inside is.
struct Edge {
  int64_t dx, dy, ax, ay;
  int64_t bias;  // 0 on a top or left edge, which owns the pixels on it; else -1
  Edge(int64_t x0, int64_t y0, int64_t x1, int64_t y1)
      : dx(x1 - x0), dy(y1 - y0), ax(x0), ay(y0), bias(dy < 0 || (dy == 0 && dx < 0) ? 0 : -1) {}
  int64_t at(int64_t px, int64_t py) const { return dx * (py - ay) - dy * (px - ax); }
};

void writeInputs(const SetupTriangle& t, const VertexRows& rows, const FragmentInputs& layout, int x, int y,
                 const double b[3], float depth, float* out) {
  float p[3], s = 0;
  for (int i = 0; i < 3; ++i) s += p[i] = float(b[i]) * t.invW[i];
  const float q[3] = {p[0] / s, p[1] / s, p[2] / s};
  for (const FragmentInputs::Input& in : layout.inputs) {
    float* o = out + in.offset;
    switch (in.source) {
      case FragmentInputs::Source::Varying: {
        const float* r0 = rows.row(t.row[0]) + in.vertexOffset;
        const float* r1 = rows.row(t.row[1]) + in.vertexOffset;
        const float* r2 = rows.row(t.row[2]) + in.vertexOffset;
        for (uint32_t c = 0; c < in.components; ++c) o[c] = q[0] * r0[c] + q[1] * r1[c] + q[2] * r2[c];
        break;
      }
      case FragmentInputs::Source::FragCoord:
        o[0] = float(x) + 0.5f, o[1] = float(y) + 0.5f, o[2] = depth, o[3] = s;
        break;
      case FragmentInputs::Source::FrontFacing: o[0] = t.frontFacing ? 1.0f : 0.0f; break;
      case FragmentInputs::Source::PointCoord:
        o[0] = t.point ? 0.5f + (float(x) + 0.5f - t.pointX) / t.pointSize : 0.0f;
        o[1] = t.point ? 0.5f - (float(y) + 0.5f - t.pointY) / t.pointSize : 0.0f;
        break;
    }
  }
}

}  // namespace

void rasterizeTile(const std::vector<SetupTriangle>& triangles, const std::vector<uint32_t>& binned, int tileX,
                   int tileY, const Rect& bounds, const VertexRows& rows, const FragmentInputs& layout,
                   TileFragments& out) {
  const int x0 = std::max(tileX, bounds.x), x1 = std::min(tileX + kTileSize, bounds.x + bounds.width) - 1;
  const int y0 = std::max(tileY, bounds.y), y1 = std::min(tileY + kTileSize, bounds.y + bounds.height) - 1;
  for (uint32_t index : binned) {
    const SetupTriangle& t = triangles[index];
    const int minX = std::max(t.minX, x0), maxX = std::min(t.maxX, x1);
    const int minY = std::max(t.minY, y0), maxY = std::min(t.maxY, y1);
    if (minX > maxX || minY > maxY) continue;
    const Edge edges[3] = {{t.x[1], t.y[1], t.x[2], t.y[2]}, {t.x[2], t.y[2], t.x[0], t.y[0]},
                           {t.x[0], t.y[0], t.x[1], t.y[1]}};
    const double invArea = 1.0 / double(edges[2].at(t.x[2], t.y[2]));
    for (int qy = minY & ~1; qy <= maxY; qy += 2)
      for (int qx = minX & ~1; qx <= maxX; qx += 2) {
        int64_t e[4][3];
        uint8_t coverage = 0;
        for (int l = 0; l < 4; ++l) {
          const int px = qx + (l & 1), py = qy + (l >> 1);
          const int64_t cx = int64_t(px) * kSubpixel + kSubpixel / 2, cy = int64_t(py) * kSubpixel + kSubpixel / 2;
          bool in = px >= minX && px <= maxX && py >= minY && py <= maxY;
          for (int k = 0; k < 3; ++k) {
            e[l][k] = edges[k].at(cx, cy);
            in = in && e[l][k] + edges[k].bias >= 0;
          }
          coverage |= uint8_t(in) << l;
        }
        if (!coverage) continue;
        Quad quad{qx, qy, index, coverage, {}};
        float* quadRows = out.inputs.append(4 * size_t(layout.stride));
        for (int l = 0; l < 4; ++l) {
          const double b[3] = {double(e[l][0]) * invArea, double(e[l][1]) * invArea, double(e[l][2]) * invArea};
          quad.depth[l] = float(b[0] * t.z[0] + b[1] * t.z[1] + b[2] * t.z[2]);
          writeInputs(t, rows, layout, qx + (l & 1), qy + (l >> 1), b, quad.depth[l],
                      quadRows + size_t(l) * layout.stride);
        }
        out.quads.push_back(quad);
      }
  }
}

}  // namespace raster
