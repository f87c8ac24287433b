// The interpreter's floor, beneath the API (vm::Executor on prepared input
// rows, no fetch and no output layout): what one bytecode instruction costs
// on each SIMD backend, from straight-line code of 64 multiply-adds (a mad
// and its operands per instruction), once as one dependent chain, once as
// eight independent chains; the report divides by the instruction count.
// The gap between the two is the round trip of each result through the
// in-memory register file. And dispatch: computed goto against a plain
// switch, on two seed shaders.
#include <map>

#include "bench/BenchSupport.h"
#include "compiler/Compiler.h"
#include "vm/Backend.h"

namespace {

using namespace lanevm;

std::string chainShader(int chains) {
  std::string s = "attribute vec4 a_position;\nvoid main() {\n";
  for (int c = 0; c < chains; ++c) s += "  float x" + std::to_string(c) + " = a_position[" + std::to_string(c % 4) + "];\n";
  for (int k = 0; k < 64 / chains; ++k)
    for (int c = 0; c < chains; ++c)
      s += "  x" + std::to_string(c) + " = x" + std::to_string(c) + " * 1.0001 + 0." + std::to_string(c + 1) + ";\n";
  s += "  gl_Position = vec4(0.0";
  for (int c = 0; c < chains; ++c) s += " + x" + std::to_string(c);
  return s + ");\n}\n";
}

const vm::VerifiedCode& compiled(const std::string& source) {
  static auto* programs = new std::map<std::string, vm::VerifiedCode>;
  auto it = programs->find(source);
  if (it != programs->end()) return it->second;
  compiler::CompiledShader shader = compiler::compileGlsl(source, {});
  if (!shader.ok()) {
    std::fprintf(stderr, "benchmark shader does not compile:\n%s", compiler::format(shader.diagnostics).c_str());
    std::exit(1);
  }
  return programs->emplace(source, *shader.program).first->second;
}

// `count` invocations per iteration on the executor, inputs all 1.0.
void runExecutor(benchmark::State& state, const vm::VerifiedCode& program, vm::Backend backend, bool threaded) {
  if (!vm::cpuSupports(backend)) return state.SkipWithError("this CPU lacks the backend");
  constexpr size_t kCount = 4096;
  const vm::StageCode& p = program.program();
  std::vector<uint32_t> uniforms(p.layout.uniforms, 0), inputs(kCount * p.layout.inputs, 0x3f800000u);
  std::vector<uint32_t> outputs(kCount * p.layout.outputs);
  const auto plan = vm::makeDrawPlan(backend, program, uniforms.data(), threaded);
  vm::Executor executor(backend);
  vm::RowStreams streams;
  const vm::Invocations calls = vm::rows(p, inputs.data(), outputs.data(), nullptr, kCount, streams);
  for (auto _ : state) {
    const vm::ExecResult r = executor.run(*plan, {}, calls);
    benchmark::DoNotOptimize(r.ok);
  }
  state.counters["vertices/s"] = benchmark::Counter(double(kCount) * double(state.iterations()), benchmark::Counter::kIsRate);
}

void runChains(benchmark::State& state, int chains, vm::Backend backend) {
  const vm::VerifiedCode& program = compiled(chainShader(chains));
  runExecutor(state, program, backend, true);
  const vm::StageCode& p = program.program();
  size_t instructions = 0;
  for (size_t pc = 0; pc < p.code.size(); pc += vm::instructionUnits(static_cast<vm::Op>(p.code[pc]))) ++instructions;
  state.counters["instructions"] = double(instructions);
}

void runDispatch(benchmark::State& state, const char* shader, bool threaded) {
  runExecutor(state, compiled(bench::readSample(shader)), vm::Backend::Avx2, threaded);
}

const int kRegistered = [] {
  for (vm::Backend b : {vm::Backend::Sse4, vm::Backend::Avx2, vm::Backend::Avx512})
    for (int chains : {1, 8})
      benchmark::RegisterBenchmark(("interpreter/" + std::string(vm::backendName(b)) +
                                    (chains == 1 ? "/dependent" : "/independent")).c_str(),
                                   runChains, chains, b)
          ->Unit(benchmark::kMicrosecond);
  for (const char* shader : {"transform.vert", "spot_light.vert"})
    for (bool threaded : {true, false})
      benchmark::RegisterBenchmark((std::string("dispatch/") + shader + (threaded ? "/goto" : "/switch")).c_str(),
                                   runDispatch, shader, threaded)
          ->Unit(benchmark::kMicrosecond);
  return 0;
}();

}  // namespace
