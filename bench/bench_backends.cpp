// Vertices per second for every seed shader on every backend, at 4,096 and
// 1,000,000 vertices, through vm::run (AoS inputs in, AoS outputs out), one
// thread; beside them the hand-written native versions (bench/Native.h) on
// the same rows. On AVX2 also computed-goto dispatch against a plain
// switch, and the fixed-function pipeline without the preshader.
#include <bit>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <tuple>

#include "bench/BenchSupport.h"
#include "bench/Native.h"

namespace {

using namespace lanevm;

constexpr size_t kSizes[] = {4096, 1000000};

const bench::VmDraw& draw(const std::string& shader, size_t count, bool preshader) {
  static std::map<std::tuple<std::string, size_t, bool>, bench::VmDraw> cache;
  auto key = std::make_tuple(shader, count, preshader);
  auto it = cache.find(key);
  if (it == cache.end()) {
    compiler::CompileOptions options;
    options.preshader = preshader;
    it = cache.emplace(key, bench::prepareDraw(bench::makeScene(shader, count), options)).first;
  }
  return it->second;
}

void runShader(benchmark::State& state, std::string shader, vm::Backend backend, bool threaded, bool preshader) {
  const size_t count = size_t(state.range(0));
  const bench::VmDraw& d = draw(shader, count, preshader);
  bench::runDraws(state, backend, *d.program, d.uniforms, d.inputs, count, threaded);
}

// A native version: its rows where the VM's are; `bind` reads its uniforms
// from the scene once, before timing, and returns the kernel to time.
using Kernel = std::function<void(const bench::Rows&)>;
struct Native {
  const char* shader;
  std::vector<const char*> inputs, outputs;
  Kernel (*bind)(const bench::Scene&, bool avx2);
};

template <class Uniforms>
Kernel bindKernel(Uniforms u, bool avx2, void (*scalar)(const Uniforms&, const bench::Rows&),
                  void (*vector)(const Uniforms&, const bench::Rows&)) {
  return [u, f = avx2 ? vector : scalar](const bench::Rows& r) { f(u, r); };
}

void copyUniform(const bench::Scene& s, const char* name, float* to, size_t n) {
  const std::vector<double>& v = bench::sceneUniform(s, name);
  for (size_t i = 0; i < n && i < v.size(); ++i) to[i] = float(v[i]);
}

bench::TransformUniforms transformUniforms(const bench::Scene& s) {
  bench::TransformUniforms u;
  copyUniform(s, "u_mvp_matrix", u.mvp, 16);
  return u;
}

// The light's and the material's colours multiplied once, as hand-written code would.
bench::DirectionalLightUniforms directionalUniforms(const bench::Scene& s) {
  bench::DirectionalLightUniforms u;
  copyUniform(s, "u_mvp_matrix", u.mvp, 16);
  copyUniform(s, "u_normal_matrix", u.normalMatrix, 9);
  copyUniform(s, "light.direction", u.direction, 3);
  copyUniform(s, "light.halfplane", u.halfplane, 3);
  copyUniform(s, "material.specular_exponent", &u.specularExponent, 1);
  const std::pair<float*, const char*> colors[] = {{u.ambient, "ambient_color"}, {u.diffuse, "diffuse_color"},
                                                   {u.specular, "specular_color"}};
  for (const auto& [to, name] : colors) {
    float light[4], material[4];
    copyUniform(s, (std::string("light.") + name).c_str(), light, 4);
    copyUniform(s, (std::string("material.") + name).c_str(), material, 4);
    for (int c = 0; c < 4; ++c) to[c] = light[c] * material[c];
  }
  return u;
}

bench::SkinningUniforms skinningUniforms(const bench::Scene& s) {
  bench::SkinningUniforms u;
  copyUniform(s, "u_mvp_matrix", u.mvp, 16);
  copyUniform(s, "matrix_palette", u.palette, bench::SkinningUniforms::kBones * 12);
  return u;
}

const Native kNatives[] = {
    {"transform.vert", {"a_position", "a_color"}, {"gl_Position", "v_color"},
     [](const bench::Scene& s, bool avx2) {
       return bindKernel(transformUniforms(s), avx2, bench::transformScalar, bench::transformAvx2);
     }},
    {"directional_light.vert", {"a_position", "a_normal"}, {"gl_Position", "v_color"},
     [](const bench::Scene& s, bool avx2) {
       return bindKernel(directionalUniforms(s), avx2, bench::directionalLightScalar, bench::directionalLightAvx2);
     }},
    {"skinning.vert", {"a_position", "a_normal", "a_matrix_indices", "a_matrix_weights"}, {"gl_Position", "v_normal"},
     [](const bench::Scene& s, bool avx2) {
       return bindKernel(skinningUniforms(s), avx2, bench::skinningScalar, bench::skinningAvx2);
     }},
};

size_t firstRegister(const std::vector<vm::Binding>& list, const char* name) {
  for (const auto& b : list)
    if (b.name == name) return b.first;
  std::fprintf(stderr, "native baseline: the program has no %s\n", name);
  std::exit(1);
}

void runNative(benchmark::State& state, const Native* native, bool avx2) {
  if (avx2 && !vm::cpuSupports(vm::Backend::Avx2)) {
    state.SkipWithError("this CPU lacks AVX2");
    return;
  }
  const size_t count = size_t(state.range(0));
  const bench::Scene scene = bench::makeScene(native->shader, count);
  const bench::VmDraw& d = draw(native->shader, count, true);
  const vm::Program& p = d.program->program();
  std::vector<size_t> inputs, outputs;
  for (const char* name : native->inputs) inputs.push_back(firstRegister(p.inputs, name));
  for (const char* name : native->outputs) outputs.push_back(firstRegister(p.outputs, name));
  std::vector<float> out(count * p.layout.outputs);
  const bench::Rows rows{reinterpret_cast<const float*>(d.inputs.data()), p.layout.inputs, inputs.data(),
                         out.data(), p.layout.outputs, outputs.data(), count};
  const Kernel body = native->bind(scene, avx2);
  // The baseline must compute what the shader computes: checked against the VM once.
  std::vector<uint32_t> vmOut(out.size());
  vm::DrawState state0;
  state0.uniforms = d.uniforms.data();
  vm::run(vm::bestBackend(), *d.program, state0, d.inputs.data(), vmOut.data(), nullptr, count);
  body(rows);
  for (size_t i = 0; i < out.size(); ++i) {
    const float expected = std::bit_cast<float>(vmOut[i]);
    if (!(std::fabs(out[i] - expected) <= 1e-4f * (1.0f + std::fabs(expected)))) {
      state.SkipWithError("the native version disagrees with the VM");
      return;
    }
  }
  for (auto _ : state) {
    body(rows);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["vertices/s"] =
      benchmark::Counter(double(count) * double(state.iterations()), benchmark::Counter::kIsRate);
}

void registerAll() {
  bench::describeMachine();
  auto add = [](const std::string& name, const std::string& shader, vm::Backend b, bool threaded, bool preshader,
                size_t count) {
    benchmark::RegisterBenchmark(name.c_str(), runShader, shader, b, threaded, preshader)
        ->Arg(int64_t(count))->Unit(benchmark::kMicrosecond);
  };
  for (const std::string& shader : bench::seedVertexShaders())
    for (size_t count : kSizes) {
      for (vm::Backend b : vm::kAllBackends) add(shader + "/" + vm::backendName(b), shader, b, true, true, count);
      for (const Native& n : kNatives)
        if (n.shader == shader) {
          benchmark::RegisterBenchmark((shader + "/native-scalar").c_str(), runNative, &n, false)
              ->Arg(int64_t(count))->Unit(benchmark::kMicrosecond);
          benchmark::RegisterBenchmark((shader + "/native-avx2").c_str(), runNative, &n, true)
              ->Arg(int64_t(count))->Unit(benchmark::kMicrosecond);
        }
    }
  for (const char* shader : {"transform.vert", "spot_light.vert"})
    add(std::string(shader) + "/avx2-switch", shader, vm::Backend::Avx2, false, true, 4096);
  add("fixed_function.vert/avx2-no-preshader", "fixed_function.vert", vm::Backend::Avx2, true, false, 4096);
}

const int kRegistered = (registerAll(), 0);

}  // namespace
