// Vertices per second for each backend on the seed's transform and spot
// light shaders, through vm::run (AoS inputs in, AoS outputs out), one
// thread; computed-goto dispatch against a plain switch; the preshader on
// the fixed-function pipeline.
#include <bit>
#include <cmath>
#include <cstring>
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

#include "bench/Native.h"

namespace {

// The hand-written transform shader on the same AoS buffers as the VM's.
void runNative(benchmark::State& state, bool avx2) {
  if (avx2 && !vm::cpuSupports(vm::Backend::Avx2)) {
    state.SkipWithError("this CPU lacks AVX2");
    return;
  }
  const size_t count = size_t(state.range(0));
  Fixture& f = fixture("transform.vert", count, true);
  const vm::Program& p = f.program->program();
  float mvp[16];
  for (const auto& b : p.uniforms)
    if (b.name == "u_mvp_matrix") std::memcpy(mvp, f.uniforms.data() + b.first, sizeof mvp);
  std::vector<float> out(count * 8);
  const float* in = reinterpret_cast<const float*>(f.inputs.data());
  // The baseline must compute what the shader computes: checked against the VM once.
  std::vector<uint32_t> vmOut(count * 8);
  vm::DrawState draw;
  draw.uniforms = f.uniforms.data();
  vm::run(vm::Backend::Scalar, *f.program, draw, f.inputs.data(), vmOut.data(), nullptr, count);
  (avx2 ? lanevm::bench::transformAvx2 : lanevm::bench::transformScalar)(mvp, in, out.data(), count);
  for (size_t i = 0; i < out.size(); ++i)
    if (std::fabs(out[i] - std::bit_cast<float>(vmOut[i])) > 1e-5f * (1.0f + std::fabs(out[i]))) {
      state.SkipWithError("the native transform disagrees with the VM");
      return;
    }
  for (auto _ : state) {
    (avx2 ? lanevm::bench::transformAvx2 : lanevm::bench::transformScalar)(mvp, in, out.data(), count);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["vertices/s"] =
      benchmark::Counter(double(count) * double(state.iterations()), benchmark::Counter::kIsRate);
}

const int kNativeRegistered = [] {
  benchmark::RegisterBenchmark("transform.vert/native-scalar", runNative, false)->Arg(4096)->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("transform.vert/native-avx2", runNative, true)->Arg(4096)->Unit(benchmark::kMicrosecond);
  return 0;
}();

}  // namespace
