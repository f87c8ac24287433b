// A software rasterizer with both shader stages on lanevm: the public face
// of the sample. A draw takes an lvm_state that the caller has filled
// through lanevm's API (program, uniforms, vertex inputs, textures) and a
// RenderState shaped like OpenGL ES 2.0's fixed-function state, and puts
// its primitives into a Framebuffer.
//
// The stages, one file each, in the order a triangle meets them:
//   VertexStage    the vertex shader over the draw's vertices (lvm_draw)
//   Assembly       primitives from the mode and the indices
//   Clipping       against the view volume, in clip space
//   Setup          divide, viewport, culling, fixed-point edge functions,
//                  each triangle's planes; lines and points become triangles
//   Rasterize      tiles, binning, 8x8 blocks, 2x2 quads with coverage,
//                  an early depth test where the shader allows one
//   FragmentStage  the fragment shader over a tile's quads (lvm_draw_quads)
//   FragmentOps    scissor, stencil, depth, blending, colour mask
#pragma once

#include <lanevm/lanevm.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace raster {

// GL's names and meanings.
enum class Primitive { Points, Lines, LineStrip, LineLoop, Triangles, TriangleStrip, TriangleFan };
enum class CompareFunc { Never, Less, Equal, LessEqual, Greater, NotEqual, GreaterEqual, Always };
enum class StencilOp { Keep, Zero, Replace, Increment, Decrement, Invert, IncrementWrap, DecrementWrap };
enum class BlendEquation { Add, Subtract, ReverseSubtract };
enum class BlendFactor {
  Zero, One, SrcColor, OneMinusSrcColor, DstColor, OneMinusDstColor, SrcAlpha, OneMinusSrcAlpha, DstAlpha,
  OneMinusDstAlpha, ConstantColor, OneMinusConstantColor, ConstantAlpha, OneMinusConstantAlpha, SrcAlphaSaturate
};
enum class CullFace { Front, Back, FrontAndBack };

struct Rect {
  int x = 0, y = 0, width = 0, height = 0;
};

// glViewport, glDepthRangef, glCullFace, glFrontFace, glScissor, glDepthFunc,
// glStencilFunc/Op/Mask (one set for both faces), glBlendEquation/Func,
// glBlendColor, glColorMask. Defaults are GL's, but the viewport, which a
// draw takes as the whole framebuffer while it is empty.
struct RenderState {
  Rect viewport;
  float depthNear = 0.0f, depthFar = 1.0f;
  bool cull = false;
  CullFace cullFace = CullFace::Back;
  bool frontFaceCounterClockwise = true;
  bool scissorTest = false;
  Rect scissor;
  bool depthTest = false;
  CompareFunc depthFunc = CompareFunc::Less;
  bool depthWrite = true;
  bool stencilTest = false;
  CompareFunc stencilFunc = CompareFunc::Always;
  uint8_t stencilRef = 0, stencilReadMask = 0xff, stencilWriteMask = 0xff;
  StencilOp stencilFail = StencilOp::Keep, depthFail = StencilOp::Keep, depthPass = StencilOp::Keep;
  bool blend = false;
  BlendEquation blendRgb = BlendEquation::Add, blendAlpha = BlendEquation::Add;
  BlendFactor srcRgb = BlendFactor::One, dstRgb = BlendFactor::Zero;
  BlendFactor srcAlpha = BlendFactor::One, dstAlpha = BlendFactor::Zero;
  float blendColor[4] = {0, 0, 0, 0};
  bool colorMask[4] = {true, true, true, true};
  // glPolygonOffset with GL_POLYGON_OFFSET_FILL: triangles' depth moved by
  // factor times their steepest depth slope plus units of the smallest
  // difference the float depth buffer resolves there.
  bool polygonOffsetFill = false;
  float polygonOffsetFactor = 0.0f, polygonOffsetUnits = 0.0f;
};

// GL_ALIASED_POINT_SIZE_RANGE's top: gl_PointSize is clamped to [1, this].
constexpr float kMaxPointSize = 1024.0f;

