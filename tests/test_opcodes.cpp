// Every opcode on the scalar reference interpreter, in hand-assembled
// programs: exact results for arithmetic, comparisons, conversions and
// integer edge cases; stated error bounds for the transcendental functions
// (against double-precision libm); array clamping, textures and control flow.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <sstream>

#include "ProgramBuilder.h"
#include "vm/Backend.h"

namespace lanevm::test {
namespace {

using vm::Op;

constexpr float kInf = std::numeric_limits<float>::infinity();
const float kNaN = std::numeric_limits<float>::quiet_NaN();

// One instruction over a list of operand tuples: out0 = op(in0, in1, in2).
std::vector<uint32_t> runOne(Op op, const std::vector<std::array<uint32_t, 3>>& args) {
  ProgramBuilder b(3, 1, 0);
  switch (vm::info(op).opClass) {
    case vm::OpClass::Unary: b.op(op, {b.out(0), b.in(0)}); break;
    case vm::OpClass::Binary: b.op(op, {b.out(0), b.in(0), b.in(1)}); break;
    default: b.op(op, {b.out(0), b.in(0), b.in(1), b.in(2)}); break;
  }
  std::vector<uint32_t> inputs;
  for (const auto& a : args) inputs.insert(inputs.end(), a.begin(), a.end());
  return b.run(inputs, args.size());
}

const std::vector<float> kSpecialFloats = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, -2.5f, 3.5f, 1e-40f, -1e-40f,
                                           1e30f, -1e30f, kInf, -kInf, kNaN, 7.0f, 123.456f};

bool sameFloat(float a, float b) { return (std::isnan(a) && std::isnan(b)) || std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b); }

// Exact float operations, checked on every pair (and triple) of special values.
void expectExactFloat(Op op, const std::function<float(float, float, float)>& expected) {
  std::vector<std::array<uint32_t, 3>> args;
  for (float a : kSpecialFloats)
    for (float b : kSpecialFloats)
      for (float c : {0.25f, -3.0f, kNaN}) args.push_back({bits(a), bits(b), bits(c)});
  const auto out = runOne(op, args);
  for (size_t i = 0; i < args.size(); ++i) {
    const float a = floatOf(args[i][0]), b = floatOf(args[i][1]), c = floatOf(args[i][2]);
    const float want = expected(a, b, c), got = floatOf(out[i]);
    ASSERT_TRUE(sameFloat(got, want)) << vm::info(op).mnemonic << "(" << a << ", " << b << ", " << c << ") = " << got
                                      << ", expected " << want;
  }
}

// Bool results are all ones or zero.
void expectPredicate(Op op, const std::function<bool(float, float)>& expected) {
  std::vector<std::array<uint32_t, 3>> args;
  for (float a : kSpecialFloats)
    for (float b : kSpecialFloats) args.push_back({bits(a), bits(b), 0});
  const auto out = runOne(op, args);
  for (size_t i = 0; i < args.size(); ++i)
    ASSERT_EQ(out[i], expected(floatOf(args[i][0]), floatOf(args[i][1])) ? vm::kTrue : 0u)
        << vm::info(op).mnemonic << "(" << floatOf(args[i][0]) << ", " << floatOf(args[i][1]) << ")";
}

// Integer operations on listed cases: {a, b, expected}.
void expectInt(Op op, const std::vector<std::array<uint32_t, 3>>& cases) {
  std::vector<std::array<uint32_t, 3>> args;
  for (const auto& c : cases) args.push_back({c[0], c[1], 0});
  const auto out = runOne(op, args);
  for (size_t i = 0; i < cases.size(); ++i)
    ASSERT_EQ(out[i], cases[i][2]) << vm::info(op).mnemonic << "(" << int32_t(cases[i][0]) << ", "
                                   << int32_t(cases[i][1]) << ")";
}

// |vm - ref| <= abs + rel * |ref| over samples of a domain, against libm in double.
void expectApprox(Op op, float lo, float hi, const std::function<double(double, double)>& ref, double abs,
                  double rel, float lo2 = 1.0f, float hi2 = 1.0f) {
  std::vector<std::array<uint32_t, 3>> args;
  const int n = 4000;
  for (int i = 0; i <= n; ++i) {
    const float a = lo + (hi - lo) * float(i) / n;
    const float b = lo2 + (hi2 - lo2) * float((i * 7919) % (n + 1)) / n;
    args.push_back({bits(a), bits(b), 0});
  }
  const auto out = runOne(op, args);
  double worst = 0;
  for (size_t i = 0; i < args.size(); ++i) {
    const double a = floatOf(args[i][0]), b = floatOf(args[i][1]);
    const double want = ref(a, b), got = floatOf(out[i]);
    const double excess = std::fabs(got - want) - (abs + rel * std::fabs(want));
    ASSERT_LE(excess, 0.0) << vm::info(op).mnemonic << "(" << a << ", " << b << ") = " << got << ", libm " << want;
    worst = std::max(worst, excess);
  }
}

// .lvm files hold opcode numbers, so a row of the table keeps its number:
// tests/data/opcode_numbers.txt lists every number with its mnemonic, and
// the table must agree with it line for line (a new row is appended there).
TEST(Opcodes, NumbersArePinned) {
  std::ifstream in(std::string(LANEVM_SOURCE_DIR) + "/tests/data/opcode_numbers.txt");
  ASSERT_TRUE(in) << "tests/data/opcode_numbers.txt is missing";
  uint32_t listed = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    uint32_t number = 0;
    std::string mnemonic;
    fields >> number >> mnemonic;
    ASSERT_LT(number, vm::kOpCount) << "opcode " << mnemonic << " (" << number << ") was removed";
    EXPECT_EQ(vm::kOpInfo[number].mnemonic, mnemonic) << "opcode " << number << " moved";
    EXPECT_EQ(number, listed) << "the list must run 0, 1, 2, ...";
    ++listed;
  }
  EXPECT_EQ(listed, vm::kOpCount) << "a new opcode must be appended to tests/data/opcode_numbers.txt";
}

TEST(Opcodes, ExactFloatArithmetic) {
  expectExactFloat(Op::MOV, [](float a, float, float) { return a; });
  expectExactFloat(Op::FNEG, [](float a, float, float) { return -a; });
  expectExactFloat(Op::FABS, [](float a, float, float) { return std::fabs(a); });
  expectExactFloat(Op::FSIGN, [](float a, float, float) { return a > 0 ? 1.0f : a < 0 ? -1.0f : a; });
  expectExactFloat(Op::FLOOR, [](float a, float, float) { return std::floor(a); });
  expectExactFloat(Op::CEIL, [](float a, float, float) { return std::ceil(a); });
  expectExactFloat(Op::FRACT, [](float a, float, float) { return a - std::floor(a); });
  expectExactFloat(Op::TRUNC, [](float a, float, float) { return std::trunc(a); });
  expectExactFloat(Op::ROUNDEVEN, [](float a, float, float) { return std::nearbyint(a); });
  expectExactFloat(Op::SQRT, [](float a, float, float) { return std::sqrt(a); });
  expectExactFloat(Op::RSQ, [](float a, float, float) { return 1.0f / std::sqrt(a); });
  expectExactFloat(Op::FADD, [](float a, float b, float) { return a + b; });
  expectExactFloat(Op::FSUB, [](float a, float b, float) { return a - b; });
  expectExactFloat(Op::FMUL, [](float a, float b, float) { return a * b; });
  expectExactFloat(Op::FDIV, [](float a, float b, float) { return a / b; });
  expectExactFloat(Op::FMOD, [](float a, float b, float) { return a - b * std::floor(a / b); });
  expectExactFloat(Op::FMIN, [](float a, float b, float) { return a < b ? a : b; });
  expectExactFloat(Op::FMAX, [](float a, float b, float) { return a > b ? a : b; });
  expectExactFloat(Op::STEP, [](float edge, float x, float) { return x < edge ? 0.0f : 1.0f; });
  expectExactFloat(Op::MAD, [](float a, float b, float c) {
    volatile float product = a * b;  // two roundings, never a fused multiply-add
    return product + c;
  });
  expectExactFloat(Op::MIX, [](float a, float b, float c) { return a * (1.0f - c) + b * c; });
  expectExactFloat(Op::CLAMP, [](float a, float lo, float hi) {
    const float m = a > lo ? a : lo;
    return m < hi ? m : hi;
  });
  expectExactFloat(Op::SMOOTHSTEP, [](float e0, float e1, float x) {
    float t = (x - e0) / (e1 - e0);
    t = t > 0.0f ? t : 0.0f;
    t = t < 1.0f ? t : 1.0f;
    return t * t * (3.0f - 2.0f * t);
  });
}

