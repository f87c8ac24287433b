#include "bench/BenchSupport.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "runtime/ShaderData.h"

namespace lanevm::bench {

std::string readSample(const std::string& name) {
  std::ifstream in(std::string(LANEVM_SOURCE_DIR) + "/samples/shaders/" + name);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

vm::VerifiedProgram compileProgram(const std::string& source, const compiler::CompileOptions& options) {
  const compiler::CompiledShader shader = compiler::compileGlsl(source, options);
  std::string error;
  std::optional<vm::VerifiedProgram> program;
  if (shader.ok()) program = vm::verify(*shader.program, error);
  if (!program) {
    std::fprintf(stderr, "benchmark shader does not compile:\n%s%s\n", compiler::format(shader.diagnostics).c_str(),
                 error.c_str());
    std::exit(1);
  }
  return *program;
}

namespace {

[[noreturn]] void fail(const std::string& what) {
  std::fprintf(stderr, "benchmark scene: %s\n", what.c_str());
  std::exit(1);
}

}  // namespace

VmDraw prepareDraw(const Scene& scene, const compiler::CompileOptions& options) {
  compiler::CompileOptions o = options;
  o.fileName = scene.shader;
  VmDraw d;
  d.program = compileProgram(readSample(scene.shader), o);
  const vm::Program& p = d.program->program();
  std::string error;
  runtime::UniformValues uniforms(p);
  for (const auto& u : scene.uniforms)
    if (!uniforms.set(u.name, u.values, error)) fail(scene.shader + ": " + error);
  runtime::VertexInputs inputs(p, scene.count);
  for (const auto& a : scene.attributes) {
    runtime::AttributeFormat format;
    format.components = a.components;
    if (!inputs.setAttribute(a.name, format, a.data.data(), a.data.size() * sizeof(float), error))
      fail(scene.shader + ": " + error);
  }
  d.uniforms = uniforms.words();
  d.inputs = inputs.words();
  d.count = scene.count;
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

void runDraws(benchmark::State& state, vm::Backend backend, const vm::VerifiedProgram& program,
              const std::vector<uint32_t>& uniforms, const std::vector<uint32_t>& inputs, size_t count,
              bool threaded) {
  if (!vm::cpuSupports(backend)) {
    state.SkipWithError("this CPU lacks the backend");
    return;
  }
  std::vector<uint32_t> outputs(count * program.program().layout.outputs);
  vm::DrawState draw;
  draw.uniforms = uniforms.data();
  for (auto _ : state) {
    const vm::ExecResult r = vm::run(backend, program, draw, inputs.data(), outputs.data(), nullptr, count, threaded);
    benchmark::DoNotOptimize(r.ok);
  }
  state.counters["vertices/s"] =
      benchmark::Counter(double(count) * double(state.iterations()), benchmark::Counter::kIsRate);
}

}  // namespace lanevm::bench
