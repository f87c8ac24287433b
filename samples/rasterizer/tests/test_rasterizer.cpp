// The rasterizer's rules, each against a value computed here by hand:
// coverage (the top-left rule, areas), depth functions, clipping,
// perspective-correct interpolation, derivatives and the mip level they
// choose on every backend, points and lines, and the other fragment
// operations; the early depth test, flat inputs from the provoking vertex,
// polygon offset, wide points, draw buffers and the deferred clear. Coverage is counted with additive blending: each fragment
// adds 1/255, so a pixel's red byte is how often it was drawn.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <functional>

#include "Raster.h"

namespace {

using raster::Framebuffer;
using raster::Primitive;
using raster::RenderState;

// Positions in window coordinates (pixels, y up) to clip space, w = 1.
struct Window {
  int width, height;
  std::vector<float> clip(const std::vector<float>& xy) const {
    std::vector<float> out;
    out.reserve(xy.size() * 2);
    for (size_t i = 0; i + 1 < xy.size(); i += 2)
      for (float c : {xy[i] / float(width) * 2 - 1, xy[i + 1] / float(height) * 2 - 1, 0.0f, 1.0f}) out.push_back(c);
    return out;
  }
};

const char* const kPositionVs = "attribute vec4 a_position;\nattribute vec4 a_value;\nvarying vec4 v_value;\n"
                                "void main() { gl_Position = a_position; v_value = a_value; gl_PointSize = a_value.w; }\n";
const char* const kValueFs = "precision highp float;\nvarying vec4 v_value;\nvoid main() { gl_FragColor = v_value; }\n";
const char* const kCountFs = "precision highp float;\nvoid main() { gl_FragColor = vec4(1.0 / 255.0, 0.0, 0.0, 1.0); }\n";

class Scene {
 public:
  Scene(int width, int height, const char* fs = kCountFs, const char* vs = kPositionVs, uint32_t threads = 1,
        const char* backend = nullptr, int colorBuffers = 1)
      : context_(threads, backend), program_(context_, lanevm::Shader::glsl(vs), lanevm::Shader::glsl(fs)),
        state_(program_), renderer_(context_), fb_(width, height, colorBuffers) {
    const float black[4] = {0, 0, 0, 0};
    fb_.clear(black);
  }
  // Draws `positions` (clip space, 4 a vertex) with per-vertex `values` (4
  // a vertex; default 0).
  void draw(Primitive mode, const std::vector<float>& positions, const RenderState& state,
            std::vector<float> values = {}, const std::vector<uint16_t>& indices = {}, Framebuffer* into = nullptr) {
    const size_t count = positions.size() / 4;
    if (values.empty()) values.assign(positions.size(), 0.0f);
    positions_ = positions;
    values_ = values;
    state_.input(LVM_STAGE_VERTEX, "a_position", positions_.data(), positions_.size() * 4);
    if (program_.inputLocation(LVM_STAGE_VERTEX, "a_value") >= 0)
      state_.input(LVM_STAGE_VERTEX, "a_value", values_.data(), values_.size() * 4);
    raster::DrawCall call{mode, 0, indices.empty() ? count : indices.size(), indices.empty() ? nullptr : indices.data()};
    renderer_.draw(state_, program_, state, call, into ? *into : fb_);
    renderer_.finish();
  }
  Framebuffer& fb() { return fb_; }
  raster::Renderer& renderer() { return renderer_; }
  lanevm::Context& context() { return context_; }
  lanevm::State& state() { return state_; }
  // Pixels whose red byte is `times`.
  size_t count(int times) const {
    size_t n = 0;
    for (int y = 0; y < fb_.height(); ++y)
      for (int x = 0; x < fb_.width(); ++x) n += fb_.pixel(x, y)[0] == times;
    return n;
  }

