// Vertices per second for each backend on the seed's transform and spot
// light shaders, through vm::run (AoS inputs in, AoS outputs out), one
// thread; computed-goto dispatch against a plain switch; the preshader on
// the fixed-function pipeline.
#include <bit>
#include <map>
#include <optional>
#include <random>
#include <tuple>

#include "bench/BenchSupport.h"

namespace {

using namespace lanevm;
using bench::readSample;

struct Fixture {
  std::optional<vm::VerifiedProgram> program;
  std::vector<uint32_t> uniforms, inputs;
};

// Random floats in [-1, 1] everywhere; lights and materials get sensible
// values only through chance, which is fine for timing straight-line code.
Fixture& fixture(const std::string& shader, size_t count, bool preshader) {
  static std::map<std::tuple<std::string, size_t, bool>, Fixture> cache;
  Fixture& f = cache[{shader, count, preshader}];
  if (f.program) return f;
  compiler::CompileOptions options;
  options.fileName = shader;
  options.preshader = preshader;
  f.program = bench::compileProgram(readSample(shader), options);
  const vm::Program& p = f.program->program();
  // Separate streams, so that two builds of one shader (with and without the
  // preshader: more uniform registers) run on the same uniforms and vertices.
  std::mt19937 uniformGen(1), inputGen(2);
  std::uniform_real_distribution<float> d(-1, 1);
  f.uniforms.resize(p.layout.uniforms);
  for (auto& u : f.uniforms) u = std::bit_cast<uint32_t>(d(uniformGen));
  f.inputs.resize(count * p.layout.inputs);
  for (auto& i : f.inputs) i = std::bit_cast<uint32_t>(d(inputGen));
  return f;
}

void runShader(benchmark::State& state, const char* shader, vm::Backend backend, bool threaded, bool preshader) {
  const size_t count = size_t(state.range(0));
  Fixture& f = fixture(shader, count, preshader);
  bench::runDraws(state, backend, *f.program, f.uniforms, f.inputs, count, threaded);
}

// Every backend on transform and spot light; on AVX2 also the switch
// dispatch, and the fixed-function pipeline with and without the preshader.
void registerAll() {
  auto add = [](const std::string& name, const char* shader, vm::Backend b, bool threaded, bool preshader) {
    benchmark::RegisterBenchmark(name.c_str(), runShader, shader, b, threaded, preshader)
        ->Arg(4096)->Unit(benchmark::kMicrosecond);
  };
  for (const char* shader : {"transform.vert", "spot_light.vert"})
    for (vm::Backend b : vm::kAllBackends) {
      const std::string name = std::string(shader) + "/" + vm::backendName(b);
      add(name, shader, b, true, true);
      if (b == vm::Backend::Avx2) add(name + "/switch", shader, b, false, true);
    }
  add("fixed_function.vert/avx2", "fixed_function.vert", vm::Backend::Avx2, true, true);
  add("fixed_function.vert/avx2/no-preshader", "fixed_function.vert", vm::Backend::Avx2, true, false);
}

}  // namespace

const int kRegistered = (registerAll(), 0);
