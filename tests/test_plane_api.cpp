// The fragment path as an embedder writing a rasterizer uses it, through
// the public API: primitives as planes, quads with coverage, outputs as
// RGBA8 or words, coverage back after discards; state clones, the calling
// thread and the context's lent pool; and every misuse refused before
// anything runs. Values are worked out here from the documented formulas.
#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <mutex>
#include <set>

#include "lanevm/lanevm.hpp"

namespace lanevm::test {
namespace {

constexpr lvm_stage F = LVM_STAGE_FRAGMENT;

const char* const kVertex = R"(#version 300 es
in vec4 a_position;
out vec4 v_color;
flat out ivec2 v_id;
void main() { v_color = a_position; v_id = ivec2(1); gl_Position = a_position; }
)";

const char* const kFragment = R"(#version 300 es
precision highp float;
in vec4 v_color;
flat in ivec2 v_id;
layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_extra;
void main() {
  if (v_color.a < 0.0) discard;
  o_color = v_color;
  o_extra = vec4(gl_FragCoord.xy, float(v_id.x * 10 + v_id.y), gl_FrontFacing ? 1.0 : 0.0);
}
)";

struct Pair {
  Context context{1, "scalar"};
  Program program{context, Shader::glsl(kVertex), Shader::glsl(kFragment)};
};

// A primitive whose colour is (x / 100, y / 100, 0.5, 1 - x / 10) over a
// 1/w plane of 2: so a plane of colour / w is twice each, and v_id (3, 4).
struct Primitive {
  std::vector<lvm_plane> planes;
  lvm_primitive primitive{};
  Primitive(const Program& program, int frontFacing) {
    planes.resize(lvm_fragment_plane_count(program.get()));
    int32_t color = -1, id = -1;
    for (const auto& in : program.inputs(F)) {
      if (std::string(in.name) == "v_color") color = in.plane;
      if (std::string(in.name) == "v_id") id = in.plane;
    }
    // Origin (0, 0): each plane is its value at (0, 0) and its slopes.
    planes[size_t(color) + 0] = {0.0f, 2.0f / 100, 0.0f};
    planes[size_t(color) + 1] = {0.0f, 0.0f, 2.0f / 100};
    planes[size_t(color) + 2] = {1.0f, 0.0f, 0.0f};
    planes[size_t(color) + 3] = {2.0f, -2.0f / 10, 0.0f};
    planes[size_t(id) + 0].a0 = std::bit_cast<float>(3);
    planes[size_t(id) + 1].a0 = std::bit_cast<float>(4);
    primitive.inv_w = {2.0f, 0.0f, 0.0f};
    primitive.z = {0.25f, 0.0f, 0.0f};
    primitive.planes = planes.data();
    primitive.front_facing = frontFacing;
  }
};

uint8_t unorm8(float v) { return uint8_t(std::floor(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f)); }

TEST(PlaneApi, InputsAreDescribedByTheirPlanes) {
  Pair s;
  const auto inputs = s.program.inputs(F);
  ASSERT_EQ(lvm_fragment_plane_count(s.program.get()), 6u);
  for (const auto& in : inputs) {
    const std::string name = in.name;
    if (name == "v_color") {
      EXPECT_EQ(in.interpolation, LVM_INTERPOLATION_SMOOTH);
    } else if (name == "v_id") {
      EXPECT_EQ(in.interpolation, LVM_INTERPOLATION_FLAT);
    }
    if (name.rfind("gl_", 0) == 0) {
      EXPECT_EQ(in.plane, -1) << name;
    } else {
      EXPECT_GE(in.plane, 0) << name;
    }
  }
  for (const auto& out : s.program.outputs(LVM_STAGE_VERTEX)) EXPECT_EQ(out.plane, -1);
}