 private:
  lanevm::Context context_;
  lanevm::Program program_;
  lanevm::State state_;
  raster::Renderer renderer_;
  Framebuffer fb_;
  std::vector<float> positions_, values_;
};

RenderState counting() {
  RenderState s;
  s.blend = true;
  s.srcRgb = s.dstRgb = s.srcAlpha = s.dstAlpha = raster::BlendFactor::One;
  return s;
}

// Whether the pixel centre (x + 0.5, y + 0.5) is strictly inside the convex
// polygon `xy` (counter-clockwise), at least `margin` pixels from each edge.
bool insideBy(const std::vector<double>& xy, int x, int y, double margin) {
  const double px = x + 0.5, py = y + 0.5;
  const size_t n = xy.size() / 2;
  for (size_t i = 0; i < n; ++i) {
    const double ax = xy[2 * i], ay = xy[2 * i + 1], bx = xy[2 * ((i + 1) % n)], by = xy[2 * ((i + 1) % n) + 1];
    const double cross = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
    if (cross / std::hypot(bx - ax, by - ay) < margin) return false;
  }
  return true;
}

// Every pixel whose centre is inside the polygon (not on its edges) was drawn exactly once.
void expectDrawnOnceInside(Scene& s, const std::vector<double>& polygon) {
  for (int y = 0; y < s.fb().height(); ++y)
    for (int x = 0; x < s.fb().width(); ++x)
      if (insideBy(polygon, x, y, 1e-3)) {
        EXPECT_EQ(s.fb().pixel(x, y)[0], 1) << x << ", " << y;
      }
}

TEST(Rasterizer, TwoTrianglesSharingAnEdgeCoverEachPixelOnce) {
  const Window w{64, 64};
  // A quad split along a diagonal at subpixel positions, and again along
  // the other; each pixel of the union exactly once, none twice.
  const std::vector<float> a = {3.3f, 2.7f, 60.1f, 5.25f, 50.5f, 61.5f};
  const std::vector<float> b = {3.3f, 2.7f, 50.5f, 61.5f, 7.0f, 55.0f};
  Scene both(w.width, w.height), first(w.width, w.height), second(w.width, w.height);
  std::vector<float> ab = a;
  ab.insert(ab.end(), b.begin(), b.end());
  both.draw(Primitive::Triangles, w.clip(ab), counting());
  first.draw(Primitive::Triangles, w.clip(a), counting());
  second.draw(Primitive::Triangles, w.clip(b), counting());
  EXPECT_EQ(both.count(2), 0u) << "a pixel of the shared edge drawn twice";
  EXPECT_EQ(both.count(1), first.count(1) + second.count(1)) << "a pixel of the shared edge dropped";
  const std::vector<double> quad = {3.3, 2.7, 60.1, 5.25, 50.5, 61.5, 7.0, 55.0};
  expectDrawnOnceInside(both, quad);
}

TEST(Rasterizer, AFanAroundAVertexCoversEachPixelOnce) {
  const Window w{64, 64};
  // Eight triangles around (31.5, 32): the centre on pixel boundaries, spokes at all angles.
  std::vector<float> fan = {31.5f, 32.0f};
  std::vector<double> octagon;
  for (int i = 0; i <= 8; ++i) {
    const double angle = 2 * M_PI * i / 8 + 0.3;
    fan.insert(fan.end(), {float(31.5 + 25 * std::cos(angle)), float(32.0 + 25 * std::sin(angle))});
    if (i < 8) octagon.insert(octagon.end(), {31.5 + 25 * std::cos(angle), 32.0 + 25 * std::sin(angle)});
  }
  Scene s(w.width, w.height);
  s.draw(Primitive::TriangleFan, w.clip(fan), counting());
  EXPECT_EQ(s.count(2) + s.count(3) + s.count(4), 0u);
  expectDrawnOnceInside(s, octagon);
}

TEST(Rasterizer, CoverageEqualsAreaWithinOnePixelRow) {
  const Window w{128, 128};
  const std::vector<std::vector<float>> triangles = {
      {10, 10, 110, 10, 10, 110}, {5.5f, 7.25f, 120.75f, 30.5f, 40.125f, 122.0f}, {64, 2, 126, 126, 2, 90}};
  for (const auto& t : triangles) {
    Scene s(w.width, w.height);
    s.draw(Primitive::Triangles, w.clip(t), counting());
    const double area = std::fabs((t[2] - t[0]) * (t[5] - t[1]) - (t[4] - t[0]) * (t[3] - t[1])) / 2;
    const double row = std::max({t[0], t[2], t[4]}) - std::min({t[0], t[2], t[4]});
    EXPECT_NEAR(double(s.count(1)), area, row) << "triangle " << t[0] << ", " << t[1];
  }
}

TEST(Rasterizer, EveryDepthFunctionOrdersAsGlSays) {
  using raster::CompareFunc;
  const Window w{16, 16};
  const CompareFunc funcs[] = {CompareFunc::Never, CompareFunc::Less, CompareFunc::Equal, CompareFunc::LessEqual,
                               CompareFunc::Greater, CompareFunc::NotEqual, CompareFunc::GreaterEqual, CompareFunc::Always};
  auto square = [&](float z) {
    std::vector<float> p = w.clip({0, 0, 16, 0, 16, 16, 0, 0, 16, 16, 0, 16});
    for (size_t i = 2; i < p.size(); i += 4) p[i] = z;
    return p;
  };
  for (int f = 0; f < 8; ++f)
    for (float z : {-0.5f, 0.0f, 0.5f}) {  // window depths 0.25, 0.5, 0.75 against 0.5
      Scene s(w.width, w.height, kValueFs);
      RenderState first;
      first.depthTest = true;
      first.depthFunc = CompareFunc::Always;
      s.draw(Primitive::Triangles, square(0.0f), first, std::vector<float>(24, 0.2f));
      RenderState second = first;
      second.depthFunc = funcs[f];
      s.draw(Primitive::Triangles, square(z), second, std::vector<float>(24, 0.8f));
      const float window = 0.5f * z + 0.5f;
      const bool passes = f == 0 ? false : f == 1 ? window < 0.5f : f == 2 ? window == 0.5f : f == 3 ? window <= 0.5f
                          : f == 4 ? window > 0.5f : f == 5 ? window != 0.5f : f == 6 ? window >= 0.5f : true;
      EXPECT_EQ(s.fb().pixel(8, 8)[0], passes ? 204 : 51) << "depth function " << f << ", z " << z;
      EXPECT_FLOAT_EQ(s.fb().depth(8, 8), passes ? window : 0.5f) << "depth function " << f << ", z " << z;
    }
}

TEST(Rasterizer, ATriangleCrossingTheNearPlaneIsClippedThere) {
  // Two corners in front of the eye (w = 1, z = 0) and one behind it (w =
  // -1): only the part with z >= -w is drawn. Without clipping, the corner
  // behind would project to (-0.5, 1) / -1 = (0.5, -1): wrapped onto the
  // wrong side.
  const Window w{64, 64};
  const std::vector<float> clip = {-0.5f, -0.5f, 0, 1, 0.5f, -0.5f, 0, 1, -0.5f, 1, -3, -1};
  Scene s(w.width, w.height);
  s.draw(Primitive::Triangles, clip, counting());
  // By hand: the edges to the corner behind meet z = -w at t = (z0 + w0) / ((z0 + w0) - (z2 + w2)) = 1 / 5.
  auto window = [&](double x, double y, double cw) { return std::pair{(x / cw + 1) * 32, (y / cw + 1) * 32}; };
  const double t = 1.0 / 5.0;
  const auto a = window(-0.5, -0.5, 1), b = window(0.5, -0.5, 1);
  const auto c = window(0.5 + t * (-0.5 - 0.5), -0.5 + t * 1.5, 1 - 2 * t);
  const auto d = window(-0.5, -0.5 + t * 1.5, 1 - 2 * t);
  const std::vector<double> polygon = {a.first, a.second, b.first, b.second, c.first, c.second, d.first, d.second};
  size_t drawn = 0;
  for (int y = 0; y < w.height; ++y)
    for (int x = 0; x < w.width; ++x) {
      if (insideBy(polygon, x, y, 0.01)) {
        EXPECT_EQ(s.fb().pixel(x, y)[0], 1) << x << ", " << y;
      }
      if (!insideBy(polygon, x, y, -0.75)) {
        EXPECT_EQ(s.fb().pixel(x, y)[0], 0) << "outside the clipped part: " << x << ", " << y;
      }
      drawn += s.fb().pixel(x, y)[0];
    }
  EXPECT_GT(drawn, 100u);
}

TEST(Rasterizer, ATriangleOutsideTheViewVolumeDrawsNothing) {
  Scene s(32, 32);
  s.draw(Primitive::Triangles, {1.5f, 0, 0, 1, 3, 0, 0, 1, 2, 1, 0, 1}, counting());          // right of x = w
  s.draw(Primitive::Triangles, {-0.5f, 0, -2, 1, 0.5f, 0, -2, 1, 0, 0.5f, -3, 1}, counting()); // in front of near
  s.draw(Primitive::Triangles, {-0.5f, 0, 0, -1, 0.5f, 0, 0, -1, 0, 0.5f, 0, -1}, counting()); // behind the eye
  EXPECT_EQ(s.count(0), 32u * 32u);
}

TEST(Rasterizer, VaryingsArePerspectiveCorrect) {
  // A triangle whose corners have w = 1, 4 and 2 and values 0, 1 and 0:
  // at a pixel with screen barycentrics b, the value is
  // (b1 / 4) / (b0 / 1 + b1 / 4 + b2 / 2), not the affine b1.
  const Window w{64, 64};
  const float ws[3] = {1, 4, 2};
  const float xy[3][2] = {{4, 4}, {60, 8}, {10, 60}};
  std::vector<float> clip;
  for (int i = 0; i < 3; ++i)
    clip.insert(clip.end(), {(xy[i][0] / 32 - 1) * ws[i], (xy[i][1] / 32 - 1) * ws[i], 0, ws[i]});
  Scene s(w.width, w.height, kValueFs);
  s.draw(Primitive::Triangles, clip, RenderState{}, {0, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1});
  const int px = 30, py = 20;
  const double cx = px + 0.5, cy = py + 0.5;
  auto edge = [&](int i, int j) {
    return (xy[j][0] - xy[i][0]) * (cy - xy[i][1]) - (xy[j][1] - xy[i][1]) * (cx - xy[i][0]);
  };
  const double area = (xy[1][0] - xy[0][0]) * (xy[2][1] - xy[0][1]) - (xy[2][0] - xy[0][0]) * (xy[1][1] - xy[0][1]);
  const double b[3] = {edge(1, 2) / area, edge(2, 0) / area, edge(0, 1) / area};
  const double correct = (b[1] / ws[1]) / (b[0] / ws[0] + b[1] / ws[1] + b[2] / ws[2]);
  ASSERT_GT(std::fabs(correct - b[1]) * 255, 20) << "the test point must tell the two apart";
  EXPECT_NEAR(s.fb().pixel(px, py)[0], correct * 255, 1.0);
}

// A texture whose level l is all (l / 8) and a quad drawn with texture
// coordinates changing `texelsPerPixel` texels a pixel: dFdx and the level
// of detail they give pick level log2(texelsPerPixel), on every backend.
TEST(Rasterizer, DerivativesChooseTheMipLevelOnEveryBackend) {
  const char* vs = "attribute vec4 a_position;\nattribute vec4 a_value;\nvarying vec2 v_uv;\n"
                   "void main() { gl_Position = a_position; v_uv = a_value.xy; }\n";
  const char* fs = "#extension GL_OES_standard_derivatives : enable\nprecision highp float;\nuniform sampler2D s;\n"
                   "varying vec2 v_uv;\nvoid main() {\n  gl_FragColor = vec4(texture2D(s, v_uv).r, dFdx(v_uv.x) * 64.0,"
                   " fwidth(v_uv.y) * 64.0, 1.0);\n}\n";
  const Window w{32, 32};
  size_t ran = 0;
  for (const std::string& backend : lanevm::backendNames()) {
    const lvm_context_desc desc{1, backend.c_str()};
    lvm_context* probe = nullptr;
    if (lvm_context_create(&desc, &probe) == LVM_ERROR_UNSUPPORTED) continue;  // this CPU lacks it
    lvm_context_destroy(probe);
    ++ran;
    for (float texelsPerPixel : {1.0f, 2.0f, 4.0f, 8.0f}) {
      Scene s(w.width, w.height, fs, vs, 1, backend.c_str());
      lanevm::Texture tex(s.context(), LVM_TEXTURE_2D);
      for (uint32_t level = 0, size = 64; size >= 1; ++level, size /= 2) {
        const std::vector<uint8_t> texels(size * size * 4, uint8_t(level * 32));
        tex.image(LVM_FACE_2D, level, LVM_RGBA8, size, size, texels.data(), texels.size());
      }
      tex.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST_MIPMAP_NEAREST);
      tex.parameter(LVM_TEXTURE_MAG_FILTER, LVM_NEAREST);
      s.state().bindTexture(0, tex);
      // 32 pixels across; coordinates 0 .. 32 * texelsPerPixel / 64.
      const float top = 32 * texelsPerPixel / 64;
      s.draw(Primitive::TriangleStrip, w.clip({0, 0, 32, 0, 0, 32, 32, 32}), RenderState{},
             {0, 0, 0, 0, top, 0, 0, 0, 0, top, 0, 0, top, top, 0, 0});
      const int level = int(std::log2(texelsPerPixel));
      EXPECT_EQ(s.fb().pixel(16, 16)[0], level * 32) << backend << ", " << texelsPerPixel << " texels a pixel";
      EXPECT_NEAR(s.fb().pixel(16, 16)[1], std::min(255.0, double(texelsPerPixel) * 255), 1) << backend << ": dFdx";
      EXPECT_NEAR(s.fb().pixel(16, 16)[2], std::min(255.0, double(texelsPerPixel) * 255), 1) << backend << ": fwidth";
    }
  }
  EXPECT_GE(ran, 2u) << "the scalar reference and at least one SIMD backend";
}