TEST(Opcodes, FloatComparisonsAndClassification) {
  expectPredicate(Op::FEQ, [](float a, float b) { return a == b; });
  expectPredicate(Op::FNE, [](float a, float b) { return !(a == b); });
  expectPredicate(Op::FLT, [](float a, float b) { return a < b; });
  expectPredicate(Op::FLE, [](float a, float b) { return a <= b; });
  expectPredicate(Op::ISNAN, [](float a, float) { return std::isnan(a); });
  expectPredicate(Op::ISINF, [](float a, float) { return std::isinf(a); });
}

TEST(Opcodes, SelectTakesBitsByMask) {
  const auto out = runOne(Op::SELECT, {{vm::kTrue, 11, 22}, {0, 11, 22}, {vm::kTrue, bits(kNaN), 0}});
  EXPECT_EQ(out[0], 11u);
  EXPECT_EQ(out[1], 22u);
  EXPECT_EQ(out[2], bits(kNaN));
}

uint32_t u(int32_t v) { return uint32_t(v); }
constexpr int32_t kMin = std::numeric_limits<int32_t>::min(), kMax = std::numeric_limits<int32_t>::max();

TEST(Opcodes, IntegerArithmeticNeverTraps) {
  expectInt(Op::IADD, {{u(kMax), 1, u(kMin)}, {u(-5), 3, u(-2)}});
  expectInt(Op::ISUB, {{u(kMin), 1, u(kMax)}, {3, 5, u(-2)}});
  expectInt(Op::IMUL, {{u(kMax), 2, u(-2)}, {u(-3), 7, u(-21)}, {65536, 65536, 0}});
  expectInt(Op::IDIV, {{7, 2, 3}, {u(-7), 2, u(-3)}, {7, 0, 0}, {u(kMin), u(-1), u(kMin)}, {u(-8), u(-2), 4}});
  expectInt(Op::IREM, {{7, 2, 1}, {u(-7), 2, u(-1)}, {7, 0, 7}, {u(kMin), u(-1), 0}, {7, u(-2), 1}});
  expectInt(Op::IMOD, {{7, 2, 1}, {u(-7), 2, 1}, {7, u(-2), u(-1)}, {7, 0, 7}, {u(kMin), u(-1), 0}, {6, 3, 0}});
  expectInt(Op::UDIV, {{7, 2, 3}, {0xffffffffu, 2, 0x7fffffffu}, {7, 0, 0}});
  expectInt(Op::UMOD, {{7, 2, 1}, {0xffffffffu, 16, 15}, {7, 0, 7}});
  expectInt(Op::INEG, {{5, 0, u(-5)}, {u(kMin), 0, u(kMin)}});
  expectInt(Op::IABS, {{u(-5), 0, 5}, {u(kMin), 0, u(kMin)}, {9, 0, 9}});
  expectInt(Op::ISIGN, {{u(-5), 0, u(-1)}, {0, 0, 0}, {9, 0, 1}});
  expectInt(Op::IMIN, {{u(-5), 3, u(-5)}, {u(kMax), u(kMin), u(kMin)}});
  expectInt(Op::IMAX, {{u(-5), 3, 3}, {u(kMax), u(kMin), u(kMax)}});
  expectInt(Op::UMIN, {{0xffffffffu, 3, 3}});
  expectInt(Op::UMAX, {{0xffffffffu, 3, 0xffffffffu}});
}

TEST(Opcodes, IntegerComparisonsBitsAndShifts) {
  expectInt(Op::IEQ, {{3, 3, vm::kTrue}, {3, 4, 0}, {vm::kTrue, vm::kTrue, vm::kTrue}});
  expectInt(Op::INE, {{3, 3, 0}, {3, 4, vm::kTrue}});
  expectInt(Op::ILT, {{u(-1), 0, vm::kTrue}, {0, u(-1), 0}, {2, 2, 0}});
  expectInt(Op::ILE, {{2, 2, vm::kTrue}, {3, 2, 0}});
  expectInt(Op::ULT, {{u(-1), 0, 0}, {0, u(-1), vm::kTrue}});
  expectInt(Op::ULE, {{2, 2, vm::kTrue}, {u(-1), 2, 0}});
  expectInt(Op::AND, {{0xf0f0, 0xff00, 0xf000}});
  expectInt(Op::OR, {{0xf0f0, 0xff00, 0xfff0}});
  expectInt(Op::XOR, {{0xf0f0, 0xff00, 0x0ff0}});
  expectInt(Op::NOT, {{0, 0, vm::kTrue}, {vm::kTrue, 0, 0}});
  expectInt(Op::SHL, {{1, 4, 16}, {1, 33, 2}});
  expectInt(Op::SHR, {{u(-16), 2, u(-4)}, {16, 34, 4}});
  expectInt(Op::USHR, {{u(-16), 28, 15}, {16, 34, 4}});
}

TEST(Opcodes, ConversionsSaturateAndMapNaNToZero) {
  expectInt(Op::F2I, {{bits(1.9f), 0, 1}, {bits(-1.9f), 0, u(-1)}, {bits(3e9f), 0, u(kMax)}, {bits(-3e9f), 0, u(kMin)},
                      {bits(kNaN), 0, 0}, {bits(-kInf), 0, u(kMin)}, {bits(-2147483648.0f), 0, u(kMin)}});
  expectInt(Op::F2U, {{bits(3.7f), 0, 3}, {bits(-1.0f), 0, 0}, {bits(5e9f), 0, 0xffffffffu}, {bits(kNaN), 0, 0},
                      {bits(kInf), 0, 0xffffffffu}});
  expectInt(Op::I2F, {{u(-3), 0, bits(-3.0f)}, {u(kMin), 0, bits(-2147483648.0f)}, {16777217, 0, bits(16777216.0f)}});
  expectInt(Op::U2F, {{0xffffffffu, 0, bits(4294967296.0f)}, {7, 0, bits(7.0f)}});
  expectInt(Op::F2H, {{bits(1.0f), 0, 0x3c00}, {bits(-2.0f), 0, 0xc000}, {bits(65504.0f), 0, 0x7bff},
                      {bits(65520.0f), 0, 0x7c00}, {bits(std::ldexp(1.0f, -24)), 0, 1}, {bits(kNaN), 0, 0x7e00},
                      {bits(1.0f + std::ldexp(1.0f, -11)), 0, 0x3c00}, {bits(1.0f + 3 * std::ldexp(1.0f, -11)), 0, 0x3c02}});
  expectInt(Op::H2F, {{0x3c00, 0, bits(1.0f)}, {0x0001, 0, bits(std::ldexp(1.0f, -24))}, {0x7c00, 0, bits(kInf)},
                      {0xc000, 0, bits(-2.0f)}, {0x8000, 0, bits(-0.0f)}});
}

// The bounds vm/README.md documents for the shared approximations.
TEST(Opcodes, ExponentialsAndLogarithmsWithinTheirBounds) {
  const double ulp = std::ldexp(1.0, -23);
  expectApprox(Op::EXP, -80, 80, [](double a, double) { return std::exp(a); }, 0, 3 * ulp);
  expectApprox(Op::EXP2, -120, 120, [](double a, double) { return std::exp2(a); }, 0, 2 * ulp);
  expectApprox(Op::LOG, 1e-30f, 1e30f, [](double a, double) { return std::log(a); }, 2 * ulp, 2 * ulp);
  expectApprox(Op::LOG, 0.5f, 2.0f, [](double a, double) { return std::log(a); }, 2 * ulp * 0.1, 2 * ulp);
  expectApprox(Op::LOG2, 1e-30f, 1e30f, [](double a, double) { return std::log2(a); }, 2 * ulp, 2 * ulp);
  expectApprox(Op::POW, 0.01f, 10.0f, [](double a, double b) { return std::pow(a, b); }, 0, 24 * ulp, -5, 5);
  // Exact where it matters: powers of two in and out.
  const auto out = runOne(Op::EXP2, {{bits(10.0f), 0, 0}, {bits(-3.0f), 0, 0}});
  EXPECT_EQ(floatOf(out[0]), 1024.0f);
  EXPECT_EQ(floatOf(out[1]), 0.125f);
  const auto logs = runOne(Op::LOG2, {{bits(1024.0f), 0, 0}, {bits(1.0f), 0, 0}, {bits(0.0f), 0, 0},
                                      {bits(-1.0f), 0, 0}, {bits(kInf), 0, 0}, {bits(1e-40f), 0, 0}});
  EXPECT_EQ(floatOf(logs[0]), 10.0f);
  EXPECT_EQ(floatOf(logs[1]), 0.0f);
  EXPECT_EQ(floatOf(logs[2]), -kInf);
  EXPECT_TRUE(std::isnan(floatOf(logs[3])));
  EXPECT_EQ(floatOf(logs[4]), kInf);
  EXPECT_NEAR(floatOf(logs[5]), std::log2(1e-40), 1e-4);  // subnormal input
  const auto exps = runOne(Op::EXP, {{bits(-kInf), 0, 0}, {bits(kInf), 0, 0}, {bits(kNaN), 0, 0}, {bits(100.0f), 0, 0}});
  EXPECT_EQ(floatOf(exps[0]), 0.0f);
  EXPECT_EQ(floatOf(exps[1]), kInf);
  EXPECT_TRUE(std::isnan(floatOf(exps[2])));
  EXPECT_EQ(floatOf(exps[3]), kInf);
}

