// A frame from buffer to pixel: the stages of Stages.h in order, in two
// halves, as llvmpipe splits them. draw() runs the vertex shader (on
// lanevm's pool), clipping, setup and binning, on the calling thread but
// for the shading, and keeps what the rest needs: the draw's setup, its
// render state, and a clone of its lvm_state for each thread, so that the
// caller may change its state for the next draw. finish() runs the rest:
// each tile is one task on the same pool and takes every draw of the frame
// in order, start to finish: the pending clear, then for each draw the
// tile's quads (an early depth test where the shader allows it), shaded
// through the plane path by the draw's clone for the task's thread, and the
// fragment operations. A tile's colour, depth and stencil stay in cache for
// the whole frame; its pixels are its own, so tiles need no order between
// them, and the picture is the same bits on any number of threads. The
// buffers are kept from frame to frame.
#include <algorithm>
#include <exception>
#include <mutex>

#include "Stages.h"

namespace raster {

namespace {
constexpr int kMaxViewport = 16384;  // GL_MAX_VIEWPORT_DIMS of a large GPU
// The lanes a coverage mask has (a table: a popcount without the CPU's
// instruction is a library call).
constexpr uint8_t kCoveredLanes[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
}  // namespace

// What finish() needs of one draw.
struct DeferredDraw {
  RenderState render;
  Rect bounds;  // the framebuffer, within the scissor box when it is on
  Setup setup;
  EarlyDepth early;
  ColorOutputs colors;
  std::vector<lanevm::State> workers;  // one a thread, LVM_THREADING_CALLER
};

// A tile's triangles in draw order, as runs of one draw each.
struct TileBin {
  struct Run {
    uint32_t draw, end;  // the run is triangles[previous end, end) of draws[draw]
  };
  std::vector<uint32_t> triangles;
  std::vector<Run> runs;
  void add(uint32_t draw, uint32_t triangle) {
    if (runs.empty() || runs.back().draw != draw) runs.push_back({draw, 0});
    triangles.push_back(triangle);
    runs.back().end = uint32_t(triangles.size());
  }
};

// One thread's tile buffers.
struct TileScratch {
  std::vector<lvm_quad> quads;
  ShadedQuads shaded;
  size_t quadCount = 0, fragments = 0;
};

struct Renderer::Scratch {
  Framebuffer* target = nullptr;  // the frame's, from its first draw or clear to finish()
  bool clearPending = false;
  float clearColor[4] = {0, 0, 0, 0};
  float clearDepth = 1.0f;
  uint8_t clearStencil = 0;
  int tilesX = 0, tilesY = 0;
  VertexRows rows;
  std::vector<DeferredDraw> draws;  // the first `drawCount` are the frame's; the rest keep their buffers
  size_t drawCount = 0;
  std::vector<TileBin> bins;
  std::vector<size_t> busy;
  std::vector<TileScratch> threads;