// The rasterizer binds GLSL ES 3.00's other texture targets through the
// API as it binds 2D ones: a 2D array's layer 1 (red 255), a 3D texture's
// slice 1 (green 128), a shadow comparison that passes (0.5 <= 0.75: blue
// 255) and a usampler's int (51), in every fragment of a full-screen quad.
TEST(Rasterizer, ArrayVolumeShadowAndIntegerTexturesBindThroughTheApi) {
  const char* vs = "#version 300 es\nin vec4 a_position;\nin vec4 a_value;\nout vec2 v_uv;\n"
                   "void main() { gl_Position = a_position; v_uv = a_value.xy; }\n";
  const char* fs = "#version 300 es\nprecision highp float;\nuniform highp sampler2DArray layers;\n"
                   "uniform highp sampler3D volume;\nuniform highp sampler2DShadow shadow;\nuniform highp usampler2D counts;\n"
                   "in vec2 v_uv;\nout vec4 color;\nvoid main() {\n"
                   "  color = vec4(texture(layers, vec3(v_uv, 1.0)).r, texture(volume, vec3(v_uv, 0.75)).g,\n"
                   "               texture(shadow, vec3(v_uv, 0.5)), float(texture(counts, v_uv).r) / 255.0);\n}\n";
  const Window w{8, 8};
  Scene s(w.width, w.height, fs, vs);
  lanevm::Texture layers(s.context(), LVM_TEXTURE_2D_ARRAY), volume(s.context(), LVM_TEXTURE_3D),
      shadow(s.context(), LVM_TEXTURE_2D), counts(s.context(), LVM_TEXTURE_2D);
  const uint8_t layerTexels[8] = {0, 0, 0, 255, 255, 0, 0, 255}, sliceTexels[8] = {0, 0, 0, 255, 0, 128, 0, 255};
  layers.image3D(0, LVM_RGBA8, 1, 1, 2, layerTexels, sizeof layerTexels);
  volume.image3D(0, LVM_RGBA8, 1, 1, 2, sliceTexels, sizeof sliceTexels);
  const float depth = 0.75f;
  shadow.image(LVM_FACE_2D, 0, LVM_DEPTH_COMPONENT32F, 1, 1, &depth, sizeof depth);
  shadow.parameter(LVM_TEXTURE_COMPARE_MODE, LVM_COMPARE_REF_TO_TEXTURE);
  const uint8_t count = 51;
  counts.image(LVM_FACE_2D, 0, LVM_R8UI, 1, 1, &count, 1);
  const char* names[] = {"layers", "volume", "shadow", "counts"};
  lanevm::Texture* textures[] = {&layers, &volume, &shadow, &counts};
  for (uint32_t unit = 0; unit < 4; ++unit) {
    textures[unit]->parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST);
    textures[unit]->parameter(LVM_TEXTURE_MAG_FILTER, LVM_NEAREST);
    s.state().sampler(names[unit], unit);
    s.state().bindTexture(unit, *textures[unit]);
  }
  s.draw(Primitive::TriangleStrip, w.clip({0, 0, 8, 0, 0, 8, 8, 8}), RenderState{},
         {0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 1, 1, 0, 0});
  for (int y = 0; y < w.height; ++y)
    for (int x = 0; x < w.width; ++x) {
      const auto p = s.fb().pixel(x, y);
      ASSERT_EQ((std::array<int, 4>{p[0], p[1], p[2], p[3]}), (std::array<int, 4>{255, 128, 255, 51})) << x << ", " << y;
    }
}

