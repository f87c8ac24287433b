// Fragments per second for the demo's fragment shaders over a whole
// 1024x1024 viewport (bench/FragmentScenes.h), one thread, on every SIMD
// backend: through the plane path (lvm_draw_quads, RGBA8 out) and the row
// path (rows interpolated by the embedder, lvm_draw, floats out), each
// including the embedder's own share. Mesa's llvmpipe draws the same
// viewport in bench/mesa, beside the plane path on AVX2.
#include "bench/BenchSupport.h"
#include "bench/FragmentScenes.h"

namespace {

using namespace lanevm;

bench::FragmentDraw* fragmentDraw(size_t scene, const std::string& backend) {
  static std::map<std::pair<size_t, std::string>, std::unique_ptr<bench::FragmentDraw>> cache;
  auto key = std::make_pair(scene, backend);
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, bench::prepareFragmentDraw(bench::fragmentScenes()[scene], backend.c_str())).first;
  return it->second.get();
}

void runFragments(benchmark::State& state, size_t scene, std::string backend, bool planes) {
  bench::FragmentDraw* d = fragmentDraw(scene, backend);
  if (!d) return state.SkipWithError("this CPU lacks the backend");
  bench::runFragmentDraws(state, *d, planes);
}

const bool registered = [] {
  for (size_t s = 0; s < bench::fragmentScenes().size(); ++s)
    for (const char* backend : {"sse4", "avx2", "avx512", "generic"})
      for (bool planes : {true, false}) {
        const std::string name = "fragments/" + bench::fragmentScenes()[s].name + "/" + (planes ? "planes-" : "rows-") +
                                 backend + "/" + std::to_string(bench::kFragmentViewport);
        benchmark::RegisterBenchmark(name.c_str(), runFragments, s, std::string(backend), planes)
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
      }
  return true;
}();

}  // namespace