// Two primitives' quads, partly covered, one lane discarding: covered lanes
// are written (as RGBA8 and as words), helpers and discards are not, and the
// coverage that comes back is less the discard.
TEST(PlaneApi, QuadsAreShadedFromPlanesIntoTheCallersLayout) {
  Pair s;
  State state(s.program);
  Primitive front(s.program, 1), back(s.program, 0);
  // Alpha is (2 - 0.2 x) / 2 = 1 - x / 10: negative, so discarded, past x = 10.
  const lvm_primitive primitives[2] = {front.primitive, back.primitive};
  const lvm_quad quads[3] = {{2, 4, 0, 0xf}, {12, 0, 1, 0x5}, {6, 8, 0, 0x8}};
  std::vector<uint32_t> rgba(12, 0xdeadbeef);
  std::vector<float> extra(12 * 4, -99.0f);
  std::vector<uint8_t> coverage(3, 0xee);
  state.outputRgba8(F, "o_color", rgba.data(), 0, 0, rgba.size() * 4);
  state.output(F, "o_extra", extra.data(), 0, extra.size() * 4);
  state.drawQuads(primitives, 2, quads, 3, coverage.data());
  for (size_t q = 0; q < 3; ++q) {
    uint8_t kept = 0;
    for (uint32_t l = 0; l < 4; ++l) {
      const size_t i = 4 * q + l;
      const float x = float(quads[q].x + int32_t(l & 1)) + 0.5f, y = float(quads[q].y + int32_t(l >> 1)) + 0.5f;
      const float alpha = (2.0f + (-2.0f / 10) * x) / 2.0f;
      const bool covered = (quads[q].coverage >> l) & 1, discarded = alpha < 0.0f;
      if (!covered || discarded) {
        EXPECT_EQ(rgba[i], 0xdeadbeef) << i;
        EXPECT_EQ(extra[4 * i], -99.0f) << i;
        continue;
      }
      kept |= uint8_t(1u << l);
      const float r = ((2.0f / 100) * x) / 2.0f, g = ((2.0f / 100) * y) / 2.0f;
      const uint32_t want = uint32_t(unorm8(r)) | uint32_t(unorm8(g)) << 8 | uint32_t(unorm8(0.5f)) << 16 |
                            uint32_t(unorm8(alpha)) << 24;
      EXPECT_EQ(rgba[i], want) << i;
      EXPECT_EQ(extra[4 * i + 0], x);
      EXPECT_EQ(extra[4 * i + 1], y);
      EXPECT_EQ(extra[4 * i + 2], 34.0f);
      EXPECT_EQ(extra[4 * i + 3], quads[q].primitive == 0 ? 1.0f : 0.0f);
    }
    EXPECT_EQ(coverage[q], kept) << q;
  }
  EXPECT_EQ(coverage[1], 0) << "x >= 12 discards";
  EXPECT_EQ(coverage[0], 0xf);
}

// What the plane path refuses, each before anything is written.
TEST(PlaneApi, MisuseIsRefusedBeforeAnythingRuns) {
  Pair s;
  State state(s.program);
  Primitive prim(s.program, 1);
  std::vector<uint32_t> rgba(8, 0xdeadbeef);
  state.outputRgba8(F, "o_color", rgba.data(), 0, 0, rgba.size() * 4);
  auto fails = [&](const lvm_primitive* p, size_t n, std::vector<lvm_quad> quads, lvm_status status, const char* text) {
    const lvm_status got = lvm_draw_quads(state.get(), p, n, quads.data(), quads.size(), nullptr);
    EXPECT_EQ(got, status) << lvm_last_error();
    EXPECT_NE(std::string(lvm_last_error()).find(text), std::string::npos) << lvm_last_error();
    for (uint32_t w : rgba) EXPECT_EQ(w, 0xdeadbeef);
  };
  fails(&prim.primitive, 1, {{0, 0, 1, 0xf}}, LVM_ERROR_OUT_OF_RANGE, "names primitive 1 of 1");
  fails(&prim.primitive, 1, {{0, 0, 0, 0x10}}, LVM_ERROR_OUT_OF_RANGE, "coverage 16");
  fails(&prim.primitive, 1, {{1 << 24, 0, 0, 1}}, LVM_ERROR_OUT_OF_RANGE, "2^24");
  fails(&prim.primitive, 1, {{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}}, LVM_ERROR_OUT_OF_RANGE, "past the buffer's 32");
  fails(nullptr, 0, {{0, 0, 0, 1}}, LVM_ERROR_INVALID_ARGUMENT, "the primitives are NULL");
  lvm_primitive noPlanes = prim.primitive;
  noPlanes.planes = nullptr;
  fails(&noPlanes, 1, {{0, 0, 0, 1}}, LVM_ERROR_INVALID_ARGUMENT, "the planes are NULL");
  EXPECT_EQ(lvm_draw_quads(state.get(), &prim.primitive, 1, nullptr, 1, nullptr), LVM_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lvm_draw_quads(state.get(), &prim.primitive, 1, nullptr, 0, nullptr), LVM_OK) << "no quads, nothing to do";
  EXPECT_EQ(lvm_output_rgba8(state.get(), F, 0, rgba.data(), 3, 0, 32), LVM_ERROR_OUT_OF_RANGE);
  // A vertex-only program has no fragment stage to draw.
  Program vertexOnly(s.context, Shader::glsl(kVertex));
  State vs(vertexOnly);
  EXPECT_EQ(lvm_draw_quads(vs.get(), &prim.primitive, 1, nullptr, 0, nullptr), LVM_ERROR_INVALID_OPERATION);
  EXPECT_EQ(lvm_fragment_plane_count(nullptr), 0u);
  EXPECT_EQ(lvm_state_set_threading(state.get(), lvm_threading(7)), LVM_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lvm_state_clone(nullptr, nullptr), LVM_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lvm_context_parallel_for(s.context.get(), 3, nullptr, nullptr), LVM_ERROR_INVALID_ARGUMENT);
}