TEST(Rasterizer, PointsCoverTheirSquareAndGiveThePointCoordinate) {
  const Window w{32, 32};
  const char* fs = "precision highp float;\nvoid main() { gl_FragColor = vec4(1.0 / 255.0, gl_PointCoord, 1.0); }\n";
  Scene s(w.width, w.height, fs);
  // A 1-pixel point at the centre of pixel (10, 7), a 4-pixel point centred on the corner (20, 20).
  s.draw(Primitive::Points, w.clip({10.5f, 7.5f, 20, 20}), counting(), {0, 0, 0, 1, 0, 0, 0, 4});
  EXPECT_EQ(s.count(1), 1u + 16u);
  EXPECT_EQ(s.fb().pixel(10, 7)[0], 1);
  for (int y = 18; y < 22; ++y)
    for (int x = 18; x < 22; ++x) EXPECT_EQ(s.fb().pixel(x, y)[0], 1) << x << ", " << y;
  // gl_PointCoord: s grows to the right, t downwards; pixel (18, 21) is the top left: (0.125, 0.125).
  EXPECT_NEAR(s.fb().pixel(18, 21)[1], 0.125 * 255, 1);
  EXPECT_NEAR(s.fb().pixel(18, 21)[2], 0.125 * 255, 1);
  EXPECT_NEAR(s.fb().pixel(21, 18)[1], 0.875 * 255, 1);
  EXPECT_NEAR(s.fb().pixel(21, 18)[2], 0.875 * 255, 1);
}

