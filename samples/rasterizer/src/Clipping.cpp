// Clipping in clip space, GL ES 2.0 2.13: against the six planes of the view
// volume, -w <= x, y, z <= w. Every output of a vertex is interpolated
// linearly in clip space at a cut, which perspective-correct interpolation
// after the divide then undoes exactly. Triangles are cut polygon by
// polygon (Sutherland-Hodgman) and come back as fans; a triangle crossing
// the near plane is cut there, never projected through w <= 0.
#include <array>

#include "Stages.h"

namespace raster {

namespace {

// The signed distance to plane p of a clip-space position: >= 0 inside.
float distance(const float* position, int plane) {
  const float c = position[plane / 2], w = position[3];
  return plane % 2 ? w - c : w + c;
}

bool inside(const float* position) {
  for (int p = 0; p < 6; ++p)
    if (!(distance(position, p) >= 0)) return false;
  return true;
}

// A new row between rows a and b at t (0: a), appended; its number.
uint32_t cut(VertexRows& rows, uint32_t a, uint32_t b, float t) {
  const size_t at = rows.rows.size();
  rows.rows.resize(at + rows.stride);
  const float* ra = rows.rows.data() + size_t(a) * rows.stride;
  const float* rb = rows.rows.data() + size_t(b) * rows.stride;
  float* out = rows.rows.data() + at;
  for (uint32_t c = 0; c < rows.stride; ++c) out[c] = ra[c] + t * (rb[c] - ra[c]);
  return uint32_t(at / rows.stride);
}

const float* position(const VertexRows& rows, uint32_t v) { return rows.row(v) + rows.position; }

void clipTriangle(const uint32_t* corners, uint32_t provoking, VertexRows& rows, PrimitiveList& out) {
  if (inside(position(rows, corners[0])) && inside(position(rows, corners[1])) && inside(position(rows, corners[2]))) {
    out.vertices.insert(out.vertices.end(), corners, corners + 3);
    out.provoking.push_back(provoking);
    return;
  }
  std::vector<uint32_t> polygon(corners, corners + 3), next;
  for (int p = 0; p < 6 && !polygon.empty(); ++p) {
    next.clear();
    for (size_t i = 0; i < polygon.size(); ++i) {
      const uint32_t a = polygon[i], b = polygon[(i + 1) % polygon.size()];
      const float da = distance(position(rows, a), p), db = distance(position(rows, b), p);
      if (da >= 0) next.push_back(a);
      if ((da >= 0) != (db >= 0)) next.push_back(da >= 0 ? cut(rows, a, b, da / (da - db)) : cut(rows, b, a, db / (db - da)));
    }
    polygon.swap(next);
  }
  for (size_t i = 1; i + 1 < polygon.size(); ++i) {
    out.vertices.insert(out.vertices.end(), {polygon[0], polygon[i], polygon[i + 1]});
    out.provoking.push_back(provoking);
  }
}

void clipLine(const uint32_t* ends, uint32_t provoking, VertexRows& rows, PrimitiveList& out) {
  float t0 = 0, t1 = 1;
  for (int p = 0; p < 6; ++p) {
    const float d0 = distance(position(rows, ends[0]), p), d1 = distance(position(rows, ends[1]), p);
    if (d0 < 0 && d1 < 0) return;
    if (d0 < 0) t0 = std::max(t0, d0 / (d0 - d1));
    if (d1 < 0) t1 = std::min(t1, d0 / (d0 - d1));
  }
  if (!(t0 < t1)) return;
  const uint32_t a = t0 > 0 ? cut(rows, ends[0], ends[1], t0) : ends[0];
  const uint32_t b = t1 < 1 ? cut(rows, ends[0], ends[1], t1) : ends[1];
  out.vertices.insert(out.vertices.end(), {a, b});
  out.provoking.push_back(provoking);
}

}  // namespace

PrimitiveList clip(const PrimitiveList& in, VertexRows& rows) {
  PrimitiveList out;
  out.kind = in.kind;
  const size_t k = size_t(in.kind);
  for (size_t i = 0, p = 0; i + k <= in.vertices.size(); i += k, ++p) {
    const uint32_t* v = in.vertices.data() + i;
    switch (in.kind) {
      case PrimitiveKind::Point:
        if (inside(position(rows, v[0]))) {
          out.vertices.push_back(v[0]);
          out.provoking.push_back(v[0]);
        }
        break;
      case PrimitiveKind::Line: clipLine(v, in.provoking[p], rows, out); break;
      case PrimitiveKind::Triangle: clipTriangle(v, in.provoking[p], rows, out); break;
    }
  }
  return out;
}

}  // namespace raster
