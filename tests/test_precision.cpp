// Precision emulation (LVM_PROGRAM_EMULATE_PRECISION, `--precision
// emulate`): mediump float values rounded to IEEE half precision and lowp
// ones to lowp's minimum (2^-8 steps within [-2, 2]) where they are made and
// where they are stored, against values computed by hand; an operation at
// its highest-precision operand's precision; highp values and the default
// mode untouched.
#include <lanevm/lanevm.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using namespace lanevm;

// v = the shader's outputs for one vertex a.
std::vector<float> outputs(const char* source, const float a[4], uint32_t flags) {
  Context context(1, "scalar");
  Program program(context, Shader::glsl(source), Shader(), LVM_MODE_AUTO, flags);
  State state(program);
  state.input(LVM_STAGE_VERTEX, "a", a, 16);
  std::vector<float> v(8);
  state.output(LVM_STAGE_VERTEX, "v", v.data(), 0, 16);
  state.output(LVM_STAGE_VERTEX, "h", v.data() + 4, 0, 16);
  state.draw(LVM_STAGE_VERTEX, 0, 1);
  return v;
}

const char* const kShader =
    "attribute vec4 a;\nvarying mediump vec4 v;\nvarying highp vec4 h;\nvoid main() {\n"
    "  mediump float x = a.x * 1000.0;\n"   // 1000.1: half's spacing at 1000 is 0.5
    "  mediump float big = a.y * 100000.0;\n"  // past half's largest, 65504
    "  mediump float tiny = a.z * 1e-8;\n"     // below half's smallest subnormal, 2^-24
    "  v = vec4(x, big, tiny, a.w * 3.14159265);\n"
    "  h = vec4(a.x * 1000.0, a.y * 100000.0, a.z * 1e-8, 3.14159265);\n"
    "  gl_Position = a;\n}\n";

TEST(PrecisionEmulation, MediumpRoundsToHalfPrecision) {
  const float a[4] = {1.0001f, 1.0f, 1.0f, 1.0f};
  const std::vector<float> v = outputs(kShader, a, LVM_PROGRAM_EMULATE_PRECISION);
  EXPECT_EQ(v[0], 1000.0f) << "1000.1 rounds to the nearest half, 1000";
  EXPECT_EQ(v[1], std::numeric_limits<float>::infinity()) << "overflow to infinity";
  EXPECT_EQ(v[2], 0.0f) << "underflow to 0";
  EXPECT_EQ(v[3], 3.140625f) << "pi in half precision";
  EXPECT_EQ(v[4], 1.0001f * 1000.0f) << "highp untouched";
  EXPECT_EQ(v[5], 100000.0f);
  EXPECT_EQ(v[7], 3.14159265f);
  // Half's subnormals are kept: 2^-20 is one, exactly.
  const float s[4] = {std::ldexp(1.0f, -20) / 1000.0f * 1000.0f, 0, 0, 0};
  const std::vector<float> w = outputs("attribute vec4 a;\nvarying mediump vec4 v;\nvarying highp vec4 h;\n"
                                       "void main() { v = a; h = a; gl_Position = a; }\n",
                                       s, LVM_PROGRAM_EMULATE_PRECISION);
  EXPECT_EQ(w[0], std::ldexp(1.0f, -20));
}

TEST(PrecisionEmulation, TheDefaultIsHighpBitForBit) {
  const float a[4] = {1.0001f, 1.0f, 1.0f, 1.0f};
  const std::vector<float> v = outputs(kShader, a, 0);
  EXPECT_EQ(v[0], 1.0001f * 1000.0f);
  EXPECT_EQ(v[1], 100000.0f);
  EXPECT_EQ(v[2], 1e-8f);
  EXPECT_EQ(v[3], 3.14159265f);
}

// A specular term computed at mediump: pow of a half-precision cosine
// differs visibly from the highp one.
TEST(PrecisionEmulation, AMediumpSpecularPowDiffers) {
  const char* source = "attribute vec4 a;\nvarying mediump vec4 v;\nvarying highp vec4 h;\nvoid main() {\n"
                       "  mediump float c = a.x;\n  mediump float s = pow(c, 64.0);\n"
                       "  v = vec4(s);\n  h = vec4(pow(a.x, 64.0));\n  gl_Position = a;\n}\n";
  const float a[4] = {0.99f, 0, 0, 0};
  const std::vector<float> emulated = outputs(source, a, LVM_PROGRAM_EMULATE_PRECISION);
  const std::vector<float> highp = outputs(source, a, 0);
  EXPECT_NEAR(highp[0], std::pow(0.99, 64.0), 1e-5);
  // 0.99 is 0.990234375 in half precision; its 64th power is 0.5336, rounded to half.
  EXPECT_NEAR(emulated[0], std::pow(0.990234375, 64.0), 1e-3);
  EXPECT_GT(std::fabs(emulated[0] - highp[0]), 2.0f / 255.0f) << "more than two steps of an 8-bit colour";
  EXPECT_EQ(emulated[4], highp[4]) << "the highp copy is the same in both modes";
}

const char* const kLowp =
    "attribute vec4 a;\nvarying lowp vec4 v;\nvarying mediump vec4 h;\nvoid main() {\n"
    "  lowp float x = a.x * 0.3;\n"    // 0.3: 76.8 steps of 2^-8, so 77
    "  lowp float big = a.y * 5.0;\n"  // past lowp's range: 2
    "  mediump float m = a.z * 0.3;\n"
    "  lowp float l = a.x;\n"
    "  v = vec4(x, big, l * 0.1, -a.w * 3.0);\n"  // l * 0.1: lowp, a constant has no precision
    "  h = vec4(m, l * m, 0.0, 0.0);\n"           // l * m: mediump, the higher of the two
    "  gl_Position = a;\n}\n";

TEST(PrecisionEmulation, LowpRoundsToItsMinimumAndOperationsTakeTheHigherPrecision) {
  const float a[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  const std::vector<float> v = outputs(kLowp, a, LVM_PROGRAM_EMULATE_PRECISION);
  EXPECT_EQ(v[0], 77.0f / 256.0f);
  EXPECT_EQ(v[1], 2.0f);
  EXPECT_EQ(v[2], 26.0f / 256.0f) << "0.1 is 25.6 steps";
  EXPECT_EQ(v[3], -2.0f) << "the varying is lowp: -3 stored at lowp";
  const float mediump03 = 1229.0f / 4096.0f;  // 0.3 in half precision: 0x34CD
  EXPECT_EQ(v[4], mediump03);
  EXPECT_EQ(v[5], mediump03) << "lowp 1 times mediump 0.3 is mediump";
  const std::vector<float> highp = outputs(kLowp, a, 0);
  EXPECT_EQ(highp[0], 0.3f);
  EXPECT_EQ(highp[1], 5.0f);
}

TEST(PrecisionEmulation, APrecisionStatementSetsTheDefault) {
  const char* source = "precision lowp float;\nattribute vec4 a;\nvarying vec4 v;\nvarying highp vec4 h;\n"
                       "void main() {\n  float x = a.x * 0.3;\n  v = vec4(x);\n  h = vec4(x);\n  gl_Position = a;\n}\n";
  const float a[4] = {1.0f, 0, 0, 0};
  const std::vector<float> v = outputs(source, a, LVM_PROGRAM_EMULATE_PRECISION);
  EXPECT_EQ(v[0], 77.0f / 256.0f);
  EXPECT_EQ(v[4], 77.0f / 256.0f) << "a lowp value stored in a highp varying stays what it was";
}

}  // namespace
