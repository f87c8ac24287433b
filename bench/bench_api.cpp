// What the API adds around the interpreter: a draw split across threads
// (1,000,000 vertices on one and on two threads; wall time, since the
// calling thread's CPU time does not see the pool's), and the cost of a
// draw call itself, for the 1, 16 and 1,024 vertices a rasterizer's tile
// might ask for (the per-draw overhead it pays for each); and memory's own
// bandwidth on one and two threads.
#include <cstring>

#include "bench/BenchSupport.h"

namespace {

using namespace lanevm;

void runThreads(benchmark::State& state, const char* shader, uint32_t threads) {
  static std::map<std::pair<std::string, uint32_t>, std::unique_ptr<bench::ApiDraw>> draws;
  auto& d = draws[{shader, threads}];
  if (!d) d = bench::prepareDraw(bench::makeScene(shader, 1000000), "avx2", threads);
  if (!d) return state.SkipWithError("this CPU lacks AVX2");
  bench::runDraws(state, *d);
  // What a vertex moves to and from memory, for the report's bandwidth.
  state.counters["bytes/vertex"] = double(d->vertexFloats + d->outputFloats) * 4;
}

// The machine's ceiling for a draw that streams its vertices: 64 MB
// copied per iteration on the same pool, in the 256 KB pieces a chunk of
// 4,096 transform vertices moves, so that a thread-scaling miss can be set
// beside what memory itself gives two threads.
void runMemoryCopy(benchmark::State& state, uint32_t threads) {
  constexpr size_t kBytes = size_t(64) << 20, kPiece = size_t(256) << 10;
  static std::map<uint32_t, std::unique_ptr<Context>> contexts;
  auto& context = contexts[threads];
  if (!context) context = std::make_unique<Context>(threads);
  static std::vector<char> from(kBytes, 1), to(kBytes, 0);
  for (auto _ : state) {
    context->parallelFor(kBytes / kPiece, [](size_t piece, uint32_t) {
      std::memcpy(to.data() + piece * kPiece, from.data() + piece * kPiece, kPiece);
    });
    benchmark::DoNotOptimize(to.data());
  }
  // Read and written, as bytes/vertex counts them.
  state.counters["bytes/s"] = benchmark::Counter(2.0 * double(kBytes) * double(state.iterations()), benchmark::Counter::kIsRate);
}

void runDrawCall(benchmark::State& state, const char* shader) {
  const size_t count = size_t(state.range(0));
  static std::map<std::pair<std::string, size_t>, std::unique_ptr<bench::ApiDraw>> draws;
  auto& d = draws[{shader, count}];
  if (!d) d = bench::prepareDraw(bench::makeScene(shader, count), "avx2", 1);
  if (!d) return state.SkipWithError("this CPU lacks AVX2");
  for (auto _ : state) {
    d->state->draw(LVM_STAGE_VERTEX, 0, d->count);
    benchmark::DoNotOptimize(d->outputs.data());
  }
  state.counters["draws/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

const int kRegistered = [] {
  for (const char* shader : {"transform.vert", "directional_light.vert", "skinning.vert"})
    for (uint32_t threads : {1u, 2u})
      benchmark::RegisterBenchmark((std::string("threads/") + shader + "/" + std::to_string(threads)).c_str(), runThreads,
                                   shader, threads)
          ->Unit(benchmark::kMillisecond)->UseRealTime();
  for (uint32_t threads : {1u, 2u})
    benchmark::RegisterBenchmark(("memory/copy/" + std::to_string(threads)).c_str(), runMemoryCopy, threads)
        ->Unit(benchmark::kMillisecond)->UseRealTime();
  for (const char* shader : {"transform.vert", "fixed_function.vert"})
    benchmark::RegisterBenchmark((std::string("drawcall/") + shader).c_str(), runDrawCall, shader)
        ->Arg(1)->Arg(16)->Arg(1024)->Unit(benchmark::kMicrosecond);
  return 0;
}();

}  // namespace
