// Compiling and running from several threads at once, as an embedder with a
// job system would: every result must equal the one-thread result. Run under
// ThreadSanitizer by `make sanitize-thread` (CI).
#include <gtest/gtest.h>

#include <thread>

#include "TestUtil.h"
#include "vm/Backend.h"

namespace lanevm::test {
namespace {

std::vector<uint32_t> compileAndRun(const std::string& sample, vm::Backend backend) {
  auto shader = compile(readSample(sample));
  if (!shader.ok()) return {};
  std::string error;
  std::optional<vm::VerifiedProgram> program = shader.program;
  const vm::Program& p = program->program();
  std::vector<uint32_t> uniforms(p.layout.uniforms, 0x3f000000u), inputs(64 * p.layout.inputs, 0x3e800000u);
  std::vector<uint32_t> outputs(64 * p.layout.outputs);
  vm::DrawState draw;
  draw.uniforms = uniforms.data();
  if (!vm::run(backend, *program, draw, inputs.data(), outputs.data(), nullptr, 64).ok) return {};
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

}  // namespace
}  // namespace lanevm::test
