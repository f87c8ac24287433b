// The back-end passes one at a time, on IR built by hand: parallel copies,
// copy coalescing, register allocation; then the limits and rules the
// lowering and the emitter enforce, through the whole compiler.
#include <gtest/gtest.h>

#include <bit>
#include <map>
#include <sstream>

#include "TestUtil.h"
#include "compiler/ir/CopyCoalescing.h"
#include "compiler/ir/IrLiveness.h"
#include "compiler/ir/IrText.h"
#include "compiler/ir/IrValidator.h"
#include "compiler/ir/IntegerPowers.h"
#include "compiler/ir/MadFusion.h"
#include "compiler/ir/PrecisionEmulation.h"
#include "compiler/lowering/ParallelCopy.h"
#include "compiler/ir/RegisterAllocator.h"

namespace lanevm::test {
namespace {

using compiler::Copy;
using compiler::IrInst;
using compiler::IrCode;
using compiler::IrReg;
using compiler::Space;
using vm::Op;

IrReg v(uint32_t i) { return {Space::Virtual, i}; }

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

// The IR of `text` (compiler/IrText.h), which must be valid.
IrCode ir(std::string_view text) {
  IrCode p;
  std::string error;
  EXPECT_TRUE(compiler::parseIr(text, p, error)) << error;
  EXPECT_EQ(compiler::validateIr(p), "") << text;
  return p;
}

// The instruction lines of IR text, trimmed: comments, blank lines and
// indentation do not count.
std::string instructions(std::string_view text) {
  std::string out;
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find(';', 1));
    const size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == ';') continue;
    out += line.substr(start, line.find_last_not_of(" \t") - start + 1) + "\n";
  }
  return out;
}

// A pass turns `before` into `after`, as SPIRV-Tools' pass fixtures check:
// the printed IR after the pass, instruction for instruction, and still valid.
::testing::AssertionResult transforms(void (*pass)(IrCode&), std::string_view before, std::string_view after) {
  IrCode p = ir(before);
  pass(p);
  const std::string got = compiler::printIr(p);
  if (const std::string broken = compiler::validateIr(p); !broken.empty())
    return ::testing::AssertionFailure() << "the pass left invalid IR: " << broken << "\n" << got;
  if (instructions(got) != instructions(after))
    return ::testing::AssertionFailure() << "expected:\n" << instructions(after) << "got:\n" << instructions(got);
  return ::testing::AssertionSuccess();
}

TEST(CopyCoalescing, WritesAResultStraightIntoItsDestination) {
  EXPECT_TRUE(transforms(compiler::coalesceCopies, R"(
      fadd %0, c0, c1
      mov out0, %0
      fmul %1, c0, c1
      mov out1, %1
      mov out2, %1      ; %1 has two uses: kept
    )", R"(
      fadd out0, c0, c1
      fmul %1, c0, c1
      mov out1, %1
      mov out2, %1
    )"));
}

TEST(CopyCoalescing, KeepsTheCopyAcrossControlFlowOrAnInterveningUse) {
  const char* kept = R"(
      fadd %0, c0, c1
      if c0
        mov out0, %0
      endif
      fadd %1, c0, c1
      fmul out1, out1, c0
      mov out1, %1
    )";
  EXPECT_TRUE(transforms(compiler::coalesceCopies, kept, kept));
}

TEST(MadFusion, AProductUsedOnlyByASumBecomesOneMad) {
  EXPECT_TRUE(transforms(compiler::fuseMultiplyAdds, R"(
      fmul %0, c0, c1
      fadd %1, %0, c2     ; t + c
      fmul %2, c1, c2
      fadd %3, c0, %2     ; c + t
      mov out0, %1
      mov out1, %3
    )", R"(
      mad %1, c0, c1, c2
      mad %3, c1, c2, c0
      mov out0, %1
      mov out1, %3
    )"));
}

TEST(MadFusion, KeepsAProductWithOtherUsesOrAcrossControlFlowOrAChangedOperand) {
  const char* kept = R"(
      fmul %0, c0, c1
      fadd %1, %0, c2     ; %0 is used twice
      mov out0, %0
      fmul %2, c0, c1
      if c0               ; across an if
        fadd %3, %2, c2
      endif
      fmul %4, out1, c1
      fmul out1, c0, c0   ; out1 rewritten between the product and the sum
      fadd %5, %4, c2
      mov out2, %1
      mov out3, %3
      mov out4, %5
    )";
  EXPECT_TRUE(transforms(compiler::fuseMultiplyAdds, kept, kept));
}

