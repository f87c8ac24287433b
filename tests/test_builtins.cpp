// The GLSL built-in functions through the whole compiler, each against glm
// on random arguments: the ES 1.00 angle, exponential, common, geometric,
// matrix, vector relational and texture functions, and the ES 3.00
// additions a vertex shader uses. Tolerances: exact where the lowering is
// exact arithmetic; otherwise the opcode bounds of test_opcodes.cpp
// compounded over the few operations a function expands into.
#include <gtest/gtest.h>

#include <random>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_access.hpp>

#include "ShaderRun.h"

namespace lanevm::test {
namespace {

constexpr size_t kSamples = 300;

struct Domain {
  float lo, hi;
};

// v_r = vec4(expr) for random vec4 attributes a and b in `domain`.
void checkBuiltin(const std::string& expr, const std::function<glm::vec4(glm::vec4, glm::vec4)>& ref, float tolerance,
                  Domain domain = {-4, 4}, const char* version = "100") {
  SCOPED_TRACE(expr);
  const bool es3 = std::string(version) == "300 es";
  const std::string source = std::string("#version ") + version + "\n" + (es3 ? "in" : "attribute") +
                             " vec4 a;\n" + (es3 ? "in" : "attribute") + " vec4 b;\n" + (es3 ? "out" : "varying") +
                             " vec4 v_r;\nvoid main() { v_r = vec4(" + expr + "); gl_Position = a; }\n";
  std::mt19937 gen(uint32_t(std::hash<std::string>()(expr)));
  std::uniform_real_distribution<float> d(domain.lo, domain.hi);
  std::vector<glm::vec4> as(kSamples), bs(kSamples);
  for (size_t i = 0; i < kSamples; ++i) {
    as[i] = {d(gen), d(gen), d(gen), d(gen)};
    bs[i] = {d(gen), d(gen), d(gen), d(gen)};
  }
  ShaderRun run(source, kSamples);
  run.input("a", as);
  run.input("b", bs);
  ASSERT_TRUE(run.run());
  for (size_t i = 0; i < kSamples; ++i) {
    const glm::vec4 want = ref(as[i], bs[i]), got = run.vec4("v_r", i);
    for (int c = 0; c < 4; ++c) {
      const bool bothNaN = std::isnan(want[c]) && std::isnan(got[c]);
      ASSERT_TRUE(bothNaN || std::fabs(got[c] - want[c]) <= tolerance * std::max(1.0f, std::fabs(want[c])))
          << "component " << c << " for a = (" << as[i].x << ", " << as[i].y << ", " << as[i].z << ", " << as[i].w
          << "), b = (" << bs[i].x << ", " << bs[i].y << ", " << bs[i].z << ", " << bs[i].w << "): got " << got[c]
          << ", glm " << want[c];
    }
  }
}

using V = glm::vec4;
constexpr float kExact = 0.0f;
constexpr float kUlps = 4e-7f;
constexpr float kMath = 2e-6f;

// pow(x, n) for a whole constant n up to 16 is x multiplied out, as GPUs
// give it: a negative x has a power (libretro's bicubic squares signed
// weights with pow(x, 2.0)), where exp2(n * log2(x)) would be NaN. A
// non-whole exponent still goes through exp2 and log2.
TEST(Builtins, PowOfAWholeConstantIsMultipliedOutAndKeepsANegativeBase) {
  ShaderRun run(R"(
attribute float a;
varying vec4 v;
void main() {
  v = vec4(pow(a, 2.0), pow(a, 3.0), pow(a, 5.0), pow(abs(a), 2.5));
  gl_Position = vec4(a);
})", 3);
  const std::vector<float> as = {-3.0f, -0.7f, 1.3f};
  run.input("a", {{as[0]}, {as[1]}, {as[2]}});
  ASSERT_TRUE(run.run());
  for (size_t i = 0; i < as.size(); ++i) {
    const float x = as[i], x2 = x * x;
    EXPECT_EQ(run.vec4("v", i)[0], x2) << x;
    EXPECT_EQ(run.vec4("v", i)[1], x2 * x) << x;
    EXPECT_EQ(run.vec4("v", i)[2], (x2 * x2) * x) << x;
    EXPECT_NEAR(run.vec4("v", i)[3], std::pow(std::fabs(x), 2.5f), 1e-5f * std::pow(std::fabs(x), 2.5f)) << x;
  }
}

TEST(Builtins, AngleAndTrigonometry) {
  checkBuiltin("radians(a)", [](V a, V) { return glm::radians(a); }, kUlps);
  checkBuiltin("degrees(a)", [](V a, V) { return glm::degrees(a); }, kUlps);
  checkBuiltin("sin(a)", [](V a, V) { return glm::sin(a); }, kMath);
  checkBuiltin("cos(a)", [](V a, V) { return glm::cos(a); }, kMath);
  checkBuiltin("tan(a)", [](V a, V) { return glm::tan(a); }, kMath, {-1.4f, 1.4f});
  checkBuiltin("asin(a)", [](V a, V) { return glm::asin(a); }, kMath, {-1, 1});
  checkBuiltin("acos(a)", [](V a, V) { return glm::acos(a); }, kMath, {-1, 1});
  checkBuiltin("atan(a)", [](V a, V) { return glm::atan(a); }, kMath);
  checkBuiltin("atan(a, b)", [](V a, V b) { return glm::atan(a, b); }, kMath);
}

TEST(Builtins, Exponential) {
  checkBuiltin("pow(a, b)", [](V a, V b) { return glm::pow(a, b); }, 1e-5f, {0.1f, 4});
  checkBuiltin("exp(a)", [](V a, V) { return glm::exp(a); }, kMath);
  checkBuiltin("log(a)", [](V a, V) { return glm::log(a); }, kMath, {0.01f, 100});
  checkBuiltin("exp2(a)", [](V a, V) { return glm::exp2(a); }, kMath);
  checkBuiltin("log2(a)", [](V a, V) { return glm::log2(a); }, kMath, {0.01f, 100});
  checkBuiltin("sqrt(a)", [](V a, V) { return glm::sqrt(a); }, kExact, {0, 100});
  checkBuiltin("inversesqrt(a)", [](V a, V) { return 1.0f / glm::sqrt(a); }, kExact, {0.01f, 100});
}

TEST(Builtins, Common) {
  checkBuiltin("abs(a)", [](V a, V) { return glm::abs(a); }, kExact);
  checkBuiltin("sign(a)", [](V a, V) { return glm::sign(a); }, kExact);
  checkBuiltin("floor(a)", [](V a, V) { return glm::floor(a); }, kExact);
  checkBuiltin("ceil(a)", [](V a, V) { return glm::ceil(a); }, kExact);
  checkBuiltin("fract(a)", [](V a, V) { return a - glm::floor(a); }, kExact);
  checkBuiltin("mod(a, b)", [](V a, V b) { return a - b * glm::floor(a / b); }, kExact);
  checkBuiltin("mod(a, b.x)", [](V a, V b) { return a - b.x * glm::floor(a / b.x); }, kExact);
  checkBuiltin("min(a, b)", [](V a, V b) { return glm::min(a, b); }, kExact);
  checkBuiltin("max(a, 0.5)", [](V a, V) { return glm::max(a, 0.5f); }, kExact);
  checkBuiltin("clamp(a, -1.0, b.y)", [](V a, V b) { return glm::min(glm::max(a, -1.0f), b.y); }, kExact);
  checkBuiltin("mix(a, b, 0.25)", [](V a, V b) { return a * 0.75f + b * 0.25f; }, kUlps);
  checkBuiltin("step(b, a)", [](V a, V b) { return glm::step(b, a); }, kExact);
  checkBuiltin("smoothstep(-1.0, 2.0, a)", [](V a, V) { return glm::smoothstep(-1.0f, 2.0f, a); }, kUlps);
}

TEST(Builtins, Geometric) {
  auto xyz = [](V v) { return glm::vec3(v); };
  checkBuiltin("length(a)", [](V a, V) { return V(glm::length(a)); }, kUlps);
  checkBuiltin("distance(a.xy, b.xy)", [](V a, V b) { return V(glm::distance(glm::vec2(a), glm::vec2(b))); }, kUlps);
  checkBuiltin("dot(a, b)", [](V a, V b) { return V(glm::dot(a, b)); }, 1e-6f);
  checkBuiltin("cross(a.xyz, b.xyz), 1.0", [=](V a, V b) { return V(glm::cross(xyz(a), xyz(b)), 1); }, 1e-6f);
  checkBuiltin("normalize(a)", [](V a, V) { return glm::normalize(a); }, 1e-6f, {0.5f, 4});
  checkBuiltin("faceforward(a.xyz, b.xyz, vec3(0.0, 1.0, 0.0)), 0.0",
               [=](V a, V b) { return V(glm::faceforward(xyz(a), xyz(b), glm::vec3(0, 1, 0)), 0); }, kExact);
  checkBuiltin("reflect(a.xyz, normalize(b.xyz)), 0.0",
               [=](V a, V b) { return V(glm::reflect(xyz(a), glm::normalize(xyz(b))), 0); }, 1e-5f, {0.5f, 2});
  checkBuiltin("refract(normalize(a.xyz), normalize(b.xyz), 0.7), 0.0",
               [=](V a, V b) { return V(glm::refract(glm::normalize(xyz(a)), glm::normalize(xyz(b)), 0.7f), 0); },
               1e-5f, {0.5f, 2});
}

TEST(Builtins, MatrixAndVectorRelational) {
  checkBuiltin("matrixCompMult(mat2(a), mat2(b))[1], 0.0, 1.0",
               [](V a, V b) { return V(a.z * b.z, a.w * b.w, 0, 1); }, kExact);
  checkBuiltin("mat2(a) * b.xy, b.xy * mat2(a)",
               [](V a, V b) {
                 glm::mat2 m(a.x, a.y, a.z, a.w);
                 return V(m * glm::vec2(b), glm::vec2(b) * m);
               },
               1e-6f);
  auto f = [](glm::bvec4 v) { return V(v); };
  checkBuiltin("lessThan(a, b)", [=](V a, V b) { return f(glm::lessThan(a, b)); }, kExact);
  checkBuiltin("lessThanEqual(a, b)", [=](V a, V b) { return f(glm::lessThanEqual(a, b)); }, kExact);
  checkBuiltin("greaterThan(a, b)", [=](V a, V b) { return f(glm::greaterThan(a, b)); }, kExact);
  checkBuiltin("greaterThanEqual(a, b)", [=](V a, V b) { return f(glm::greaterThanEqual(a, b)); }, kExact);
  checkBuiltin("equal(floor(a), floor(b))", [=](V a, V b) { return f(glm::equal(glm::floor(a), glm::floor(b))); }, kExact);
  checkBuiltin("notEqual(floor(a), floor(b))", [=](V a, V b) { return f(glm::notEqual(glm::floor(a), glm::floor(b))); }, kExact);
  checkBuiltin("float(any(lessThan(a, b))), float(all(lessThan(a, b))), not(lessThan(a.xy, b.xy))",
               [](V a, V b) {
                 const glm::bvec4 lt = glm::lessThan(a, b);
                 return V(glm::any(lt), glm::all(lt), !lt.x, !lt.y);
               },
               kExact);
}

TEST(Builtins, Es300Additions) {
  const char* es3 = "300 es";
  checkBuiltin("sinh(a)", [](V a, V) { return glm::sinh(a); }, kMath, {-4, 4}, es3);
  checkBuiltin("cosh(a)", [](V a, V) { return glm::cosh(a); }, kMath, {-4, 4}, es3);
  checkBuiltin("tanh(a)", [](V a, V) { return glm::tanh(a); }, kMath, {-4, 4}, es3);
  checkBuiltin("asinh(a)", [](V a, V) { return glm::asinh(a); }, kMath, {-4, 4}, es3);
  checkBuiltin("acosh(a)", [](V a, V) { return glm::acosh(a); }, kMath, {1, 8}, es3);
  checkBuiltin("atanh(a)", [](V a, V) { return glm::atanh(a); }, kMath, {-0.9f, 0.9f}, es3);
  checkBuiltin("trunc(a)", [](V a, V) { return glm::trunc(a); }, kExact, {-4, 4}, es3);
  checkBuiltin("roundEven(a * 2.0)", [](V a, V) { return glm::roundEven(a * 2.0f); }, kExact, {-4, 4}, es3);
  checkBuiltin("modf(a, gl_Position)", [](V a, V) { return a - glm::trunc(a); }, kExact, {-4, 4}, es3);
  checkBuiltin("vec4(floatBitsToInt(a)) * 0.0 + intBitsToFloat(floatBitsToInt(a))", [](V a, V) { return a; }, kExact,
               {-4, 4}, es3);
  checkBuiltin("unpackHalf2x16(packHalf2x16(a.xy)), unpackSnorm2x16(packSnorm2x16(b.xy * 0.25))",
               [](V a, V b) { return V(a.x, a.y, b.x * 0.25f, b.y * 0.25f); },
               2e-3f, {-1, 1}, es3);
  checkBuiltin("unpackUnorm2x16(packUnorm2x16(abs(a.xy))), 0.0, 0.0",
               [](V a, V) { return V(glm::abs(a.x), glm::abs(a.y), 0, 0); }, 2e-5f, {-1, 1}, es3);
  checkBuiltin("outerProduct(a.xy, b.xy)[1], transpose(mat2(a))[0]",
               [](V a, V b) { return V(a.x * b.y, a.y * b.y, a.x, a.z); }, kExact, {-4, 4}, es3);
  checkBuiltin("determinant(mat2(a)), determinant(mat3(a.xyz, b.xyz, a.wzy)), 0.0, 0.0",
               [](V a, V b) {
                 return V(glm::determinant(glm::mat2(a.x, a.y, a.z, a.w)),
                          glm::determinant(glm::mat3(glm::vec3(a), glm::vec3(b), glm::vec3(a.w, a.z, a.y))), 0, 0);
               },
               1e-5f, {-2, 2}, es3);
  checkBuiltin("(inverse(mat4(a, b, a.wxyz + vec4(2.0, 0.0, 0.0, 0.0), b.yzwx - vec4(0.0, 0.0, 3.0, 0.0))) * a)",
               [](V a, V b) {
                 glm::mat4 m(a, b, V(a.w, a.x, a.y, a.z) + V(2, 0, 0, 0), V(b.y, b.z, b.w, b.x) - V(0, 0, 3, 0));
                 return glm::inverse(m) * a;
               },
               2e-3f, {-1, 1}, es3);
}

// Red, green, blue and white in a 2x2 texture, sampled nearest.
Texture rgbTexture(Context& context) {
  const float texels[16] = {1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1};
  Texture tex(context, LVM_TEXTURE_2D);
  tex.image(LVM_FACE_2D, 0, LVM_RGBA32F, 2, 2, texels, sizeof texels);
  tex.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST);
  tex.parameter(LVM_TEXTURE_MAG_FILTER, LVM_NEAREST);
  return tex;
}

// texture2D, the projective forms and the cube map, from GLSL, with the
// sampler uniforms on units in declaration order.
TEST(Builtins, TextureLookups) {
  Context context(1);
  const Texture tex = rgbTexture(context);
  const float face[4] = {0.5f, 0.25f, 0.125f, 1.0f};
  Texture cube(context, LVM_TEXTURE_CUBE_MAP);
  for (int f = 0; f < 6; ++f) cube.image(lvm_face(LVM_FACE_POSITIVE_X + f), 0, LVM_RGBA32F, 1, 1, face, sizeof face);
  cube.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST);
  ShaderRun run(R"(
uniform sampler2D s_tex;
uniform samplerCube s_cube;
attribute vec4 a;
varying vec4 v_proj3;
varying vec4 v_proj4;
varying vec4 v_lod;
varying vec4 v_cube;
void main() {
  v_proj3 = texture2DProj(s_tex, vec3(a.xy * 2.0, 2.0));
  v_proj4 = texture2DProjLod(s_tex, vec4(a.xy * 4.0, 9.0, 4.0), 0.0);
  v_lod = texture2DLod(s_tex, a.xy, 0.0);
  v_cube = textureCubeLod(s_cube, a.xyz, 0.0) + textureCube(s_cube, -a.xyz);
  gl_Position = a;
})", 2);
  run.input("a", std::vector<glm::vec4>{{0.75f, 0.25f, 0.5f, 1}, {0.25f, 0.75f, -0.5f, 1}});
  ASSERT_TRUE(run.run(1u << 20, {&tex, &cube}));
  EXPECT_EQ(run.vec4("v_proj3", 0), glm::vec4(0, 1, 0, 1));  // (0.75, 0.25): green
  EXPECT_EQ(run.vec4("v_proj4", 0), glm::vec4(0, 1, 0, 1));
  EXPECT_EQ(run.vec4("v_lod", 1), glm::vec4(0, 0, 1, 1));  // (0.25, 0.75): blue
  EXPECT_EQ(run.vec4("v_cube", 1), glm::vec4(1.0f, 0.5f, 0.25f, 2.0f));
}

