// Primitive assembly, GL ES 2.0 2.6.1: the vertices of each point, line or
// triangle of a mode, in draw order. Strips keep each triangle's winding
// (odd triangles swap their first two vertices), fans turn about the first
// vertex, a loop closes with the last-to-first line.
#include "Stages.h"

namespace raster {

PrimitiveList assemble(const DrawCall& call) {
  PrimitiveList list;
  const size_t n = call.count;
  auto vertex = [&](size_t i) { return uint32_t(call.indices ? call.indices[i] : call.first + i); };
  // Each primitive with its provoking vertex (GL ES 3.0 table 2.12): the
  // last of its own, whatever order it is given in, so given here.
  auto add = [&](std::initializer_list<size_t> at, size_t provoking) {
    for (size_t i : at) list.vertices.push_back(vertex(i));
    list.provoking.push_back(vertex(provoking));
  };
  switch (call.mode) {
    case Primitive::Points:
      list.kind = PrimitiveKind::Point;
      for (size_t i = 0; i < n; ++i) add({i}, i);
      break;
    case Primitive::Lines:
      list.kind = PrimitiveKind::Line;
      for (size_t i = 0; i + 1 < n; i += 2) add({i, i + 1}, i + 1);
      break;
    case Primitive::LineStrip: case Primitive::LineLoop:
      list.kind = PrimitiveKind::Line;
      for (size_t i = 0; i + 1 < n; ++i) add({i, i + 1}, i + 1);
      if (call.mode == Primitive::LineLoop && n > 2) add({n - 1, 0}, 0);
      break;
    case Primitive::Triangles:
      for (size_t i = 0; i + 2 < n; i += 3) add({i, i + 1, i + 2}, i + 2);
      break;
    case Primitive::TriangleStrip:
      for (size_t i = 0; i + 2 < n; ++i) {
        if (i % 2) add({i + 1, i, i + 2}, i + 2);
        else add({i, i + 1, i + 2}, i + 2);
      }
      break;
    case Primitive::TriangleFan:
      for (size_t i = 1; i + 1 < n; ++i) add({0, i, i + 1}, i + 1);
      break;
  }
  return list;
}

}  // namespace raster