// x^2 one multiply, x^5 a squaring twice and one by x, x^16 four squarings;
// 2.5 and 17 are left to pow, x^1 is a copy.
TEST(IntegerPowers, AWholeConstantExponentUpTo16BecomesMultiplies) {
  EXPECT_TRUE(transforms(compiler::expandIntegerPowers, R"(
      ; registers: 6 constant, 0 uniform, 1 input, 6 output, 0 local, 0 virtual; 0 derived
      ; c0 = 2.0
      ; c1 = 5.0
      ; c2 = 16.0
      ; c3 = 2.5
      ; c4 = 17.0
      ; c5 = 1.0
      pow out0, in0, c0
      pow out1, in0, c1
      pow out2, in0, c2
      pow out3, in0, c3    ; not whole
      pow out4, in0, c4    ; over 16
      pow out5, in0, c5
    )", R"(
      fmul out0, in0, in0
      fmul %0, in0, in0
      fmul %1, %0, %0
      fmul out1, %1, in0
      fmul %2, in0, in0
      fmul %3, %2, %2
      fmul %4, %3, %3
      fmul out2, %4, %4
      pow out3, in0, c3
      pow out4, in0, c4
      mov out5, in0
    )"));
}

TEST(PrecisionEmulation, AMarkedCopyRoundsItsSourceAndAMarkedOperationItsResult) {
  EXPECT_TRUE(transforms(compiler::emulatePrecision, R"(
      fmul %0, in0, in1
      mediump mov %1, %0
      mediump fadd %2, %1, in2
      mov out0, %1
      mov out1, %2
    )", R"(
      fmul %0, in0, in1
      f2h %3, %0
      h2f %1, %3
      fadd %4, %1, in2
      f2h %5, %4
      h2f %2, %5
      mov out0, %1
      mov out1, %2
    )"));
}

TEST(PrecisionEmulation, LowpIsStepsOf2ToTheMinus8WithinPlusMinus2) {
  IrCode p = ir(R"(
      ; registers: 1 constant, 0 uniform, 1 input, 1 output, 0 local, 1 virtual; 0 derived
      ; c0 = 2.0
      lowp mov %0, in0
      mov out0, %0
    )");
  compiler::emulatePrecision(p);
  EXPECT_EQ(compiler::validateIr(p), "");
  EXPECT_EQ(instructions(compiler::printIr(p)), instructions(R"(
      fmul %1, in0, c1
      roundeven %2, %1
      fmul %3, %2, c2
      clamp %0, %3, c3, c0
      mov out0, %0
    )"));
  // 2.0 was in the pool already and is shared; 256, 1/256 and -2 are added.
  EXPECT_EQ(p.constants, (std::vector<uint32_t>{std::bit_cast<uint32_t>(2.0f), std::bit_cast<uint32_t>(256.0f),
                                                std::bit_cast<uint32_t>(1.0f / 256.0f),
                                                std::bit_cast<uint32_t>(-2.0f)}));
}

TEST(PrecisionEmulation, AMarkOnAnInstructionWithoutOneResultIsInvalidIr) {
  IrCode p;
  std::string error;
  ASSERT_TRUE(compiler::parseIr(R"(
      mediump if in0
      endif
    )", p, error)) << error;
  EXPECT_NE(compiler::validateIr(p).find("no one result"), std::string::npos) << compiler::validateIr(p);
}

// A phi (a value defined on both sides of an if) copied into an output:
// both sides write the output instead, unless something could see the
// difference.
TEST(CopyCoalescing, APhiCopiedIntoAnOutputIsWrittenThereOnBothSides) {
  const std::string phi = R"(
      if c0
        fadd %0, c0, c1
      else
        fmul %0, c0, c1
      endif
    )";
  EXPECT_TRUE(transforms(compiler::coalesceCopies, phi + "mov out0, %0", R"(
      if c0
        fadd out0, c0, c1
      else
        fmul out0, c0, c1
      endif
    )"));
  // The output read first (its old value matters), or a ret first (it would
  // see the output early): the copy stays.
  for (const std::string before : {"fadd out1, out0, c0\n", "if c1\nret\nendif\n"}) {
    const std::string kept = before + phi + "mov out0, %0";
    EXPECT_TRUE(transforms(compiler::coalesceCopies, kept, kept)) << before;
  }
  // Nor with a loop between the sides and the copy: the copy resets the
  // output on every trip, and the loop goes on to change it.
  const std::string looped = phi + "loop\nmov out0, %0\nfadd out0, out0, c0\nloopcont\nendloop\n";
  EXPECT_TRUE(transforms(compiler::coalesceCopies, looped, looped));
}

// Where an invocation can go: an if's sides exclude each other, else jumps
// to the endif, endloop back to the loop's first instruction, break past
// the endloop, ret nowhere.
TEST(IrLiveness, SuccessorsFollowTheNesting) {
  const IrCode p = ir(R"(
      if c0          ; 0
        fadd %0, c0, c1
      else           ; 2
        fmul %0, c0, c1
      endif          ; 4
      loop           ; 5
        break.if %0  ; 6
        loopcont     ; 7
      endloop        ; 8
      ret            ; 9
      mov out0, %0   ; 10
    )");
  const std::vector<std::vector<uint32_t>> expected = {{1, 3}, {2}, {4}, {4}, {5}, {6}, {7, 9}, {8}, {6}, {}, {11}};
  EXPECT_EQ(compiler::successorsOf(p.code), expected);
}

TEST(IrLiveness, SidesOfAnIfAndTheBackEdgeOfALoop) {
  const IrCode p = ir(R"(
      fadd %0, c0, c1  ; 0
      if c0            ; 1
        fmul %1, %0, c1
      else             ; 3
        mov %1, c0     ; 4: %0 is not needed on this side
      endif            ; 5
      loop             ; 6
        fadd %2, %1, c0
        break.if c0    ; 8
        mov %1, %2     ; 9: carried around the back edge
        loopcont       ; 10
      endloop          ; 11
      mov out0, %2     ; 12
    )");
  const compiler::Liveness live(p, {0, 1, 2});
  EXPECT_TRUE(live.liveAfter(0, 0));
  EXPECT_TRUE(live.liveAfter(1, 0));   // the then side reads it
  EXPECT_FALSE(live.liveAfter(4, 0));  // not after the else side's copy
  EXPECT_FALSE(live.liveAfter(2, 0));
  EXPECT_TRUE(live.liveAfter(9, 1));   // read again after endloop goes back
  EXPECT_TRUE(live.liveAfter(8, 2));   // the break leads to its use
  EXPECT_FALSE(live.liveAfter(9, 2));  // rewritten before anything reads it
  EXPECT_FALSE(live.liveAtEntry(0));
  EXPECT_FALSE(live.liveAtEntry(1));
}

// A phi's copy on one side of an if: the value and the phi never need to
// be apart, so they become one register and the copy goes; and likewise a
// value carried around a loop.
//
// A phi of an if: %1 is %0 times c1, or %0 itself.
const std::string kPhiOfAnIf = R"(
      fadd %0, c0, c1
      if c0
        fmul %1, %0, c1
      else
        mov %1, %0
      endif
    )";
// A value carried around a loop: %0 is the value entering each trip, %1 the
// one leaving it.
const std::string kCarriedAroundALoop = R"(
      fadd %0, c0, c1
      loop
        fadd %1, %0, c1
        break.if c0
        mov %0, %1
        loopcont
      endloop
    )";

TEST(CopyCoalescing, NonInterferingCopiesBecomeOneRegister) {
  EXPECT_TRUE(transforms(compiler::coalesceCopies, kPhiOfAnIf + "fadd out0, %1, c0\nfadd out1, %1, c1", R"(
      fadd %0, c0, c1
      if c0
        fmul %0, %0, c1
      else
      endif
      fadd out0, %0, c0
      fadd out1, %0, c1
    )"));
  EXPECT_TRUE(transforms(compiler::coalesceCopies, kCarriedAroundALoop + "fadd out0, %1, c0", R"(
      fadd %1, c0, c1
      loop
        fadd %1, %1, c1
        break.if c0
        loopcont
      endloop
      fadd out0, %1, c0
    )"));
}

TEST(CopyCoalescing, KeepsCopiesBetweenValuesThatMustStayApart) {
  // The source is read after the phi is written.
  const std::string usedAfter = kPhiOfAnIf + "fadd out0, %1, %0\nfadd out1, %1, c1";
  EXPECT_TRUE(transforms(compiler::coalesceCopies, usedAfter, usedAfter));
  // Both values are needed when the loop ends.
  const std::string bothLive = kCarriedAroundALoop + "fadd out0, %0, %1";
  EXPECT_TRUE(transforms(compiler::coalesceCopies, bothLive, bothLive));
  // The source is read before any write when c0 is false (it reads 0).
  const char* readFirst = R"(
      if c0
        fadd %0, c0, c1
      endif
      mov %1, %0
      fadd out0, %1, c0
      fadd out1, %1, c1
    )";
  EXPECT_TRUE(transforms(compiler::coalesceCopies, readFirst, readFirst));
  // One instruction writes both.
  const char* oneWriter = R"(
      nrm3 %0, %1, %2, c0, c1, c2
      mov %3, %0
      fadd %0, %1, c0
      fadd out0, %3, %0
      fadd out1, %2, c1
    )";
  EXPECT_TRUE(transforms(compiler::coalesceCopies, oneWriter, oneWriter));
}

TEST(RegisterAllocator, ReusesRegistersOfDeadValues) {
  const IrCode p = ir(R"(
      fadd %0, c0, c1
      fmul %1, %0, %0    ; %0 dies here
      fadd %2, %1, c0
      fadd %3, %2, %1    ; %1 and %2 die here
      mov out0, %3
    )");
  const compiler::Allocation a = compiler::allocateRegisters(p);
  EXPECT_EQ(a.temporaries, 2u);
  // %1 takes the register of %0, whose last read is the instruction writing it.
  EXPECT_EQ(instructions(compiler::printIr(p, a)), instructions(R"(
      fadd r0, c0, c1
      fmul r0, r0, r0
      fadd r1, r0, c0
      fadd r0, r1, r0
      mov out0, r0
    )"));
}

TEST(RegisterAllocator, KeepsValuesAliveAcrossTheLoopsTheyCross) {
  // %0 is defined before the loop and read inside it: it must survive every
  // iteration, so %1 (defined and dead inside the loop, after %0's last read)
  // cannot take its register. %2 is loop-carried: read at the top, written at the end.
  const IrCode p = ir(R"(
      fadd %0, c0, c1
      mov %2, c0
      loop
        fadd %2, %2, %0
        fmul %1, %2, c0
        mov out0, %1
      loopcont
      endloop
      mov out1, %2
    )");
  const compiler::Allocation a = compiler::allocateRegisters(p);
  EXPECT_NE(a.physical[1], a.physical[0]);
  EXPECT_NE(a.physical[1], a.physical[2]);
  EXPECT_EQ(a.temporaries, 3u);
}

// The IR's text reads back to the same IR, and the validator names what is
// broken in IR that a pass must never leave.
TEST(IrText, PrintsAndReadsBackTheSameProgram) {
  const IrCode p = ir(R"(
      ; registers: 2 constant, 8 uniform, 2 input, 4 output, 4 local, 3 virtual; 1 derived
      ; c0 = 1.5
      ; c1 = nan | 0x7fc00001
      ; sampler slot 0: samplerCube s
      ; preshader
      fmul u7, u0, c0
      ; code
      ; line 4
      ldx %0, u0, in0, n=4, stride=1
      stx l0, %0, in1, n=4, stride=1
      texcube out0, out1, out2, out3, slot 0, %0, c0, c1
      ; line 5
      loop
        break.if %0
        fadd %1, %0, u7
      loopcont
      endloop
      mov %2, %1
    )");
  const std::string text = compiler::printIr(p);
  IrCode q;
  std::string error;
  ASSERT_TRUE(compiler::parseIr(text, q, error)) << error;
  EXPECT_EQ(compiler::printIr(q), text);
  EXPECT_EQ(q.constants, (std::vector<uint32_t>{0x3fc00000u, 0x7fc00001u}));
  EXPECT_EQ(q.code[0].line, 4u);
  EXPECT_EQ(q.code[3].line, 5u);
  EXPECT_EQ(q.preshader.size(), 1u);
}

TEST(IrValidator, NamesWhatIsBroken) {
  auto broken = [](std::string_view text) {
    IrCode p;
    std::string error;
    EXPECT_TRUE(compiler::parseIr(text, p, error)) << error;
    return compiler::validateIr(p);
  };
  const std::string layout = "; registers: 1 constant, 2 uniform, 1 input, 1 output, 2 local, 2 virtual; 1 derived\n";
  EXPECT_EQ(broken(layout + "mov out0, %1"), "%1 is read but never written");
  EXPECT_EQ(broken(layout + "mov in0, c0"), "instruction 0 (mov): writes in0, which is read-only");
  EXPECT_EQ(broken(layout + "mov out0, in3"), "instruction 0 (mov): register in3 is outside its space of 1");
  EXPECT_EQ(broken(layout + "ldx %0, l1, in0, n=2, stride=1\nmov out0, %0"),
            "instruction 0 (ldx): register l1 (to index 2) is outside its space of 2");
  EXPECT_EQ(broken(layout + "; preshader\nmov u0, c0"), "preshader: instruction 0 (mov): writes u0, not a derived uniform");
  EXPECT_EQ(broken(layout + "; preshader\nfadd u1, in0, c0"), "preshader: instruction 0 (fadd): reads in0, not a constant or a uniform");
  EXPECT_EQ(broken(layout + "loop\nendloop"), "instruction 1 (endloop): loop without a loopcont");
  EXPECT_EQ(broken(layout + "break"), "instruction 0 (break): break outside a loop");
  EXPECT_EQ(broken(layout + "if c0"), "if at offset 0 is never closed");
  EXPECT_EQ(broken(layout + "kill"), "instruction 0 (kill): only in a fragment shader");
  EXPECT_EQ(broken(layout + "tex2d out0, %0, %1, %1, slot 0, c0, c0"), "instruction 0 (tex2d): sampler slot 0 does not exist");
  IrCode wrongArity = ir(layout + "mov out0, c0");
  wrongArity.code[0].regs.pop_back();
  EXPECT_EQ(compiler::validateIr(wrongArity), "instruction 0 (mov): takes 2 registers and 0 immediates, has 1 and 0");
}

// With CompileOptions::trace, every pass that ran is kept by name, in order.
TEST(Pipeline, TraceKeepsEachPassInOrder) {
  compiler::CompileOptions options;
  options.trace = true;
  const auto shader = compiler::compileGlsl(readSample("spot_light.vert"), options);
  ASSERT_TRUE(shader.ok());
  std::vector<std::string> passes;
  for (const auto& t : shader.trace) passes.push_back(t.pass);
  EXPECT_EQ(passes, std::vector<std::string>(std::begin(compiler::kTracedPasses), std::end(compiler::kTracedPasses)));
  auto after = [&](std::string_view pass) {
    for (const auto& t : shader.trace)
      if (t.pass == pass) return t.text;
    return std::string();
  };
  EXPECT_NE(after("spirv").find("OpFunctionCall"), std::string::npos);  // glslang's SPIR-V, before inlining
  EXPECT_NE(after("preshader").find("; preshader"), std::string::npos);  // spot_light has a preshader
  EXPECT_NE(shader.trace.back().text.find(" r0"), std::string::npos);         // allocated registers
}

// Every pass that ran is timed, in the table's order: the traced ones among
// them in kTracedPasses' order, and a compile that stops at a pass times
// the passes up to it and no further.
TEST(Pipeline, EachPassThatRanIsTimedInOrder) {
  const auto shader = compiler::compileGlsl(readSample("spot_light.vert"), compiler::CompileOptions());
  ASSERT_TRUE(shader.ok());
  std::vector<std::string> timed;
  double total = 0;
  for (const auto& t : shader.timings) {
    timed.push_back(t.pass);
    EXPECT_GE(t.seconds, 0.0) << t.pass;
    total += t.seconds;
  }
  EXPECT_GT(total, 0.0);
  EXPECT_EQ(timed.back(), "emit");
  size_t next = 0;  // the traced passes appear among the timed ones, in order
  for (const std::string& pass : timed)
    if (next < compiler::kTracedPasses.size() && pass == compiler::kTracedPasses[next]) ++next;
  EXPECT_EQ(next, compiler::kTracedPasses.size());
  const auto broken = compiler::compileGlsl("void main() { gl_Position = vec4(undeclared); }", compiler::CompileOptions());
  ASSERT_FALSE(broken.ok());
  ASSERT_FALSE(broken.timings.empty());
  EXPECT_LT(broken.timings.size(), shader.timings.size());
  EXPECT_EQ(std::find_if(broken.timings.begin(), broken.timings.end(),
                         [](const compiler::PassTime& t) { return std::string(t.pass) == "emit"; }),
            broken.timings.end());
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

// Appendix A in the bytecode: after optimisation an attribute must still be
// indexed by a constant (relaxed mode lets the source through; the lowering
// does not). A sampler array indexed at run time (GLSL 4.00's dynamically
// uniform index, or an ES 1.00 loop index that did not unroll) samples every
// slot and selects: one texture row a slot.
TEST(AppendixAInTheBytecode, ASamplerArrayIndexedAtRunTimeSamplesEverySlot) {
  auto shader = compile(R"(#version 400
uniform sampler2D u_tex[3];
uniform int u_which;
out vec4 o_color;
void main() {
  o_color = texture(u_tex[u_which], vec2(0.5));
})", Stage::Fragment);
  ASSERT_TRUE(compiles(shader));
  size_t rows = 0, selects = 0;
  const std::vector<uint16_t>& code = shader.program->program().code;
  for (size_t pc = 0; pc < code.size(); pc += vm::instructionUnits(vm::Op(code[pc]))) {
    rows += vm::Op(code[pc]) == vm::Op::TEX2DGRAD;
    selects += vm::Op(code[pc]) == vm::Op::SELECT;
  }
  EXPECT_EQ(rows, 3u);
  EXPECT_EQ(selects, 2u * 4u);
}

// Every sampler type of GLSL ES 3.00 compiles in both stages, its lookups
// and textureSize too, and is reflected by its GLSL name: none is refused.
TEST(Samplers, EveryEs300SamplerTypeCompilesInBothStages) {
  const std::pair<const char*, const char*> samplers[] = {
      {"sampler2D", "vec2"},         {"sampler3D", "vec3"},          {"samplerCube", "vec3"},
      {"sampler2DArray", "vec3"},    {"sampler2DShadow", "vec3"},    {"samplerCubeShadow", "vec4"},
      {"sampler2DArrayShadow", "vec4"}, {"isampler2D", "vec2"},      {"isampler3D", "vec3"},
      {"isamplerCube", "vec3"},      {"isampler2DArray", "vec3"},    {"usampler2D", "vec2"},
      {"usampler3D", "vec3"},        {"usamplerCube", "vec3"},       {"usampler2DArray", "vec3"}};
  for (const auto& [type, coordinate] : samplers) {
    for (Stage stage : {Stage::Vertex, Stage::Fragment}) {
      const std::string out = stage == Stage::Vertex ? "gl_Position" : "o";
      const std::string source = std::string("#version 300 es\nprecision highp float;\nuniform highp ") + type +
                                 " s;\n" + (stage == Stage::Fragment ? "out vec4 o;\n" : "") + "void main() { " + out +
                                 " = vec4(texture(s, " + coordinate + "(0.5))) + vec4(textureSize(s, 0).x); }\n";
      const auto shader = compile(source, stage);
      ASSERT_TRUE(shader.ok()) << type << "\n" << compiler::format(shader.diagnostics);
      ASSERT_EQ(shader.program->program().samplers.size(), 1u);
      bool reflected = false;
      for (const auto& u : shader.reflection.samplers) reflected = reflected || (u.name == "s" && glslName(u.type) == type);
      EXPECT_TRUE(reflected) << type;
    }
  }
}

// Appendix A asks attributes to be indexed by constant-index expressions,
// which the front end checks in strict mode. ES 3.00 indexes them freely,
// and so may the bytecode (tests/test_access_chains.cpp reads them).
TEST(AppendixAInTheBytecode, AnAttributeMatrixIndexedByAVaryingFailsInStrictModeOnly) {
  const std::string body = "\nattribute mat4 a_m;\nattribute float a_i;\nvoid main() {\n  gl_Position = a_m[int(a_i)];\n}\n";
  EXPECT_TRUE(failsAt(compile(body), 5, 21, "Appendix A: Non-constant-index-expression"));
  EXPECT_TRUE(compiles(compile(body, Stage::Vertex, compiler::Mode::Relaxed)));
  EXPECT_TRUE(compiles(compile("#version 300 es\nin mat4 a_m;\nin float a_i;\n"
                               "void main() {\n  gl_Position = a_m[int(a_i)];\n}\n")));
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
