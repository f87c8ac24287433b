// The data each stage hands the next, and the stages' entry points. Each
// stage is one .cpp file of the same name; Renderer.cpp runs them in order.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "Raster.h"

namespace raster {

// ------------------------------------------------------------ VertexStage

// Every shaded vertex as one row of floats: the vertex shader's outputs
// one after another (gl_Position among them). Clipping appends the
// vertices it makes, interpolated in all of the row.
struct VertexRows {
  struct Slot {
    std::string name;
    uint32_t offset = 0, components = 0;
  };
  uint32_t stride = 0;  // floats a row
  std::vector<Slot> slots;
  uint32_t position = 0;    // gl_Position's offset
  int32_t pointSize = -1;   // gl_PointSize's, if the shader writes it
  std::vector<float> rows;
  size_t count() const { return stride ? rows.size() / stride : 0; }
  const float* row(size_t v) const { return rows.data() + v * stride; }
  const Slot* find(const std::string& name) const;
};

// Shades the vertices `call` uses: first .. first + count - 1, or each index
// once. Row v is vertex v. The rows are the caller's, kept from draw to draw.
void shadeVertices(lanevm::State& state, const lanevm::Program& program, const DrawCall& call, VertexRows& rows);

// --------------------------------------------------------------- Assembly

enum class PrimitiveKind : uint8_t { Point = 1, Line = 2, Triangle = 3 };

// Vertex numbers (rows), `kind` of them per primitive, in draw order, and
// each primitive's provoking vertex (GL ES 3.0 2.18: the last one), whose
// values its flat inputs take.
struct PrimitiveList {
  PrimitiveKind kind = PrimitiveKind::Triangle;
  std::vector<uint32_t> vertices;
  std::vector<uint32_t> provoking;
  size_t count() const { return vertices.size() / size_t(kind); }
};

PrimitiveList assemble(const DrawCall& call);

// --------------------------------------------------------------- Clipping

// Clips against the view volume -w <= x, y, z <= w: a point goes when its
// centre is outside; lines and triangles are cut, new vertices appended to
// `rows`. A clipped triangle comes back as a fan of triangles, so that the
// list stays the same kind; every piece keeps its primitive's provoking vertex.
PrimitiveList clip(const PrimitiveList& in, VertexRows& rows);

// ------------------------------------------------------------------ Setup

// Window coordinates in fixed point: 8 bits below the pixel.
constexpr int kSubpixelBits = 8;
constexpr int64_t kSubpixel = 1 << kSubpixelBits;

// Where the plane path finds each fragment input in a vertex row: the
// input's first plane, its components, and its place in the row.
struct FragmentLayout {
  struct Input {
    int32_t plane;
    uint32_t components, vertexOffset;
    bool flat;
  };
  std::vector<Input> inputs;
  uint32_t planes = 0;  // a primitive's
};
FragmentLayout fragmentLayout(const lanevm::Program& program, const VertexRows& rows);

// A triangle ready to rasterise: its corners in fixed point, counter-
// clockwise, and its pixel bounds; its lvm_primitive (planes of every
// fragment input, of 1/w and of depth, facing, a point's centre and size)
// is primitives[k] for triangle k, and gives each fragment its depth too.
// Lines and points are two triangles each (a one-pixel-wide rectangle, a
// square of gl_PointSize), their corners' inputs those of their vertex.
struct SetupTriangle {
  int64_t x[3], y[3];
  int minX, minY, maxX, maxY;  // pixel bounds, inside the viewport and framebuffer
};
struct Setup {
  std::vector<SetupTriangle> triangles;
  std::vector<lvm_primitive> primitives;  // one a triangle
  std::vector<lvm_plane> planes;          // layout.planes a triangle
  void clear() {
    triangles.clear();
    primitives.clear();
    planes.clear();
  }
};

// Appends to `out` (cleared first), whose planes it points the primitives at.
void setup(const PrimitiveList& primitives, const VertexRows& rows, const FragmentLayout& layout,
           const RenderState& render, int width, int height, Setup& out);

// The depth a primitive gives the pixel centre (x, y): its z plane, as the
// VM evaluates it for gl_FragCoord.z, clamped to [0, 1].
inline float depthAt(const lvm_primitive& p, float x, float y) {
  return std::clamp((p.z.a0 + p.z.dadx * (x - p.origin_x)) + p.z.dady * (y - p.origin_y), 0.0f, 1.0f);
}

// -------------------------------------------------------------- Rasterize

constexpr int kTileSize = 64;
constexpr int kBlockSize = 8;  // the hierarchical test's blocks, within a tile

// The tile's quads from the triangles binned to it, clipped to `bounds`,
// in draw order: 8x8 blocks wholly outside a triangle are skipped and
// blocks wholly inside taken whole; the rest pixel by pixel. With `early`,
// the depth test runs here (the shader neither discards nor writes depth,
// and no stencil test runs): fragments that fail it are dropped, those that
// pass write their depth, in draw order, so that only visible fragments are
// shaded.
struct EarlyDepth {
  bool enabled = false;
  CompareFunc func = CompareFunc::Less;
  bool write = true;
};
void rasterizeTile(const Setup& setup, const uint32_t* triangles, size_t count, int tileX, int tileY, const Rect& bounds,
                   const EarlyDepth& early, Framebuffer& target, std::vector<lvm_quad>& quads);

// ---------------------------------------------------------- FragmentStage

// Which fragment output draws into which colour buffer (GL ES 3.0 4.2.1):
// the output at layout(location = k), element e of an array, into buffer
// k + e; a lone output without a location, gl_FragColor and gl_FragData[0]
// into buffer 0. Outputs past the framebuffer's buffers draw nowhere.
struct ColorOutputs {
  struct Output {
    uint32_t index;        // the program's fragment output
    uint32_t firstBuffer;  // its (first element's) colour buffer
  };
  std::vector<Output> outputs;
  uint32_t planes = 0;   // colour planes a shaded quad has: past the last element
  uint32_t written = 0;  // bit b: colour buffer b is drawn into
};
ColorOutputs colorOutputs(const lanevm::Program& program, int colorBuffers);

// The fragment shader over a tile's quads on the calling thread (the
// worker's own state, LVM_THREADING_CALLER): each lane's RGBA8 colour for
// each colour buffer, and each quad's coverage less its discards.
struct ShadedQuads {
  // Plane b, colour buffer b's, is 4 words a quad: a lane's bytes r, g, b, a
  // as lanevm writes them.
  std::vector<uint32_t> colors;
  std::vector<uint8_t> coverage;
  const uint32_t* plane(uint32_t buffer) const { return colors.data() + size_t(buffer) * 4 * coverage.size(); }
};
void shadeQuads(lanevm::State& worker, const ColorOutputs& outputs, const Setup& setup,
                const std::vector<lvm_quad>& quads, ShadedQuads& out);

// ------------------------------------------------------------ FragmentOps

// The per-fragment operations, GL ES 2.0 chapter 4.1, for a tile's quads in
// order, on the lanes shading kept, into every colour buffer `written`
// names. With the depth test done early, it is not done again.
void fragmentOps(const std::vector<lvm_quad>& quads, const ShadedQuads& shaded, uint32_t written, const Setup& setup,
                 const RenderState& render, bool depthDone, Framebuffer& target);

}  // namespace raster
