// Rasterisation, GL ES 2.0 3.5: which pixel centres a triangle covers,
// decided exactly by edge functions in fixed point. A pixel on an edge
// belongs to the triangle for which that edge is a top or a left one (the
// top-left rule), so triangles that share an edge cover each pixel once.
// Pixels are taken as 2x2 quads with their coverage; the uncovered pixels of
// a quad are helpers, which lanevm runs for the quad's derivatives.
//
// Hierarchical: a tile is walked in 8x8 blocks. An edge function is linear,
// so its values at a block's four corner pixels bound it over the block: a
// block outside one edge is skipped, a block inside all three is covered
// whole, and only the blocks an edge crosses are tested pixel by pixel.
#include <algorithm>

#include "Stages.h"

namespace raster {

namespace {

// One edge, from corner a to corner b: E(p) = (b - a) x (p - a), positive on
// its left, where a counter-clockwise triangle's inside is; `bias` is 0 on a
// top or left edge, which owns the pixels on it, else -1. At pixel (x, y)'s
// centre it is at(x, y) = origin + x * stepX + y * stepY.
struct Edge {
  int64_t origin, stepX, stepY, bias;
  Edge(int64_t x0, int64_t y0, int64_t x1, int64_t y1) {
    const int64_t dx = x1 - x0, dy = y1 - y0;
    bias = dy < 0 || (dy == 0 && dx < 0) ? 0 : -1;
    stepX = -dy * kSubpixel, stepY = dx * kSubpixel;
    // The centre of pixel (0, 0) is (kSubpixel / 2, kSubpixel / 2).
    origin = dx * (kSubpixel / 2 - y0) - dy * (kSubpixel / 2 - x0) + bias;
  }
  int64_t at(int x, int y) const { return origin + int64_t(x) * stepX + int64_t(y) * stepY; }
  // The least and largest value over the pixels x0..x1, y0..y1.
  int64_t least(int x0, int y0, int x1, int y1) const {
    return origin + (stepX < 0 ? int64_t(x1) : int64_t(x0)) * stepX + (stepY < 0 ? int64_t(y1) : int64_t(y0)) * stepY;
  }
  int64_t largest(int x0, int y0, int x1, int y1) const {
    return origin + (stepX < 0 ? int64_t(x0) : int64_t(x1)) * stepX + (stepY < 0 ? int64_t(y0) : int64_t(y1)) * stepY;
  }
};

bool passes(CompareFunc f, float value, float stored) {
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

}  // namespace

void rasterizeTile(const Setup& setup, const std::vector<uint32_t>& binned, int tileX, int tileY, const Rect& bounds,
                   const EarlyDepth& early, Framebuffer& target, std::vector<lvm_quad>& quads) {
  quads.clear();
  const int x0 = std::max(tileX, bounds.x), x1 = std::min(tileX + kTileSize, bounds.x + bounds.width) - 1;
  const int y0 = std::max(tileY, bounds.y), y1 = std::min(tileY + kTileSize, bounds.y + bounds.height) - 1;
  for (uint32_t index : binned) {
    const SetupTriangle& t = setup.triangles[index];
    const int minX = std::max(t.minX, x0), maxX = std::min(t.maxX, x1);
    const int minY = std::max(t.minY, y0), maxY = std::min(t.maxY, y1);
    if (minX > maxX || minY > maxY) continue;
    const Edge edges[3] = {{t.x[1], t.y[1], t.x[2], t.y[2]}, {t.x[2], t.y[2], t.x[0], t.y[0]},
                           {t.x[0], t.y[0], t.x[1], t.y[1]}};
    const lvm_primitive& prim = setup.primitives[index];
    // Blocks are aligned to the tile (so quads are aligned to pixel pairs).
    for (int by = (minY - tileY) / kBlockSize * kBlockSize + tileY; by <= maxY; by += kBlockSize)
      for (int bx = (minX - tileX) / kBlockSize * kBlockSize + tileX; bx <= maxX; bx += kBlockSize) {
        const int px0 = std::max(bx, minX), px1 = std::min(bx + kBlockSize - 1, maxX);
        const int py0 = std::max(by, minY), py1 = std::min(by + kBlockSize - 1, maxY);
        bool outside = false, inside = true;
        for (const Edge& e : edges) {
          outside = outside || e.largest(px0, py0, px1, py1) < 0;
          inside = inside && e.least(px0, py0, px1, py1) >= 0;
        }
        if (outside) continue;
        for (int qy = py0 & ~1; qy <= py1; qy += 2)
          for (int qx = px0 & ~1; qx <= px1; qx += 2) {
            uint32_t coverage = 0;
            for (uint32_t l = 0; l < 4; ++l) {
              const int px = qx + int(l & 1), py = qy + int(l >> 1);
              bool in = px >= px0 && px <= px1 && py >= py0 && py <= py1;
              if (in && !inside)
                for (const Edge& e : edges) in = in && e.at(px, py) >= 0;
              coverage |= uint32_t(in) << l;
            }
            if (coverage && early.enabled)
              for (uint32_t l = 0; l < 4; ++l) {
                if (!((coverage >> l) & 1)) continue;
                const int px = qx + int(l & 1), py = qy + int(l >> 1);
                const float depth = depthAt(prim, float(px) + 0.5f, float(py) + 0.5f);
                float& stored = target.depth(px, py);
                if (!passes(early.func, depth, stored)) coverage &= ~(1u << l);
                else if (early.write) stored = depth;
              }
            if (coverage) quads.push_back({qx, qy, index, coverage});
          }
      }
  }
}

}  // namespace raster
