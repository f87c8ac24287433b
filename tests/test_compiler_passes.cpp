// The back-end passes one at a time, on IR built by hand: parallel copies,
// copy coalescing, register allocation; then the limits and rules the
// lowering and the emitter enforce, through the whole compiler.
#include <gtest/gtest.h>

#include <map>

#include "TestUtil.h"
#include "compiler/CopyCoalescing.h"
#include "compiler/MadFusion.h"
#include "compiler/ParallelCopy.h"
#include "compiler/RegisterAllocator.h"

namespace lanevm::test {
namespace {

using compiler::Copy;
using compiler::IrInst;
using compiler::IrProgram;
using compiler::IrReg;
using compiler::Space;
using vm::Op;

IrReg v(uint32_t i) { return {Space::Virtual, i}; }
IrReg out(uint32_t i) { return {Space::Output, i}; }
IrReg k(uint32_t i) { return {Space::Constant, i}; }

// Runs moves on a map of register values, as the VM would.
std::map<uint32_t, int> simulate(std::map<uint32_t, int> regs, const std::vector<Copy>& moves) {
  for (const Copy& m : moves) regs[m.dst.index] = regs[m.src.index];
  return regs;
}

TEST(ParallelCopy, SwapReadsBothBeforeWritingEither) {
  uint32_t next = 10;
  const auto moves = compiler::sequentializeCopies({{v(0), v(1)}, {v(1), v(0)}}, [&] { return v(next++); });
  const auto regs = simulate({{0, 100}, {1, 200}}, moves);
  EXPECT_EQ(regs.at(0), 200);
  EXPECT_EQ(regs.at(1), 100);
  EXPECT_EQ(moves.size(), 3u);  // one scratch register breaks the cycle
}

TEST(ParallelCopy, ChainsAndCyclesTogether) {
  uint32_t next = 10;
  // 0 <- 1 <- 2 <- 0 (a cycle), 3 <- 0 (reads the old 0), 4 <- 4 (nothing), 5 <- 3 (old 3).
  const auto moves = compiler::sequentializeCopies(
      {{v(0), v(1)}, {v(1), v(2)}, {v(2), v(0)}, {v(3), v(0)}, {v(4), v(4)}, {v(5), v(3)}},
      [&] { return v(next++); });
  const auto regs = simulate({{0, 0}, {1, 1}, {2, 2}, {3, 3}, {4, 4}, {5, 5}}, moves);
  EXPECT_EQ(regs.at(0), 1);
  EXPECT_EQ(regs.at(1), 2);
  EXPECT_EQ(regs.at(2), 0);
  EXPECT_EQ(regs.at(3), 0);
  EXPECT_EQ(regs.at(4), 4);
  EXPECT_EQ(regs.at(5), 3);
  for (const Copy& m : moves) EXPECT_FALSE(m.dst == m.src);
}

IrInst inst(Op op, std::vector<IrReg> regs) { return {op, std::move(regs), {}, 0}; }

TEST(CopyCoalescing, WritesAResultStraightIntoItsDestination) {
  IrProgram p;
  p.virtualRegisters = 2;
  p.code = {inst(Op::FADD, {v(0), k(0), k(1)}), inst(Op::MOV, {out(0), v(0)}),
            inst(Op::FMUL, {v(1), k(0), k(1)}), inst(Op::MOV, {out(1), v(1)}), inst(Op::MOV, {out(2), v(1)})};
  compiler::coalesceCopies(p);
  ASSERT_EQ(p.code.size(), 4u);
  EXPECT_EQ(p.code[0].regs[0], out(0));  // fadd out0
  EXPECT_EQ(p.code[1].regs[0], v(1));    // v1 has two uses: kept
}

TEST(CopyCoalescing, KeepsTheCopyAcrossControlFlowOrAnInterveningUse) {
  IrProgram p;
  p.virtualRegisters = 2;
  p.code = {inst(Op::FADD, {v(0), k(0), k(1)}), inst(Op::IF, {k(0)}), inst(Op::MOV, {out(0), v(0)}),
            inst(Op::ENDIF, {}), inst(Op::FADD, {v(1), k(0), k(1)}), inst(Op::FMUL, {out(1), out(1), k(0)}),
            inst(Op::MOV, {out(1), v(1)})};
  const size_t before = p.code.size();
  compiler::coalesceCopies(p);
  EXPECT_EQ(p.code.size(), before);
}

TEST(MadFusion, AProductUsedOnlyByASumBecomesOneMad) {
  IrProgram p;
  p.virtualRegisters = 4;
  p.code = {inst(Op::FMUL, {v(0), k(0), k(1)}), inst(Op::FADD, {v(1), v(0), k(2)}),   // t + c
            inst(Op::FMUL, {v(2), k(1), k(2)}), inst(Op::FADD, {v(3), k(0), v(2)}),   // c + t
            inst(Op::MOV, {out(0), v(1)}), inst(Op::MOV, {out(1), v(3)})};
  compiler::fuseMultiplyAdds(p);
  ASSERT_EQ(p.code.size(), 4u);
  EXPECT_EQ(p.code[0].op, Op::MAD);
  EXPECT_EQ(p.code[0].regs, (std::vector<IrReg>{v(1), k(0), k(1), k(2)}));
  EXPECT_EQ(p.code[1].op, Op::MAD);
  EXPECT_EQ(p.code[1].regs, (std::vector<IrReg>{v(3), k(1), k(2), k(0)}));
}

TEST(MadFusion, KeepsAProductWithOtherUsesOrAcrossControlFlowOrAChangedOperand) {
  IrProgram p;
  p.virtualRegisters = 7;
  p.code = {inst(Op::FMUL, {v(0), k(0), k(1)}), inst(Op::FADD, {v(1), v(0), k(2)}),   // v0 used twice
            inst(Op::MOV, {out(0), v(0)}),
            inst(Op::FMUL, {v(2), k(0), k(1)}), inst(Op::IF, {k(0)}),                 // across an if
            inst(Op::FADD, {v(3), v(2), k(2)}), inst(Op::ENDIF, {}),
            inst(Op::FMUL, {v(4), out(1), k(1)}), inst(Op::FMUL, {out(1), k(0), k(0)}),  // out1 rewritten
            inst(Op::FADD, {v(5), v(4), k(2)}),
            inst(Op::MOV, {out(2), v(1)}), inst(Op::MOV, {out(3), v(3)}), inst(Op::MOV, {out(4), v(5)})};
  const auto before = p.code;
  compiler::fuseMultiplyAdds(p);
  ASSERT_EQ(p.code.size(), before.size());
  for (size_t i = 0; i < before.size(); ++i) EXPECT_EQ(p.code[i].op, before[i].op) << i;
}

// A phi (a value defined on both sides of an if) copied into an output:
// both sides write the output instead, unless something could see the
// difference.
TEST(CopyCoalescing, APhiCopiedIntoAnOutputIsWrittenThereOnBothSides) {
  auto phiProgram = [](std::vector<IrInst> before) {
    IrProgram p;
    p.virtualRegisters = 1;
    p.outputRegisters = 2;
    p.code = std::move(before);
    for (IrInst i : {inst(Op::IF, {k(0)}), inst(Op::FADD, {v(0), k(0), k(1)}), inst(Op::ELSE, {}),
                     inst(Op::FMUL, {v(0), k(0), k(1)}), inst(Op::ENDIF, {}), inst(Op::MOV, {out(0), v(0)})})
      p.code.push_back(i);
    return p;
  };
  IrProgram merged = phiProgram({});
  compiler::coalesceCopies(merged);
  ASSERT_EQ(merged.code.size(), 5u);
  EXPECT_EQ(merged.code[1].regs[0], out(0));
  EXPECT_EQ(merged.code[3].regs[0], out(0));
  // The output read first (its old value matters), or a ret first (it would
  // see the output early): the copy stays.
  for (auto before : {std::vector<IrInst>{inst(Op::FADD, {out(1), out(0), k(0)})},
                      std::vector<IrInst>{inst(Op::IF, {k(1)}), inst(Op::RET, {}), inst(Op::ENDIF, {})}}) {
    IrProgram kept = phiProgram(before);
    const size_t size = kept.code.size();
    compiler::coalesceCopies(kept);
    EXPECT_EQ(kept.code.size(), size) << vm::info(before.front().op).mnemonic;
  }
  // Nor with a loop between the sides and the copy: the copy resets the
  // output on every trip, and the loop goes on to change it.
  IrProgram looped = phiProgram({});
  const IrInst copy = looped.code.back();
  looped.code.pop_back();
  for (IrInst i : {inst(Op::LOOP, {}), copy, inst(Op::FADD, {out(0), out(0), k(0)}), inst(Op::LOOPCONT, {}),
                   inst(Op::ENDLOOP, {})})
    looped.code.push_back(i);
  const size_t size = looped.code.size();
  compiler::coalesceCopies(looped);
  EXPECT_EQ(looped.code.size(), size);
}

TEST(RegisterAllocator, ReusesRegistersOfDeadValues) {
  IrProgram p;
  p.virtualRegisters = 4;
  p.code = {inst(Op::FADD, {v(0), k(0), k(1)}), inst(Op::FMUL, {v(1), v(0), v(0)}),   // v0 dies here
            inst(Op::FADD, {v(2), v(1), k(0)}), inst(Op::FADD, {v(3), v(2), v(1)}),     // v1, v2 die here
            inst(Op::MOV, {out(0), v(3)})};
  const compiler::Allocation a = compiler::allocateRegisters(p);
  EXPECT_EQ(a.temporaries, 2u);
  EXPECT_EQ(a.physical[1], a.physical[0]);  // written by the instruction that reads v0 last
  EXPECT_NE(a.physical[2], a.physical[1]);
}

TEST(RegisterAllocator, KeepsValuesAliveAcrossTheLoopsTheyCross) {
  IrProgram p;
  p.virtualRegisters = 3;
  // v0 is defined before the loop and read inside it: it must survive every
  // iteration, so v1 (defined and dead inside the loop, after v0's last read)
  // cannot take its register. v2 is loop-carried: read at the top, written at the end.
  p.code = {inst(Op::FADD, {v(0), k(0), k(1)}), inst(Op::MOV, {v(2), k(0)}), inst(Op::LOOP, {}),
            inst(Op::FADD, {v(2), v(2), v(0)}), inst(Op::FMUL, {v(1), v(2), k(0)}), inst(Op::MOV, {out(0), v(1)}),
            inst(Op::LOOPCONT, {}), inst(Op::ENDLOOP, {}), inst(Op::MOV, {out(1), v(2)})};
  const compiler::Allocation a = compiler::allocateRegisters(p);
  EXPECT_NE(a.physical[1], a.physical[0]);
  EXPECT_NE(a.physical[1], a.physical[2]);
  EXPECT_EQ(a.temporaries, 3u);
}

::testing::AssertionResult failsWith(const char* sample, const compiler::Limits& limits, const std::string& text) {
  auto shader = compile(readSample(sample), Stage::Vertex, compiler::Mode::Auto, limits);
  const std::string log = compiler::format(shader.diagnostics);
  if (!shader.ok() && log.find(text) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << (shader.ok() ? "compiled" : log);
}

TEST(BytecodeLimits, ProgramLengthOverTheLimitIsACompileError) {
  compiler::Limits limits;
  limits.maxInstructions = 10;
  EXPECT_TRUE(failsWith("spot_light.vert", limits, "instructions, over the limit of 10 by"));
}

TEST(BytecodeLimits, TemporaryRegistersOverTheLimitIsACompileError) {
  compiler::Limits limits;
  limits.maxTemporaryRegisters = 8;
  EXPECT_TRUE(failsWith("fixed_function.vert", limits, "needs 28 temporary registers, over the limit of 8 by 20"));
  limits.maxTemporaryRegisters = 28;
  EXPECT_TRUE(compiles(compile(readSample("fixed_function.vert"), Stage::Vertex, compiler::Mode::Auto, limits)));
}

// Appendix A in the bytecode: after optimisation a sampler array or an
// attribute must still be indexed by a constant (relaxed mode lets the
// source through; the lowering does not).
TEST(AppendixAInTheBytecode, ASamplerArrayIndexedByAUniformFails) {
  auto shader = compile(R"(#version 400
uniform sampler2D u_tex[2];
uniform int u_which;
out vec4 o_color;
void main() {
  o_color = texture(u_tex[u_which], vec2(0.5));
})", Stage::Fragment);
  EXPECT_TRUE(failsAt(shader, 6, 0, "sampler array 'u_tex' must be indexed by a constant expression"));
}

TEST(AppendixAInTheBytecode, AnAttributeMatrixIndexedByAVaryingFails) {
  auto shader = compile(R"(#version 300 es
in mat4 a_m;
in float a_i;
void main() {
  gl_Position = a_m[int(a_i)];
})");
  EXPECT_TRUE(failsAt(shader, 5, 0, "attribute 'a_m' must be indexed by a constant expression"));
}

TEST(AppendixAInTheBytecode, ALoopIndexThatBecomesConstantPasses) {
  // Unrolling makes every index constant, so this samples two units.
  EXPECT_TRUE(compiles(compile(R"(
precision mediump float;
uniform sampler2D u_tex[2];
void main() {
  vec4 c = vec4(0.0);
  for (int i = 0; i < 2; i++) c += texture2D(u_tex[i], vec2(0.5));
  gl_FragColor = c;
})", Stage::Fragment)));
}

}  // namespace
}  // namespace lanevm::test