TEST(Opcodes, TrigonometryWithinItsBounds) {
  expectApprox(Op::SIN, -100, 100, [](double a, double) { return std::sin(a); }, 2e-6, 0);
  expectApprox(Op::COS, -100, 100, [](double a, double) { return std::cos(a); }, 2e-6, 0);
  expectApprox(Op::SIN, -3.2f, 3.2f, [](double a, double) { return std::sin(a); }, 2e-7, 2e-7);
  expectApprox(Op::COS, -3.2f, 3.2f, [](double a, double) { return std::cos(a); }, 2e-7, 0);
  expectApprox(Op::TAN, -1.5f, 1.5f, [](double a, double) { return std::tan(a); }, 2e-7, 4e-7);
  expectApprox(Op::ASIN, -1, 1, [](double a, double) { return std::asin(a); }, 4e-7, 0);
  expectApprox(Op::ACOS, -1, 1, [](double a, double) { return std::acos(a); }, 4e-7, 0);
  expectApprox(Op::ATAN, -50, 50, [](double a, double) { return std::atan(a); }, 4e-7, 0);
  expectApprox(Op::ATAN2, -5, 5, [](double y, double x) { return std::atan2(y, x); }, 6e-7, 0, -5, 5);
  const auto special = runOne(Op::SIN, {{bits(kInf), 0, 0}, {bits(kNaN), 0, 0}, {bits(-0.0f), 0, 0}});
  EXPECT_TRUE(std::isnan(floatOf(special[0])));
  EXPECT_TRUE(std::isnan(floatOf(special[1])));
  EXPECT_EQ(bits(floatOf(special[2])), bits(-0.0f));
  EXPECT_TRUE(std::isnan(floatOf(runOne(Op::ASIN, {{bits(1.5f), 0, 0}})[0])));
}

TEST(Opcodes, HyperbolicFunctionsWithinTheirBounds) {
  expectApprox(Op::SINH, -10, 10, [](double a, double) { return std::sinh(a); }, 1e-7, 1e-6);
  expectApprox(Op::COSH, -10, 10, [](double a, double) { return std::cosh(a); }, 0, 1e-6);
  expectApprox(Op::TANH, -12, 12, [](double a, double) { return std::tanh(a); }, 1e-7, 1e-6);
  expectApprox(Op::ASINH, -100, 100, [](double a, double) { return std::asinh(a); }, 1e-7, 1e-6);
  expectApprox(Op::ACOSH, 1, 100, [](double a, double) { return std::acosh(a); }, 2e-6, 1e-6);
  expectApprox(Op::ATANH, -0.99f, 0.99f, [](double a, double) { return std::atanh(a); }, 1e-7, 2e-6);
  expectApprox(Op::ASINH, -1e-3f, 1e-3f, [](double a, double) { return std::asinh(a); }, 1e-12, 1e-6);
}

TEST(Opcodes, DotProductsSumInTheirFixedOrder) {
  ProgramBuilder b(8, 2, 0);
  b.op(Op::DP3, {b.out(0), b.in(0), b.in(1), b.in(2), b.in(4), b.in(5), b.in(6)});
  b.op(Op::DP4, {b.out(1), b.in(0), b.in(1), b.in(2), b.in(3), b.in(4), b.in(5), b.in(6), b.in(7)});
  // ((1e8 * 1 + 1 * 1) - 1e8 * 1) + 1 * 1: 1e8 + 1 rounds to 1e8, so 0, then + 1.
  const auto out = b.run({bits(1e8f), bits(1.0f), bits(-1e8f), bits(1.0f), bits(1.0f), bits(1.0f), bits(1.0f),
                          bits(1.0f)}, 1);
  EXPECT_EQ(floatOf(out[0]), 0.0f);
  EXPECT_EQ(floatOf(out[1]), 1.0f);
}

TEST(Opcodes, IndexedLoadsAndStoresClampTheirIndex) {
  // A local array of 4 vec2 in r0..r7; element k's component 1 is r[2k + 1].
  ProgramBuilder b(1, 3, 8, {bits(10.0f), bits(20.0f), bits(30.0f), bits(40.0f)});
  for (uint32_t k = 0; k < 4; ++k) b.op(Op::MOV, {b.r(2 * k + 1), b.c(k)});
  b.op(Op::LDX, {b.out(0), b.r(1), b.in(0), 4, 2});
  b.op(Op::STX, {b.r(1), b.in(0), b.c(0), 4, 2});  // writes 10 into the clamped element
  b.op(Op::LDX, {b.out(2), b.r(1), b.in(0), 4, 2});
  const std::vector<int32_t> indices = {0, 2, 3, 4, 1000, -1, std::numeric_limits<int32_t>::min()};
  const std::vector<float> expected = {10, 30, 40, 40, 40, 10, 10};
  std::vector<uint32_t> in;
  for (int32_t i : indices) in.push_back(uint32_t(i));
  const auto out = b.run(in, indices.size());
  for (size_t v = 0; v < indices.size(); ++v) {
    EXPECT_EQ(floatOf(out[v * 3]), expected[v]) << "index " << indices[v];
    EXPECT_EQ(floatOf(out[v * 3 + 2]), 10.0f) << "after the store at index " << indices[v];
  }
}

// nrm3 is exactly dp3, rsq and three fmul, bit for bit, on every backend:
// also for a zero vector (NaN), infinities, subnormals, and in place.
TEST(Opcodes, Nrm3IsTheDp3RsqFmulSequence) {
  ProgramBuilder b(3, 9, 4);
  b.op(Op::NRM3, {b.out(0), b.out(1), b.out(2), b.in(0), b.in(1), b.in(2)});
  b.op(Op::DP3, {b.r(0), b.in(0), b.in(1), b.in(2), b.in(0), b.in(1), b.in(2)});
  b.op(Op::RSQ, {b.r(0), b.r(0)});
  for (uint32_t c = 0; c < 3; ++c) b.op(Op::FMUL, {b.out(3 + c), b.in(c), b.r(0)});
  for (uint32_t c = 0; c < 3; ++c) b.op(Op::MOV, {b.r(1 + c), b.in(c)});
  b.op(Op::NRM3, {b.r(1), b.r(2), b.r(3), b.r(1), b.r(2), b.r(3)});  // in place
  for (uint32_t c = 0; c < 3; ++c) b.op(Op::MOV, {b.out(6 + c), b.r(1 + c)});
  const float inf = std::numeric_limits<float>::infinity();
  std::vector<float> values = {0.0f, -0.0f, 1.0f, -2.5f, 1e-40f, 3e38f, inf, -inf, 1e-20f, 7.0f};
  std::mt19937 gen(11);
  std::uniform_real_distribution<float> d(-100, 100);
  for (int i = 0; i < 30; ++i) values.push_back(d(gen));
  std::vector<uint32_t> in;
  for (size_t v = 0; v + 2 < values.size(); ++v)
    for (size_t c = 0; c < 3; ++c) in.push_back(bits(values[(v * 7 + c * 3) % values.size()]));
  const size_t count = in.size() / 3;
  const auto out = b.run(in, count);
  for (size_t v = 0; v < count; ++v)
    for (uint32_t c = 0; c < 3; ++c) {
      EXPECT_EQ(out[v * 9 + c], out[v * 9 + 3 + c]) << "vertex " << v << " component " << c;
      EXPECT_EQ(out[v * 9 + 6 + c], out[v * 9 + c]) << "in place, vertex " << v;
    }
  std::string error;
  const auto verified = b.verify(error);
  ASSERT_TRUE(verified) << error;
  for (vm::Backend backend : {vm::Backend::Sse4, vm::Backend::Avx2, vm::Backend::Avx512}) {
    if (!vm::cpuSupports(backend)) continue;
    std::vector<uint32_t> got(out.size());
    ASSERT_TRUE(vm::run(backend, *verified, {}, in.data(), got.data(), nullptr, count).ok);
    for (size_t i = 0; i < out.size(); ++i) {
      if (std::isnan(floatOf(out[i]))) continue;  // a NaN's payload may differ (vm/README.md)
      EXPECT_EQ(got[i], out[i]) << vm::backendName(backend) << " word " << i;
    }
  }
}