TEST(Rasterizer, LinesCoverOnePixelAColumnOrRow) {
  const Window w{32, 32};
  Scene s(w.width, w.height);
  // A horizontal line through row 5 from x = 2 to 12, a vertical one
  // through column 20 from y = 10 to 25, a diagonal.
  s.draw(Primitive::Lines, w.clip({2, 5.5f, 12, 5.5f, 20.5f, 10, 20.5f, 25, 3, 14, 13, 24}), counting());
  for (int x = 0; x < 32; ++x) EXPECT_EQ(s.fb().pixel(x, 5)[0], x >= 2 && x < 12 ? 1 : 0) << x;
  for (int y = 0; y < 32; ++y) EXPECT_EQ(s.fb().pixel(20, y)[0], y >= 10 && y < 25 ? 1 : 0) << y;
  for (int x = 3; x < 13; ++x) {
    int inColumn = 0;
    for (int y = 12; y < 26; ++y) inColumn += s.fb().pixel(x, y)[0];
    EXPECT_EQ(inColumn, 1) << "the x-major diagonal, column " << x;
  }
  EXPECT_EQ(s.count(1), 10u + 15u + 10u);
}

TEST(Rasterizer, ScissorStencilColorMaskAndBackFaceCulling) {
  const Window w{16, 16};
  const std::vector<float> square = w.clip({0, 0, 16, 0, 16, 16, 0, 0, 16, 16, 0, 16});
  Scene s(w.width, w.height, kValueFs);
  RenderState r;
  r.scissorTest = true;
  r.scissor = {4, 4, 8, 8};
  r.stencilTest = true;
  r.stencilFunc = raster::CompareFunc::Always;
  r.stencilRef = 7;
  r.depthPass = raster::StencilOp::Replace;
  r.colorMask[1] = false;
  s.draw(Primitive::Triangles, square, r, std::vector<float>(24, 0.6f));
  EXPECT_EQ(s.fb().pixel(3, 3)[0], 0);
  EXPECT_EQ(s.fb().pixel(4, 4)[0], 153);
  EXPECT_EQ(s.fb().pixel(4, 4)[1], 0) << "green is masked";
  EXPECT_EQ(s.fb().stencil(11, 11), 7);
  EXPECT_EQ(s.fb().stencil(12, 12), 0);
  // Only where the stencil is 7, and clockwise (back) faces culled.
  RenderState second;
  second.stencilTest = true;
  second.stencilFunc = raster::CompareFunc::Equal;
  second.stencilRef = 7;
  second.cull = true;
  s.draw(Primitive::Triangles, square, second, std::vector<float>(24, 1.0f));
  EXPECT_EQ(s.fb().pixel(8, 8)[0], 255);
  EXPECT_EQ(s.fb().pixel(2, 2)[0], 0);
  const std::vector<float> clockwise = w.clip({0, 0, 16, 16, 16, 0});
  s.draw(Primitive::Triangles, clockwise, second, std::vector<float>(12, 0.2f));
  EXPECT_EQ(s.fb().pixel(10, 8)[0], 255) << "a back face was drawn";
}

TEST(Rasterizer, TheSameBitsOnOneThreadAndOnTwo) {
  const Window w{256, 256};
  std::vector<float> xy, values;
  for (int i = 0; i < 60; ++i) {
    const float a = float(i) * 0.37f;
    xy.insert(xy.end(), {128 + 120 * std::cos(a), 128 + 120 * std::sin(a), 128 + 60 * std::cos(a * 3), 128 + 60 * std::sin(a * 2),
                         128 + 90 * std::sin(a), 128 + 90 * std::cos(a * 5)});
    for (int v = 0; v < 3; ++v) values.insert(values.end(), {float(i % 7) / 7, float(v) / 3, 0.5f, 1});
  }
  RenderState r;
  r.blend = true;
  r.srcRgb = raster::BlendFactor::SrcAlpha;
  r.dstRgb = raster::BlendFactor::OneMinusSrcAlpha;
  Scene one(w.width, w.height, kValueFs, kPositionVs, 1), two(w.width, w.height, kValueFs, kPositionVs, 2);
  one.draw(Primitive::Triangles, w.clip(xy), r, values);
  two.draw(Primitive::Triangles, w.clip(xy), r, values);
  EXPECT_EQ(one.fb().colors(), two.fb().colors());
  EXPECT_GT(one.count(0), 0u);
}

