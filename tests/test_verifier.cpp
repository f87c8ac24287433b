// The verifier rejects corrupt and hostile programs with a reason, and the
// .lvm format round-trips exactly and refuses damaged files.
#include <gtest/gtest.h>

#include <random>

#include "ProgramBuilder.h"
#include "TestUtil.h"
#include "vm/Serialization.h"

namespace lanevm::test {
namespace {

using vm::Op;

vm::Program compiled(const std::string& sample) {
  Stage stage = Stage::Vertex;
  compiler::stageFromFileName(sample, stage);
  auto shader = compile(readSample(sample), stage);
  EXPECT_TRUE(compiles(shader));
  return shader.ok() ? shader.program->program() : vm::Program{};
}

::testing::AssertionResult rejected(const vm::Program& p, const std::string& reason) {
  std::string error;
  if (vm::verify(p, error)) return ::testing::AssertionFailure() << "the verifier accepted it";
  if (error.find(reason) == std::string::npos)
    return ::testing::AssertionFailure() << "rejected for another reason: " << error;
  return ::testing::AssertionSuccess();
}

// Offset of the first instruction with opcode `op`.
uint32_t find(const vm::Program& p, Op op) {
  for (uint32_t pc = 0; pc < p.code.size(); pc += vm::instructionUnits(Op(p.code[pc])))
    if (Op(p.code[pc]) == op) return pc;
  ADD_FAILURE() << "no " << vm::info(op).mnemonic;
  return 0;
}

TEST(Verifier, AcceptsEverySeedShader) {
  for (const char* s : {"transform.vert", "directional_light.vert", "spot_light.vert", "cube_map_texgen.vert",
                        "skinning.vert", "texture_enable.vert", "texture_enable_const.vert", "fixed_function.vert",
                        "color.frag"}) {
    std::string error;
    EXPECT_TRUE(vm::verify(compiled(s), error)) << s << ": " << error;
  }
}

TEST(Verifier, RejectsTruncatedCode) {
  vm::Program p = compiled("spot_light.vert");
  p.code.pop_back();
  EXPECT_TRUE(rejected(p, "cut off by the end of the code"));
}

TEST(Verifier, RejectsABadOpcode) {
  vm::Program p = compiled("transform.vert");
  p.code[0] = uint16_t(vm::kOpCount);
  EXPECT_TRUE(rejected(p, "unknown opcode"));
  p.code[0] = uint16_t(Op::MOV) | 0x100;
  EXPECT_TRUE(rejected(p, "reserved bits"));
}

TEST(Verifier, RejectsARegisterOutOfRange) {
  vm::Program p = compiled("transform.vert");
  p.code[find(p, Op::DP4) + 2] = 60000;
  EXPECT_TRUE(rejected(p, "register 60000 is outside the register file"));
}

TEST(Verifier, RejectsWritesToReadOnlyRegions) {
  vm::Program p = compiled("transform.vert");
  p.code[find(p, Op::DP4) + 1] = uint16_t(p.layout.uniformBase());
  EXPECT_TRUE(rejected(p, "is read-only"));
}

TEST(Verifier, RejectsAJumpOutOfRange) {
  vm::Program p = compiled("spot_light.vert");
  const uint32_t at = find(p, Op::IF);
  p.code[at + 2] = uint16_t(p.code.size() + 100);
  EXPECT_TRUE(rejected(p, "jump target"));
  p = compiled("spot_light.vert");
  p.code[find(p, Op::ELSE) + 2] = 0xffff;  // the high half of the target
  EXPECT_TRUE(rejected(p, "jump target"));
}

TEST(Verifier, RejectsBrokenNesting) {
  vm::Program p = compiled("spot_light.vert");
  p.code[find(p, Op::ENDIF)] = uint16_t(Op::LOOPCONT);
  EXPECT_TRUE(rejected(p, "loopcont outside its loop"));
  ProgramBuilder b(0, 1, 0, {1});
  b.op(Op::ENDIF, {});
  EXPECT_TRUE(rejected(b.program(), "endif without a matching if"));
  ProgramBuilder open(0, 1, 0, {1});
  open.op(Op::LOOP, {});
  EXPECT_TRUE(rejected(open.program(), "is never closed"));
  ProgramBuilder stray(0, 1, 0);
  stray.op(Op::BREAK, {0});
  EXPECT_TRUE(rejected(stray.program(), "break outside a loop"));
  ProgramBuilder noCont(0, 1, 0);
  noCont.op(Op::LOOP, {}).op(Op::ENDLOOP, {1});
  EXPECT_TRUE(rejected(noCont.program(), "loop without a loopcont"));
}

TEST(Verifier, RejectsNestingDeeperThanTheMaskStacks) {
  ProgramBuilder b(0, 1, 0, {0});
  for (uint32_t i = 0; i <= vm::kMaxNesting; ++i) b.op(Op::IF, {b.c(0), 0});
  EXPECT_TRUE(rejected(b.program(), "nesting deeper than"));
}

TEST(Verifier, RejectsIndexedAccessesOutsideTheirRegion) {
  ProgramBuilder b(1, 1, 4, {});
  b.op(Op::LDX, {b.out(0), b.r(1), b.in(0), 4, 1});  // r1..r4: one past the end
  EXPECT_TRUE(rejected(b.program(), "outside the register file"));
  ProgramBuilder spans(1, 4, 4, {});
  spans.op(Op::LDX, {spans.out(0), spans.out(2), spans.in(0), 4, 1});  // out2..r1
  EXPECT_TRUE(rejected(spans.program(), "spans two register regions"));
  ProgramBuilder readOnly(4, 1, 0, {});
  readOnly.op(Op::STX, {readOnly.in(0), readOnly.in(1), readOnly.in(2), 2, 1});
  EXPECT_TRUE(rejected(readOnly.program(), "read-only region"));
  ProgramBuilder zero(1, 1, 1, {});
  zero.op(Op::LDX, {zero.out(0), zero.r(0), zero.in(0), 0, 1});
  EXPECT_TRUE(rejected(zero.program(), "at least 1"));
  // ldx4 reads four registers of the last element too: u0 + 4 + 3 = u7 is
  // the last uniform; with a stride of 5 the last element ends in the inputs.
  ProgramBuilder fits(1, 4, 0, {}, 8);
  fits.op(Op::LDX4, {fits.out(0), fits.out(1), fits.out(2), fits.out(3), fits.u(0), fits.in(0), 2, 4});
  std::string error;
  EXPECT_TRUE(fits.verify(error)) << error;
  ProgramBuilder past(1, 4, 0, {}, 8);
  past.op(Op::LDX4, {past.out(0), past.out(1), past.out(2), past.out(3), past.u(0), past.in(0), 2, 5});
  EXPECT_TRUE(rejected(past.program(), "spans two register regions"));
}

TEST(Verifier, RejectsBadSamplerSlots) {
  ProgramBuilder b(2, 4, 0, {});
  b.op(Op::TEX2D, {b.out(0), b.out(1), b.out(2), b.out(3), 0, b.in(0), b.in(1)});
  EXPECT_TRUE(rejected(b.program(), "sampler slot 0 does not exist"));
  b.program().samplers = {{"s_cube", SamplerDim::Cube}};
  EXPECT_TRUE(rejected(b.program(), "of the other kind"));
}

TEST(Verifier, RejectsKillInAVertexShader) {
  ProgramBuilder b(0, 1, 0);
  b.op(Op::KILL, {});
  EXPECT_TRUE(rejected(b.program(), "kill outside a fragment shader"));
}

TEST(Verifier, RejectsInconsistentTables) {
  vm::Program p = compiled("spot_light.vert");
  p.constants.pop_back();
  EXPECT_TRUE(rejected(p, "constant pool"));
  p = compiled("spot_light.vert");
  p.uniforms.back().first = 60000;
  EXPECT_TRUE(rejected(p, "lies outside its register region"));
  p = compiled("spot_light.vert");
  p.outputs[0].stride = 1;
  EXPECT_TRUE(rejected(p, "stride"));
  p = compiled("spot_light.vert");
  p.layout.temporaries = 65500;
  EXPECT_TRUE(rejected(p, "more than 65536"));
}

// Random corruption of real programs: whatever the verifier accepts must run
// without a crash (ASan and UBSan builds check the "without" part).
TEST(Verifier, RandomCorruptionIsRejectedOrRunsSafely) {
  std::mt19937 gen(11);
  const vm::Program original = compiled("fixed_function.vert");
  int accepted = 0;
  for (int trial = 0; trial < 300; ++trial) {
    vm::Program p = original;
    for (int k = 0; k < 3; ++k) {
      const size_t at = std::uniform_int_distribution<size_t>(0, p.code.size() - 1)(gen);
      p.code[at] = uint16_t(std::uniform_int_distribution<uint32_t>(0, 0xffff)(gen) % (k == 0 ? 0x10000 : 512));
    }
    std::string error;
    auto verified = vm::verify(p, error);
    if (!verified) {
      EXPECT_FALSE(error.empty());
      continue;
    }
    ++accepted;
    std::vector<uint32_t> uniforms(p.layout.uniforms, 0), inputs(p.layout.inputs, 0), outputs(p.layout.outputs);
    vm::DrawState draw;
    draw.uniforms = uniforms.data();
    draw.limits.maxLoopIterations = 1000;
    vm::runScalar(*verified, draw, inputs.data(), outputs.data(), nullptr, 1);
  }
  EXPECT_LT(accepted, 300);
}

TEST(LvmFile, RoundTripsExactly) {
  for (const char* s : {"fixed_function.vert", "skinning.vert", "color.frag"}) {
    const vm::Program p = compiled(s);
    const std::vector<uint8_t> bytes = vm::writeProgram(p);
    vm::Program back;
    std::string error;
    ASSERT_TRUE(vm::readProgram(bytes, back, error)) << error;
    EXPECT_EQ(back, p) << s;
    EXPECT_EQ(vm::writeProgram(back), bytes);
  }
}

TEST(LvmFile, RefusesDamagedFiles) {
  const std::vector<uint8_t> good = vm::writeProgram(compiled("spot_light.vert"));
  vm::Program p;
  std::string error;
  auto refuses = [&](std::vector<uint8_t> bytes, const std::string& reason) {
    error.clear();
    if (vm::readProgram(bytes, p, error)) return ::testing::AssertionFailure() << "read it";
    if (error.find(reason) == std::string::npos) return ::testing::AssertionFailure() << error;
    return ::testing::AssertionSuccess();
  };
  EXPECT_TRUE(refuses({}, "bad magic"));
  EXPECT_TRUE(refuses({'L', 'V', 'M', '2', 0, 0}, "bad magic"));
  std::vector<uint8_t> bytes = good;
  bytes[4] = 9;
  EXPECT_TRUE(refuses(bytes, "format version 9"));
  bytes = good;
  bytes.resize(bytes.size() - 10);
  EXPECT_TRUE(refuses(bytes, "truncated"));
  bytes = good;
  bytes[bytes.size() / 2] ^= 0x40;
  EXPECT_TRUE(refuses(bytes, "checksum"));
  // A payload whose checksum is right but whose counts lie.
  bytes = good;
  bytes[16 + 11] = 0xff;  // the constant count's top byte
  const uint32_t crc = vm::crc32(bytes.data() + 16, bytes.size() - 16);
  for (int k = 0; k < 4; ++k) bytes[12 + k] = uint8_t(crc >> (8 * k));
  EXPECT_TRUE(refuses(bytes, "past the end"));
}

}  // namespace
}  // namespace lanevm::test
