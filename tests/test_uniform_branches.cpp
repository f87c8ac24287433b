// Draw-time branch resolution (vm/UniformBranches.h): for every setting of
// the uniforms, the decided code is well-formed (the verifier accepts it,
// every jump relinked), holds no branch on a uniform any more, keeps only
// the sides taken, and computes what the code as compiled computes.
#include <gtest/gtest.h>

#include <bit>
#include <random>

#include "TestUtil.h"
#include "vm/Backend.h"
#include "vm/UniformBranches.h"

namespace lanevm {
namespace {

// Nested uniform and per-vertex ifs, a uniform if inside a loop, and a
// uniform break: every shape the resolver cuts.
const char* const kShader = R"(#version 300 es
uniform bool u_a, u_b, u_c;
in vec4 a_p;
out vec4 v_out;
void main() {
  vec4 x = a_p;
  if (u_a) {
    x = sin(x);
    if (a_p.x > 0.0) { x *= 2.0; if (u_b) x += 1.0; else x -= 1.0; }
  } else {
    x = cos(x);
  }
  for (int i = 0; i < int(a_p.y * 4.0) + 4; i++) {
    if (u_c) break;
    if (u_b) x += a_p; else x.yx += 0.5;
  }
  v_out = x;
  gl_Position = a_p;
}
)";

struct Decided {
  std::vector<uint16_t> code;  // with the sentinel
  std::vector<uint32_t> uniforms;
};

const vm::VerifiedCode& program() {
  static const vm::VerifiedCode p = [] {
    const compiler::CompiledShader s = test::compile(kShader);
    EXPECT_TRUE(test::compiles(s));
    return *s.program;
  }();
  return p;
}

Decided decide(bool a, bool b, bool c) {
  const vm::StageCode& p = program().program();
  Decided d{{}, std::vector<uint32_t>(p.layout.uniforms, 0u)};
  for (const vm::Binding& u : p.uniforms)
    d.uniforms[u.first] = (u.name == "u_a" ? a : u.name == "u_b" ? b : c) ? vm::kTrue : 0u;
  d.code = vm::resolveUniformBranches(p.code, {p.constants.data(), p.layout.constants, d.uniforms.data(),
                                               p.layout.uniforms});
  return d;
}

size_t count(const std::vector<uint16_t>& code, vm::Op op) {
  size_t n = 0;
  for (size_t pc = 0; pc < code.size() && code[pc] != vm::kOpCount; pc += vm::instructionUnits(vm::Op(code[pc])))
    n += code[pc] == uint16_t(op);
  return n;
}

TEST(UniformBranches, TheDecidedCodeIsWellFormedAndHasNoUniformBranch) {
  const vm::StageCode& p = program().program();
  const uint32_t uniformEnd = p.layout.inputBase();
  for (int k = 0; k < 8; ++k) {
    const Decided d = decide(k & 1, k & 2, k & 4);
    ASSERT_FALSE(d.code.empty());
    ASSERT_EQ(d.code.back(), uint16_t(vm::kOpCount));
    vm::StageCode cut = p;
    cut.code.assign(d.code.begin(), d.code.end() - 1);
    cut.lines.clear();
    std::string error;
    EXPECT_TRUE(vm::verify(cut, error)) << "uniforms " << k << ": " << error;
    for (size_t pc = 0; pc + 1 < d.code.size(); pc += vm::instructionUnits(vm::Op(d.code[pc]))) {
      const auto op = vm::Op(d.code[pc]);
      if (op == vm::Op::IF || op == vm::Op::BRKIF || op == vm::Op::BRKIFNOT) {
        EXPECT_GE(d.code[pc + 1], uniformEnd) << "a branch on a uniform is left at " << pc;
      }
    }
    EXPECT_LT(d.code.size(), p.code.size() + 1);
  }
}

TEST(UniformBranches, OnlyTheSidesTakenRemain) {
  // u_a picks sin or cos; u_c = true breaks before the loop body.
  EXPECT_EQ(count(decide(true, false, false).code, vm::Op::SIN), 4u);
  EXPECT_EQ(count(decide(true, false, false).code, vm::Op::COS), 0u);
  EXPECT_EQ(count(decide(false, false, false).code, vm::Op::SIN), 0u);
  EXPECT_EQ(count(decide(false, false, false).code, vm::Op::COS), 4u);
  EXPECT_EQ(count(decide(false, false, true).code, vm::Op::BREAK), 1u);
  EXPECT_EQ(count(decide(false, false, false).code, vm::Op::BREAK), 0u);
  // The per-vertex if on a_p.x stays, under u_a only.
  const auto& original = program().program().code;
  EXPECT_EQ(count(decide(true, true, false).code, vm::Op::IF), 1u);  // a_p.x > 0
  EXPECT_LT(count(decide(false, true, false).code, vm::Op::IF), count(original, vm::Op::IF));
}

TEST(UniformBranches, NothingToDecideLeavesTheCodeAlone) {
  const compiler::CompiledShader s = test::compile(
      "attribute vec4 a_p;\nvoid main() { gl_Position = a_p.x > 0.0 ? a_p : -a_p; if (a_p.y > 0.0) gl_Position.x = 1.0; }\n");
  ASSERT_TRUE(test::compiles(s));
  const vm::StageCode& p = s.program->program();
  std::vector<uint32_t> uniforms(p.layout.uniforms, 0);
  EXPECT_TRUE(vm::resolveUniformBranches(p.code, {p.constants.data(), p.layout.constants, uniforms.data(),
                                                  p.layout.uniforms}).empty());
}

TEST(UniformBranches, EveryBackendComputesWhatTheCodeAsCompiledComputes) {
  const vm::StageCode& p = program().program();
  constexpr size_t kCount = 77;
  std::mt19937 gen(5);
  std::uniform_real_distribution<float> d(-1, 1);
  std::vector<uint32_t> inputs(kCount * p.layout.inputs);
  for (auto& w : inputs) w = std::bit_cast<uint32_t>(d(gen));
  for (int k = 0; k < 8; ++k) {
    const Decided decided = decide(k & 1, k & 2, k & 4);
    vm::DrawState draw;
    draw.uniforms = decided.uniforms.data();
    std::vector<uint32_t> want(kCount * p.layout.outputs), got(want.size());
    ASSERT_TRUE(vm::runScalar(program(), draw, inputs.data(), want.data(), nullptr, kCount).ok);
    for (vm::Backend b : {vm::Backend::Sse4, vm::Backend::Avx2, vm::Backend::Avx512}) {
      if (!vm::cpuSupports(b)) continue;
      ASSERT_TRUE(vm::run(b, program(), draw, inputs.data(), got.data(), nullptr, kCount).ok);
      EXPECT_EQ(got, want) << vm::backendName(b) << ", uniforms " << k;
    }
  }
}

}  // namespace
}  // namespace lanevm
