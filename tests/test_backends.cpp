// Every backend against the scalar reference, bit for bit: the seed shaders
// and a divergence suite (nested if/else, data-dependent loops, break and
// continue, early return, switch, dynamic uniform indexing, discard), over
// random inputs whose branch conditions are random per vertex, coherent
// within each batch, or mixed, and over partial batches of 1 to 17
// invocations. Each backend is forced in turn, so all of them run here.
#include <gtest/gtest.h>

#include <bit>
#include <random>

#include "TestUtil.h"
#include "vm/Backend.h"
#include "vm/Disassembler.h"

namespace lanevm::test {
namespace {

using vm::Backend;

enum class Divergence { Random, Coherent, Mixed };

// Random words for every input and uniform, by type: floats in [-4, 4],
// ints in [-3, 40] (past the end of small arrays), bools. Under Coherent the
// first input is the same for all lanes of each block of 32 (the widest
// batch, AVX-512's); under Mixed for every other block.
struct Data {
  std::vector<uint32_t> uniforms, inputs;
};

uint32_t randomWord(std::mt19937& gen, ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Float: return std::bit_cast<uint32_t>(std::uniform_real_distribution<float>(-4, 4)(gen));
    case ScalarKind::Bool: return gen() & 1 ? vm::kTrue : 0;
    default: return uint32_t(std::uniform_int_distribution<int32_t>(-3, 40)(gen));
  }
}

void fill(std::vector<uint32_t>& words, size_t stride, size_t rows, const std::vector<vm::Binding>& bindings,
          std::mt19937& gen) {
  words.assign(stride * rows, 0);
  for (size_t row = 0; row < rows; ++row)
    for (const auto& b : bindings)
      for (uint32_t c = 0; c < b.registers(); ++c) words[row * stride + b.first + c] = randomWord(gen, b.type.kind);
}

Data randomData(const vm::StageCode& p, size_t count, Divergence divergence, uint32_t seed) {
  std::mt19937 gen(seed);
  Data d;
  fill(d.uniforms, p.layout.uniforms, 1, p.uniforms, gen);
  fill(d.inputs, p.layout.inputs, count, p.inputs, gen);
  if (divergence != Divergence::Random && p.layout.inputs)
    for (size_t v = 0; v < count; ++v) {
      const size_t block = v / 32;
      if (divergence == Divergence::Mixed && block % 2) continue;
      d.inputs[v * p.layout.inputs] = d.inputs[block * 32 * p.layout.inputs];
    }
  return d;
}

struct Outcome {
  std::vector<uint32_t> outputs;
  std::vector<uint8_t> killed;
  vm::ExecResult result;
};

Outcome runOn(Backend backend, const vm::VerifiedCode& program, const Data& data, size_t count,
              uint64_t budget = vm::ExecutionLimits{}.maxLoopIterations) {
  Outcome o;
  o.outputs.assign(count * program.program().layout.outputs, 0xdeadbeef);
  o.killed.assign(count, 7);
  vm::DrawState draw;
  draw.uniforms = data.uniforms.data();
  draw.limits.maxLoopIterations = budget;
  o.result = vm::run(backend, program, draw, data.inputs.data(), o.outputs.data(), o.killed.data(), count);
  return o;
}

class Backends : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    if (!vm::cpuSupports(GetParam())) GTEST_SKIP() << "this CPU has no " << vm::backendName(GetParam());
  }

  // Same outputs, bit for bit, as the scalar reference.
  void expectSameAsScalar(const std::string& source, Stage stage, size_t count, Divergence divergence,
                          uint32_t seed) {
    auto shader = compile(source, stage, compiler::Mode::Relaxed);
    ASSERT_TRUE(compiles(shader));
    std::string error;
    std::optional<vm::VerifiedCode> program = shader.program;
    ASSERT_TRUE(program) << error;
    const Data data = randomData(program->program(), count, divergence, seed);
    const Outcome want = runOn(Backend::Scalar, *program, data, count);
    const Outcome got = runOn(GetParam(), *program, data, count);
    ASSERT_TRUE(want.result.ok) << want.result.error;
    ASSERT_TRUE(got.result.ok) << got.result.error;
    const uint32_t perVertex = program->program().layout.outputs;
    for (size_t i = 0; i < want.outputs.size(); ++i)
      ASSERT_EQ(got.outputs[i], want.outputs[i])
          << "vertex " << i / perVertex << ", output register " << i % perVertex << " of " << count << ": "
          << std::bit_cast<float>(got.outputs[i]) << " against " << std::bit_cast<float>(want.outputs[i]);
    EXPECT_EQ(got.killed, want.killed);
  }

  void everyDivergence(const std::string& source, Stage stage = Stage::Vertex) {
    uint32_t seed = 1;
    for (Divergence d : {Divergence::Random, Divergence::Coherent, Divergence::Mixed})
      for (size_t count : {size_t(1), size_t(7), size_t(8), size_t(9), size_t(15), size_t(16), size_t(17), size_t(31),
                           size_t(32), size_t(33), size_t(100)})
        expectSameAsScalar(source, stage, count, d, seed++);
  }
};

