// What one bytecode instruction costs on each SIMD backend, the floor under
// every shader's figure: straight-line code of 64 multiply-adds (a mad and
// its operands per instruction), once as one dependent chain, once as
// eight independent chains. The report divides by the instruction count:
// nanoseconds per instruction per batch. The gap between the two is the
// round trip of each result through the in-memory register file.
#include <map>

#include "bench/BenchSupport.h"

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

void runChains(benchmark::State& state, int chains, vm::Backend backend) {
  static std::map<int, vm::VerifiedProgram>* programs = new std::map<int, vm::VerifiedProgram>;
  auto it = programs->find(chains);
  if (it == programs->end()) it = programs->emplace(chains, bench::compileProgram(chainShader(chains))).first;
  const vm::Program& p = it->second.program();
  constexpr size_t kCount = 4096;
  std::vector<uint32_t> uniforms(p.layout.uniforms, 0), inputs(kCount * p.layout.inputs, 0x3f800000u);
  bench::runDraws(state, backend, it->second, uniforms, inputs, kCount);
  size_t instructions = 0;
  for (size_t pc = 0; pc < p.code.size(); pc += vm::instructionUnits(static_cast<vm::Op>(p.code[pc]))) ++instructions;
  state.counters["instructions"] = double(instructions);
}

const int kRegistered = [] {
  for (vm::Backend b : {vm::Backend::Sse4, vm::Backend::Avx2, vm::Backend::Avx512})
    for (int chains : {1, 8})
      benchmark::RegisterBenchmark(("interpreter/" + std::string(vm::backendName(b)) +
                                    (chains == 1 ? "/dependent" : "/independent")).c_str(),
                                   runChains, chains, b)
          ->Unit(benchmark::kMicrosecond);
  return 0;
}();

}  // namespace