// ldx4 reads a whole element, index clamped, from a uniform array (the
// SIMD backends' table path) and from a local one (their gather path),
// also when a destination is the index register itself; bit for bit the
// same on every backend.
TEST(Opcodes, Ldx4ReadsAWholeElementWithItsIndexClamped) {
  // Uniforms: 3 elements of 5 registers (a vec4 and a pad); element e's
  // component c is 100 e + c. The local array copies them to r4..r18.
  ProgramBuilder b(1, 12, 19, {}, 15);
  for (uint32_t r = 0; r < 15; ++r) b.op(Op::MOV, {b.r(4 + r), b.u(r)});
  b.op(Op::LDX4, {b.out(0), b.out(1), b.out(2), b.out(3), b.u(0), b.in(0), 3, 5});
  b.op(Op::LDX4, {b.out(4), b.out(5), b.out(6), b.out(7), b.r(4), b.in(0), 3, 5});
  b.op(Op::MOV, {b.r(0), b.in(0)});
  b.op(Op::LDX4, {b.r(0), b.r(1), b.r(2), b.r(3), b.u(0), b.r(0), 3, 5});  // d0 is the index
  for (uint32_t c = 0; c < 4; ++c) b.op(Op::MOV, {b.out(8 + c), b.r(c)});
  std::vector<uint32_t> uniforms(15);
  for (uint32_t e = 0; e < 3; ++e)
    for (uint32_t c = 0; c < 5; ++c) uniforms[e * 5 + c] = bits(float(100 * e + c));
  const std::vector<int32_t> indices = {0, 1, 2, 3, -1, 1000, std::numeric_limits<int32_t>::min(), 2, 1, 0, 2, 1,
                                        0, 1, 2, 0, 1, 2, 2, 1, 0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2, 1, 0, 2};
  std::vector<uint32_t> in;
  for (int32_t i : indices) in.push_back(uint32_t(i));
  const auto out = b.run(in, indices.size(), uniforms);
  for (size_t v = 0; v < indices.size(); ++v) {
    const int32_t e = std::clamp(indices[v], 0, 2);
    for (uint32_t c = 0; c < 4; ++c)
      for (uint32_t copy = 0; copy < 3; ++copy)
        EXPECT_EQ(floatOf(out[v * 12 + copy * 4 + c]), float(100 * e + int32_t(c))) << "index " << indices[v];
  }
  std::string error;
  const auto verified = b.verify(error);
  ASSERT_TRUE(verified) << error;
  vm::DrawState draw;
  draw.uniforms = uniforms.data();
  for (vm::Backend backend : {vm::Backend::Sse4, vm::Backend::Avx2, vm::Backend::Avx512}) {
    if (!vm::cpuSupports(backend)) continue;
    std::vector<uint32_t> got(out.size());
    ASSERT_TRUE(vm::run(backend, *verified, draw, in.data(), got.data(), nullptr, indices.size()).ok);
    EXPECT_EQ(got, out) << vm::backendName(backend);
  }
}

TEST(Opcodes, TextureLookups) {
  // A 2x2 texture, row t = 0 first: red, green / blue, white. A cube whose
  // face f is (f, f + 0.1, f + 0.2, f + 0.3).
  const float texels[16] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1};
  vm::TextureData data2d, cubeData;
  data2d.addLevel(2, 2, texels);
  vm::TextureView tex2d;
  data2d.point(tex2d, 1);
  tex2d.magFilter = tex2d.minFilter = vm::Filter::Nearest;
  float faces[6][4];
  vm::TextureView cube;
  cube.dim = SamplerDim::Cube;
  for (int f = 0; f < 6; ++f) {
    for (int c = 0; c < 4; ++c) faces[f][c] = float(f) + 0.1f * float(c);
    cubeData.addLevel(1, 1, faces[f]);
  }
  cubeData.point(cube, 1);
  cube.magFilter = cube.minFilter = vm::Filter::Nearest;  // a face's own texel (LINEAR would blend its neighbours)
  ProgramBuilder b(3, 28, 0, {bits(0.0f), bits(1.0f)});
  b.program().samplers = {{"s_2d", SamplerDim::Tex2D}, {"s_cube", SamplerDim::Cube}, {"s_unbound", SamplerDim::Tex2D}};
  auto dst = [&](uint32_t first) { return std::array<uint32_t, 4>{b.out(first), b.out(first + 1), b.out(first + 2), b.out(first + 3)}; };
  auto d = dst(0);
  b.op(Op::TEX2D, {d[0], d[1], d[2], d[3], 0, b.in(0), b.in(1)});
  d = dst(4);
  b.op(Op::TEX2DLOD, {d[0], d[1], d[2], d[3], 0, b.in(0), b.in(1), b.c(0)});
  d = dst(8);
  b.op(Op::TEX2DBIAS, {d[0], d[1], d[2], d[3], 0, b.in(0), b.in(1), b.c(1)});
  d = dst(12);
  b.op(Op::TEXCUBE, {d[0], d[1], d[2], d[3], 1, b.in(0), b.in(1), b.in(2)});
  d = dst(16);
  b.op(Op::TEXCUBELOD, {d[0], d[1], d[2], d[3], 1, b.in(0), b.in(1), b.in(2), b.c(0)});
  d = dst(20);
  b.op(Op::TEX2D, {d[0], d[1], d[2], d[3], 2, b.in(0), b.in(1)});
  d = dst(24);
  b.op(Op::TEXCUBEBIAS, {d[0], d[1], d[2], d[3], 1, b.in(0), b.in(1), b.in(2), b.c(1)});
  const auto out = b.run({bits(0.75f), bits(0.25f), bits(-0.1f),  // green; cube +X
                          bits(1.25f), bits(0.75f), bits(0.2f),   // s repeats to 0.25: blue; cube +X
                          bits(0.1f), bits(-0.9f), bits(0.2f)},   // cube -Y
                         3, {}, {&tex2d, &cube, nullptr});
  auto rgba = [&](size_t v, uint32_t first) {
    return std::array<float, 4>{floatOf(out[v * 28 + first]), floatOf(out[v * 28 + first + 1]),
                                floatOf(out[v * 28 + first + 2]), floatOf(out[v * 28 + first + 3])};
  };
  using C = std::array<float, 4>;
  EXPECT_EQ(rgba(0, 0), (C{0, 1, 0, 1}));
  EXPECT_EQ(rgba(0, 4), (C{0, 1, 0, 1}));
  EXPECT_EQ(rgba(0, 8), (C{0, 1, 0, 1}));  // a vertex shader ignores the bias
  EXPECT_EQ(rgba(1, 0), (C{0, 0, 1, 1}));
  auto face = [&](int f) { return C{faces[f][0], faces[f][1], faces[f][2], faces[f][3]}; };
  EXPECT_EQ(rgba(0, 12), face(0));
  EXPECT_EQ(rgba(1, 16), face(0));
  EXPECT_EQ(rgba(2, 12), face(3));
  EXPECT_EQ(rgba(2, 24), face(3));
  EXPECT_EQ(rgba(0, 20), (C{0, 0, 0, 1}));  // unbound: GL's incomplete texture
}

TEST(Opcodes, TextureSizeAndTexelFetch) {
  const float level0[4 * 4 * 2] = {0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3,
                                   4, 4, 4, 4, 5, 5, 5, 5, 6, 6, 6, 6, 7, 7, 7, 7};  // 4x2
  const float level1[4 * 2] = {8, 8, 8, 8, 9, 9, 9, 9};                            // 2x1
  vm::TextureData data;
  data.addLevel(4, 2, level0);
  data.addLevel(2, 1, level1);
  vm::TextureView tex;
  data.point(tex, 2);
  ProgramBuilder b(3, 6, 0);
  b.program().samplers = {{"s", SamplerDim::Tex2D}};
  b.op(Op::TEXSIZE, {b.out(0), b.out(1), 0, b.in(2)});
  b.op(Op::TEXFETCH, {b.out(2), b.out(3), b.out(4), b.out(5), 0, b.in(0), b.in(1), b.in(2)});
  const auto out = b.run({1, 1, 0, 1, 0, 1, 4, 0, 0, 0, 0, 7}, 4, {}, {&tex});
  EXPECT_EQ(out[0], 4u);
  EXPECT_EQ(out[1], 2u);
  EXPECT_EQ(floatOf(out[2]), 5.0f);  // (1, 1) of level 0
  EXPECT_EQ(out[6], 2u);
  EXPECT_EQ(out[7], 1u);
  EXPECT_EQ(floatOf(out[8]), 9.0f);  // (1, 0) of level 1
  EXPECT_EQ(floatOf(out[14]), 0.0f);  // x = 4 is outside level 0
  EXPECT_EQ(out[18], 0u);  // level 7 does not exist
  EXPECT_EQ(floatOf(out[23]), 0.0f);
}

