// Uniform against divergent branching, per SIMD backend (4,096 vertices), on
// the scenes of bench/Scenes.h:
//   uniform      if (u_take): a uniform branch, a plain jump
//   mixed p      if (a_select > 0.5) with a fraction p of the 32-vertex
//                blocks mixed per vertex; mixed 0 is the coherent branch
//   then, else   the two sides as shaders of their own, with no branch
// A mixed batch runs both sides under masks, so mixed 1 is the one to
// set against then + else; uniform against `then`; coherent against uniform.
// And loops: a constant, a uniform and a per-vertex trip count, with break.
// All through the public API.
#include "bench/BenchSupport.h"

namespace {

using namespace lanevm;

constexpr size_t kCount = 4096;

void runVariant(benchmark::State& state, std::string variant, const char* backend, double mixed) {
  const auto d = bench::prepareDraw(bench::makeDivergenceScene(variant, mixed, kCount), backend);
  if (!d) return state.SkipWithError("this CPU lacks the backend");
  bench::runDraws(state, *d);
}

void registerAll() {
  for (const char* backend : {"sse4", "avx2", "avx512"}) {
    for (const std::string& v : bench::divergenceVariants()) {
      if (v == "branch") {
        for (double p : {0.0, 0.125, 0.5, 1.0}) {
          const std::string name = "divergence/" + std::string(backend) + "/mixed:" + std::to_string(p).substr(0, 5);
          benchmark::RegisterBenchmark(name.c_str(), runVariant, v, backend, p)->Unit(benchmark::kMicrosecond);
        }
        continue;
      }
      const std::string name = "divergence/" + std::string(backend) + "/" + v;
      benchmark::RegisterBenchmark(name.c_str(), runVariant, v, backend, 0.0)->Unit(benchmark::kMicrosecond);
    }
  }
}

const int kRegistered = [] {
  registerAll();
  return 0;
}();

}  // namespace
