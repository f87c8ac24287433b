// The fragment benchmark's draws (bench_fragments.cpp, and Mesa's peer in
// bench/mesa): one of the demo's fragment shaders over a whole square
// viewport, described by GL name so that lanevm and Mesa are given the same
// draw. A vertex shader of the benchmark's own feeds the fragment shader's
// varyings from the position, so that every input varies across the screen;
// one triangle, larger than the viewport, covers it (as a full-screen pass
// does).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench/Scenes.h"
#include "lanevm/lanevm.hpp"

namespace lanevm::bench {

constexpr int kFragmentViewport = 1024;  // pixels on a side

struct FragmentTexture {
  std::string sampler;  // the uniform it is bound to, unit by order
  bool cube = false;
  uint32_t size = 0;                      // square levels
  std::vector<std::vector<uint8_t>> faces;  // RGBA8 level 0, one a face
  bool mipmapped = false;                 // LINEAR_MIPMAP_LINEAR, generated; else LINEAR
};

struct FragmentScene {
  std::string name;  // the fragment shader's file in samples/rasterizer/shaders
  std::string vertexSource, fragmentSource;
  std::vector<UniformSetting> uniforms;
  std::vector<FragmentTexture> textures;
};

// The triangle's corners in clip space, x y z w each.
extern const float kFullScreenTriangle[3][4];

// Textured and fogged (fixed_function.frag), the environment map, the grid
// with fwidth, and vertex colour: the demo's fragment shaders.
const std::vector<FragmentScene>& fragmentScenes();

// A scene on lanevm through the public API, both ways an embedder can
// shade fragments, each including the embedder's own share of the work:
//   planes: the triangle's inputs as planes, every quad of the viewport
//           (lvm_draw_quads), colours packed RGBA8;
//   rows:   each fragment's inputs interpolated into a row of floats
//           (what a rasterizer writes for lvm_draw), colours as floats.
struct FragmentDraw {
  std::optional<Context> context;
  std::optional<Program> program;
  std::optional<State> state;
  std::vector<Texture> textures;
  std::vector<lvm_plane> planes;
  lvm_primitive primitive{};
  std::vector<lvm_quad> quads;
  std::vector<uint32_t> rgba;  // the plane path's picture, quad after quad
  int32_t colorOutput = -1;
  // The row path's inputs: each fragment input's offset in a row, and its
  // source (a plane, or gl_FragCoord's words).
  struct RowInput {
    int32_t index, plane;
    uint32_t offset, components;
    bool fragCoord;
  };
  std::vector<RowInput> rowInputs;
  uint32_t rowFloats = 0;
  std::vector<float> rows, colors;

  void drawPlanes();
  void drawRows();
  // The plane path's picture as RGBA8 rows, bottom row first.
  std::vector<uint8_t> picture() const;
};

// nullptr when this CPU lacks the backend.
std::unique_ptr<FragmentDraw> prepareFragmentDraw(const FragmentScene& scene, const char* backend);

}  // namespace lanevm::bench
