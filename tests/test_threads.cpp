// Compiling and running from several threads at once, as an embedder with a
// job system would: every result must equal the one-thread result. Run under
// ThreadSanitizer by `make sanitize-thread` (CI).
#include <gtest/gtest.h>

#include <thread>

#include "TestUtil.h"
#include "lanevm/lanevm.hpp"
#include "vm/Backend.h"

namespace lanevm::test {
namespace {

std::vector<uint32_t> compileAndRun(const std::string& sample, vm::Backend backend) {
  auto shader = compile(readSample(sample));
  if (!shader.ok()) return {};
  const vm::VerifiedCode& program = *shader.program;
  const vm::StageCode& p = program.program();
  std::vector<uint32_t> uniforms(p.layout.uniforms, 0x3f000000u), inputs(64 * p.layout.inputs, 0x3e800000u);
  std::vector<uint32_t> outputs(64 * p.layout.outputs);
  vm::DrawState draw;
  draw.uniforms = uniforms.data();
  if (!vm::run(backend, program, draw, inputs.data(), outputs.data(), nullptr, 64).ok) return {};
  return outputs;
}

TEST(Threads, CompileAndRunOnSeveralThreadsAtOnce) {
  const char* samples[] = {"spot_light.vert", "skinning.vert", "fixed_function.vert", "cube_map_texgen.vert"};
  std::vector<std::vector<uint32_t>> expected;
  for (const char* s : samples) expected.push_back(compileAndRun(s, vm::Backend::Scalar));
  std::vector<std::vector<uint32_t>> got(8);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&, t] { got[t] = compileAndRun(samples[t % 4], t % 2 ? vm::bestBackend() : vm::Backend::Scalar); });
  for (auto& t : threads) t.join();
  for (size_t t = 0; t < got.size(); ++t) {
    ASSERT_FALSE(got[t].empty()) << samples[t % 4];
    EXPECT_EQ(got[t], expected[t % 4]) << samples[t % 4] << " on thread " << t;
  }
}

// Through the API: one context (its compile cache and its pool of two
// threads) and one program shared by four threads, each with its own state
// and uniforms, each draw split across the pool. Every thread's result
// equals the same draw on a one-thread context.
TEST(Threads, ASharedContextAndProgramDrawFromSeveralThreads) {
  const std::string source = readSample("directional_light.vert");
  constexpr size_t kCount = 5000;  // above the size a draw runs inline
  std::vector<float> position(kCount * 4), normal(kCount * 3);
  for (size_t i = 0; i < position.size(); ++i) position[i] = float(i % 97) * 0.01f - 0.4f;
  for (size_t i = 0; i < normal.size(); ++i) normal[i] = float(i % 89) * 0.02f - 0.8f;
  auto draw = [&](Context& context, float light, const Program* shared) {
    std::optional<Program> own;
    if (!shared) own.emplace(context, Shader::glsl(source));  // from the cache after the first
    const Program& program = shared ? *shared : *own;
    State state(program);
    state.set("u_mvp_matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, light, 1});
    state.set("u_normal_matrix", {1, 0, 0, 0, 1, 0, 0, 0, 1});
    state.set("light.direction", {light, 1, 0.5});
    state.set("light.halfplane", {0, light, 1});
    state.set("light.diffuse_color", {1, 0.5, light, 1});
    state.set("light.specular_color", {0.5, 1, light, 1});
    state.set("material.specular_exponent", {light * 8});
    state.set("material.diffuse_color", {0.5, 0.5, 1, 1});
    state.set("material.specular_color", {1, 1, 0.5, 1});
    state.input(LVM_STAGE_VERTEX, "a_position", position.data(), position.size() * 4);
    state.input(LVM_STAGE_VERTEX, "a_normal", normal.data(), normal.size() * 4, {3});
    std::vector<float> color(kCount * 4), clip(kCount * 4);
    state.output(LVM_STAGE_VERTEX, "v_color", color.data(), 0, color.size() * 4);
    state.output(LVM_STAGE_VERTEX, "gl_Position", clip.data(), 0, clip.size() * 4);
    state.draw(LVM_STAGE_VERTEX, 0, kCount);
    color.insert(color.end(), clip.begin(), clip.end());
    return color;
  };
  Context one(1);
  std::vector<std::vector<float>> expected;
  for (int t = 0; t < 4; ++t) expected.push_back(draw(one, 0.25f * float(t + 1), nullptr));
  ASSERT_NE(expected[0], expected[1]);  // the uniforms matter
  Context pool(2);
  const Program shared(pool, Shader::glsl(source));
  std::vector<std::vector<float>> got(8);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < got.size(); ++t)
    threads.emplace_back([&, t] { got[t] = draw(pool, 0.25f * float(t % 4 + 1), t % 2 ? &shared : nullptr); });
  for (auto& t : threads) t.join();
  for (size_t t = 0; t < got.size(); ++t) EXPECT_EQ(got[t], expected[t % 4]) << "thread " << t;
}