// Draw buffers: outputs at their declared locations, an array's elements
// as RGBA8 planes (element_stride apart) or side by side; the location
// survives a .lvm file; elements that would overlap are refused.
TEST(PlaneApi, ArrayOutputsGoToTheirDrawBuffers) {
  Context context(1, "scalar");
  const char* vertex = "#version 300 es\nin vec4 a;\nvoid main() { gl_Position = a; }\n";
  const char* fragment = R"(#version 300 es
precision highp float;
layout(location = 1) out vec4 o[2];
layout(location = 0) out vec4 p;
void main() { o[0] = vec4(1.0, 0.0, 0.0, 1.0); o[1] = vec4(0.0, 1.0, 0.0, 0.5); p = vec4(gl_FragCoord.xy / 8.0, 0.0, 1.0); }
)";
  Program glsl(context, Shader::glsl(vertex), Shader::glsl(fragment));
  const std::vector<uint8_t> file = glsl.lvmFile(F);
  Program fromFile(context, Shader::glsl(vertex), Shader::lvm(file.data(), file.size()));
  for (const Program* program : {&glsl, &fromFile}) {
    const auto outputs = program->outputs(F);
    ASSERT_EQ(outputs.size(), 2u);
    for (const auto& o : outputs) EXPECT_EQ(o.layout_location, std::string(o.name) == "o" ? 1 : 0) << o.name;
  }
  const int32_t o = glsl.outputLocation(F, "o");
  State state(glsl);
  lvm_primitive prim{};
  prim.inv_w = {1, 0, 0};
  const std::vector<lvm_quad> quads = {{0, 0, 0, 0xf}, {2, 0, 0, 0x9}};
  // Planes: element e of quad q's lane l at word e * 8 + 4q + l.
  std::vector<uint32_t> planes(16, 0xdeadbeef);
  state.outputRgba8(F, o, planes.data(), 0, 8 * 4, planes.size() * 4);
  state.drawQuads(&prim, 1, quads.data(), quads.size(), nullptr);
  const uint32_t red = 0xff0000ffu, green = 0x8000ff00u;  // bytes r, g, b, a as little-endian words
  for (uint32_t q = 0; q < 2; ++q)
    for (uint32_t l = 0; l < 4; ++l) {
      const bool written = (quads[q].coverage >> l) & 1;
      EXPECT_EQ(planes[4 * q + l], written ? red : 0xdeadbeef) << q << ", " << l;
      EXPECT_EQ(planes[8 + 4 * q + l], written ? green : 0xdeadbeef) << q << ", " << l;
    }
  // Side by side: two words an invocation.
  std::vector<uint32_t> pairs(16, 0);
  state.outputRgba8(F, o, pairs.data(), 8, 0, pairs.size() * 4);
  state.drawQuads(&prim, 1, quads.data(), 1, nullptr);
  for (uint32_t l = 0; l < 4; ++l) {
    EXPECT_EQ(pairs[2 * l], red);
    EXPECT_EQ(pairs[2 * l + 1], green);
  }
  // Elements 4 bytes apart and invocations 4 apart write each word twice.
  std::vector<uint32_t> small(64, 0);
  EXPECT_EQ(lvm_output_rgba8(state.get(), F, uint32_t(o), small.data(), 4, 4, small.size() * 4), LVM_OK);
  EXPECT_EQ(lvm_draw_quads(state.get(), &prim, 1, quads.data(), 2, nullptr), LVM_ERROR_OUT_OF_RANGE);
  EXPECT_NE(std::string(lvm_last_error()).find("overlap"), std::string::npos) << lvm_last_error();
  for (uint32_t w : small) EXPECT_EQ(w, 0u);
  EXPECT_EQ(lvm_output_rgba8(state.get(), F, uint32_t(o), small.data(), 4, 2, small.size() * 4), LVM_ERROR_OUT_OF_RANGE);
}