TEST(Opcodes, LinearFilteringAndWrapModes) {
  const float texels[8] = {0, 0, 0, 0, 1, 1, 1, 1};  // 2x1: black, white
  vm::TextureData data;
  data.addLevel(2, 1, texels);
  vm::TextureView tex;
  data.point(tex, 1);
  ProgramBuilder b(2, 4, 0);
  b.program().samplers = {{"s", SamplerDim::Tex2D}};
  b.op(Op::TEX2D, {b.out(0), b.out(1), b.out(2), b.out(3), 0, b.in(0), b.in(1)});
  auto sample = [&](vm::Wrap wrap, float s) {
    tex.wrapS = wrap;
    return floatOf(b.run({bits(s), bits(0.5f)}, 1, {}, {&tex})[0]);
  };
  EXPECT_FLOAT_EQ(sample(vm::Wrap::ClampToEdge, 0.5f), 0.5f);  // halfway between the texel centres
  EXPECT_FLOAT_EQ(sample(vm::Wrap::ClampToEdge, 0.375f), 0.25f);
  EXPECT_FLOAT_EQ(sample(vm::Wrap::ClampToEdge, 0.0f), 0.0f);
  EXPECT_FLOAT_EQ(sample(vm::Wrap::Repeat, 0.0f), 0.5f);  // wraps to the white texel
  EXPECT_FLOAT_EQ(sample(vm::Wrap::MirroredRepeat, 1.125f), 1.0f);
  EXPECT_FLOAT_EQ(sample(vm::Wrap::Repeat, kNaN), sample(vm::Wrap::Repeat, 0.0f));  // NaN coordinates are safe
}

// if/else, a loop with break.if, continue and loopcont, and ret, by hand:
//   out0 = 0; for (i = 0; ; i++) { if (i >= n) break; if (i == 2) continue; out0 += i; }
//   if (n > 5) { out1 = 1; ret; } else { out1 = 2; }  out2 = 7
TEST(Opcodes, ControlFlowByHand) {
  ProgramBuilder b(1, 3, 2, {0, 1, 2, 5, bits(1.0f), bits(2.0f), bits(7.0f)});
  b.op(Op::MOV, {b.out(0), b.c(0)});
  b.op(Op::MOV, {b.r(0), b.c(0)});
  const uint32_t loopBody = b.here() + 1;
  b.op(Op::LOOP, {});
  b.op(Op::ILE, {b.r(1), b.in(0), b.r(0)});  // n <= i
  const uint32_t breakAt = b.here();
  b.op(Op::BRKIF, {b.r(1), 0});
  b.op(Op::IEQ, {b.r(1), b.r(0), b.c(2)});
  const uint32_t ifAt = b.here();
  b.op(Op::IF, {b.r(1), 0});
  const uint32_t continueAt = b.here();
  b.op(Op::CONTINUE, {0});
  const uint32_t endifAt = b.here();
  b.op(Op::ENDIF, {});
  b.op(Op::IADD, {b.out(0), b.out(0), b.r(0)});
  const uint32_t loopCont = b.here();
  b.op(Op::LOOPCONT, {});
  b.op(Op::IADD, {b.r(0), b.r(0), b.c(1)});
  b.op(Op::ENDLOOP, {loopBody});
  const uint32_t afterLoop = b.here();
  b.op(Op::ILT, {b.r(1), b.c(3), b.in(0)});
  const uint32_t if2 = b.here();
  b.op(Op::IF, {b.r(1), 0});
  b.op(Op::MOV, {b.out(1), b.c(4)});
  b.op(Op::RET, {});
  const uint32_t elseAt = b.here();
  b.op(Op::ELSE, {0});
  const uint32_t elseBody = b.here();
  b.op(Op::MOV, {b.out(1), b.c(5)});
  const uint32_t endif2 = b.here();
  b.op(Op::ENDIF, {});
  b.op(Op::MOV, {b.out(2), b.c(6)});
  auto patch = [&](uint32_t at, uint32_t target) {
    const uint32_t units = vm::instructionUnits(Op(b.program().code[at]));
    b.program().code[at + units - 2] = uint16_t(target);
  };
  patch(breakAt, afterLoop);
  patch(ifAt, endifAt);
  patch(continueAt, loopCont);
  patch(if2, elseBody);
  patch(elseAt, endif2);

  const auto out = b.run({0, 3, 6}, 3);
  EXPECT_EQ(out[0], 0u);  // n = 0
  EXPECT_EQ(out[1], bits(2.0f));
  EXPECT_EQ(out[2], bits(7.0f));
  EXPECT_EQ(out[3], 1u);  // n = 3: 0 + 1, 2 skipped
  EXPECT_EQ(out[6], 0u + 1 + 3 + 4 + 5);  // n = 6
  EXPECT_EQ(out[7], bits(1.0f));
  EXPECT_EQ(out[8], 0u);  // returned before out2 = 7
}

TEST(Opcodes, KillDiscardsTheFragment) {
  ProgramBuilder b(1, 1, 0, {bits(5.0f)}, 0, Stage::Fragment);
  b.op(Op::IF, {b.in(0), 5});  // if (4 units), kill (1), endif at 5
  b.op(Op::KILL, {});
  b.op(Op::ENDIF, {});
  b.op(Op::MOV, {b.out(0), b.c(0)});
  std::string error;
  auto verified = b.verify(error);
  ASSERT_TRUE(verified) << error;
  std::vector<uint32_t> out(2);
  std::vector<uint8_t> killed(2);
  vm::DrawState draw;
  ASSERT_TRUE(vm::runScalar(*verified, draw, std::vector<uint32_t>{vm::kTrue, 0}.data(), out.data(), killed.data(), 2).ok);
  EXPECT_EQ(killed[0], 1);
  EXPECT_EQ(killed[1], 0);
  EXPECT_EQ(out[1], bits(5.0f));
}

TEST(Opcodes, ARunawayLoopStopsAtTheBudget) {
  ProgramBuilder b(0, 1, 0, {1});
  b.op(Op::LOOP, {});
  b.op(Op::IADD, {b.out(0), b.out(0), b.c(0)});
  b.op(Op::LOOPCONT, {});
  b.op(Op::ENDLOOP, {1});
  std::string error;
  auto verified = b.verify(error);
  ASSERT_TRUE(verified) << error;
  uint32_t out = 0;
  vm::DrawState draw;
  draw.limits.maxLoopIterations = 1000;
  const vm::ExecResult result = vm::runScalar(*verified, draw, nullptr, &out, nullptr, 1);
  EXPECT_FALSE(result.ok);
  EXPECT_NE(result.error.find("1000 loop iterations"), std::string::npos) << result.error;
  EXPECT_EQ(out, 0u) << "an invocation the budget stopped writes nothing";
}