INSTANTIATE_TEST_SUITE_P(Forced, Backends, ::testing::ValuesIn(vm::kAllBackends),
                         [](const auto& info) { return std::string(vm::backendName(info.param)); });

TEST_P(Backends, EverySeedShader) {
  for (const char* s : kSeedShaders) {
    SCOPED_TRACE(s);
    Stage stage = Stage::Vertex;
    compiler::stageFromFileName(s, stage);
    expectSameAsScalar(readSample(s), stage, 1000, Divergence::Random, 42);
  }
}

// Random values in every uniform make the seed's uniform switches (lights,
// fog modes) take all their paths across seeds.
TEST_P(Backends, FixedFunctionAcrossUniformStates) {
  for (uint32_t seed = 0; seed < 20; ++seed) expectSameAsScalar(readSample("fixed_function.vert"), Stage::Vertex, 50,
                                                                Divergence::Random, seed);
}

const char* kHeader = "#version 300 es\nin float a_x;\nin float a_y;\nin vec4 a_v;\nout vec4 v_r;\n";

TEST_P(Backends, NestedIfElse) {
  everyDivergence(std::string(kHeader) + R"(
void main() {
  vec4 r = a_v;
  if (a_x > 0.0) {
    if (a_y > 1.0) r *= 2.0; else if (a_y > -1.0) r = sin(r); else r.x = 7.0;
  } else {
    r = a_y < 0.0 ? r.wzyx : exp(r);
    if (a_x < -2.0) { r += 1.0; }
  }
  v_r = r;
})");
}

TEST_P(Backends, DataDependentLoopsWithBreakAndContinue) {
  everyDivergence(std::string(kHeader) + R"(
void main() {
  vec4 acc = vec4(0.0);
  int n = int(a_x * 4.0);
  for (int i = 0; i < n; i++) {
    if (i == int(a_y * 3.0)) continue;
    acc += a_v * float(i);
    if (acc.x > 20.0) break;
    for (int j = 0; j < i; j++) { if (j > 2) break; acc.y += 1.0; }
  }
  float x = a_y;
  while (x < 3.0) { x += 0.7; if (x > a_x) break; }
  do { x -= 1.0; } while (x > a_y);
  v_r = acc + x;
})");
}

TEST_P(Backends, EarlyReturnAndSwitch) {
  everyDivergence(std::string(kHeader) + R"(
void main() {
  v_r = a_v;
  if (a_x < -3.0) return;
  switch (int(a_y * 2.0)) {
    case 0: v_r.x += 1.0;
    case 1: v_r.y += 2.0; break;
    case -3: case 3: v_r = v_r.yxwz; if (a_x > 0.0) return; v_r.z = 9.0; break;
    default: v_r *= -1.0;
  }
  for (int i = 0; i < 4; i++) { if (float(i) > a_x) return; v_r.w += 1.0; }
  v_r.x = 100.0;
})");
}