TEST(Rasterizer, FragmentBuiltInsAndOutputs) {
  const char* vs = "#version 300 es\nin vec4 a_position;\nin vec4 a_value;\nout vec4 v_value;\n"
                   "void main() { gl_Position = a_position; v_value = a_value; }\n";
  const char* fs = "#version 300 es\nprecision highp float;\nin vec4 v_value;\nout vec4 o_color;\nvoid main() {\n"
                   "  if (gl_FragCoord.x < 4.0) discard;\n"
                   "  o_color = vec4(gl_FrontFacing ? 1.0 : 0.5, gl_FragCoord.x / 255.0, gl_FragCoord.y / 255.0, 1.0);\n}\n";
  const Window w{16, 16};
  Scene s(w.width, w.height, fs, vs);
  s.draw(Primitive::Triangles, w.clip({0, 0, 8, 0, 8, 16, 16, 0, 8.5f, 0, 16, 16}), RenderState{});  // front, then back
  EXPECT_EQ(s.fb().pixel(2, 2)[3], 0) << "discarded";
  EXPECT_EQ(s.fb().pixel(6, 3)[0], 255) << "front-facing";
  EXPECT_EQ(s.fb().pixel(6, 3)[1], 7) << "gl_FragCoord.x is 6.5";
  EXPECT_EQ(s.fb().pixel(6, 3)[2], 4) << "gl_FragCoord.y is 3.5";
  EXPECT_EQ(s.fb().pixel(15, 8)[0], 128) << "back-facing";

  Scene data(w.width, w.height, "precision mediump float;\nvoid main() { gl_FragData[0] = vec4(0.0, 1.0, 0.0, 1.0); }\n");
  data.draw(Primitive::Triangles, w.clip({0, 0, 16, 0, 0, 16}), RenderState{});
  EXPECT_EQ(data.fb().pixel(2, 2)[1], 255) << "gl_FragData[0]";
}

// Strips, fans, loops and indexed draws cover what the same primitives
// listed one by one cover.
TEST(Rasterizer, EveryModeIsItsPrimitivesInOrder) {
  const Window w{48, 48};
  const std::vector<float> v = {4, 4, 40, 6, 8, 30, 44, 36, 20, 44};
  auto at = [&](std::initializer_list<int> order) {
    std::vector<float> xy;
    for (int i : order) xy.insert(xy.end(), {v[2 * i], v[2 * i + 1]});
    return w.clip(xy);
  };
  auto same = [&](Primitive mode, std::initializer_list<int> listed, Primitive as, const std::vector<uint16_t>& indices = {}) {
    Scene a(w.width, w.height), b(w.width, w.height);
    a.draw(mode, indices.empty() ? at({0, 1, 2, 3, 4}) : at({0, 1, 2, 3, 4}), counting(), {}, indices);
    b.draw(as, at(listed), counting());
    EXPECT_EQ(a.fb().colors(), b.fb().colors()) << "mode " << int(mode);
    EXPECT_GT(a.count(1), 0u);
  };
  same(Primitive::TriangleStrip, {0, 1, 2, 2, 1, 3, 2, 3, 4}, Primitive::Triangles);
  same(Primitive::TriangleFan, {0, 1, 2, 0, 2, 3, 0, 3, 4}, Primitive::Triangles);
  same(Primitive::LineStrip, {0, 1, 1, 2, 2, 3, 3, 4}, Primitive::Lines);
  same(Primitive::LineLoop, {0, 1, 1, 2, 2, 3, 3, 4, 4, 0}, Primitive::Lines);
  same(Primitive::Triangles, {4, 3, 1, 0, 2, 1}, Primitive::Triangles, {4, 3, 1, 0, 2, 1});
  same(Primitive::Points, {3, 3, 0}, Primitive::Points, {3, 3, 0});
}

// Positions no clipping can make sense of, and a viewport far larger than
// GL allows: nothing crashes, nothing outside the view is drawn, and the
// finite triangle beside them still is.
TEST(Rasterizer, HostilePositionsAndViewports) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  Scene s(16, 16);
  const std::vector<float> hostile = {nan, 0, 0, 1, 0.5f, 0, 0, 1, 0, 0.5f, 0, 1,          // a NaN corner
                                      -inf, -1, 0, 1, inf, -1, 0, 1, 0, inf, 0, 1,        // infinities
                                      0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0,                 // w = 0
                                      -1e30f, -1e30f, 0, 1, 1e30f, -1e30f, 0, 1, 0, 1e30f, 0, 1,
                                      -1, -1, 0, 1, 1, -1, 0, 1, -1, 1, 0, 1};            // fine: the lower left half
  s.draw(Primitive::Triangles, hostile, counting());
  for (int y = 0; y < 7; ++y)  // the fine triangle's inside, whatever the 1e30 one's cut corners give
    for (int x = 0; x + y < 14; ++x) EXPECT_GE(s.fb().pixel(x, y)[0], 1) << x << ", " << y;
  s.draw(Primitive::Points, {nan, nan, 0, 1, 0, 0, nan, 1}, counting(), {0, 0, 0, 1e30f, 0, 0, 0, nan});
  s.draw(Primitive::Lines, {nan, 0, 0, 1, 1, 1, 0, 1}, counting());
  RenderState huge = counting();
  huge.viewport = {-2000000000, -2000000000, 2000000000, 2000000000};
  s.draw(Primitive::Triangles, {-1, -1, 0, 1, 1, -1, 0, 1, 0, 1, 0, 1}, huge);
  SUCCEED();
}

