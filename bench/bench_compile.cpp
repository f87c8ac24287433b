// Compile time per seed shader, GLSL to verified bytecode through the
// public API, and the bytecode and SPIR-V sizes beside it: cold (a fresh
// context, so an empty compile cache, every time) and from the context's
// cache. Wall time: the compiler runs on a thread of its own (a large stack
// for glslang), so the caller's CPU time says nothing.
#include "bench/BenchSupport.h"

namespace {

using namespace lanevm;

void compileShader(benchmark::State& state, const char* file, bool cached) {
  const std::string source = bench::readSample(file);
  const bool fragment = std::string(file).find(".frag") != std::string::npos;
  const Shader shader = Shader::glsl(source, file);
  Context warm(1);
  lvm_program_stats stats{};
  for (auto _ : state) {
    std::optional<Context> fresh;
    if (!cached) fresh.emplace(1);
    Context& context = cached ? warm : *fresh;
    const Program p = fragment ? Program(context, Shader(), shader) : Program(context, shader);
    check(lvm_program_stats_get(p.get(), fragment ? LVM_STAGE_FRAGMENT : LVM_STAGE_VERTEX, &stats));
  }
  state.counters["bytecode_bytes"] = double(stats.code_bytes + stats.preshader_bytes + stats.constant_bytes);
  state.counters["spirv_bytes"] = double(stats.spirv_bytes);
}

const int kRegistered = [] {
  for (const char* f : {"transform.vert", "directional_light.vert", "spot_light.vert", "cube_map_texgen.vert",
                        "skinning.vert", "texture_enable.vert", "texture_enable_const.vert", "fixed_function.vert",
                        "color.frag"}) {
    benchmark::RegisterBenchmark((std::string("compile/") + f).c_str(), compileShader, f, false)
        ->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RegisterBenchmark((std::string("compile-cached/") + f).c_str(), compileShader, f, true)
        ->Unit(benchmark::kMicrosecond)->UseRealTime();
  }
  return 0;
}();

}  // namespace