// Every opcode of the table has a test in this file; a new opcode fails here until it gets one.
TEST(Opcodes, EveryOpcodeIsTested) {
  const std::set<std::string> tested = {
      "mov", "fneg", "fabs", "fsign", "floor", "ceil", "fract", "trunc", "roundeven", "sqrt", "rsq", "exp", "exp2",
      "log", "log2", "sin", "cos", "tan", "asin", "acos", "atan", "sinh", "cosh", "tanh", "asinh", "acosh", "atanh",
      "isnan", "isinf", "f2i", "f2u", "i2f", "u2f", "f2h", "h2f", "ineg", "iabs", "isign", "not", "fadd", "fsub",
      "fmul", "fdiv", "fmod", "fmin", "fmax", "pow", "atan2", "step", "feq", "fne", "flt", "fle", "iadd", "isub",
      "imul", "idiv", "irem", "imod", "udiv", "umod", "imin", "imax", "umin", "umax", "ieq", "ine", "ilt", "ile",
      "ult", "ule", "and", "or", "xor", "shl", "shr", "ushr", "mad", "mix", "clamp", "smoothstep", "select", "dp3",
      "dp4", "nrm3", "ldx", "ldx4", "stx", "tex2d", "tex2d.bias", "tex2d.lod", "texcube", "texcube.bias", "texcube.lod", "texsize", "texfetch", "if",
      "else", "endif", "loop", "break", "break.if", "break.ifnot", "continue", "loopcont", "endloop", "ret", "kill",
      "dfdx", "dfdy", "tex2d.grad", "texcube.grad", "tex2d.lod.offset", "tex2d.grad.offset", "tex3d.lod",
      "tex3d.grad", "tex2darray.lod", "tex2darray.grad", "texfetch3", "texsize3", "tex2dshadow.lod",
      "tex2dshadow.grad", "texcubeshadow.lod", "texcubeshadow.grad", "tex2darrayshadow.lod", "tex2darrayshadow.grad"};
  for (uint32_t op = 0; op < vm::kOpCount; ++op)
    EXPECT_TRUE(tested.count(vm::kOpInfo[op].mnemonic)) << vm::kOpInfo[op].mnemonic << " has no test";
}

}  // namespace
}  // namespace lanevm::test

#include "vm/Backend.h"

namespace lanevm::test {
namespace {

// Every ALU opcode on every backend, bit for bit against the scalar
// reference: special values (±0, subnormals, ±inf, NaN, huge, integer
// extremes) and random words, in every lane position of a batch. The one
// allowance, documented in vm/README.md: a float result that is NaN on one
// backend is NaN on all, but its sign and payload are not specified.
bool floatResult(vm::Op op) {
#define LANEVM_IS_F(name, n, mn, R, ...) #R[0] == 'F',
  static const bool kFloat[] = {LANEVM_UNARY_OPS(LANEVM_IS_F) LANEVM_BINARY_OPS(LANEVM_IS_F)
                                    LANEVM_TERNARY_OPS(LANEVM_IS_F)};
#undef LANEVM_IS_F
  return uint32_t(op) < sizeof(kFloat) && kFloat[uint32_t(op)];
}

class OpcodesOnBackends : public ::testing::TestWithParam<vm::Backend> {};

INSTANTIATE_TEST_SUITE_P(Forced, OpcodesOnBackends, ::testing::ValuesIn(vm::kAllBackends),
                         [](const auto& info) { return std::string(vm::backendName(info.param)); });

TEST_P(OpcodesOnBackends, EveryAluOpcodeMatchesTheScalarReference) {
  if (!vm::cpuSupports(GetParam())) GTEST_SKIP() << "this CPU lacks " << vm::backendName(GetParam());
  std::vector<uint32_t> values;
  for (float f : kSpecialFloats) values.push_back(bits(f));
  for (uint32_t w : {0u, 1u, 2u, 31u, 32u, 33u, 0x7fffffffu, 0x80000000u, 0xffffffffu, 0xfffffffeu, 0x3c00u, 0x7c01u})
    values.push_back(w);
  std::mt19937 gen(5);
  for (int i = 0; i < 200; ++i) values.push_back(i % 2 ? uint32_t(gen()) : bits(std::ldexp(float(gen() % 2000) / 1000.0f - 1.0f, int(gen() % 40) - 20)));
  std::vector<uint32_t> inputs;
  size_t count = 0;
  for (size_t i = 0; i < values.size(); ++i, ++count)
    inputs.insert(inputs.end(), {values[i], values[(i * 7 + 3) % values.size()], values[(i * 13 + 5) % values.size()]});
  for (uint32_t op = 0; op < vm::kOpCount; ++op) {
    if (vm::kOpInfo[op].opClass == vm::OpClass::Special) continue;
    ProgramBuilder b(3, 1, 0);
    const vm::Op o = vm::Op(op);
    switch (vm::kOpInfo[op].opClass) {
      case vm::OpClass::Unary: b.op(o, {b.out(0), b.in(0)}); break;
      case vm::OpClass::Binary: b.op(o, {b.out(0), b.in(0), b.in(1)}); break;
      default: b.op(o, {b.out(0), b.in(0), b.in(1), b.in(2)}); break;
    }
    std::string error;
    auto verified = b.verify(error);
    ASSERT_TRUE(verified) << error;
    std::vector<uint32_t> want(count), got(count);
    vm::DrawState draw;
    ASSERT_TRUE(vm::run(vm::Backend::Scalar, *verified, draw, inputs.data(), want.data(), nullptr, count).ok);
    // Both dispatches: computed goto, and the switch a compiler without labels as values gets.
    for (bool threaded : {true, false}) {
      ASSERT_TRUE(vm::run(GetParam(), *verified, draw, inputs.data(), got.data(), nullptr, count, threaded).ok);
      for (size_t i = 0; i < count; ++i) {
        if (floatResult(o) && std::isnan(floatOf(got[i])) && std::isnan(floatOf(want[i]))) continue;
        ASSERT_EQ(got[i], want[i]) << vm::kOpInfo[op].mnemonic << "(" << inputs[3 * i] << ", " << inputs[3 * i + 1]
                                   << ", " << inputs[3 * i + 2] << ")" << (threaded ? "" : ", switch dispatch");
      }
    }
  }
}

}  // namespace
}  // namespace lanevm::test

namespace lanevm::test {
namespace {

// Denormals are kept, not flushed, and the same on every backend:
// 1e-20 * 1e-20 is the subnormal 1e-40, and subnormal + subnormal adds up.
TEST_P(OpcodesOnBackends, DenormalsAreKept) {
  if (!vm::cpuSupports(GetParam())) GTEST_SKIP();
  ProgramBuilder b(2, 2, 0);
  b.op(vm::Op::FMUL, {b.out(0), b.in(0), b.in(0)});
  b.op(vm::Op::FADD, {b.out(1), b.in(1), b.in(1)});
  std::string error;
  auto verified = b.verify(error);
  ASSERT_TRUE(verified) << error;
  std::vector<uint32_t> in, out(2 * 9);
  for (int i = 0; i < 9; ++i) in.insert(in.end(), {bits(1e-20f), bits(std::numeric_limits<float>::denorm_min())});
  vm::DrawState draw;
  ASSERT_TRUE(vm::run(GetParam(), *verified, draw, in.data(), out.data(), nullptr, 9).ok);
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(floatOf(out[2 * i]), 1e-20f * 1e-20f) << "lane " << i;
    EXPECT_GT(floatOf(out[2 * i]), 0.0f);
    EXPECT_EQ(out[2 * i + 1], 2u) << "lane " << i;  // two times the smallest subnormal
  }
}

}  // namespace
}  // namespace lanevm::test