// The depth test before shading: a square behind one already drawn shades
// no fragment at all, and gives the picture and depth buffer, bit for bit,
// of the late test that a shader which may discard must take.
TEST(Rasterizer, TheEarlyDepthTestShadesOnlyWhatIsSeen) {
  const Window w{64, 64};
  auto square = [&](float z) {
    std::vector<float> p = w.clip({0, 0, 64, 0, 64, 64, 0, 0, 64, 64, 0, 64});
    for (size_t i = 2; i < p.size(); i += 4) p[i] = z;
    return p;
  };
  const char* discards = "precision highp float;\nvarying vec4 v_value;\n"
                         "void main() { if (v_value.x > 2.0) discard; gl_FragColor = v_value; }\n";
  Scene early(w.width, w.height, kValueFs), late(w.width, w.height, discards);
  RenderState r;
  r.depthTest = true;
  std::vector<float> sloped = square(0.0f);
  for (size_t i = 0; i < sloped.size(); i += 4) sloped[i + 2] = sloped[i] * 0.5f;  // depth varies across
  for (Scene* s : {&early, &late}) {
    s->draw(Primitive::Triangles, sloped, r, std::vector<float>(24, 0.2f));
    s->renderer().resetStats();
    s->draw(Primitive::Triangles, square(0.9f), r, std::vector<float>(24, 0.8f));  // behind all of it
  }
  EXPECT_EQ(early.renderer().stats().fragments, 0u) << "every fragment failed before shading";
  EXPECT_EQ(late.renderer().stats().fragments, 64u * 64u) << "a shader that may discard is shaded first";
  EXPECT_EQ(early.fb().colors(), late.fb().colors());
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) ASSERT_EQ(early.fb().depth(x, y), late.fb().depth(x, y)) << x << ", " << y;
  EXPECT_EQ(early.fb().pixel(10, 10)[0], 51);
}

// A flat input takes the value of its primitive's provoking vertex, the
// last (GL ES 3.0 2.18): for strip triangle i vertex i + 2, for a fan's
// vertex i + 2 too, for a line its second vertex.
TEST(Rasterizer, FlatInputsTakeTheProvokingVertex) {
  const char* vs = "#version 300 es\nin vec4 a_position;\nin vec4 a_value;\nflat out vec4 v_flat;\nflat out int v_id;\n"
                   "void main() { gl_Position = a_position; v_flat = a_value; v_id = gl_VertexID; }\n";
  const char* fs = "#version 300 es\nprecision highp float;\nflat in vec4 v_flat;\nflat in int v_id;\nout vec4 o;\n"
                   "void main() { o = vec4(v_flat.rgb, float(v_id) / 255.0); }\n";
  const Window w{32, 32};
  Scene s(w.width, w.height, fs, vs);
  // A strip of two triangles: (0, 1, 2) over the left, (1, 3, 2) over the right.
  const std::vector<float> values = {0.2f, 0, 0, 1, 0.4f, 0, 0, 1, 0.6f, 0, 0, 1, 0.8f, 0, 0, 1};
  s.draw(Primitive::TriangleStrip, w.clip({0, 0, 32, 0, 0, 32, 32, 32}), RenderState{}, values);
  EXPECT_EQ(s.fb().pixel(4, 4)[0], 153) << "triangle 0's provoking vertex is 2";
  EXPECT_EQ(s.fb().pixel(4, 4)[3], 2);
  EXPECT_EQ(s.fb().pixel(28, 28)[0], 204) << "triangle 1's is 3";
  EXPECT_EQ(s.fb().pixel(28, 28)[3], 3);
  Scene line(w.width, w.height, fs, vs);
  line.draw(Primitive::Lines, w.clip({2, 5.5f, 30, 5.5f}), RenderState{}, {0.2f, 0, 0, 1, 0.4f, 0, 0, 1});
  EXPECT_EQ(line.fb().pixel(3, 5)[0], 102) << "a line's provoking vertex is its second";
}

// glPolygonOffset: a triangle's depth moves by factor times its steepest
// depth slope plus units of the depth buffer's resolution at its depth
// (2^(e - 24) for a float whose exponent is e); lines and points do not move.
TEST(Rasterizer, PolygonOffsetMovesTrianglesBySlopeAndUnits) {
  const Window w{64, 64};
  std::vector<float> p = w.clip({0, 0, 64, 0, 0, 64});
  // window depth 0.5 to 0.75 across x: a slope of 0.25 / 64 a pixel
  p[2] = 0.0f;
  p[6] = 0.5f;
  p[10] = 0.0f;
  RenderState r;
  r.depthTest = true;
  r.depthFunc = raster::CompareFunc::Always;
  Scene plain(w.width, w.height, kValueFs), moved(w.width, w.height, kValueFs);
  plain.draw(Primitive::Triangles, p, r);
  r.polygonOffsetFill = true;
  r.polygonOffsetFactor = 2.0f;
  r.polygonOffsetUnits = 3.0f;
  moved.draw(Primitive::Triangles, p, r);
  const double slope = 0.25 / 64, unit = std::ldexp(1.0, -24);  // the largest depth, 0.75, has exponent 0
  for (const auto& [x, y] : {std::pair{5, 5}, std::pair{30, 10}, std::pair{10, 40}})
    EXPECT_NEAR(double(moved.fb().depth(x, y)) - double(plain.fb().depth(x, y)), 2 * slope + 3 * unit, 1e-7) << x;
  Scene lines(w.width, w.height, kValueFs);
  lines.draw(Primitive::Lines, w.clip({2, 5.5f, 60, 5.5f}), r);
  EXPECT_EQ(lines.fb().depth(10, 5), 0.5f) << "the offset is GL_POLYGON_OFFSET_FILL's: triangles only";
}