  void begin(Framebuffer& fb) {
    target = &fb;
    tilesX = (fb.width() + kTileSize - 1) / kTileSize;
    tilesY = (fb.height() + kTileSize - 1) / kTileSize;
    bins.resize(size_t(tilesX) * size_t(tilesY));
    for (TileBin& bin : bins) { // capacity kept
      bin.triangles.clear();
      bin.runs.clear();
    }
  }
};

Renderer::Renderer(lanevm::Context& context) : context_(context), scratch_(std::make_unique<Scratch>()) {}

Renderer::~Renderer() = default;

void Renderer::clear(Framebuffer& target, const float rgba[4], float depth, uint8_t stencil) {
  Scratch& s = *scratch_;
  // Draws before the clear come first, and another framebuffer's frame ends.
  if (s.drawCount > 0 || (s.target && s.target != &target)) finish();
  if (!s.target) s.begin(target);
  s.clearPending = true;
  std::copy(rgba, rgba + 4, s.clearColor);
  s.clearDepth = depth;
  s.clearStencil = stencil;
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
  vp.width = std::min(vp.width, kMaxViewport);
  vp.height = std::min(vp.height, kMaxViewport);
  vp.x = std::clamp(vp.x, -kMaxViewport, kMaxViewport);
  vp.y = std::clamp(vp.y, -kMaxViewport, kMaxViewport);

  Scratch& s = *scratch_;
  if (s.target && s.target != &target) finish();
  if (!s.target) s.begin(target);
  if (s.draws.size() == s.drawCount) s.draws.emplace_back();
  DeferredDraw& d = s.draws[s.drawCount];

  state.depthRange(render.depthNear, render.depthFar);  // what gl_DepthRange reads
  shadeVertices(state, program, call, s.rows);
  stats_.vertices += call.count;
  const PrimitiveList primitives = clip(assemble(call), s.rows);
  stats_.primitives += primitives.count();
  setup(primitives, s.rows, fragmentLayout(program, s.rows), render, target.width(), target.height(), d.setup);
  if (d.setup.triangles.empty()) return;

  const uint32_t index = uint32_t(s.drawCount++);
  for (uint32_t i = 0; i < d.setup.triangles.size(); ++i) {
    const SetupTriangle& t = d.setup.triangles[i];
    for (int ty = t.minY / kTileSize; ty <= t.maxY / kTileSize; ++ty)
      for (int tx = t.minX / kTileSize; tx <= t.maxX / kTileSize; ++tx)
        s.bins[size_t(ty) * size_t(s.tilesX) + size_t(tx)].add(index, i);
  }
  d.render = render;
  d.bounds = {0, 0, target.width(), target.height()};
  if (render.scissorTest) {
    const int x0 = std::max(0, render.scissor.x), y0 = std::max(0, render.scissor.y);
    const int x1 = std::min(target.width(), render.scissor.x + render.scissor.width);
    const int y1 = std::min(target.height(), render.scissor.y + render.scissor.height);
    d.bounds = {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
  }
  // The depth test before shading where it cannot change what is drawn: the
  // shader neither discards nor writes depth, and no stencil test runs.
  const uint32_t flags = program.stageFlags(LVM_STAGE_FRAGMENT);
  d.early = {render.depthTest && !render.stencilTest && !(flags & (LVM_STAGE_DISCARDS | LVM_STAGE_WRITES_DEPTH)),
             render.depthFunc, render.depthWrite};
  d.colors = colorOutputs(program, target.colorBuffers());
  d.workers.clear();  // clones share the state's prepared draw, made once here
  for (uint32_t t = 0; t < context_.threads(); ++t) {
    d.workers.push_back(state.clone());
    d.workers.back().threading(LVM_THREADING_CALLER);
  }
}

void Renderer::finish() {
  Scratch& s = *scratch_;
  if (!s.target) return;
  Framebuffer& target = *s.target;
  s.busy.clear();
  for (size_t b = 0; b < s.bins.size(); ++b)
    if (s.clearPending || !s.bins[b].runs.empty()) s.busy.push_back(b);
  s.threads.resize(context_.threads());
  std::exception_ptr failure;
  std::mutex failureMutex;
  context_.parallelFor(s.busy.size(), [&](size_t i, uint32_t thread) {
    try {
      const size_t b = s.busy[i];
      const int tileX = int(b % size_t(s.tilesX)) * kTileSize, tileY = int(b / size_t(s.tilesX)) * kTileSize;
      if (s.clearPending) target.clear(Rect{tileX, tileY, kTileSize, kTileSize}, s.clearColor, s.clearDepth, s.clearStencil);
      TileScratch& tile = s.threads[thread];
      const TileBin& bin = s.bins[b];
      uint32_t begin = 0;
      for (const TileBin::Run& run : bin.runs) {
        DeferredDraw& d = s.draws[run.draw];
        rasterizeTile(d.setup, bin.triangles.data() + begin, run.end - begin, tileX, tileY, d.bounds, d.early, target,
                      tile.quads);
        begin = run.end;
        if (tile.quads.empty()) continue;
        shadeQuads(d.workers[thread], d.colors, d.setup, tile.quads, tile.shaded);
        fragmentOps(tile.quads, tile.shaded, d.colors.written, d.setup, d.render, d.early.enabled, target);
        tile.quadCount += tile.quads.size();
        for (const lvm_quad& q : tile.quads) tile.fragments += kCoveredLanes[q.coverage & 15u];
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure) failure = std::current_exception();
    }
  });
  for (TileScratch& tile : s.threads) {
    stats_.quads += tile.quadCount;
    stats_.fragments += tile.fragments;
    tile.quadCount = tile.fragments = 0;
  }
  for (size_t d = 0; d < s.drawCount; ++d) s.draws[d].workers.clear();
  s.drawCount = 0;
  s.clearPending = false;
  s.target = nullptr;
  if (failure) std::rethrow_exception(failure);
}

}  // namespace raster