namespace lanevm::test {
namespace {

// dfdx and dfdy within 2x2 quads (lanes 4k .. 4k + 3: (x, y), (x + 1, y),
// (x, y + 1), (x + 1, y + 1)), on every backend and both dispatches. The
// last quad has three lanes: the missing one is replaced by the lane asking.
TEST_P(OpcodesOnBackends, DerivativesAreDifferencesWithinAQuad) {
  if (!vm::cpuSupports(GetParam())) GTEST_SKIP();
  ProgramBuilder b(1, 2, 0, {}, 0, Stage::Fragment);
  b.op(vm::Op::DFDX, {b.out(0), b.in(0)});
  b.op(vm::Op::DFDY, {b.out(1), b.in(0)});
  std::string error;
  auto verified = b.verify(error);
  ASSERT_TRUE(verified) << error;
  // 9 quads of the pattern a, a + dx, a + dy, a + dx + dy (dx = q + 1, dy =
  // 10 (q + 1)), then 3 lanes.
  const size_t count = 39;
  std::vector<uint32_t> in(count), out(2 * count);
  for (size_t i = 0; i < count; ++i) {
    const float q = float(i / 4 + 1);
    in[i] = bits(100.0f * q + ((i & 1) ? q : 0.0f) + ((i & 2) ? 10.0f * q : 0.0f));
  }
  vm::DrawState draw;
  for (bool threaded : {true, false}) {
    ASSERT_TRUE(vm::run(GetParam(), *verified, draw, in.data(), out.data(), nullptr, count, threaded).ok);
    for (size_t i = 0; i < 36; ++i) {
      const float q = float(i / 4 + 1);
      EXPECT_EQ(floatOf(out[2 * i]), q) << "dFdx, lane " << i;
      EXPECT_EQ(floatOf(out[2 * i + 1]), 10.0f * q) << "dFdy, lane " << i;
    }
    EXPECT_EQ(floatOf(out[2 * 36]), 10.0f);
    EXPECT_EQ(floatOf(out[2 * 37]), 10.0f);
    EXPECT_EQ(floatOf(out[2 * 38]), 0.0f) << "dFdx of a lane whose row partner is missing";
    EXPECT_EQ(floatOf(out[2 * 36 + 1]), 100.0f);
    EXPECT_EQ(floatOf(out[2 * 37 + 1]), 0.0f) << "dFdy of a lane whose column partner is missing";
    EXPECT_EQ(floatOf(out[2 * 38 + 1]), 100.0f);
  }
}

// tex2d.grad and texcube.grad choose the level log2 of the larger gradient
// (in level 0's texels) plus the bias gives: an 8x8 texture whose level l
// is l everywhere, NEAREST_MIPMAP_NEAREST, on every backend.
TEST_P(OpcodesOnBackends, GradientsChooseTheMipLevel) {
  if (!vm::cpuSupports(GetParam())) GTEST_SKIP();
  vm::TextureData data2d, cubeData;
  vm::TextureView tex2d, cube;
  cube.dim = SamplerDim::Cube;
  for (int face = 0; face < 7; ++face)
    for (uint32_t l = 0, size = 8; l < 4; ++l, size /= 2) {
      const std::vector<float> level(size * size * 4, float(l));
      (face == 6 ? data2d : cubeData).addLevel(size, size, level.data());
    }
  data2d.point(tex2d, 4);
  cubeData.point(cube, 4);
  for (vm::TextureView* t : {&tex2d, &cube}) {
    t->mipmapped = true;
    t->minFilter = t->magFilter = vm::Filter::Nearest;
    t->mipFilter = vm::Filter::Nearest;
  }
  // Inputs: s, t, ds/dx, dt/dx, ds/dy, dt/dy, bias. The cube map looks down
  // +Z, where the face's s is (x + 1) / 2, so its x gradient is twice the
  // 2D one.
  ProgramBuilder b(7, 8, 2, {bits(1.0f), bits(0.0f)}, 0, Stage::Fragment);
  b.program().samplers = {{"s_2d", SamplerDim::Tex2D}, {"s_cube", SamplerDim::Cube}};
  b.op(vm::Op::TEX2DGRAD, {b.out(0), b.out(1), b.out(2), b.out(3), 0, b.in(0), b.in(1), b.in(2), b.in(3), b.in(4),
                           b.in(5), b.in(6)});
  b.op(vm::Op::FADD, {b.r(0), b.in(2), b.in(2)});
  b.op(vm::Op::FADD, {b.r(1), b.in(5), b.in(5)});
  b.op(vm::Op::TEXCUBEGRAD, {b.out(4), b.out(5), b.out(6), b.out(7), 1, b.c(1), b.c(1), b.c(0), b.r(0), b.c(1),
                             b.c(1), b.c(1), b.r(1), b.c(1), b.in(6)});
  std::string error;
  auto verified = b.verify(error);
  ASSERT_TRUE(verified) << error;
  struct Case {
    float dsdx, dtdy, bias;
    float level;
  };
  const Case cases[] = {
      {1 / 8.0f, 1 / 8.0f, 0, 0},   // one texel a pixel: level 0
      {4 / 8.0f, 1 / 8.0f, 0, 2},   // four texels across: level 2 (the larger gradient)
      {1 / 8.0f, 2 / 8.0f, 0, 1},   // two texels down: level 1
      {2 / 8.0f, 2 / 8.0f, 1, 2},   // level 1, biased by 1
      {64 / 8.0f, 0, 0, 3},         // beyond the last level: the last
      {0, 0, 0, 0},                 // no gradient: magnified, level 0
  };
  std::vector<uint32_t> in, out(8 * std::size(cases));
  for (const Case& c : cases)
    in.insert(in.end(), {bits(0.5f), bits(0.5f), bits(c.dsdx), 0, 0, bits(c.dtdy), bits(c.bias)});
  const std::vector<const vm::TextureView*> textures = {&tex2d, &cube};
  vm::DrawState draw;
  draw.textures = textures.data();
  draw.textureCount = textures.size();
  ASSERT_TRUE(vm::run(GetParam(), *verified, draw, in.data(), out.data(), nullptr, std::size(cases)).ok);
  for (size_t i = 0; i < std::size(cases); ++i) {
    EXPECT_EQ(floatOf(out[8 * i]), cases[i].level) << "2D, case " << i;
    EXPECT_EQ(floatOf(out[8 * i + 4]), cases[i].level) << "cube, case " << i;
  }
}

}  // namespace
}  // namespace lanevm::test