TEST_P(Backends, DynamicIndexingInAndOutOfRange) {
  everyDivergence(std::string(kHeader) + R"(
uniform vec4 u_table[5];
uniform mat4 u_m[2];
void main() {
  int i = int(a_x * 3.0);
  float local[6];
  for (int k = 0; k < 6; k++) local[k] = a_v[k % 4] * float(k);
  local[int(a_y * 4.0)] = 5.0;
  v_r = u_table[i] + u_m[int(a_y)][i] + local[i + 2];
})");
}

TEST_P(Backends, IntegerEdgeCases) {
  everyDivergence(std::string(kHeader) + R"(
uniform int u_d;
void main() {
  int a = int(a_x * 1e9), b = int(a_y) + u_d;
  v_r = vec4(float(a / b), float(a % (b + 1)), float((a >> (b & 31)) ^ (a << 3)), float(uint(a) / uint(b)));
})");
}

// The interface of the fragment shaders below.
const char* const kFragmentHeader = R"(#version 300 es
precision highp float;
in float v_x;
in vec4 v_c;
out vec4 o_color;
)";

TEST_P(Backends, DiscardInAFragmentShader) {
  everyDivergence(std::string(kFragmentHeader) + R"(
void main() {
  if (v_x > 1.0) discard;
  o_color = v_c * v_x;
  if (v_c.y < 0.0) { o_color.y = 0.0; if (v_x < -1.0) discard; }
})",
                  Stage::Fragment);
}

// Derivatives read the quad's other lanes: in uniform control flow, after a
// discard, and inside divergent if/else sides, where a lane the branch left
// out is replaced by the lane asking (vm/Opcodes.h), the same on every
// backend.
TEST_P(Backends, DerivativesInUniformAndDivergentFlow) {
  everyDivergence(std::string(kFragmentHeader) + R"(
void main() {
  vec4 d = vec4(dFdx(v_c.x * v_c.y), dFdy(v_c.z), fwidth(v_c.xy));
  if (v_c.w > 2.0) discard;
  float later = dFdx(v_c.w) + dFdy(v_c.x);
  if (v_x > 0.0) {
    d.x += dFdy(v_c.y * v_x);
  } else {
    d.y -= dFdx(v_c.x);
    if (v_c.y < 0.0) d.z += fwidth(v_x);
  }
  o_color = d + vec4(later);
})",
                  Stage::Fragment);
}

TEST_P(Backends, ARunawayLoopStopsAtTheBudget) {
  auto shader = compile(std::string(kHeader) + "void main() { float x = a_x; while (x > -10.0) { x += 1.0; } v_r = vec4(x); }",
                        Stage::Vertex, compiler::Mode::Relaxed);
  ASSERT_TRUE(compiles(shader));
  std::string error;
  std::optional<vm::VerifiedCode> program = shader.program;
  const Data data = randomData(program->program(), 40, Divergence::Random, 3);
  const Outcome got = runOn(GetParam(), *program, data, 40, 1000);
  EXPECT_FALSE(got.result.ok);
  EXPECT_NE(got.result.error.find("1000 loop iterations"), std::string::npos) << got.result.error;
}

