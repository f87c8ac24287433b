// The data each stage hands the next, and the stages' entry points. Each
// stage is one .cpp file of the same name; Renderer.cpp runs them in order.
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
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
// once. Row v is vertex v.
VertexRows shadeVertices(lanevm::State& state, const lanevm::Program& program, const DrawCall& call);

// --------------------------------------------------------------- Assembly

enum class PrimitiveKind : uint8_t { Point = 1, Line = 2, Triangle = 3 };

// Vertex numbers (rows), `kind` of them per primitive, in draw order.
struct PrimitiveList {
  PrimitiveKind kind = PrimitiveKind::Triangle;
  std::vector<uint32_t> vertices;
  size_t count() const { return vertices.size() / size_t(kind); }
};

PrimitiveList assemble(const DrawCall& call);

// --------------------------------------------------------------- Clipping

// Clips against the view volume -w <= x, y, z <= w: a point goes when its
// centre is outside; lines and triangles are cut, new vertices appended to
// `rows`. A clipped triangle comes back as a fan of triangles, so that the
// list stays the same kind.
PrimitiveList clip(const PrimitiveList& in, VertexRows& rows);

// ------------------------------------------------------------------ Setup

// Window coordinates in fixed point: 8 bits below the pixel.
constexpr int kSubpixelBits = 8;
constexpr int64_t kSubpixel = 1 << kSubpixelBits;

// A triangle ready to rasterise: its three corners in fixed point with their
// depth and 1/w, and which vertex rows give their inputs. Lines and points
// are two such triangles each (a one-pixel-wide rectangle, a square of
// gl_PointSize), their corners' inputs those of their vertex.
struct SetupTriangle {
  int64_t x[3], y[3];  // counter-clockwise, fixed point
  float z[3];          // window depth
  float invW[3];
  uint32_t row[3];
  uint32_t primitive;  // its primitive's number in the draw, for ordering
  bool frontFacing;
  bool point;            // gl_PointCoord from the point's square:
  float pointX, pointY;  // its centre, in pixels
  float pointSize;
  int minX, minY, maxX, maxY;  // pixel bounds, inside the viewport and framebuffer
};

std::vector<SetupTriangle> setup(const PrimitiveList& primitives, const VertexRows& rows, const RenderState& render,
                                 int width, int height);

// -------------------------------------------------------------- Rasterize

constexpr int kTileSize = 64;

// What the fragment shader reads, one row of floats a fragment (its inputs
// one after another) and how to fill it.
struct FragmentInputs {
  enum class Source : uint8_t { Varying, FragCoord, FrontFacing, PointCoord };
  struct Input {
    uint32_t index;  // lvm_input_location
    Source source;
    uint32_t offset, components;  // in the fragment row
    uint32_t vertexOffset;        // Varying: in the vertex row
    int32_t columnSize;           // components a column (lvm_input_pointer's size)
  };
  std::vector<Input> inputs;
  uint32_t stride = 0;
};
FragmentInputs fragmentInputs(const lanevm::Program& program, const VertexRows& rows);

// A 2x2 quad: pixels (x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1), which
// of them the triangle covers, and the depth at each.
struct Quad {
  int32_t x, y;
  uint32_t triangle;
  uint8_t coverage;  // bit l: lane l
  float depth[4];
};

// Floats that grow without being zeroed first, for buffers whose every
// float is written next: zeroing them would double the stores of a
// memory-bound loop.
class FloatRows {
 public:
  float* append(size_t n) {
    if (size_ + n > capacity_) {
      capacity_ = std::max(2 * capacity_, size_ + n);
      std::unique_ptr<float[]> grown(new float[capacity_]);
      std::copy(data_.get(), data_.get() + size_, grown.get());
      data_ = std::move(grown);
    }
    size_ += n;
    return data_.get() + size_ - n;
  }
  void clear() { size_ = 0; }
  size_t size() const { return size_; }
  const float* data() const { return data_.get(); }

 private:
  std::unique_ptr<float[]> data_;
  size_t size_ = 0, capacity_ = 0;
};

// One tile's quads in draw order, and their fragments' inputs (four rows a
// quad). A cache line each: threads fill neighbouring tiles at once.
struct alignas(64) TileFragments {
  std::vector<Quad> quads;
  FloatRows inputs;
};

// Rasterises the triangles binned to the tile at (tileX, tileY), clipped to `bounds`.
void rasterizeTile(const std::vector<SetupTriangle>& triangles, const std::vector<uint32_t>& binned, int tileX,
                   int tileY, const Rect& bounds, const VertexRows& rows, const FragmentInputs& layout,
                   TileFragments& out);

// ---------------------------------------------------------- FragmentStage

// The fragment shader over `count` fragments (whole quads) whose input rows
// are `inputs`: RGBA of colour output 0 and the discard flags.
struct ShadedFragments {
  std::vector<float> colors;  // RGBA first of each fragment's `colorStride` floats
  uint32_t colorStride = 4;
  std::vector<uint8_t> discarded;
};
void shadeFragments(lanevm::State& state, const lanevm::Program& program, const FragmentInputs& layout,
                    const float* inputs, size_t count, ShadedFragments& out);

// ------------------------------------------------------------ FragmentOps

// The per-fragment operations, GL ES 2.0 chapter 4.1, for a tile's quads in
// order: fragments `first` onwards of `shaded` are these quads' lanes.
void fragmentOps(const std::vector<Quad>& quads, const ShadedFragments& shaded, size_t first,
                 const RenderState& render, Framebuffer& target);

// --------------------------------------------------------------- Parallel

// Threads kept for the renderer's life: run(n, fn) calls fn(0) .. fn(n - 1)
// on them and the calling thread, each index once, and returns when all
// are done. (A draw runs several such steps; starting threads for each
// would cost more than a small step.)
class Workers {
 public:
  explicit Workers(unsigned threads);
  ~Workers();
  void run(size_t n, const std::function<void(size_t)>& fn);

 private:
  void work();
  void loop();
  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  const std::function<void(size_t)>* job_ = nullptr;
  size_t count_ = 0;
  std::atomic<size_t> next_{0};
  unsigned running_ = 0;
  uint64_t generation_ = 0;
  bool stop_ = false;
  std::vector<std::thread> threads_;
};

}  // namespace raster
