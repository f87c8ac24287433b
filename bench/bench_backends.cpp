// Vertices per second for every seed shader on every backend, at 4,096 and
// 1,000,000 vertices, through the public API (one interleaved vertex buffer
// in, one interleaved output buffer out), one thread; beside them the
// hand-written native versions (bench/Native.h) on the same two buffers.
// Also the fixed-function pipeline without the preshader.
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

// The draws, made once per shader, size, backend and flags.
bench::ApiDraw* draw(const std::string& shader, size_t count, const std::string& backend, uint32_t flags = 0) {
  static std::map<std::tuple<std::string, size_t, std::string, uint32_t>, std::unique_ptr<bench::ApiDraw>> cache;
  auto key = std::make_tuple(shader, count, backend, flags);
  auto it = cache.find(key);
  if (it == cache.end())
    it = cache.emplace(key, bench::prepareDraw(bench::makeScene(shader, count), backend.c_str(), 1, flags)).first;
  return it->second.get();
}

void runShader(benchmark::State& state, std::string shader, std::string backend, uint32_t flags) {
  bench::ApiDraw* d = draw(shader, size_t(state.range(0)), backend, flags);
  if (!d) return state.SkipWithError("this CPU lacks the backend");
  bench::runDraws(state, *d);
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

void runNative(benchmark::State& state, const Native* native, bool avx2) {
  const size_t count = size_t(state.range(0));
  bench::ApiDraw* d = draw(native->shader, count, "");  // the best backend: the check
  if (avx2 && d->context->backend() != "avx2" && d->context->backend() != "avx512")
    return state.SkipWithError("this CPU lacks AVX2");
  const bench::Scene scene = bench::makeScene(native->shader, count);
  std::vector<size_t> inputs, outputs;
  for (const char* name : native->inputs) inputs.push_back(d->inputOffset.at(name));
  for (const char* name : native->outputs) outputs.push_back(d->outputOffset.at(name));
  std::vector<float> out(d->outputs.size());
  const bench::Rows rows{d->vertices.data(), d->vertexFloats, inputs.data(), out.data(), d->outputFloats,
                         outputs.data(), count};
  const Kernel body = native->bind(scene, avx2);
  // The baseline must compute what the shader computes: checked against the VM once.
  d->state->draw(LVM_STAGE_VERTEX, 0, count);
  body(rows);
  for (size_t v = 0; v < count; ++v)
    for (size_t k = 0; k < outputs.size(); ++k)
      for (size_t c = 0; c < 3; ++c) {
        const size_t at = v * d->outputFloats + outputs[k] + c;
        if (!(std::fabs(out[at] - d->outputs[at]) <= 1e-4f * (1.0f + std::fabs(d->outputs[at]))))
          return state.SkipWithError("the native version disagrees with the VM");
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
  auto add = [](const std::string& name, const std::string& shader, const char* backend, uint32_t flags, size_t count) {
    benchmark::RegisterBenchmark(name.c_str(), runShader, shader, backend, flags)
        ->Arg(int64_t(count))->Unit(benchmark::kMicrosecond);
  };
  for (const std::string& shader : bench::seedVertexShaders())
    for (size_t count : kSizes) {
      for (const char* b : {"scalar", "sse4", "avx2", "avx512"}) add(shader + "/" + b, shader, b, 0, count);
      for (const Native& n : kNatives)
        if (n.shader == shader) {
          benchmark::RegisterBenchmark((shader + "/native-scalar").c_str(), runNative, &n, false)
              ->Arg(int64_t(count))->Unit(benchmark::kMicrosecond);
          benchmark::RegisterBenchmark((shader + "/native-avx2").c_str(), runNative, &n, true)
              ->Arg(int64_t(count))->Unit(benchmark::kMicrosecond);
        }
    }
  add("fixed_function.vert/avx2-no-preshader", "fixed_function.vert", "avx2", LVM_PROGRAM_NO_PRESHADER, 4096);
}

const int kRegistered = [] {
  registerAll();
  return 0;
}();

}  // namespace