// Points up to kMaxPointSize pixels across, and no further.
TEST(Rasterizer, WidePointsReachTheLimitAndStopThere) {
  const int size = int(raster::kMaxPointSize) + 64;
  const Window w{size, size};
  Scene s(w.width, w.height);
  s.draw(Primitive::Points, w.clip({float(size / 2), float(size / 2)}), counting(), {0, 0, 0, 4 * raster::kMaxPointSize});
  EXPECT_EQ(s.count(1), size_t(raster::kMaxPointSize) * size_t(raster::kMaxPointSize));
  EXPECT_EQ(s.fb().pixel(size / 2 - 512, size / 2 - 512)[0], 1);
  EXPECT_EQ(s.fb().pixel(size / 2 - 513, size / 2)[0], 0);
  Scene small(16, 16);
  small.draw(Primitive::Points, Window{16, 16}.clip({8, 8}), counting(), {0, 0, 0, 0.25f});
  EXPECT_EQ(small.count(1), 1u) << "a point is at least a pixel";
}

// Draw buffers: each output at its layout location, an array's elements at
// the next ones; gl_FragColor into buffer 0 alone.
TEST(Rasterizer, ColourOutputsGoToTheirDrawBuffers) {
  const char* vs = "#version 300 es\nin vec4 a_position;\nvoid main() { gl_Position = a_position; }\n";
  const char* fs = R"(#version 300 es
precision highp float;
layout(location = 2) out vec4 last;
layout(location = 0) out vec4 pair[2];
void main() { pair[0] = vec4(0.2, 0.0, 0.0, 1.0); pair[1] = vec4(0.4, 0.0, 0.0, 1.0); last = vec4(0.6, 0.0, 0.0, 1.0); }
)";
  const Window w{16, 16};
  const std::vector<float> square = w.clip({0, 0, 16, 0, 16, 16, 0, 0, 16, 16, 0, 16});
  RenderState blended;  // blending and masks apply to every buffer
  blended.blend = true;
  blended.srcRgb = blended.dstRgb = blended.srcAlpha = blended.dstAlpha = raster::BlendFactor::One;
  Scene s(w.width, w.height, fs, vs, 1, nullptr, 3);
  s.draw(Primitive::Triangles, square, RenderState{});
  s.draw(Primitive::Triangles, square, blended);
  const int twice[3] = {102, 204, 255};  // 0.2, 0.4 and 0.6 added to themselves
  for (int b = 0; b < 3; ++b) EXPECT_EQ(s.fb().pixel(5, 5, b)[0], twice[b]) << "buffer " << b;
  Scene one(w.width, w.height, kValueFs, kPositionVs, 1, nullptr, 2);
  one.draw(Primitive::Triangles, square, RenderState{}, std::vector<float>(24, 0.6f));
  EXPECT_EQ(one.fb().pixel(5, 5, 0)[0], 153);
  EXPECT_EQ(one.fb().pixel(5, 5, 1)[0], 0) << "gl_FragColor draws into buffer 0 alone";
}

// Renderer::clear is the clear of every tile, done by the first draw that
// touches it or by finish(): the same bits as the framebuffer's own clear,
// on one thread and on two, and a draw into another framebuffer finishes it.
TEST(Rasterizer, ADeferredClearIsTheSameAsAnImmediateOne) {
  const Window w{200, 150};  // tiles on the edges are partial
  const float color[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  std::vector<float> xy;
  for (int i = 0; i < 20; ++i) xy.insert(xy.end(), {float(10 * i), 5, float(10 * i + 30), 40, float(10 * i), 70});
  RenderState r;
  r.depthTest = true;
  for (uint32_t threads : {1u, 2u}) {
    Scene immediate(w.width, w.height, kValueFs, kPositionVs, threads), deferred(w.width, w.height, kValueFs, kPositionVs, threads);
    immediate.fb().clear(color, 0.75f, 5);
    immediate.draw(Primitive::Triangles, w.clip(xy), r, std::vector<float>(xy.size() * 2, 0.9f));
    deferred.renderer().clear(deferred.fb(), color, 0.75f, 5);
    deferred.draw(Primitive::Triangles, w.clip(xy), r, std::vector<float>(xy.size() * 2, 0.9f));
    deferred.renderer().finish();
    EXPECT_EQ(immediate.fb().colors(), deferred.fb().colors()) << threads;
    for (int y = 0; y < w.height; ++y)
      for (int x = 0; x < w.width; ++x) {
        ASSERT_EQ(immediate.fb().depth(x, y), deferred.fb().depth(x, y)) << x << ", " << y;
        ASSERT_EQ(immediate.fb().stencil(x, y), deferred.fb().stencil(x, y)) << x << ", " << y;
      }
    EXPECT_EQ(deferred.fb().pixel(199, 149)[2], 191) << "an untouched tile is cleared by finish()";
  }
  Scene s(w.width, w.height, kValueFs);
  s.renderer().clear(s.fb(), color);
  Framebuffer other(8, 8);
  s.draw(Primitive::Triangles, Window{8, 8}.clip({0, 0, 8, 0, 0, 8}), RenderState{}, {}, {}, &other);
  EXPECT_EQ(s.fb().pixel(100, 100)[1], 128) << "drawing elsewhere finished the clear";
}

TEST(Rasterizer, AProgramWithoutAFragmentShaderIsRefused) {
  lanevm::Context context(1);
  lanevm::Program program(context, lanevm::Shader::glsl(kPositionVs));
  lanevm::State state(program);
  raster::Renderer renderer(context);
  Framebuffer fb(8, 8);
  EXPECT_THROW(renderer.draw(state, program, RenderState{}, {Primitive::Triangles, 0, 3, nullptr}, fb), lanevm::Error);
}

}  // namespace
