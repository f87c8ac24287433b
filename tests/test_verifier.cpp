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

vm::StageCode compiled(const std::string& sample) {
  Stage stage = Stage::Vertex;
  compiler::stageFromFileName(sample, stage);
  auto shader = compile(readSample(sample), stage);
  EXPECT_TRUE(compiles(shader));
  return shader.ok() ? shader.program->program() : vm::StageCode{};
}

::testing::AssertionResult rejected(const vm::StageCode& p, const std::string& reason) {
  std::string error;
  if (vm::verify(p, error)) return ::testing::AssertionFailure() << "the verifier accepted it";
  if (error.find(reason) == std::string::npos)
    return ::testing::AssertionFailure() << "rejected for another reason: " << error;
  return ::testing::AssertionSuccess();
}

// Offset of the first instruction with opcode `op`.
uint32_t find(const vm::StageCode& p, Op op) {
  for (uint32_t pc = 0; pc < p.code.size(); pc += vm::instructionUnits(Op(p.code[pc])))
    if (Op(p.code[pc]) == op) return pc;
  ADD_FAILURE() << "no " << vm::info(op).mnemonic;
  return 0;
}

TEST(Verifier, AcceptsEverySeedShader) {
  for (const char* s : kSeedShaders) {
    std::string error;
    EXPECT_TRUE(vm::verify(compiled(s), error)) << s << ": " << error;
  }
}

TEST(Verifier, RejectsTruncatedCode) {
  vm::StageCode p = compiled("spot_light.vert");
  p.code.pop_back();
  EXPECT_TRUE(rejected(p, "cut off by the end of the code"));
}

TEST(Verifier, RejectsABadOpcode) {
  vm::StageCode p = compiled("transform.vert");
  p.code[0] = uint16_t(vm::kOpCount);
  EXPECT_TRUE(rejected(p, "unknown opcode"));
  p.code[0] = uint16_t(Op::MOV) | 0x100;
  EXPECT_TRUE(rejected(p, "reserved bits"));
}

TEST(Verifier, RejectsARegisterOutOfRange) {
  vm::StageCode p = compiled("transform.vert");
  p.code[find(p, Op::DP4) + 2] = 60000;
  EXPECT_TRUE(rejected(p, "register 60000 is outside the register file"));
}

TEST(Verifier, RejectsWritesToReadOnlyRegions) {
  vm::StageCode p = compiled("transform.vert");
  p.code[find(p, Op::DP4) + 1] = uint16_t(p.layout.uniformBase());
  EXPECT_TRUE(rejected(p, "is read-only"));
}

TEST(Verifier, RejectsAJumpOutOfRange) {
  vm::StageCode p = compiled("spot_light.vert");
  const uint32_t at = find(p, Op::IF);
  p.code[at + 2] = uint16_t(p.code.size() + 100);
  EXPECT_TRUE(rejected(p, "jump target"));
  p = compiled("spot_light.vert");
  p.code[find(p, Op::ELSE) + 2] = 0xffff;  // the high half of the target
  EXPECT_TRUE(rejected(p, "jump target"));
}

TEST(Verifier, RejectsBrokenNesting) {
  vm::StageCode p = compiled("spot_light.vert");
  p.code[find(p, Op::ENDIF)] = uint16_t(Op::LOOPCONT);
  EXPECT_TRUE(rejected(p, "loopcont outside its loop"));
  const char* kLayout = "; registers: 1 constant, 0 uniform, 0 input, 1 output, 0 temporary\n; c0 = 1\n";
  EXPECT_TRUE(rejected(assembled(std::string(kLayout) + "endif"), "endif without a matching if"));
  EXPECT_TRUE(rejected(assembled(std::string(kLayout) + "loop"), "is never closed"));
  EXPECT_TRUE(rejected(assembled(std::string(kLayout) + "break @0"), "break outside a loop"));
  EXPECT_TRUE(rejected(assembled(std::string(kLayout) + "loop\nendloop @1"), "loop without a loopcont"));
  // The if's target is right (past the first else, at 7); the second else has no if.
  EXPECT_TRUE(rejected(assembled(std::string(kLayout) + "if c0, @7\nelse @0\nelse @0\nendif"), "else without a matching if"));
}

TEST(Verifier, RejectsNestingDeeperThanTheMaskStacks) {
  std::string text = "; registers: 1 constant, 0 uniform, 0 input, 1 output, 0 temporary\n; c0 = 0\n";
  for (uint32_t i = 0; i <= vm::kMaxNesting; ++i) text += "if c0, @0\n";
  EXPECT_TRUE(rejected(assembled(text), "nesting deeper than"));
}

