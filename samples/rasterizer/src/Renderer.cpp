// A draw from buffer to pixel: the stages of Stages.h in order. The vertex
// shader runs on lanevm's pool; clipping, setup and binning on the calling
// thread. The frame is cut into tiles of kTileSize pixels and each triangle
// binned to the tiles its bounds touch; then each tile is one task on the
// same pool, start to finish: rasterised into quads (an early depth test
// where the shader allows it), shaded through the plane path by the task's
// thread's own state, and its fragment operations run in draw order. A
// tile's pixels are its own, so tiles need no order between them, and the
// picture is the same bits on any number of threads. The buffers are kept
// from draw to draw, so that a frame allocates (and the kernel zeroes
// pages) once.
#include <algorithm>
#include <exception>
#include <mutex>
#include <numeric>

#include "Stages.h"

namespace raster {

namespace {
constexpr int kMaxViewport = 16384;  // GL_MAX_VIEWPORT_DIMS of a large GPU
// The lanes a coverage mask has (a table: a popcount without the CPU's
// instruction is a library call).
constexpr uint8_t kCoveredLanes[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
}

// One thread's tile buffers.
struct TileScratch {
  std::vector<lvm_quad> quads;
  ShadedQuads shaded;
  size_t quadCount = 0, fragments = 0;
};

// A clear not yet done: its values, and which tiles have had it.
struct PendingClear {
  Framebuffer* target = nullptr;
  float color[4] = {0, 0, 0, 0};
  float depth = 1.0f;
  uint8_t stencil = 0;
  int tilesX = 0;
  std::vector<uint8_t> cleared;  // a tile
  void clearTile(size_t tile) {
    if (cleared[tile]) return;
    const int x = int(tile % size_t(tilesX)) * kTileSize, y = int(tile / size_t(tilesX)) * kTileSize;
    target->clear(Rect{x, y, kTileSize, kTileSize}, color, depth, stencil);
    cleared[tile] = 1;
  }
};

struct Renderer::Scratch {
  PendingClear clear;
  std::vector<size_t> uncleared;
  VertexRows rows;
  Setup setup;
  std::vector<std::vector<uint32_t>> bins;
  std::vector<size_t> busy;
  std::vector<TileScratch> threads;
  std::vector<lanevm::State> workers;  // one a thread, LVM_THREADING_CALLER
};

Renderer::Renderer(lanevm::Context& context) : context_(context), scratch_(std::make_unique<Scratch>()) {}

Renderer::~Renderer() = default;

void Renderer::clear(Framebuffer& target, const float rgba[4], float depth, uint8_t stencil) {
  PendingClear& c = scratch_->clear;
  if (c.target && c.target != &target) finish();
  c.target = &target;
  std::copy(rgba, rgba + 4, c.color);
  c.depth = depth, c.stencil = stencil;
  c.tilesX = (target.width() + kTileSize - 1) / kTileSize;
  const size_t tiles = size_t(c.tilesX) * size_t((target.height() + kTileSize - 1) / kTileSize);
  c.cleared.assign(tiles, 0);  // capacity kept from frame to frame
}

void Renderer::finish() {
  PendingClear& c = scratch_->clear;
  if (!c.target) return;
  std::vector<size_t>& left = scratch_->uncleared;
  left.clear();
  for (size_t t = 0; t < c.cleared.size(); ++t)
    if (!c.cleared[t]) left.push_back(t);
  context_.parallelFor(left.size(), [&](size_t i, uint32_t) { c.clearTile(left[i]); });
  c.target = nullptr;
}

void Renderer::draw(lanevm::State& state, const lanevm::Program& program, const RenderState& given,
                    const DrawCall& call, Framebuffer& target) {
  if (!program.hasStage(LVM_STAGE_FRAGMENT))
    throw lanevm::Error(LVM_ERROR_INVALID_OPERATION, "a draw needs a program with a fragment shader");
  RenderState render = given;
  if (render.viewport.width <= 0 || render.viewport.height <= 0) render.viewport = {0, 0, target.width(), target.height()};
  // GL clamps the viewport to its maximum; this one keeps window
  // coordinates small enough that fixed-point edge functions cannot overflow.
  Rect& vp = render.viewport;
  vp.width = std::min(vp.width, kMaxViewport), vp.height = std::min(vp.height, kMaxViewport);
  vp.x = std::clamp(vp.x, -kMaxViewport, kMaxViewport), vp.y = std::clamp(vp.y, -kMaxViewport, kMaxViewport);

  Scratch& s = *scratch_;
  if (s.clear.target && s.clear.target != &target) finish();
  state.depthRange(render.depthNear, render.depthFar);  // what gl_DepthRange reads
  shadeVertices(state, program, call, s.rows);
  stats_.vertices += call.count;
  const PrimitiveList primitives = clip(assemble(call), s.rows);
  stats_.primitives += primitives.count();
  const FragmentLayout layout = fragmentLayout(program, s.rows);
  setup(primitives, s.rows, layout, render, target.width(), target.height(), s.setup);
  if (s.setup.triangles.empty()) return;

  const int tilesX = (target.width() + kTileSize - 1) / kTileSize, tilesY = (target.height() + kTileSize - 1) / kTileSize;
  s.bins.resize(size_t(tilesX) * size_t(tilesY));
  for (auto& bin : s.bins) bin.clear();
  for (uint32_t i = 0; i < s.setup.triangles.size(); ++i) {
    const SetupTriangle& t = s.setup.triangles[i];
    for (int ty = t.minY / kTileSize; ty <= t.maxY / kTileSize; ++ty)
      for (int tx = t.minX / kTileSize; tx <= t.maxX / kTileSize; ++tx) s.bins[size_t(ty) * tilesX + size_t(tx)].push_back(i);
  }
  Rect bounds{0, 0, target.width(), target.height()};
  if (render.scissorTest) {
    const int x0 = std::max(bounds.x, render.scissor.x), y0 = std::max(bounds.y, render.scissor.y);
    const int x1 = std::min(bounds.width, render.scissor.x + render.scissor.width);
    const int y1 = std::min(bounds.height, render.scissor.y + render.scissor.height);
    bounds = {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
  }
  s.busy.clear();
  for (size_t b = 0; b < s.bins.size(); ++b)
    if (!s.bins[b].empty()) s.busy.push_back(b);

  // The depth test before shading where it cannot change what is drawn: the
  // shader neither discards nor writes depth, and no stencil test runs.
  const uint32_t flags = program.stageFlags(LVM_STAGE_FRAGMENT);
  const EarlyDepth early{render.depthTest && !render.stencilTest &&
                             !(flags & (LVM_STAGE_DISCARDS | LVM_STAGE_WRITES_DEPTH)),
                         render.depthFunc, render.depthWrite};
  const ColorOutputs colors = colorOutputs(program, target.colorBuffers());
  const uint32_t threads = context_.threads();
  s.threads.resize(threads);
  s.workers.clear();  // clones share the state's prepared draw, made once here
  for (uint32_t t = 0; t < threads; ++t) {
    s.workers.push_back(state.clone());
    s.workers.back().threading(LVM_THREADING_CALLER);
  }
  std::exception_ptr failure;
  std::mutex failureMutex;
  context_.parallelFor(s.busy.size(), [&](size_t i, uint32_t thread) {
    try {
      const size_t b = s.busy[i];
      if (s.clear.target) s.clear.clearTile(b);  // a tile belongs to one task: no race
      TileScratch& tile = s.threads[thread];
      rasterizeTile(s.setup, s.bins[b], int(b % size_t(tilesX)) * kTileSize, int(b / size_t(tilesX)) * kTileSize,
                    bounds, early, target, tile.quads);
      if (tile.quads.empty()) return;
      shadeQuads(s.workers[thread], colors, s.setup, tile.quads, tile.shaded);
      fragmentOps(tile.quads, tile.shaded, colors.written, s.setup, render, early.enabled, target);
      tile.quadCount += tile.quads.size();
      for (const lvm_quad& q : tile.quads) tile.fragments += kCoveredLanes[q.coverage & 15u];
    } catch (...) {
      std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure) failure = std::current_exception();
    }
  });
  for (TileScratch& tile : s.threads) {
    stats_.quads += tile.quadCount, stats_.fragments += tile.fragments;
    tile.quadCount = tile.fragments = 0;
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace raster