TEST(BackendChoice, UnknownNamesAndTheEnvironment) {
  vm::Backend chosen;
  std::string error;
  EXPECT_FALSE(vm::chooseBackend("avx1024", chosen, error));
  EXPECT_NE(error.find("unknown backend 'avx1024'"), std::string::npos) << error;
  ASSERT_TRUE(vm::chooseBackend("scalar", chosen, error)) << error;
  EXPECT_EQ(chosen, Backend::Scalar);
  setenv("LANEVM_BACKEND", "sse4", 1);
  ASSERT_TRUE(vm::chooseBackend("", chosen, error)) << error;
  EXPECT_EQ(chosen, Backend::Sse4);
  setenv("LANEVM_BACKEND", "nope", 1);
  EXPECT_FALSE(vm::chooseBackend("", chosen, error));
  EXPECT_NE(error.find("(from LANEVM_BACKEND)"), std::string::npos) << error;
  unsetenv("LANEVM_BACKEND");
  ASSERT_TRUE(vm::chooseBackend("", chosen, error));
  EXPECT_EQ(chosen, vm::bestBackend());
}

}  // namespace
}  // namespace lanevm::test

namespace lanevm::test {
namespace {

std::optional<vm::VerifiedCode> compileWithPreshader(const char* sample, bool preshader) {
  compiler::CompileOptions options;
  options.preshader = preshader;
  auto shader = compiler::compileGlsl(readSample(sample), options);
  EXPECT_TRUE(compiles(shader));
  if (!shader.ok()) return std::nullopt;
  std::string error;
  return shader.program;
}

// The preshader only moves work: the outputs are the same bits with it and without it.
TEST(Preshader, ComputesTheSameAsPerInvocationCode) {
  for (const char* s : {"spot_light.vert", "fixed_function.vert"}) {
    SCOPED_TRACE(s);
    auto with = compileWithPreshader(s, true), without = compileWithPreshader(s, false);
    ASSERT_TRUE(with && without);
    EXPECT_GT(with->program().derivedUniforms, 0u);
    EXPECT_EQ(without->program().derivedUniforms, 0u);
    EXPECT_LT(with->program().code.size(), without->program().code.size());
    for (uint32_t seed = 0; seed < 10; ++seed) {
      const Data data = randomData(without->program(), 64, Divergence::Random, seed);
      Data padded = data;
      padded.uniforms.resize(with->program().layout.uniforms, 0);
      const Outcome a = runOn(Backend::Scalar, *with, padded, 64), b = runOn(Backend::Scalar, *without, data, 64);
      ASSERT_TRUE(a.result.ok && b.result.ok);
      EXPECT_EQ(a.outputs, b.outputs);
    }
  }
}

TEST(Preshader, DisassemblyShowsBothPartsAndUniformBranches) {
  auto program = compileWithPreshader("spot_light.vert", true);
  ASSERT_TRUE(program);
  const std::string text = vm::disassemble(program->program());
  const size_t pre = text.find("; preshader: once per draw"), per = text.find("; per-invocation code");
  ASSERT_NE(pre, std::string::npos) << text;
  ASSERT_NE(per, std::string::npos);
  const size_t cos = text.find("  cos u");
  EXPECT_TRUE(cos > pre && cos < per) << "cos(radians(light.spot_cutoff_angle)) is not in the preshader:\n" << text;
  EXPECT_NE(text.find("if (uniform) u"), std::string::npos) << text;  // the cutoff test and the attenuation switch
}

TEST(Preshader, TheVerifierKeepsItStraightAndInItsRegisters) {
  auto program = compileWithPreshader("spot_light.vert", true);
  ASSERT_TRUE(program);
  std::string error;
  vm::StageCode p = program->program();
  p.preshader[1] = uint16_t(p.layout.outputBase());  // the first instruction's destination
  EXPECT_FALSE(vm::verify(p, error));
  EXPECT_NE(error.find("not a derived uniform"), std::string::npos) << error;
  p = program->program();
  p.preshader[2] = uint16_t(p.layout.inputBase());  // a source: an input
  EXPECT_FALSE(vm::verify(p, error));
  EXPECT_NE(error.find("not a constant or a uniform"), std::string::npos) << error;
  p = program->program();
  p.preshader[0] = uint16_t(vm::Op::RET);
  EXPECT_FALSE(vm::verify(p, error));
  EXPECT_NE(error.find("ret is not allowed there"), std::string::npos) << error;
}

}  // namespace
}  // namespace lanevm::test
