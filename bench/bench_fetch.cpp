// Vertex fetch per attribute format: 1,000,000 vertices of one attribute
// from a tightly packed buffer into the VM's input rows
// (runtime::VertexInputs::setAttribute), the conversion a draw from a
// user's vertex buffer pays before the shader runs.
#include <random>

#include "bench/BenchSupport.h"
#include "runtime/ShaderData.h"

namespace {

using namespace lanevm;
using runtime::AttributeFormat;
using runtime::ComponentType;

constexpr size_t kCount = 1000000;

const vm::VerifiedProgram& program() {
  static const vm::VerifiedProgram p = bench::compileProgram(
      "#version 300 es\nin vec4 a_float;\nin ivec4 a_int;\n"
      "void main() { gl_Position = a_float + vec4(a_int); }\n");
  return p;
}

void fetch(benchmark::State& state, const char* input, AttributeFormat format) {
  const size_t bytes = kCount * size_t(format.components) * runtime::componentBytes(format.type);
  std::vector<unsigned char> buffer(bytes);
  std::mt19937 gen(3);
  for (auto& b : buffer) b = static_cast<unsigned char>(gen() & 0x3f);  // half floats stay finite
  runtime::VertexInputs inputs(program().program(), kCount);
  std::string error;
  for (auto _ : state) {
    if (!inputs.setAttribute(input, format, buffer.data(), buffer.size(), error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    benchmark::DoNotOptimize(inputs.words().data());
  }
  state.counters["vertices/s"] = benchmark::Counter(double(kCount) * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bytes/s"] = benchmark::Counter(double(bytes) * double(state.iterations()), benchmark::Counter::kIsRate);
}

const int kRegistered = [] {
  struct Case {
    const char* input;
    ComponentType type;
    int components;
    bool normalized;
  };
  const Case cases[] = {
      {"a_float", ComponentType::Float32, 4, false}, {"a_float", ComponentType::Float32, 3, false},
      {"a_float", ComponentType::Float32, 2, false}, {"a_float", ComponentType::Float16, 4, false},
      {"a_float", ComponentType::UInt8, 4, true},    {"a_float", ComponentType::Int8, 4, true},
      {"a_float", ComponentType::UInt16, 4, true},   {"a_float", ComponentType::Int16, 4, true},
      {"a_float", ComponentType::Int16, 4, false},   {"a_float", ComponentType::Int32, 4, false},
      {"a_int", ComponentType::Int32, 4, false},     {"a_int", ComponentType::UInt8, 4, false},
  };
  for (const Case& c : cases) {
    AttributeFormat f;
    f.type = c.type, f.components = c.components, f.normalized = c.normalized;
    const std::string name = std::string("fetch/") + (c.input[2] == 'i' ? "ivec4/" : "vec4/") + runtime::formatName(f);
    benchmark::RegisterBenchmark(name.c_str(), fetch, c.input, f)->Unit(benchmark::kMicrosecond);
  }
  return 0;
}();

}  // namespace
