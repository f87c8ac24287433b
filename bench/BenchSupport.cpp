#include "bench/BenchSupport.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace lanevm::bench {

namespace {

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "benchmark scene: %s\n", what.c_str());
  std::exit(1);
}

}  // namespace

std::string readSample(const std::string& name) {
  std::ifstream in(std::string(LANEVM_SOURCE_DIR) + "/samples/shaders/" + name);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::unique_ptr<ApiDraw> prepareDraw(const Scene& scene, const char* backend, uint32_t threads, uint32_t flags) {
  auto d = std::make_unique<ApiDraw>();
  try {
    d->context.emplace(threads, backend);
  } catch (const Error&) {
    return nullptr;  // this CPU lacks the backend
  }
  try {
    const bool fragment = scene.shader.size() > 5 && scene.shader.substr(scene.shader.size() - 5) == ".frag";
    if (fragment) fail(scene.shader + ": the scenes are vertex shaders");
    const std::string source = scene.source.empty() ? readSample(scene.shader) : scene.source;
    d->program.emplace(*d->context, Shader::glsl(source, scene.shader), Shader(), LVM_MODE_AUTO, flags);
    d->state.emplace(*d->program);
    for (const auto& u : scene.uniforms) {
      if (d->program->uniformLocation(u.name.c_str()) < 0) fail(scene.shader + " has no active uniform " + u.name);
      d->state->set(u.name.c_str(), u.values.data(), u.values.size());
    }
    d->count = scene.count;
    for (const auto& a : scene.attributes) {
      d->inputOffset[a.name] = d->vertexFloats;
      d->vertexFloats += size_t(a.components);
    }
    d->vertices.resize(d->count * d->vertexFloats);
    for (const auto& a : scene.attributes)
      for (size_t v = 0; v < d->count; ++v)
        for (int c = 0; c < a.components; ++c)
          d->vertices[v * d->vertexFloats + d->inputOffset[a.name] + size_t(c)] = a.data[v * size_t(a.components) + size_t(c)];
    for (const auto& a : scene.attributes)
      d->state->input(LVM_STAGE_VERTEX, a.name.c_str(), d->vertices.data(), d->vertices.size() * 4,
                      {a.components, LVM_COMPONENT_FLOAT, false, d->vertexFloats * 4, d->inputOffset[a.name] * 4});
    for (const auto& o : d->program->outputs(LVM_STAGE_VERTEX)) {
      d->outputOffset[o.name] = d->outputFloats;
      d->outputFloats += lvm_type_components(o.type) * (o.array_size ? o.array_size : 1);
    }
    d->outputs.resize(d->count * d->outputFloats);
    for (const auto& o : d->program->outputs(LVM_STAGE_VERTEX))
      d->state->output(LVM_STAGE_VERTEX, o.name, d->outputs.data() + d->outputOffset[o.name], d->outputFloats * 4,
                       d->outputs.size() * 4 - d->outputOffset[o.name] * 4);
  } catch (const Error& e) {
    fail(scene.shader + ": " + e.what());
  }
  return d;
}

const std::vector<double>& sceneUniform(const Scene& scene, const std::string& name) {
  for (const auto& u : scene.uniforms)
    if (u.name == name) return u.values;
  fail(scene.shader + " sets no uniform " + name);
}

void describeMachine() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line, model = "unknown x86-64", flags;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0 && model == "unknown x86-64") model = line.substr(line.find(':') + 2);
    if (line.rfind("flags", 0) == 0 && flags.empty()) flags = line.substr(line.find(':') + 1) + " ";
  }
  // The flags the backends are chosen by.
  std::string vector;
  for (const char* f : {"sse4_1", "avx2", "fma", "avx512f", "avx512dq"})
    if (flags.find(std::string(" ") + f + " ") != std::string::npos) vector += (vector.empty() ? "" : " ") + std::string(f);
  benchmark::AddCustomContext("cpu_model", model);
  benchmark::AddCustomContext("cpu_features", vector.empty() ? "no SSE4.1" : vector);
}

void runDraws(benchmark::State& state, ApiDraw& d) {
  for (auto _ : state) {
    d.state->draw(LVM_STAGE_VERTEX, 0, d.count);
    benchmark::DoNotOptimize(d.outputs.data());
  }
  state.counters["vertices/s"] =
      benchmark::Counter(double(d.count) * double(state.iterations()), benchmark::Counter::kIsRate);
}

void runFragmentDraws(benchmark::State& state, FragmentDraw& d, bool planes) {
  for (auto _ : state) {
    if (planes) d.drawPlanes();
    else d.drawRows();
    benchmark::DoNotOptimize(d.rgba.data());
  }
  state.counters["fragments/s"] = benchmark::Counter(double(d.quads.size() * 4) * double(state.iterations()),
                                                     benchmark::Counter::kIsRate);
}

}  // namespace lanevm::bench
