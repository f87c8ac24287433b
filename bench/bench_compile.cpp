// Compile time per seed shader, GLSL to verified bytecode, and the bytecode
// and SPIR-V sizes beside it. Wall time: the compiler runs on a thread of
// its own (a large stack for glslang), so the caller's CPU time says nothing.
#include "bench/BenchSupport.h"

namespace {

using namespace lanevm;

void compileShader(benchmark::State& state, const char* file) {
  const std::string source = bench::readSample(file);
  compiler::CompileOptions options;
  compiler::stageFromFileName(file, options.stage);
  size_t bytecode = 0, spirv = 0;
  for (auto _ : state) {
    compiler::CompiledShader shader = compiler::compileGlsl(source, options);
    std::string error;
    auto verified = vm::verify(*shader.program, error);
    benchmark::DoNotOptimize(verified);
    bytecode = shader.program->bytecodeBytes(), spirv = shader.spirv.size() * 4;
  }
  state.counters["bytecode_bytes"] = double(bytecode);
  state.counters["spirv_bytes"] = double(spirv);
}

const int kRegistered = [] {
  for (const char* f : {"transform.vert", "directional_light.vert", "spot_light.vert", "cube_map_texgen.vert",
                        "skinning.vert", "texture_enable.vert", "texture_enable_const.vert", "fixed_function.vert",
                        "color.frag"})
    benchmark::RegisterBenchmark((std::string("compile/") + f).c_str(), compileShader, f)->Unit(benchmark::kMillisecond)->UseRealTime();
  return 0;
}();

}  // namespace
