// The assembler (vm/Assembler.h) reads back what the disassembler writes,
// links jumps written "@" from the nesting, and names the line of what it
// cannot read.
#include <gtest/gtest.h>

#include "ProgramBuilder.h"
#include "TestUtil.h"
#include "vm/Disassembler.h"

namespace lanevm::test {
namespace {

// Every part of a program that its disassembly shows comes back the same:
// the code to the bit, the layout, the constants, the tables, the line marks
// and the preshader.
TEST(Assembler, ReadsBackTheDisassemblyOfEverySeedShader) {
  for (const char* s : kSeedShaders) {
    SCOPED_TRACE(s);
    Stage stage = Stage::Vertex;
    compiler::stageFromFileName(s, stage);
    const auto shader = compile(readSample(s), stage);
    ASSERT_TRUE(shader.ok());
    const vm::StageCode& p = shader.program->program();
    vm::StageCode q;
    std::string error;
    ASSERT_TRUE(vm::assemble(vm::disassemble(p), q, error)) << error;
    EXPECT_EQ(q.stage, p.stage);
    EXPECT_EQ(q.code, p.code);
    EXPECT_EQ(q.preshader, p.preshader);
    EXPECT_EQ(q.derivedUniforms, p.derivedUniforms);
    EXPECT_EQ(q.constants, p.constants);
    EXPECT_EQ(q.layout.total(), p.layout.total());
    EXPECT_EQ(q.layout.inputBase(), p.layout.inputBase());
    EXPECT_EQ(q.layout.temporaryBase(), p.layout.temporaryBase());
    EXPECT_EQ(q.uniforms, p.uniforms);
    EXPECT_EQ(q.inputs, p.inputs);
    EXPECT_EQ(q.outputs, p.outputs);
    EXPECT_EQ(q.samplers, p.samplers);
    EXPECT_EQ(q.lines, p.lines);
    EXPECT_EQ(q.preshaderLines, p.preshaderLines);
    EXPECT_EQ(q.sourceName, p.sourceName);
  }
}

// A loop whose targets the assembler links: out0 = the number of doublings
// of in0 that stay below 100 (with continue and an if/else inside).
TEST(Assembler, LinksJumpsWrittenAsAt) {
  const vm::StageCode p = assembled(R"(
      ; registers: 3 constant, 0 uniform, 1 input, 1 output, 2 temporary
      ; c0 = 100
      ; c1 = 1
      ; c2 = 2
      mov r0, in0
      loop
        fle r1, c0, r0
        break.if r1, @
        fmul r0, r0, c2
        fadd out0, out0, c1
        if r1, @
          break @
        else @
          continue @
        endif
      loopcont
      endloop @
    )");
  for (uint32_t units = 0, pc = 0; pc < p.code.size(); pc += units) {
    units = vm::instructionUnits(vm::Op(p.code[pc]));
    if (vm::isJump(vm::Op(p.code[pc]))) {
      EXPECT_NE(p.code[pc + units - 2], 0) << vm::info(vm::Op(p.code[pc])).mnemonic << " at " << pc << " was not linked";
    }
  }
  const std::vector<uint32_t> in = {bits(1), bits(30), bits(200)};
  const std::vector<uint32_t> out = ProgramBuilder(p).run(in, 3);
  ASSERT_EQ(out.size(), 3u);
  EXPECT_EQ(floatOf(out[0]), 7.0f);  // 1, 2, ... 64 < 100 <= 128
  EXPECT_EQ(floatOf(out[1]), 2.0f);  // 30, 60 < 100 <= 120
  EXPECT_EQ(floatOf(out[2]), 0.0f);
}

TEST(Assembler, ErrorsNameTheLine) {
  vm::StageCode p;
  std::string error;
  const std::string layout = "; registers: 0 constant, 0 uniform, 1 input, 1 output, 0 temporary\n";
  EXPECT_FALSE(vm::assemble(layout + "mov out0, in0\nfrobnicate out0\n", p, error));
  EXPECT_EQ(error, "line 3: unknown instruction 'frobnicate'");
  EXPECT_FALSE(vm::assemble(layout + "fadd out0, in0\n", p, error));
  EXPECT_EQ(error, "line 2: fadd takes 3 operands, given 2");
  EXPECT_FALSE(vm::assemble(layout + "mov out0, x7\n", p, error));
  EXPECT_EQ(error, "line 2: 'x7' is not a register (c, u, in, out or r and a number)");
  EXPECT_FALSE(vm::assemble(layout + "ldx out0, in0, in0, 4, stride=1\n", p, error));
  EXPECT_EQ(error, "line 2: operand 4 of ldx should read like 'n=1', not '4'");
  EXPECT_FALSE(vm::assemble("mov out0, in0\n", p, error));
  EXPECT_EQ(error, "no registers line before the code");
}

}  // namespace
}  // namespace lanevm::test