// What a rasterizer schedules by: a shader that may discard cannot have its
// depth test first, one that writes gl_FragDepth neither, and one that takes
// derivatives (dFdx, or a fragment texture lookup's implicit level of
// detail) needs its quads' helper lanes.
TEST(PlaneApi, StageFlagsSayWhatTheShaderDoes) {
  Context context(1, "scalar");
  const char* vertex = "void main() { gl_Position = vec4(0.0); }";
  auto flags = [&](const char* body, const char* declarations = "") {
    const std::string fragment = std::string(declarations) + "precision mediump float;\nvarying vec2 v;\n" +
                                 "void main() {\n" + body + "\n}\n";
    const std::string vs = std::string("varying vec2 v;\n") + vertex;
    Program program(context, Shader::glsl(vs), Shader::glsl(fragment));
    EXPECT_EQ(program.stageFlags(LVM_STAGE_VERTEX), 0u) << body;
    return program.stageFlags(F);
  };
  EXPECT_EQ(flags("gl_FragColor = vec4(v, 0.0, 1.0);"), 0u);
  EXPECT_EQ(flags("if (v.x > 0.5) discard; gl_FragColor = vec4(1.0);"), uint32_t(LVM_STAGE_DISCARDS));
  EXPECT_EQ(flags("gl_FragColor = vec4(dFdx(v.x));", "#extension GL_OES_standard_derivatives : enable\n"),
            uint32_t(LVM_STAGE_TAKES_DERIVATIVES));
  EXPECT_EQ(flags("gl_FragColor = texture2D(s, v);", "uniform lowp sampler2D s;\n"),
            uint32_t(LVM_STAGE_TAKES_DERIVATIVES));
  EXPECT_EQ(flags("gl_FragColor = vec4(1.0); gl_FragDepthEXT = v.x;", "#extension GL_EXT_frag_depth : enable\n"),
            uint32_t(LVM_STAGE_WRITES_DEPTH));
  // A program without a fragment stage has no fragment flags; no program is an error.
  Program vertexOnly(context, Shader::glsl(vertex));
  EXPECT_EQ(vertexOnly.stageFlags(F), 0u);
  EXPECT_EQ(lvm_program_stage_flags(nullptr, F), 0u);
  EXPECT_NE(std::string(lvm_last_error()).find("program"), std::string::npos) << lvm_last_error();
}

// An embedder's workers: the context's pool lent through parallelFor, a
// clone of the state for each thread drawing on its own thread, and the
// same bits as one state drawing everything.
TEST(PlaneApi, ClonesDrawOnTheLentPoolWithTheSameBits) {
  Context context(3);
  Program program(context, Shader::glsl(kVertex), Shader::glsl(kFragment));
  Primitive prim(program, 1);
  constexpr size_t kTiles = 24, kQuadsPerTile = 64;
  std::vector<lvm_quad> quads;
  for (size_t t = 0; t < kTiles; ++t)
    for (size_t q = 0; q < kQuadsPerTile; ++q) quads.push_back({int32_t(2 * q), int32_t(2 * t), 0, uint32_t((q + t) % 16)});
  State reference(program);
  std::vector<uint32_t> want(quads.size() * 4, 0);
  reference.outputRgba8(F, "o_color", want.data(), 0, 0, want.size() * 4);
  reference.drawQuads(&prim.primitive, 1, quads.data(), quads.size());

  std::vector<State> clones;
  for (uint32_t t = 0; t < context.threads(); ++t) {
    clones.push_back(reference.clone());
    clones.back().threading(LVM_THREADING_CALLER);
  }
  std::vector<uint32_t> got(quads.size() * 4, 0);
  std::vector<std::atomic<int>> ran(kTiles);
  std::set<uint32_t> threads;
  std::mutex mutex;
  context.parallelFor(kTiles, [&](size_t tile, uint32_t thread) {
    ASSERT_LT(thread, context.threads());
    {
      std::lock_guard<std::mutex> lock(mutex);
      threads.insert(thread);
    }
    ++ran[tile];
    State& mine = clones[thread];
    uint32_t* out = got.data() + tile * kQuadsPerTile * 4;
    mine.outputRgba8(F, "o_color", out, 0, 0, kQuadsPerTile * 16);
    mine.drawQuads(&prim.primitive, 1, quads.data() + tile * kQuadsPerTile, kQuadsPerTile);
  });
  for (const auto& r : ran) EXPECT_EQ(r.load(), 1);
  EXPECT_EQ(got, want);
  EXPECT_GE(threads.size(), 1u);
  // The clone kept the reference's binding until it was given its own: the
  // reference's buffer holds what it drew, untouched by the clones.
  std::vector<uint32_t> again(quads.size() * 4, 0);
  reference.outputRgba8(F, "o_color", again.data(), 0, 0, again.size() * 4);
  reference.drawQuads(&prim.primitive, 1, quads.data(), quads.size());
  EXPECT_EQ(again, want);
}

}  // namespace
}  // namespace lanevm::test
