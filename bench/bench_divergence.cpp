// Uniform against divergent branching, per SIMD backend (4,096 vertices):
//   uniform      if (u_take): a uniform branch, a plain jump
//   coherent     if (a_select > 0.5), the same for every lane of a batch
//   mixed p      the same, with a fraction p of the batches mixed per lane
//   then, else   the two sides as shaders of their own, with no branch
// A mixed batch runs both sides under masks, so mixed 1 is the one to
// set against then + else; uniform against `then`; coherent against uniform.
// And loops: a constant, a uniform and a per-vertex trip count, with break.
// All through the public API.
#include <map>
#include <random>

#include "bench/BenchSupport.h"

namespace {

using namespace lanevm;

constexpr size_t kCount = 4096;

// Both sides do comparable work: a few transcendentals and arithmetic.
const char* const kThen = "v_color = vec4(sin(p.x) * cos(p.y), exp2(p.z * 0.5), sqrt(abs(p.w)) + p.x, 1.0);";
const char* const kElse = "v_color = vec4(cos(p.x) * sin(p.z), exp2(p.y * 0.5), sqrt(abs(p.x)) + p.w, 0.5);";

std::string shader(const std::string& body) {
  return std::string("#version 300 es\nuniform bool u_take;\nuniform int u_n;\nin vec4 a_position;\n"
                     "in float a_select;\nin float a_n;\nout vec4 v_color;\nvoid main() {\n  vec4 p = a_position;\n") +
         body + "\n  gl_Position = p;\n}\n";
}

struct Variant {
  const char* name;
  std::string source;
};

const std::vector<Variant>& variants() {
  static const std::vector<Variant> v = {
      {"uniform", shader(std::string("if (u_take) { ") + kThen + " } else { " + kElse + " }")},
      {"attribute", shader(std::string("if (a_select > 0.5) { ") + kThen + " } else { " + kElse + " }")},
      {"then", shader(kThen)},
      {"else", shader(kElse)},
      {"loop_constant", shader("v_color = vec4(0.0); for (int i = 0; i < 100; i++) { v_color += p * 0.01; }")},
      {"loop_uniform", shader("v_color = vec4(0.0); for (int i = 0; i < u_n; i++) { v_color += p * 0.01; }")},
      {"loop_vertex", shader("v_color = vec4(0.0); for (int i = 0; i < 200; i++) { if (float(i) >= a_n) break; "
                             "v_color += p * 0.01; }")},
  };
  return v;
}

// One draw's data: `mixedFraction` of the blocks of 32 vertices (the widest
// batch, AVX-512's) get a random a_select per vertex; the rest the same for
// all 32 (narrower batches are then coherent too).
struct Data {
  std::vector<float> position, select, trips, color, clip;
};

Data dataFor(double mixedFraction) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<float> d(-1, 1);
  Data data;
  for (size_t v = 0; v < kCount; ++v) {
    for (int c = 0; c < 4; ++c) data.position.push_back(d(gen));
    const size_t block = v / 32;
    const bool mixed = double(block % 64) < mixedFraction * 64.0;
    data.select.push_back(mixed ? float(gen() & 1) : float(block & 1));
    data.trips.push_back(float(gen() % 200));  // 100 on average
  }
  data.color.resize(kCount * 4), data.clip.resize(kCount * 4);
  return data;
}

void runVariant(benchmark::State& state, const Variant* variant, const char* backend, double mixed) {
  static std::map<std::string, std::unique_ptr<Context>> contexts;
  auto& context = contexts[backend];
  if (!context) {
    try {
      context = std::make_unique<Context>(1, backend);
    } catch (const Error&) {
      return state.SkipWithError("this CPU lacks the backend");
    }
  }
  const Program program(*context, Shader::glsl(variant->source));
  State s(program);
  s.set("u_take", {1});
  s.set("u_n", {100});
  Data data = dataFor(mixed);
  auto input = [&](const char* name, int size, std::vector<float>& v) {
    if (program.inputLocation(LVM_STAGE_VERTEX, name) >= 0)
      s.input(LVM_STAGE_VERTEX, name, size, LVM_COMPONENT_FLOAT, false, 0, v.data(), v.size() * 4);
  };
  input("a_position", 4, data.position), input("a_select", 1, data.select), input("a_n", 1, data.trips);
  s.output(LVM_STAGE_VERTEX, "v_color", data.color.data(), 0, data.color.size() * 4);
  s.output(LVM_STAGE_VERTEX, "gl_Position", data.clip.data(), 0, data.clip.size() * 4);
  for (auto _ : state) {
    s.draw(LVM_STAGE_VERTEX, 0, kCount);
    benchmark::DoNotOptimize(data.color.data());
  }
  state.counters["vertices/s"] = benchmark::Counter(double(kCount) * double(state.iterations()), benchmark::Counter::kIsRate);
}

void registerAll() {
  for (const char* backend : {"sse4", "avx2", "avx512"}) {
    for (const Variant& v : variants()) {
      if (std::string(v.name) == "attribute") {
        for (double p : {0.0, 0.125, 0.5, 1.0}) {
          const std::string name = "divergence/" + std::string(backend) + "/mixed:" + std::to_string(p).substr(0, 5);
          benchmark::RegisterBenchmark(name.c_str(), runVariant, &v, backend, p)->Unit(benchmark::kMicrosecond);
        }
        continue;
      }
      const std::string name = "divergence/" + std::string(backend) + "/" + v.name;
      benchmark::RegisterBenchmark(name.c_str(), runVariant, &v, backend, 0.0)->Unit(benchmark::kMicrosecond);
    }
  }
}

const int kRegistered = (registerAll(), 0);

}  // namespace
