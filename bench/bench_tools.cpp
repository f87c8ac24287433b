// What lanevm's tools for shader authors cost, side by side in one run, on
// the best backend of this CPU: each iteration draws the same scene twice,
// once plain and once as the tool leaves it, each timed on its own, so that
// a slow spell of a shared machine lands on both. The counters give both
// times and their ratio:
//   off      a profile made and a trace set for a vertex the draw does not
//            run: the tools present and off (the ratio says "nothing")
//   profile  the draw counted into a profile (lvm_state_set_profile)
//   trace    the draw traced for one vertex, the callback doing nothing
// Precision emulation off is the default compile: the same bytecode.
#include <chrono>

#include "bench/BenchSupport.h"

namespace {

using namespace lanevm;
using Clock = std::chrono::steady_clock;

enum class Tool { Off, Profile, Trace };

void runTool(benchmark::State& state, const char* shader, Tool tool) {
  static std::map<std::pair<std::string, Tool>, std::pair<std::unique_ptr<bench::ApiDraw>, std::unique_ptr<bench::ApiDraw>>> draws;
  auto& [plain, tooled] = draws[{shader, tool}];
  if (!plain) {
    const bench::Scene scene = bench::makeScene(shader, 4096);
    plain = bench::prepareDraw(scene, nullptr, 1);
    tooled = bench::prepareDraw(scene, nullptr, 1);
  }
  Profile profile(*tooled->program, LVM_STAGE_VERTEX);
  switch (tool) {
    case Tool::Off: tooled->state->trace(LVM_STAGE_VERTEX, tooled->count + 1, [](const lvm_trace_line&) {}); break;
    case Tool::Profile: tooled->state->profile(LVM_STAGE_VERTEX, &profile); break;
    case Tool::Trace: tooled->state->trace(LVM_STAGE_VERTEX, 0, [](const lvm_trace_line&) {}); break;
  }
  double off = 0, on = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    plain->state->draw(LVM_STAGE_VERTEX, 0, plain->count);
    const auto t1 = Clock::now();
    tooled->state->draw(LVM_STAGE_VERTEX, 0, tooled->count);
    const auto t2 = Clock::now();
    off += std::chrono::duration<double>(t1 - t0).count();
    on += std::chrono::duration<double>(t2 - t1).count();
    benchmark::DoNotOptimize(plain->outputs.data());
    benchmark::DoNotOptimize(tooled->outputs.data());
    if (tool == Tool::Profile) profile.reset();  // the counts stay the size of one draw's
  }
  tooled->state->profile(LVM_STAGE_VERTEX, nullptr);
  tooled->state->trace(LVM_STAGE_VERTEX, 0, nullptr);
  const double n = double(state.iterations());
  state.counters["plain_us"] = off / n * 1e6;
  state.counters["tool_us"] = on / n * 1e6;
  state.counters["tool/plain"] = off > 0 ? on / off : 0;
}

const int kRegistered = [] {
  for (const char* shader : {"directional_light.vert", "skinning.vert"})
    for (auto [tool, name] : {std::pair{Tool::Off, "off"}, {Tool::Profile, "profile"}, {Tool::Trace, "trace"}})
      benchmark::RegisterBenchmark((std::string("tools/") + shader + "/" + name).c_str(), runTool, shader, tool)
          ->Unit(benchmark::kMicrosecond);
  return 0;
}();

}  // namespace