// An embedder's workers on the lent pool: each task shades its tile's quads
// with its thread's clone, on that thread, and some tasks draw vertices
// through the pool from inside the task (a job nested in a job runs on the
// task's own thread); meanwhile another thread of the application draws
// with a state of its own. The same bits as one thread drawing it all.
TEST(Threads, ClonesShadeTilesOnTheLentPool) {
  const char* vs = "attribute vec4 a;\nvarying vec4 v;\nvoid main() { v = a * 2.0; gl_Position = a; }\n";
  const char* fs = "#extension GL_OES_standard_derivatives : enable\nprecision mediump float;\nvarying vec4 v;\n"
                   "void main() { gl_FragColor = vec4(fract(v.x * 7.0 + gl_FragCoord.x * 0.01), v.y, dFdx(v.x), 1.0); }\n";
  Context context(2);
  Program program(context, Shader::glsl(vs), Shader::glsl(fs));
  std::vector<lvm_plane> planes = {{0.1f, 0.01f, 0.002f}, {0.3f, -0.001f, 0.004f}, {0, 0, 0}, {1, 0, 0}};
  lvm_primitive prim{};
  prim.inv_w = {1.0f, 0.001f, 0.0f};
  prim.planes = planes.data();
  constexpr size_t kTiles = 16, kQuads = 256;
  std::vector<lvm_quad> quads;
  for (size_t q = 0; q < kTiles * kQuads; ++q) quads.push_back({int32_t(2 * (q % 64)), int32_t(2 * (q / 64)), 0, 0xf});
  State reference(program);
  std::vector<uint32_t> want(quads.size() * 4);
  reference.outputRgba8(LVM_STAGE_FRAGMENT, "gl_FragColor", want.data(), 0, 0, want.size() * 4);
  reference.drawQuads(&prim, 1, quads.data(), quads.size());

  std::vector<State> workers;
  for (uint32_t t = 0; t < context.threads(); ++t) {
    workers.push_back(reference.clone());
    workers.back().threading(LVM_THREADING_CALLER);
  }
  std::vector<float> positions(4 * 2048, 0.5f);
  std::vector<std::vector<float>> clips(kTiles, std::vector<float>(4 * 2048));
  std::vector<uint32_t> got(quads.size() * 4);
  std::thread other([&] {  // an application thread with its own state, at the same time
    State mine(program);
    std::vector<float> clip(4 * 2048);
    mine.input(LVM_STAGE_VERTEX, "a", positions.data(), positions.size() * 4);
    mine.output(LVM_STAGE_VERTEX, "gl_Position", clip.data(), 0, clip.size() * 4);
    for (int k = 0; k < 8; ++k) mine.draw(LVM_STAGE_VERTEX, 0, 2048);
    EXPECT_EQ(clip[4 * 2047], 0.5f);
  });
  context.parallelFor(kTiles, [&](size_t tile, uint32_t thread) {
    State& w = workers[thread];
    w.outputRgba8(LVM_STAGE_FRAGMENT, "gl_FragColor", got.data() + tile * kQuads * 4, 0, 0, kQuads * 16);
    w.drawQuads(&prim, 1, quads.data() + tile * kQuads, kQuads);
    if (tile % 4 == 0) {
      State nested(program);  // threading: the pool, from inside a task
      nested.input(LVM_STAGE_VERTEX, "a", positions.data(), positions.size() * 4);
      nested.output(LVM_STAGE_VERTEX, "gl_Position", clips[tile].data(), 0, clips[tile].size() * 4);
      nested.draw(LVM_STAGE_VERTEX, 0, 2048);
    }
  });
  other.join();
  EXPECT_EQ(got, want);
  for (size_t tile = 0; tile < kTiles; tile += 4) EXPECT_EQ(clips[tile][4 * 2047 + 1], 0.5f) << tile;
}

}  // namespace
}  // namespace lanevm::test
