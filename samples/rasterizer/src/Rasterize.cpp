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
#include <cstring>
#include <span>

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
    stepX = -dy * kSubpixel;
    stepY = dx * kSubpixel;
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

// Pixels i of a block row (bit i: pixel bx + i) inside all three edges:
// each edge stepped along the row, a pixel outside any edge being a
// negative value, so the sign bit of the three values ORed. Branch-free,
// so that a row costs the same wherever the edges cross it.
uint32_t rowCoverage(const Edge (&edges)[3], int bx, int y) {
  int64_t e0 = edges[0].at(bx, y), e1 = edges[1].at(bx, y), e2 = edges[2].at(bx, y);
  uint32_t mask = 0;
  for (uint32_t i = 0; i < uint32_t(kBlockSize); ++i) {
    mask |= uint32_t(~uint64_t(e0 | e1 | e2) >> 63) << i;
    e0 += edges[0].stepX;
    e1 += edges[1].stepX;
    e2 += edges[2].stepX;
  }
  return mask;
}

// Four floats or four lane masks in GCC's and Clang's vector extension:
// SSE or NEON code on every target, without intrinsics. Half a block row.
typedef float Floats4 __attribute__((vector_size(16)));
typedef int32_t Masks4 __attribute__((vector_size(16)));

Floats4 choose(Masks4 m, Floats4 a, Floats4 b) { return Floats4((Masks4(a) & m) | (Masks4(b) & ~m)); }

// The early depth test over `mask`'s pixels of one block row, whose depths
// start at `stored` (pixel bx): the pixels that pass, their depths written
// when `write`. Four depths at once, by depthAt's operations in its order,
// so that gl_FragCoord.z and the buffer agree bit for bit; only `mask`'s
// pixels are read from and written to the buffer, which may end within
// the row, and whose neighbouring tiles other threads are drawing.
template <CompareFunc Func>
uint32_t depthRow(const lvm_primitive& p, int bx, int y, uint32_t mask, bool write, float* stored) {
  const float dy = p.z.dady * ((float(y) + 0.5f) - p.origin_y);
  uint32_t passed = 0;
  for (uint32_t half = 0; half < 8; half += 4) {
    const uint32_t four = (mask >> half) & 15u;
    if (!four) continue;
    const Floats4 lane = {0, 1, 2, 3};
    const Floats4 px = (float(bx + int(half)) + lane) + 0.5f;  // exact: whole numbers and halves
    Floats4 z = (p.z.a0 + p.z.dadx * (px - p.origin_x)) + dy;
    z = choose(z < 0.0f, Floats4{} + 0.0f, z);
    z = choose(1.0f < z, Floats4{} + 1.0f, z);
    float* at = stored + half;
    Floats4 old = {};
    if (four == 15u) std::memcpy(&old, at, sizeof old);
    else
      for (uint32_t i = 0; i < 4; ++i) old[i] = (four >> i) & 1 ? at[i] : 0.0f;
    Masks4 pass = {};
    if constexpr (Func == CompareFunc::Always) pass = pass == 0;
    if constexpr (Func == CompareFunc::Less) pass = z < old;
    if constexpr (Func == CompareFunc::Equal) pass = z == old;
    if constexpr (Func == CompareFunc::LessEqual) pass = z <= old;
    if constexpr (Func == CompareFunc::Greater) pass = z > old;
    if constexpr (Func == CompareFunc::NotEqual) pass = z != old;
    if constexpr (Func == CompareFunc::GreaterEqual) pass = z >= old;
    const uint32_t bits = (uint32_t(pass[0] & 1) | uint32_t(pass[1] & 2) | uint32_t(pass[2] & 4) | uint32_t(pass[3] & 8)) & four;
    if (write && bits == 15u) std::memcpy(at, &z, sizeof z);
    else if (write)
      for (uint32_t i = 0; i < 4; ++i)
        if ((bits >> i) & 1) at[i] = z[i];
    passed |= bits << half;
  }
  return passed;
}

using DepthRow = uint32_t (*)(const lvm_primitive&, int, int, uint32_t, bool, float*);
DepthRow depthRowFor(CompareFunc f) {
  switch (f) {
    case CompareFunc::Never: return depthRow<CompareFunc::Never>;
    case CompareFunc::Less: return depthRow<CompareFunc::Less>;
    case CompareFunc::Equal: return depthRow<CompareFunc::Equal>;
    case CompareFunc::LessEqual: return depthRow<CompareFunc::LessEqual>;
    case CompareFunc::Greater: return depthRow<CompareFunc::Greater>;
    case CompareFunc::NotEqual: return depthRow<CompareFunc::NotEqual>;
    case CompareFunc::GreaterEqual: return depthRow<CompareFunc::GreaterEqual>;
    case CompareFunc::Always: break;
  }
  return depthRow<CompareFunc::Always>;
}

}  // namespace

void rasterizeTile(const Setup& setup, const uint32_t* triangles, size_t count, int tileX, int tileY, const Rect& bounds,
                   const EarlyDepth& early, Framebuffer& target, std::vector<lvm_quad>& quads) {
  quads.clear();
  const int x0 = std::max(tileX, bounds.x), x1 = std::min(tileX + kTileSize, bounds.x + bounds.width) - 1;
  const int y0 = std::max(tileY, bounds.y), y1 = std::min(tileY + kTileSize, bounds.y + bounds.height) - 1;
  const DepthRow depthTest = early.enabled ? depthRowFor(early.func) : nullptr;
  for (const uint32_t index : std::span(triangles, count)) {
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
        // Each row's coverage, bit i for pixel bx + i; two rows make a quad row.
        const uint32_t span = ((2u << (px1 - bx)) - 1) & ~((1u << (px0 - bx)) - 1);
        uint32_t rows[kBlockSize] = {};
        for (int y = py0; y <= py1; ++y) {
          uint32_t& row = rows[y - by];
          row = inside ? span : rowCoverage(edges, bx, y) & span;
          if (row && depthTest) row = depthTest(prim, bx, y, row, early.write, &target.depth(bx, y));
        }
        for (int j = 0; j < kBlockSize; j += 2) {
          if (!(rows[j] | rows[j + 1])) continue;
          for (int i = 0; i < kBlockSize; i += 2) {
            const uint32_t coverage = ((rows[j] >> i) & 3) | (((rows[j + 1] >> i) & 3) << 2);
            if (coverage) quads.push_back({bx + i, by + j, index, coverage});
          }
        }
      }
  }
}

}  // namespace raster
