// The profile behind the targets, which bench/report.py prints beside every
// target a seed shader misses. For each seed vertex shader on AVX2 at 4,096
// vertices:
//   - io/SHADER: the draw's vertex I/O alone, timed. The I/O twin is a
//     shader with the same attributes and outputs and nothing between (each
//     output is the sum of every attribute), drawn through the same
//     interleaved buffers; its time over the shader's bounds the I/O share
//     from above (the twin's own few instructions count as I/O).
//   - profile/SHADER: what the draw ran, from lanevm's profiler: counters
//     "instructions" (the bytecode instructions a batch of 16 ran, on
//     average), "twin_instructions" (the twin's), and "opcode:NAME" for
//     each opcode the draw ran, its share of the instructions run.
//     The demo's fragment scenes too (profile/SHADER.frag, the plane path).
// And for each seed shader's compile, compile-passes/SHADER: counters
// "pass:NAME", each of the three slowest passes' share of the compile
// (compiler::CompiledShader::timings, summed over the iterations).
#include <algorithm>
#include <nlohmann/json.hpp>

#include "bench/BenchSupport.h"
#include "compiler/Compiler.h"

namespace {

using namespace lanevm;

constexpr size_t kVertices = 4096;

// The twin's GLSL, ES 1.00 as the seed shaders are.
std::string ioTwin(const bench::Scene& scene, const std::vector<lvm_variable_info>& outputs) {
  std::string s = "// The I/O twin of " + scene.shader + "\n";
  for (const auto& a : scene.attributes)
    s += "attribute " + std::string(a.components == 1 ? "float" : "vec" + std::to_string(a.components)) + " " + a.name + ";\n";
  for (const auto& o : outputs)
    if (std::string(o.name).rfind("gl_", 0) != 0)
      s += "varying " + std::string(lvm_type_name(o.type)) + " " + o.name +
           (o.array_size ? "[" + std::to_string(o.array_size) + "]" : "") + ";\n";
  s += "void main() {\n  vec4 t = vec4(0.0);\n";
  static const char* const kSwizzle[] = {"", ".x", ".xy", ".xyz", ""};
  for (const auto& a : scene.attributes) s += "  t" + std::string(kSwizzle[a.components]) + " += " + a.name + ";\n";
  for (const auto& o : outputs) {
    const uint32_t n = lvm_type_components(o.type);
    const std::string value = n == 4 ? "t" : "t" + std::string(kSwizzle[n]);
    const uint32_t elements = std::max(o.array_size, 1u);
    for (uint32_t e = 0; e < elements; ++e)
      s += "  " + std::string(o.name) + (o.array_size ? "[" + std::to_string(e) + "]" : "") + " = " + value + ";\n";
  }
  return s + "}\n";
}

struct Twin {
  std::unique_ptr<bench::ApiDraw> shader, twin;
};

Twin& twinOf(const std::string& shader) {
  static std::map<std::string, Twin> twins;
  Twin& t = twins[shader];
  if (!t.shader) {
    bench::Scene scene = bench::makeScene(shader, kVertices);
    t.shader = bench::prepareDraw(scene, "avx2");
    if (!t.shader) return t;
    scene.source = ioTwin(scene, t.shader->program->outputs(LVM_STAGE_VERTEX));
    scene.shader = "io-twin-of-" + shader;
    scene.uniforms.clear();
    t.twin = bench::prepareDraw(scene, "avx2");
  }
  return t;
}

void runIo(benchmark::State& state, std::string shader) {
  Twin& t = twinOf(shader);
  if (!t.twin) return state.SkipWithError("this CPU lacks AVX2");
  bench::runDraws(state, *t.twin);
}

// What a draw ran, as lvm_profile_json tells it.
template <class Draw> nlohmann::json profiled(const Program& program, State& state, lvm_stage stage, Draw draw) {
  Profile profile(program, stage);
  state.profile(stage, &profile);
  draw();
  state.profile(stage, nullptr);
  return nlohmann::json::parse(profile.json());
}
nlohmann::json profiled(bench::ApiDraw& d) {
  return profiled(*d.program, *d.state, LVM_STAGE_VERTEX, [&] { d.state->draw(LVM_STAGE_VERTEX, 0, d.count); });
}

double instructionsPerBatch(const nlohmann::json& p) { return p["executed"].get<double>() / p["batches"].get<double>(); }

void countOpcodeMix(benchmark::State& state, const nlohmann::json& p) {
  state.counters["instructions"] = instructionsPerBatch(p);
  const double executed = p["executed"].get<double>();
  std::vector<std::pair<double, std::string>> mix;
  for (const auto& op : p["opcodes"]) mix.emplace_back(op["executed"].get<double>() / executed, op["opcode"].get<std::string>());
  for (const auto& [share, opcode] : mix) state.counters["opcode:" + opcode] = share;
}

void runProfile(benchmark::State& state, std::string shader) {
  Twin& t = twinOf(shader);
  if (!t.twin) return state.SkipWithError("this CPU lacks AVX2");
  nlohmann::json p, twin;
  for (auto _ : state) {
    p = profiled(*t.shader);
    twin = profiled(*t.twin);
  }
  countOpcodeMix(state, p);
  state.counters["twin_instructions"] = instructionsPerBatch(twin);
}

// The fragment scenes' plane path, profiled the same way (no twin: the
// plane path has no rows to move).
void runFragmentProfile(benchmark::State& state, size_t scene) {
  std::unique_ptr<bench::FragmentDraw> d = bench::prepareFragmentDraw(bench::fragmentScenes()[scene], "avx2");
  if (!d) return state.SkipWithError("this CPU lacks AVX2");
  nlohmann::json p;
  for (auto _ : state) p = profiled(*d->program, *d->state, LVM_STAGE_FRAGMENT, [&] { d->drawPlanes(); });
  countOpcodeMix(state, p);
}

void runCompilePasses(benchmark::State& state, std::string shader) {
  compiler::CompileOptions options;
  options.fileName = shader;
  const std::string source = bench::readSample(shader);
  std::map<std::string, double> seconds;
  double total = 0;
  for (auto _ : state) {
    const compiler::CompiledShader compiled = compiler::compileGlsl(source, options);
    if (!compiled.ok()) return state.SkipWithError("the seed shader does not compile");
    for (const compiler::PassTime& t : compiled.timings) {
      seconds[t.pass] += t.seconds;
      total += t.seconds;
    }
  }
  std::vector<std::pair<double, std::string>> slowest;
  for (const auto& [pass, s] : seconds) slowest.emplace_back(s / total, pass);
  std::sort(slowest.rbegin(), slowest.rend());
  for (size_t k = 0; k < slowest.size() && k < 3; ++k) state.counters["pass:" + slowest[k].second] = slowest[k].first;
}

const int kRegistered = [] {
  for (const std::string& shader : bench::seedVertexShaders()) {
    benchmark::RegisterBenchmark(("compile-passes/" + shader).c_str(), runCompilePasses, shader)->Iterations(5);
    benchmark::RegisterBenchmark(("io/" + shader + "/avx2/" + std::to_string(kVertices)).c_str(), runIo, shader)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("profile/" + shader).c_str(), runProfile, shader)->Iterations(1);
  }
  for (size_t s = 0; s < bench::fragmentScenes().size(); ++s)
    benchmark::RegisterBenchmark(("profile/" + bench::fragmentScenes()[s].name).c_str(), runFragmentProfile, s)
        ->Iterations(1);
  return 0;
}();

}  // namespace
