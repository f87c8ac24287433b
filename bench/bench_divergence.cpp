// Uniform against divergent branching, per SIMD backend (4,096 vertices):
//   uniform      if (u_take): a uniform branch, a plain jump
//   coherent     if (a_select > 0.5), the same for every lane of a batch
//   mixed p      the same, with a fraction p of the batches mixed per lane
//   then, else   the two sides as shaders of their own, with no branch
// A mixed batch runs both sides under masks, so mixed 1 is the one to
// set against then + else; uniform against `then`; coherent against uniform.
// And loops: a constant, a uniform and a per-vertex trip count, with break.
#include <bit>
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

// Inputs per vertex: a_position, a_select, a_n (registers in declaration
// order after layout). `mixedFraction` of the blocks of 32 vertices (the
// widest batch, AVX-512's) get a random a_select per vertex; the rest the
// same for all 32 (narrower batches are then coherent too).
std::vector<uint32_t> inputsFor(const vm::Program& p, double mixedFraction) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<float> d(-1, 1);
  std::vector<uint32_t> in(kCount * p.layout.inputs);
  const vm::Binding* select = nullptr;
  const vm::Binding* trips = nullptr;
  for (const auto& b : p.inputs) {
    if (b.name == "a_select") select = &b;
    if (b.name == "a_n") trips = &b;
  }
  for (size_t v = 0; v < kCount; ++v) {
    uint32_t* row = in.data() + v * p.layout.inputs;
    for (uint32_t r = 0; r < p.layout.inputs; ++r) row[r] = std::bit_cast<uint32_t>(d(gen));
    const size_t block = v / 32;
    const bool mixed = double(block % 64) < mixedFraction * 64.0;
    if (select) row[select->first] = std::bit_cast<uint32_t>(mixed ? float(gen() & 1) : float(block & 1));
    if (trips) row[trips->first] = std::bit_cast<uint32_t>(float(gen() % 200));  // 100 on average
  }
  return in;
}

void runVariant(benchmark::State& state, const Variant* variant, vm::Backend backend, double mixed) {
  static std::map<const Variant*, vm::VerifiedProgram> programs;
  auto it = programs.find(variant);
  if (it == programs.end()) it = programs.emplace(variant, bench::compileProgram(variant->source)).first;
  const vm::Program& p = it->second.program();
  std::vector<uint32_t> uniforms(p.layout.uniforms, 0);
  for (const auto& b : p.uniforms) {
    if (b.name == "u_take") uniforms[b.first] = vm::kTrue;
    if (b.name == "u_n") uniforms[b.first] = 100;
  }
  bench::runDraws(state, backend, it->second, uniforms, inputsFor(p, mixed), kCount);
}

void registerAll() {
  for (vm::Backend b : {vm::Backend::Sse4, vm::Backend::Avx2, vm::Backend::Avx512}) {
    const std::string backend = vm::backendName(b);
    for (const Variant& v : variants()) {
      if (std::string(v.name) == "attribute") {
        for (double p : {0.0, 0.125, 0.5, 1.0}) {
          const std::string name = "divergence/" + backend + "/mixed:" + std::to_string(p).substr(0, 5);
          benchmark::RegisterBenchmark(name.c_str(), runVariant, &v, b, p)->Unit(benchmark::kMicrosecond);
        }
        continue;
      }
      const std::string name = "divergence/" + backend + "/" + v.name;
      benchmark::RegisterBenchmark(name.c_str(), runVariant, &v, b, 0.0)->Unit(benchmark::kMicrosecond);
    }
  }
}

const int kRegistered = (registerAll(), 0);

}  // namespace