TEST(Verifier, RejectsIndexedAccessesOutsideTheirRegion) {
  EXPECT_TRUE(rejected(assembled(R"(
      ; registers: 0 constant, 0 uniform, 1 input, 1 output, 4 temporary
      ldx out0, r1, in0, n=4, stride=1   ; r1..r4: one past the end
    )"), "outside the register file"));
  EXPECT_TRUE(rejected(assembled(R"(
      ; registers: 0 constant, 0 uniform, 1 input, 4 output, 4 temporary
      ldx out0, out2, in0, n=4, stride=1   ; out2..r1
    )"), "spans two register regions"));
  EXPECT_TRUE(rejected(assembled(R"(
      ; registers: 0 constant, 0 uniform, 4 input, 1 output, 0 temporary
      stx in0, in1, in2, n=2, stride=1
    )"), "read-only region"));
  EXPECT_TRUE(rejected(assembled(R"(
      ; registers: 0 constant, 0 uniform, 1 input, 1 output, 1 temporary
      ldx out0, r0, in0, n=0, stride=1
    )"), "at least 1"));
  // ldx4 reads four registers of the last element too: u0 + 4 + 3 = u7 is
  // the last uniform; with a stride of 5 the last element ends in the inputs.
  std::string error;
  EXPECT_TRUE(vm::verify(assembled(R"(
      ; registers: 0 constant, 8 uniform, 1 input, 4 output, 0 temporary
      ldx4 out0, out1, out2, out3, u0, in0, n=2, stride=4
    )"), error)) << error;
  EXPECT_TRUE(rejected(assembled(R"(
      ; registers: 0 constant, 8 uniform, 1 input, 4 output, 0 temporary
      ldx4 out0, out1, out2, out3, u0, in0, n=2, stride=5
    )"), "spans two register regions"));
}

TEST(Verifier, RejectsBadSamplerSlots) {
  const std::string lookup = R"(
      ; registers: 0 constant, 0 uniform, 2 input, 4 output, 0 temporary
      tex2d out0, out1, out2, out3, slot 0, in0, in1
    )";
  EXPECT_TRUE(rejected(assembled(lookup), "sampler slot 0 does not exist"));
  EXPECT_TRUE(rejected(assembled("; sampler slot 0: samplerCube s_cube" + lookup), "of the other kind"));
}

TEST(Verifier, RejectsKillInAVertexShader) {
  const char* kill = "; registers: 0 constant, 0 uniform, 0 input, 1 output, 0 temporary\nkill\n";
  EXPECT_TRUE(rejected(assembled(std::string("; lanevm bytecode: vertex shader\n") + kill),
                       "kill outside a fragment shader"));
  std::string error;
  EXPECT_TRUE(vm::verify(assembled(std::string("; lanevm bytecode: fragment shader\n") + kill), error)) << error;
}

TEST(Verifier, RejectsInconsistentTables) {
  vm::StageCode p = compiled("spot_light.vert");
  p.constants.pop_back();
  EXPECT_TRUE(rejected(p, "constant pool"));
  p = compiled("spot_light.vert");
  p.uniforms.back().first = 60000;
  EXPECT_TRUE(rejected(p, "lies outside its register region"));
  p = compiled("spot_light.vert");
  p.outputs[0].stride = 1;
  EXPECT_TRUE(rejected(p, "stride"));
  // A binding's type must be a GLSL type (fuzz_bytecode: a one-row "matrix").
  p = compiled("spot_light.vert");
  p.uniforms.back().type.columns = 2;
  p.uniforms.back().type.rows = 1;
  EXPECT_TRUE(rejected(p, "has an invalid type"));
  p = compiled("spot_light.vert");
  p.inputs[0].type.kind = ScalarKind::Int;
  p.inputs[0].type.columns = 2;
  EXPECT_TRUE(rejected(p, "has an invalid type"));
  p = compiled("spot_light.vert");
  p.layout.temporaries = 65500;
  EXPECT_TRUE(rejected(p, "more than 65536"));
}

// Random corruption of real programs: whatever the verifier accepts must run
// without a crash (ASan and UBSan builds check the "without" part).
TEST(Verifier, RandomCorruptionIsRejectedOrRunsSafely) {
  std::mt19937 gen(11);
  const vm::StageCode original = compiled("fixed_function.vert");
  int accepted = 0;
  for (int trial = 0; trial < 300; ++trial) {
    vm::StageCode p = original;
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
    const vm::StageCode p = compiled(s);
    const std::vector<uint8_t> bytes = vm::writeProgram(p);
    vm::StageCode back;
    std::string error;
    ASSERT_TRUE(vm::readProgram(bytes, back, error)) << error;
    EXPECT_EQ(back, p) << s;
    EXPECT_EQ(vm::writeProgram(back), bytes);
  }
}

TEST(LvmFile, RefusesDamagedFiles) {
  const std::vector<uint8_t> good = vm::writeProgram(compiled("spot_light.vert"));
  vm::StageCode p;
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