TEST(Builtins, Es300TextureFunctionsInAVertexShader) {
  Context context(1);
  const Texture tex = rgbTexture(context);
  ShaderRun run(R"(#version 300 es
uniform highp sampler2D s_tex;
in vec2 a_uv;
out vec4 v_texture;
out vec4 v_lod;
out vec4 v_fetch;
flat out ivec2 v_size;
void main() {
  v_texture = texture(s_tex, a_uv);
  v_lod = textureLod(s_tex, a_uv, 0.0) + textureProj(s_tex, vec3(a_uv, 1.0));
  v_fetch = texelFetch(s_tex, ivec2(a_uv * 2.0), 0);
  v_size = textureSize(s_tex, 0);
  gl_Position = vec4(a_uv, 0.0, 1.0);
})", 1);
  run.input("a_uv", std::vector<glm::vec2>{{0.75f, 0.75f}});
  ASSERT_TRUE(run.run(1u << 20, {&tex}));
  EXPECT_EQ(run.vec4("v_texture", 0), glm::vec4(1, 1, 1, 1));
  EXPECT_EQ(run.vec4("v_lod", 0), glm::vec4(2, 2, 2, 2));
  EXPECT_EQ(run.vec4("v_fetch", 0), glm::vec4(1, 1, 1, 1));
  EXPECT_EQ(run.i("v_size", 0, 0), 2);
  EXPECT_EQ(run.i("v_size", 0, 1), 2);
}

}  // namespace
}  // namespace lanevm::test