namespace lanevm::test {
namespace {

// Every texture lookup on every backend, bit for bit against the scalar
// reference: random 2D textures (square, oblong, one texel wide) and cube
// maps, every wrap mode, every filter and mipmap filter, at coordinates,
// levels of detail and gradients that stay inside the texture and that do
// not (negative, huge, infinite, NaN), with the lanes of a batch on
// different levels and faces.
TEST_P(OpcodesOnBackends, TextureSamplingMatchesTheScalarReference) {
  if (!vm::cpuSupports(GetParam())) GTEST_SKIP();
  std::mt19937 gen(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  auto randomTexture = [&](vm::TextureData& data, uint32_t faces, uint32_t width, uint32_t height) {
    uint32_t levels = 0;
    for (uint32_t f = 0; f < faces; ++f) {
      levels = 0;
      for (uint32_t w = width, h = height;; w = std::max(1u, w / 2), h = std::max(1u, h / 2)) {
        std::vector<float> texels(size_t(w) * h * 4);
        for (float& t : texels) t = unit(gen);
        data.addLevel(w, h, texels.data());
        ++levels;
        if (w == 1 && h == 1) break;
      }
    }
    return levels;
  };
  const float specials[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 1e9f, -1e9f, std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()};
  auto coordinate = [&] { return gen() % 5 == 0 ? specials[gen() % std::size(specials)] : 4.0f * unit(gen) - 1.5f; };
  auto lod = [&] { return gen() % 5 == 0 ? specials[gen() % std::size(specials)] : 8.0f * unit(gen) - 2.0f; };
  auto gradient = [&] { return gen() % 6 == 0 ? specials[gen() % std::size(specials)] : (unit(gen) - 0.5f) * 0.5f; };

  // A 3D texture's levels halve in every dimension; a 2D array's layers each hold a chain.
  auto randomVolume = [&](vm::TextureData& data, uint32_t width, uint32_t height, uint32_t depth) {
    uint32_t levels = 0;
    for (uint32_t w = width, h = height, d = depth;; w = std::max(1u, w / 2), h = std::max(1u, h / 2), d = std::max(1u, d / 2)) {
      std::vector<float> texels(size_t(w) * h * d * 4);
      for (float& t : texels) t = unit(gen);
      data.addLevel(w, h, texels.data(), d);
      ++levels;
      if (w == 1 && h == 1 && d == 1) break;
    }
    return levels;
  };
  // Inputs: s, t, r, lod, six gradients, then two texel offsets (ints);
  // each lookup to its own outputs.
  ProgramBuilder b(12, 72, 0, {}, 0, Stage::Fragment);
  b.program().samplers = {{"s2d", SamplerDim::Tex2D},          {"scube", SamplerDim::Cube},
                          {"s3d", SamplerDim::Tex3D},          {"sarray", SamplerDim::Tex2DArray},
                          {"s2dshadow", SamplerDim::Tex2DShadow}, {"scubeshadow", SamplerDim::CubeShadow},
                          {"sarrayshadow", SamplerDim::Tex2DArrayShadow}, {"sint", SamplerDim::Tex2D, ScalarKind::Int}};
  auto d = [&](uint32_t k) { return std::array<uint32_t, 4>{b.out(4 * k), b.out(4 * k + 1), b.out(4 * k + 2), b.out(4 * k + 3)}; };
  auto o = d(0);
  b.op(vm::Op::TEX2DLOD, {o[0], o[1], o[2], o[3], 0, b.in(0), b.in(1), b.in(3)});
  o = d(1);
  b.op(vm::Op::TEX2DGRAD, {o[0], o[1], o[2], o[3], 0, b.in(0), b.in(1), b.in(4), b.in(5), b.in(6), b.in(7), b.in(3)});
  o = d(2);
  b.op(vm::Op::TEXCUBELOD, {o[0], o[1], o[2], o[3], 1, b.in(0), b.in(1), b.in(2), b.in(3)});
  o = d(3);
  b.op(vm::Op::TEXCUBEGRAD, {o[0], o[1], o[2], o[3], 1, b.in(0), b.in(1), b.in(2), b.in(4), b.in(5), b.in(6), b.in(7),
                             b.in(8), b.in(9), b.in(3)});
  o = d(4);
  b.op(vm::Op::TEXFETCH, {o[0], o[1], o[2], o[3], 0, b.in(0), b.in(1), b.in(2)});
  o = d(5);
  b.op(vm::Op::TEX2D, {o[0], o[1], o[2], o[3], 0, b.in(0), b.in(1)});
  o = d(6);
  b.op(vm::Op::TEX2DLODOFFSET, {o[0], o[1], o[2], o[3], 0, b.in(0), b.in(1), b.in(10), b.in(11), b.in(3)});
  o = d(7);
  b.op(vm::Op::TEX2DGRADOFFSET, {o[0], o[1], o[2], o[3], 0, b.in(0), b.in(1), b.in(4), b.in(5), b.in(6), b.in(7),
                                 b.in(10), b.in(11), b.in(3)});
  o = d(8);
  b.op(vm::Op::TEX3DLOD, {o[0], o[1], o[2], o[3], 2, b.in(0), b.in(1), b.in(2), b.in(10), b.in(11), b.in(10), b.in(3)});
  o = d(9);
  b.op(vm::Op::TEX3DGRAD, {o[0], o[1], o[2], o[3], 2, b.in(0), b.in(1), b.in(2), b.in(4), b.in(5), b.in(6), b.in(7),
                           b.in(8), b.in(9), b.in(11), b.in(10), b.in(11), b.in(3)});
  o = d(10);
  b.op(vm::Op::TEX2DARRAYLOD, {o[0], o[1], o[2], o[3], 3, b.in(0), b.in(1), b.in(2), b.in(10), b.in(11), b.in(3)});
  o = d(11);
  b.op(vm::Op::TEX2DARRAYGRAD, {o[0], o[1], o[2], o[3], 3, b.in(0), b.in(1), b.in(2), b.in(4), b.in(5), b.in(6),
                                b.in(7), b.in(10), b.in(11), b.in(3)});
  // texelFetch on both: x, y from the fetch lanes' int inputs, z from an offset input, the level from r's.
  o = d(12);
  b.op(vm::Op::TEXFETCH3, {o[0], o[1], o[2], o[3], 2, b.in(0), b.in(1), b.in(10), b.in(2)});
  o = d(13);
  b.op(vm::Op::TEXFETCH3, {o[0], o[1], o[2], o[3], 3, b.in(0), b.in(1), b.in(10), b.in(2)});
  b.op(vm::Op::TEXSIZE3, {b.out(56), b.out(57), b.out(58), 2, b.in(2)});
  b.op(vm::Op::TEXSIZE3, {b.out(59), b.out(60), b.out(61), 3, b.in(2)});
  // Shadow lookups on the same textures (slots 4 to 6), the reference in r's input, one result each.
  b.op(vm::Op::TEX2DSHADOWLOD, {b.out(62), 4, b.in(0), b.in(1), b.in(2), b.in(10), b.in(11), b.in(3)});
  b.op(vm::Op::TEX2DSHADOWGRAD, {b.out(63), 4, b.in(0), b.in(1), b.in(2), b.in(4), b.in(5), b.in(6), b.in(7), b.in(10),
                                 b.in(11), b.in(3)});
  b.op(vm::Op::TEXCUBESHADOWLOD, {b.out(64), 5, b.in(0), b.in(1), b.in(2), b.in(8), b.in(3)});
  b.op(vm::Op::TEXCUBESHADOWGRAD, {b.out(65), 5, b.in(0), b.in(1), b.in(2), b.in(8), b.in(4), b.in(5), b.in(6), b.in(7),
                                   b.in(8), b.in(9), b.in(3)});
  b.op(vm::Op::TEX2DARRAYSHADOWLOD, {b.out(66), 6, b.in(0), b.in(1), b.in(9), b.in(2), b.in(10), b.in(11), b.in(3)});
  b.op(vm::Op::TEX2DARRAYSHADOWGRAD, {b.out(67), 6, b.in(0), b.in(1), b.in(9), b.in(2), b.in(4), b.in(5), b.in(6),
                                      b.in(7), b.in(10), b.in(11), b.in(3)});
  // An isampler with no complete texture: (0, 0, 0, 1) in ints.
  b.op(vm::Op::TEX2DLOD, {b.out(68), b.out(69), b.out(70), b.out(71), 7, b.in(0), b.in(1), b.in(3)});
  std::string error;
  auto verified = b.verify(error);
  ASSERT_TRUE(verified) << error;

  const std::pair<uint32_t, uint32_t> sizes[] = {{8, 8}, {13, 5}, {1, 16}, {32, 3}, {1, 1}};
  const vm::Wrap wraps[] = {vm::Wrap::Repeat, vm::Wrap::ClampToEdge, vm::Wrap::MirroredRepeat};
  const vm::Filter filters[] = {vm::Filter::Nearest, vm::Filter::Linear};
  int round = 0;
  for (auto [w, h] : sizes)
    for (vm::Wrap ws : wraps)
      for (vm::Filter mag : filters)
        for (vm::Filter min : filters)
          for (int mip = 0; mip < 3; ++mip, ++round) {
            vm::TextureData data2d, cubeData, volumeData, arrayData;
            vm::TextureView tex2d, cube, volume, array;
            cube.dim = SamplerDim::Cube;
            cube.layers = 6;
            volume.dim = SamplerDim::Tex3D;
            array.dim = SamplerDim::Tex2DArray;
            array.layers = 3;
            data2d.point(tex2d, randomTexture(data2d, 1, w, h));
            cubeData.point(cube, randomTexture(cubeData, 6, w, w));
            volumeData.point(volume, randomVolume(volumeData, w, h, 1 + w % 5));
            arrayData.point(array, randomTexture(arrayData, array.layers, w, h));
            // The shadow slots read the same textures, comparing by a function that changes each round.
            vm::TextureView shadow2d = tex2d, shadowCube = cube, shadowArray = array;
            for (vm::TextureView* t : {&tex2d, &cube, &volume, &array, &shadow2d, &shadowCube, &shadowArray}) {
              t->wrapS = ws;
              t->wrapT = wraps[(size_t(ws) + 1) % 3];
              t->wrapR = wraps[(size_t(ws) + 2) % 3];
              t->magFilter = mag;
              t->minFilter = min;
              t->mipmapped = mip > 0;
              t->mipFilter = filters[mip == 2];
            }
            const size_t count = 37;  // several batches and a partial one on every backend
            std::vector<uint32_t> in;
            for (size_t i = 0; i < count; ++i) {
              // Integer texel coordinates and levels for the fetch ride in the same inputs' bits.
              const bool fetch = i % 4 == 3;
              in.insert(in.end(), {fetch ? uint32_t(int32_t(gen() % 20) - 3) : bits(coordinate()),
                                   fetch ? uint32_t(int32_t(gen() % 20) - 3) : bits(coordinate()),
                                   fetch ? uint32_t(int32_t(gen() % 7) - 1) : bits(coordinate()), bits(lod())});
              for (int g = 0; g < 6; ++g) in.push_back(bits(gradient()));
              for (int k = 0; k < 2; ++k) in.push_back(uint32_t(int32_t(gen() % 16) - 8));  // -8 to 7, GLSL's range
            }
            for (vm::TextureView* t : {&shadow2d, &shadowCube, &shadowArray}) {
              t->compare = vm::CompareFunc(round % 9);
              t->clampReference = round % 2 == 0;
            }
            const std::vector<const vm::TextureView*> textures = {&tex2d,    &cube,       &volume,      &array,
                                                                  &shadow2d, &shadowCube, &shadowArray,
                                                                  &vm::kIncompleteIntegerTexture};
            vm::DrawState draw;
            draw.textures = textures.data();
            draw.textureCount = textures.size();
            std::vector<uint32_t> want(count * 72), got(count * 72);
            ASSERT_TRUE(vm::run(vm::Backend::Scalar, *verified, draw, in.data(), want.data(), nullptr, count).ok);
            ASSERT_TRUE(vm::run(GetParam(), *verified, draw, in.data(), got.data(), nullptr, count).ok);
            ASSERT_EQ(want[71], 1u);  // the isampler's incomplete alpha: int 1
            for (size_t i = 0; i < want.size(); ++i)
              ASSERT_EQ(got[i], want[i]) << "round " << round << ", lane " << i / 72 << ", lookup " << (i % 72) / 4
                                         << ", component " << i % 4;
          }
}

}  // namespace
}  // namespace lanevm::test
