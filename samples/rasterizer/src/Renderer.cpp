// A draw from buffer to pixel: the stages of Stages.h in order. The frame
// is cut into tiles of kTileSize pixels and each triangle binned to the
// tiles its bounds touch; tiles are rasterised in passes of at most
// kTilesPerPass, each pass's quads shaded in one fragment draw on lanevm's
// pool, then each tile's fragment operations run in draw order (a tile's
// pixels are its own, so tiles run in parallel).
#include <algorithm>
#include <numeric>

#include "Stages.h"

namespace raster {

namespace {
constexpr size_t kTilesPerPass = 64;
constexpr int kMaxViewport = 16384;  // GL_MAX_VIEWPORT_DIMS of a large GPU
}

struct Renderer::Scratch {
  explicit Scratch(unsigned threads) : workers(threads) {}
  Workers workers;
  std::vector<TileFragments> tiles;
  FloatRows inputs;
  ShadedFragments shaded;
};

Renderer::Renderer(lanevm::Context& context)
    : threads_(std::max(1u, context.threads())), scratch_(std::make_unique<Scratch>(threads_)) {}

Renderer::~Renderer() = default;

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

  state.depthRange(render.depthNear, render.depthFar);  // what gl_DepthRange reads
  VertexRows rows = shadeVertices(state, program, call);
  stats_.vertices += call.count;
  const PrimitiveList primitives = clip(assemble(call), rows);
  stats_.primitives += primitives.count();
  const std::vector<SetupTriangle> triangles = setup(primitives, rows, render, target.width(), target.height());
  if (triangles.empty()) return;

  const int tilesX = (target.width() + kTileSize - 1) / kTileSize, tilesY = (target.height() + kTileSize - 1) / kTileSize;
  std::vector<std::vector<uint32_t>> bins(size_t(tilesX) * size_t(tilesY));
  for (uint32_t i = 0; i < triangles.size(); ++i) {
    const SetupTriangle& t = triangles[i];
    for (int ty = t.minY / kTileSize; ty <= t.maxY / kTileSize; ++ty)
      for (int tx = t.minX / kTileSize; tx <= t.maxX / kTileSize; ++tx) bins[size_t(ty) * tilesX + size_t(tx)].push_back(i);
  }
  Rect bounds{0, 0, target.width(), target.height()};
  if (render.scissorTest) {
    const int x0 = std::max(bounds.x, render.scissor.x), y0 = std::max(bounds.y, render.scissor.y);
    const int x1 = std::min(bounds.width, render.scissor.x + render.scissor.width);
    const int y1 = std::min(bounds.height, render.scissor.y + render.scissor.height);
    bounds = {x0, y0, std::max(0, x1 - x0), std::max(0, y1 - y0)};
  }
  std::vector<size_t> busy;
  for (size_t b = 0; b < bins.size(); ++b)
    if (!bins[b].empty()) busy.push_back(b);

  const FragmentInputs layout = fragmentInputs(program, rows);
  std::vector<TileFragments>& tiles = scratch_->tiles;
  FloatRows& inputs = scratch_->inputs;
  ShadedFragments& shaded = scratch_->shaded;
  if (tiles.size() < std::min(kTilesPerPass, busy.size())) tiles.resize(std::min(kTilesPerPass, busy.size()));
  for (size_t pass = 0; pass < busy.size(); pass += kTilesPerPass) {
    const size_t n = std::min(kTilesPerPass, busy.size() - pass);
    scratch_->workers.run(n, [&](size_t i) {
      const size_t b = busy[pass + i];
      tiles[i].quads.clear(), tiles[i].inputs.clear();
      rasterizeTile(triangles, bins[b], int(b % size_t(tilesX)) * kTileSize, int(b / size_t(tilesX)) * kTileSize,
                    bounds, rows, layout, tiles[i]);
    });
    std::vector<size_t> firsts(n + 1, 0);
    for (size_t i = 0; i < n; ++i) firsts[i + 1] = firsts[i] + 4 * tiles[i].quads.size();
    if (firsts[n] == 0) continue;
    inputs.clear();
    float* all = inputs.append(firsts[n] * layout.stride);
    scratch_->workers.run(n, [&](size_t i) {
      std::copy(tiles[i].inputs.data(), tiles[i].inputs.data() + tiles[i].inputs.size(), all + firsts[i] * layout.stride);
    });
    shadeFragments(state, program, layout, all, firsts[n], shaded);
    scratch_->workers.run(n, [&](size_t i) { fragmentOps(tiles[i].quads, shaded, firsts[i], render, target); });
    for (size_t i = 0; i < n; ++i) {
      stats_.quads += tiles[i].quads.size();
      for (const Quad& q : tiles[i].quads) stats_.fragments += size_t(__builtin_popcount(q.coverage));
    }
  }
}

}  // namespace raster
