// Vertex fetch per attribute format: 1,000,000 vertices of one attribute
// from a tightly packed buffer, drawn through the public API by a shader
// that passes it on (gl_Position = the attribute): the conversion a draw
// from a user's vertex buffer pays, with the least shader beside it.
#include <random>

#include "bench/BenchSupport.h"

namespace {

using namespace lanevm;

constexpr size_t kCount = 1000000;

size_t bytesOf(lvm_component_type t) {
  switch (t) {
    case LVM_COMPONENT_BYTE: case LVM_COMPONENT_UNSIGNED_BYTE: return 1;
    case LVM_COMPONENT_SHORT: case LVM_COMPONENT_UNSIGNED_SHORT: case LVM_COMPONENT_HALF_FLOAT: return 2;
    default: return 4;
  }
}

void fetch(benchmark::State& state, bool integer, lvm_component_type type, int components, bool normalized) {
  static Context context(1);
  static const Program floats(context, Shader::glsl("#version 300 es\nin vec4 a;\nvoid main() { gl_Position = a; }\n"));
  static const Program ints(context,
                            Shader::glsl("#version 300 es\nin ivec4 a;\nvoid main() { gl_Position = vec4(a); }\n"));
  const Program& program = integer ? ints : floats;
  const size_t bytes = kCount * size_t(components) * bytesOf(type);
  std::vector<unsigned char> buffer(bytes);
  std::mt19937 gen(3);
  for (auto& b : buffer) b = static_cast<unsigned char>(gen() & 0x3f);  // half floats stay finite
  std::vector<float> clip(kCount * 4);
  State s(program);
  s.input(LVM_STAGE_VERTEX, "a", buffer.data(), buffer.size(), {components, type, normalized});
  s.output(LVM_STAGE_VERTEX, "gl_Position", clip.data(), 0, clip.size() * 4);
  for (auto _ : state) {
    s.draw(LVM_STAGE_VERTEX, 0, kCount);
    benchmark::DoNotOptimize(clip.data());
  }
  state.counters["vertices/s"] = benchmark::Counter(double(kCount) * double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["bytes/s"] = benchmark::Counter(double(bytes) * double(state.iterations()), benchmark::Counter::kIsRate);
}

const int kRegistered = [] {
  struct Case {
    const char* name;
    bool integer;
    lvm_component_type type;
    int components;
    bool normalized;
  };
  const Case cases[] = {
      {"vec4/float32x4", false, LVM_COMPONENT_FLOAT, 4, false},  {"vec4/float32x3", false, LVM_COMPONENT_FLOAT, 3, false},
      {"vec4/float32x2", false, LVM_COMPONENT_FLOAT, 2, false},  {"vec4/float16x4", false, LVM_COMPONENT_HALF_FLOAT, 4, false},
      {"vec4/unorm8x4", false, LVM_COMPONENT_UNSIGNED_BYTE, 4, true}, {"vec4/snorm8x4", false, LVM_COMPONENT_BYTE, 4, true},
      {"vec4/unorm16x4", false, LVM_COMPONENT_UNSIGNED_SHORT, 4, true}, {"vec4/snorm16x4", false, LVM_COMPONENT_SHORT, 4, true},
      {"vec4/int16x4", false, LVM_COMPONENT_SHORT, 4, false},    {"vec4/int32x4", false, LVM_COMPONENT_INT, 4, false},
      {"vec4/fixedx4", false, LVM_COMPONENT_FIXED, 4, false},    {"ivec4/int32x4", true, LVM_COMPONENT_INT, 4, false},
      {"ivec4/uint8x4", true, LVM_COMPONENT_UNSIGNED_BYTE, 4, false},
  };
  for (const Case& c : cases)
    benchmark::RegisterBenchmark((std::string("fetch/") + c.name).c_str(), fetch, c.integer, c.type, c.components,
                                 c.normalized)
        ->Unit(benchmark::kMicrosecond);
  return 0;
}();

}  // namespace