// RGBA8 colour buffers (GL ES 3.0's draw buffers: fragment output location
// k draws into colour buffer k), a float depth buffer in [0, 1] and an
// 8-bit stencil buffer. Row 0 is the bottom row, as in GL's window
// coordinates.
constexpr int kMaxDrawBuffers = 8;  // GL_MAX_DRAW_BUFFERS
class Framebuffer {
 public:
  Framebuffer(int width, int height, int colorBuffers = 1);
  int width() const { return width_; }
  int height() const { return height_; }
  int colorBuffers() const { return int(color_.size()); }
  void clear(const float rgba[4], float depth = 1.0f, uint8_t stencil = 0);
  // The same within `area` (clipped to the framebuffer).
  void clear(const Rect& area, const float rgba[4], float depth = 1.0f, uint8_t stencil = 0);
  // Bytes r, g, b, a of pixel (x, y) in a colour buffer.
  uint8_t* pixel(int x, int y, int buffer = 0) { return &color_[size_t(buffer)][(size_t(y) * size_t(width_) + size_t(x)) * 4]; }
  const uint8_t* pixel(int x, int y, int buffer = 0) const {
    return &color_[size_t(buffer)][(size_t(y) * size_t(width_) + size_t(x)) * 4];
  }
  float& depth(int x, int y) { return depth_[size_t(y) * size_t(width_) + size_t(x)]; }
  uint8_t& stencil(int x, int y) { return stencil_[size_t(y) * size_t(width_) + size_t(x)]; }
  const std::vector<uint8_t>& colors(int buffer = 0) const { return color_[size_t(buffer)]; }
  // Colour buffer 0 as an 8-bit RGBA PNG, top row first (libpng); false with the reason.
  bool writePng(const std::string& path, std::string& error) const;

 private:
  int width_, height_;
  std::vector<std::vector<uint8_t>> color_;
  std::vector<float> depth_;
  std::vector<uint8_t> stencil_;
};

// RGBA8 pixels, the bottom row first, to and from PNG files (top row first),
// through libpng; false with the reason.
bool writePng(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba, std::string& error);
bool readPng(const std::string& path, int& width, int& height, std::vector<uint8_t>& rgba, std::string& error);

// What the draws so far cost, for the demo's figures.
struct Stats {
  size_t vertices = 0, primitives = 0, fragments = 0, quads = 0;
};

// What a draw draws: `count` vertices from `first`, or `count` indices.
struct DrawCall {
  Primitive mode = Primitive::Triangles;
  size_t first = 0, count = 0;
  const uint16_t* indices = nullptr;  // optional
};

// A frame is drawn as llvmpipe draws one: draw() shades the vertices and
// bins the primitives to tiles at once, and finish() draws every tile, on
// the context's thread pool (lvm_context_parallel_for), from the clear
// through every draw's fragments while the tile is in cache. Read the
// framebuffer after finish(); a draw or clear into another framebuffer
// finishes this one first.
class Renderer {
 public:
  explicit Renderer(lanevm::Context& context);
  ~Renderer();

  // glClear of colour (every colour buffer), depth and stencil, done tile
  // by tile by finish(). The draws before it are finished first.
  void clear(Framebuffer& target, const float rgba[4], float depth = 1.0f, uint8_t stencil = 0);

  // The state's program needs both stages. The draw sets the state's
  // vertex outputs and fragment inputs and outputs, and copies the state
  // for its fragments: the caller may change the state once draw()
  // returns, but the textures it samples must keep their contents until
  // finish(). Throws lanevm::Error on a failing call (a fragment shader's
  // failure, from finish()).
  void draw(lanevm::State& state, const lanevm::Program& program, const RenderState& render, const DrawCall& call,
            Framebuffer& target);
  // The frame's fragments: every tile's clear and draws, in order.
  void finish();

  const Stats& stats() const { return stats_; }
  void resetStats() { stats_ = {}; }

 private:
  lanevm::Context& context_;
  Stats stats_;
  // The frame's draws and buffers kept from frame to frame, so that the
  // kernel zeroes pages once, not every frame.
  struct Scratch;
  std::unique_ptr<Scratch> scratch_;
};

}  // namespace raster
