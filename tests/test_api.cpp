// The embedding API (lanevm.hpp over lanevm.h), against values worked out
// by hand or with glm: every vertex format, strides and offsets, constant
// inputs, indexed draws, every uniform type, structs, std140 blocks, every
// texture format, filter and wrap mode, mipmaps and cube maps, programs from
// SPIR-V and .lvm, threads, and every misuse the API must refuse.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numeric>
#include <optional>
#include <random>
#include <set>
#include <sstream>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "TestUtil.h"
#include "lanevm/lanevm.hpp"
#include "vm/Serialization.h"

namespace lanevm::test {
namespace {

constexpr lvm_stage V = LVM_STAGE_VERTEX;
constexpr lvm_stage F = LVM_STAGE_FRAGMENT;

// A status, and the message of a failure, for EXPECT_* on API calls.
::testing::AssertionResult fails(lvm_status got, lvm_status want, const std::string& text = "") {
  if (got != want)
    return ::testing::AssertionFailure() << "status " << lvm_status_name(got) << ", expected " << lvm_status_name(want)
                                         << " (" << lvm_last_error() << ")";
  if (std::string(lvm_last_error()).find(text) == std::string::npos)
    return ::testing::AssertionFailure() << "message '" << lvm_last_error() << "' lacks '" << text << "'";
  return ::testing::AssertionSuccess();
}

// A one-thread context on `backend`, or none when this CPU lacks it.
std::optional<Context> contextOn(const std::string& backend) {
  try {
    return std::optional<Context>(std::in_place, 1, backend.c_str());
  } catch (const Error&) {
    return std::nullopt;
  }
}

// A vertex-only program and a state, with every output read back tightly.
struct Draw {
  Context context;
  Program program;
  State state;
  std::vector<std::vector<float>> outputs;

  explicit Draw(const std::string& vertex, const char* backend = "scalar")
      : context(1, backend), program(context, Shader::glsl(vertex, "api.vert")), state(program) {}

  // Draws `count` vertices from `first`, every output into its own buffer of first + count.
  void run(size_t count, size_t first = 0) {
    const auto list = program.outputs(V);
    outputs.assign(list.size(), std::vector<float>((first + count) * 16, -7.0f));
    for (uint32_t o = 0; o < list.size(); ++o)
      check(lvm_output_buffer(state.get(), V, o, outputs[o].data(), 64, outputs[o].size() * 4));
    state.draw(V, first, count);
  }
  glm::vec4 out(const char* name, size_t vertex) {
    const int32_t o = program.outputLocation(V, name);
    EXPECT_GE(o, 0) << name;
    const float* p = outputs[size_t(o)].data() + vertex * 16;
    return {p[0], p[1], p[2], p[3]};
  }
  glm::ivec4 outI(const char* name, size_t vertex) {
    const glm::vec4 v = out(name, vertex);
    return {std::bit_cast<int32_t>(v.x), std::bit_cast<int32_t>(v.y), std::bit_cast<int32_t>(v.z),
            std::bit_cast<int32_t>(v.w)};
  }
  uint32_t input(const char* name) {
    const int32_t i = program.inputLocation(V, name);
    EXPECT_GE(i, 0) << name;
    return uint32_t(i);
  }
};

const char* const kPassFloat = "#version 300 es\nin vec4 a;\nout vec4 v;\nvoid main() { v = a; gl_Position = vec4(0.0); }\n";
const char* const kPassInt =
    "#version 300 es\nin ivec4 a;\nin uvec4 b;\nflat out ivec4 v;\nflat out uvec4 w;\n"
    "void main() { v = a; w = b; gl_Position = vec4(0.0); }\n";

TEST(Api, TypeNamesAndSizes) {
  EXPECT_STREQ(lvm_type_name(LVM_FLOAT_MAT2x3), "mat2x3");
  EXPECT_EQ(lvm_type_components(LVM_FLOAT_MAT2x3), 6u);
  EXPECT_EQ(lvm_type_column_size(LVM_FLOAT_MAT2x3), 3u);
  EXPECT_EQ(lvm_type_components(LVM_FLOAT_MAT4), 16u);
  EXPECT_EQ(lvm_type_column_size(LVM_FLOAT_MAT4), 4u);
  EXPECT_EQ(lvm_type_components(LVM_BOOL_VEC3), 3u);
  EXPECT_EQ(lvm_type_column_size(LVM_INT_VEC2), 2u);
  EXPECT_EQ(lvm_type_components(LVM_UNSIGNED_INT), 1u);
  EXPECT_EQ(lvm_type_components(LVM_SAMPLER_CUBE), 1u);
  EXPECT_STREQ(lvm_type_name(lvm_type(12345)), "");
  EXPECT_EQ(lvm_type_components(lvm_type(12345)), 0u);
  EXPECT_EQ(lvm_type_column_size(lvm_type(12345)), 0u);
}

TEST(Api, EveryFloatFormatAndNormalisation) {
  struct Case {
    lvm_component_type type;
    bool normalized;
    std::vector<uint8_t> bytes;  // one vertex, two components
    glm::vec2 expected;
  };
  auto le = [](std::initializer_list<uint32_t> words, size_t width) {
    std::vector<uint8_t> b;
    for (uint32_t w : words)
      for (size_t k = 0; k < width; ++k) b.push_back(uint8_t(w >> (8 * k)));
    return b;
  };
  const Case cases[] = {
      {LVM_COMPONENT_FLOAT, false, le({std::bit_cast<uint32_t>(1.5f), std::bit_cast<uint32_t>(-2.0f)}, 4), {1.5f, -2.0f}},
      {LVM_COMPONENT_HALF_FLOAT, false, le({0x3c00, 0xc000}, 2), {1.0f, -2.0f}},
      {LVM_COMPONENT_UNSIGNED_BYTE, true, {255, 51}, {1.0f, 51.0f / 255.0f}},
      {LVM_COMPONENT_UNSIGNED_BYTE, false, {255, 51}, {255.0f, 51.0f}},
      {LVM_COMPONENT_BYTE, true, {0x80, 0x40}, {-1.0f, 64.0f / 127.0f}},
      {LVM_COMPONENT_BYTE, false, {0x80, 0x40}, {-128.0f, 64.0f}},
      {LVM_COMPONENT_UNSIGNED_SHORT, true, le({65535, 1000}, 2), {1.0f, 1000.0f / 65535.0f}},
      {LVM_COMPONENT_SHORT, true, le({0x8000, 0x4000}, 2), {-1.0f, 16384.0f / 32767.0f}},
      {LVM_COMPONENT_SHORT, false, le({0xfffb, 300}, 2), {-5.0f, 300.0f}},
      {LVM_COMPONENT_UNSIGNED_INT, true, le({0xffffffffu, 0}, 4), {1.0f, 0.0f}},
      {LVM_COMPONENT_INT, false, le({uint32_t(-7), 100000}, 4), {-7.0f, 100000.0f}},
      {LVM_COMPONENT_FIXED, false, le({0x18000, uint32_t(-0x8000)}, 4), {1.5f, -0.5f}},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(int(c.type) * 2 + c.normalized);
    Draw d(kPassFloat);
    check(lvm_input_pointer(d.state.get(), V, d.input("a"), 2, c.type, c.normalized, 0, c.bytes.data(), c.bytes.size(), 0));
    d.run(1);
    // z and w come from (0, 0, 0, 1), as in GL.
    EXPECT_EQ(d.out("v", 0), glm::vec4(c.expected, 0.0f, 1.0f));
  }
}

TEST(Api, IntegerInputsTakeIntegerFormats) {
  Draw d(kPassInt);
  const int8_t a[4] = {-3, 7, -128, 5};
  const uint16_t b[4] = {65535, 1, 2, 3};
  check(lvm_input_pointer(d.state.get(), V, d.input("a"), 4, LVM_COMPONENT_BYTE, 0, 0, a, sizeof a, 0));
  check(lvm_input_pointer(d.state.get(), V, d.input("b"), 3, LVM_COMPONENT_UNSIGNED_SHORT, 0, 0, b, sizeof b, 0));
  d.run(1);
  EXPECT_EQ(d.outI("v", 0), glm::ivec4(-3, 7, -128, 5));
  EXPECT_EQ(d.outI("w", 0), glm::ivec4(65535, 1, 2, 1));  // the fourth from (0, 0, 0, 1)
  // Floats and normalised integers are refused for an integer input.
  EXPECT_TRUE(fails(lvm_input_pointer(d.state.get(), V, d.input("a"), 4, LVM_COMPONENT_FLOAT, 0, 0, a, sizeof a, 0),
                    LVM_ERROR_INVALID_OPERATION, "integer formats only"));
  EXPECT_TRUE(fails(lvm_input_pointer(d.state.get(), V, d.input("a"), 4, LVM_COMPONENT_BYTE, 1, 0, a, sizeof a, 0),
                    LVM_ERROR_INVALID_OPERATION, "not normalized"));
}

TEST(Api, StridesOffsetsAndConstantInputs) {
  Draw d("#version 300 es\nin vec3 p;\nin vec2 t;\nin vec4 c;\nout vec4 v0;\nout vec4 v1;\nout vec4 v2;\n"
         "void main() { v0 = vec4(p, 1.0); v1 = vec4(t, 0.0, 1.0); v2 = c; gl_Position = vec4(0.0); }\n");
  // Interleaved, unaligned: 2 bytes of padding, p (3 floats) at offset 2,
  // t (2 shorts) at offset 14, 10 bytes to the next vertex at 28.
  constexpr size_t stride = 28, pOffset = 2, tOffset = 14;
  std::vector<uint8_t> bytes(stride * 3, 0xee);
  for (int v = 0; v < 3; ++v) {
    const float p[3] = {float(v), float(v) * 2, -float(v)};
    const int16_t t[2] = {int16_t(v * 10), int16_t(-v)};
    std::memcpy(&bytes[size_t(v) * stride + pOffset], p, sizeof p);
    std::memcpy(&bytes[size_t(v) * stride + tOffset], t, sizeof t);
  }
  check(lvm_input_pointer(d.state.get(), V, d.input("p"), 3, LVM_COMPONENT_FLOAT, 0, stride, bytes.data(),
                          bytes.size(), pOffset));
  check(lvm_input_pointer(d.state.get(), V, d.input("t"), 2, LVM_COMPONENT_SHORT, 0, stride, bytes.data(),
                          bytes.size(), tOffset));
  // c is a constant: its value until set, then what it is set to.
  d.run(3);
  EXPECT_EQ(d.out("v2", 1), glm::vec4(0, 0, 0, 1));
  check(lvm_input_value4f(d.state.get(), V, d.input("c"), 0.5f, 0.25f, 2, 3));
  d.run(2, 1);  // vertices 1 and 2, written at their own places
  for (int v = 1; v < 3; ++v) {
    EXPECT_EQ(d.out("v0", size_t(v)), glm::vec4(v, v * 2, -v, 1));
    EXPECT_EQ(d.out("v1", size_t(v)), glm::vec4(v * 10, -v, 0, 1));
    EXPECT_EQ(d.out("v2", size_t(v)), glm::vec4(0.5f, 0.25f, 2, 3));
  }
  EXPECT_EQ(d.out("v0", 0).x, -7.0f);  // vertex 0 not drawn, not written
  // Disabling an input makes it read its value again.
  check(lvm_disable_input(d.state.get(), V, d.input("p")));
  d.run(1);
  EXPECT_EQ(d.out("v0", 0), glm::vec4(0, 0, 0, 1));
}

TEST(Api, IndexedDrawsShadeEachVertexOnceAtItsIndex) {
  Draw d("#version 300 es\nin vec4 a;\nflat out int id;\nout vec4 v;\n"
         "void main() { id = gl_VertexID; v = a * 2.0; gl_Position = a; }\n");
  std::vector<float> a(8 * 4);
  std::iota(a.begin(), a.end(), 0.0f);
  check(lvm_input_pointer(d.state.get(), V, d.input("a"), 4, LVM_COMPONENT_FLOAT, 0, 0, a.data(), a.size() * 4, 0));
  const uint8_t i8[] = {5, 2, 5, 7};
  const uint16_t i16[] = {7, 2, 5, 5};
  const uint32_t i32[] = {2, 5, 7, 2};
  const void* lists[] = {i8, i16, i32};
  const lvm_index_type types[] = {LVM_INDEX_UINT8, LVM_INDEX_UINT16, LVM_INDEX_UINT32};
  for (int k = 0; k < 3; ++k) {
    SCOPED_TRACE(k);
    const auto list = d.program.outputs(V);
    d.outputs.assign(list.size(), std::vector<float>(8 * 16, -7.0f));
    for (uint32_t o = 0; o < list.size(); ++o)
      check(lvm_output_buffer(d.state.get(), V, o, d.outputs[o].data(), 64, d.outputs[o].size() * 4));
    d.state.drawIndexed(lists[k], types[k], 4);
    for (size_t v = 0; v < 8; ++v) {
      const bool named = v == 2 || v == 5 || v == 7;
      EXPECT_EQ(d.outI("id", v).x, named ? int32_t(v) : std::bit_cast<int32_t>(-7.0f)) << v;
      if (named) {
        EXPECT_EQ(d.out("v", v), glm::vec4(v * 4, v * 4 + 1, v * 4 + 2, v * 4 + 3) * 2.0f);
      }
    }
  }
  // An index past the vertex buffer fails before anything runs.
  const uint16_t far[] = {1, 8};
  EXPECT_TRUE(fails(lvm_draw_indexed(d.state.get(), far, LVM_INDEX_UINT16, 2), LVM_ERROR_OUT_OF_RANGE,
                    "vertex 8"));
}

TEST(Api, EveryUniformTypeArraysAndStructs) {
  Draw d(R"(#version 300 es
struct Light { vec3 color; float power; };
uniform float f; uniform vec2 f2; uniform vec3 f3; uniform vec4 f4;
uniform int i; uniform ivec2 i2; uniform ivec3 i3; uniform ivec4 i4;
uniform uint u; uniform uvec2 u2; uniform uvec3 u3; uniform uvec4 u4;
uniform bool b; uniform bvec2 b2; uniform bvec3 b3; uniform bvec4 b4;
uniform mat2 m2; uniform mat3 m3; uniform mat4 m4; uniform mat2x3 m23; uniform mat4x2 m42;
uniform vec4 arr[4];
uniform Light lights[2];
out vec4 o0; out vec4 o1; out vec4 o2; out vec4 o3; out vec4 o4; out vec4 o5; out vec4 o6;
void main() {
  o0 = vec4(f, f2, f3.z) + f4;
  o1 = vec4(ivec4(i, i2.y, i3.z, i4.w)) + vec4(uvec4(u, u2.y, u3.z, u4.w));
  o2 = vec4(b, b2.y, b3.z, b4.w);
  o3 = vec4(m2[1], m3[2].yz) + m4[3];
  o4 = vec4(m23[1], m42[3].x);
  o5 = arr[0] + arr[3];
  o6 = vec4(lights[1].color * lights[1].power, lights[0].power);
  gl_Position = vec4(0.0);
})");
  const lvm_state* s = d.state.get();
  auto at = [&](const char* name) { return d.program.uniformLocation(name); };
  lvm_state* st = d.state.get();
  check(lvm_uniform1f(st, at("f"), 1));
  check(lvm_uniform2f(st, at("f2"), 2, 3));
  check(lvm_uniform3f(st, at("f3"), 0, 0, 4));
  check(lvm_uniform4f(st, at("f4"), 10, 20, 30, 40));
  check(lvm_uniform1i(st, at("i"), -1));
  check(lvm_uniform2i(st, at("i2"), 0, -2));
  const int32_t i3[] = {0, 0, -3}, i4[] = {0, 0, 0, -4};
  check(lvm_uniform3iv(st, at("i3"), 1, i3));
  check(lvm_uniform4iv(st, at("i4"), 1, i4));
  check(lvm_uniform1ui(st, at("u"), 10));
  check(lvm_uniform2ui(st, at("u2"), 0, 20));
  check(lvm_uniform3ui(st, at("u3"), 0, 0, 30));
  const uint32_t u4[] = {0, 0, 0, 40};
  check(lvm_uniform4uiv(st, at("u4"), 1, u4));
  check(lvm_uniform1i(st, at("b"), 5));     // bools from ints: non-zero is true
  check(lvm_uniform2f(st, at("b2"), 0, 0.5f));  // and from floats
  check(lvm_uniform3ui(st, at("b3"), 0, 0, 1));
  check(lvm_uniform4i(st, at("b4"), 0, 0, 0, 0));
  const glm::mat2 m2(1, 2, 3, 4);
  const glm::mat3 m3(1, 2, 3, 4, 5, 6, 7, 8, 9);
  const glm::mat4 m4 = glm::translate(glm::mat4(1), glm::vec3(5, 6, 7));
  check(lvm_uniform_matrix2fv(st, at("m2"), 1, 0, glm::value_ptr(m2)));
  // Transposed: rows given, columns stored.
  const glm::mat3 rows = glm::transpose(m3);
  check(lvm_uniform_matrix3fv(st, at("m3"), 1, 1, glm::value_ptr(rows)));
  check(lvm_uniform_matrix4fv(st, at("m4"), 1, 0, glm::value_ptr(m4)));
  const float m23[6] = {1, 2, 3, 4, 5, 6}, m42[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  check(lvm_uniform_matrix2x3fv(st, at("m23"), 1, 0, m23));
  check(lvm_uniform_matrix4x2fv(st, at("m42"), 1, 0, m42));
  // An array: from element 0, and one element by its own location; past the end is ignored.
  const float arr[] = {1, 1, 1, 1, 2, 2, 2, 2};
  check(lvm_uniform4fv(st, at("arr"), 2, arr));
  EXPECT_EQ(at("arr[3]"), at("arr") + 3);
  check(lvm_uniform4fv(st, at("arr[3]"), 2, arr));
  // A struct's members by GL name.
  check(lvm_uniform3f(st, at("lights[1].color"), 1, 2, 3));
  check(lvm_uniform1f(st, at("lights[1].power"), 2));
  check(lvm_uniform1f(st, at("lights[0].power"), 9));
  (void)s;
  d.run(1);
  EXPECT_EQ(d.out("o0", 0), glm::vec4(11, 22, 33, 44));
  EXPECT_EQ(d.out("o1", 0), glm::vec4(9, 18, 27, 36));
  EXPECT_EQ(d.out("o2", 0), glm::vec4(1, 1, 1, 0));
  EXPECT_EQ(d.out("o3", 0), glm::vec4(3 + 5, 4 + 6, 8 + 7, 9 + 1));
  EXPECT_EQ(d.out("o4", 0), glm::vec4(4, 5, 6, 7));
  EXPECT_EQ(d.out("o5", 0), glm::vec4(2, 2, 2, 2));
  EXPECT_EQ(d.out("o6", 0), glm::vec4(2, 4, 6, 9));
  // The active uniforms, with GL's types.
  bool sawMatrix = false;
  for (const auto& u : d.program.uniforms())
    if (std::string(u.name) == "m23") sawMatrix = u.type == LVM_FLOAT_MAT2x3 && u.location == at("m23");
  EXPECT_TRUE(sawMatrix);
}

TEST(Api, UniformMisuseIsRefused) {
  Draw d("uniform vec3 v;\nuniform vec4 a[2];\nuniform sampler2D s;\nattribute vec4 p;\n"
         "void main() { gl_Position = texture2DLod(s, p.xy, 0.0) + vec4(v, 1.0) + a[1]; }\n");
  lvm_state* st = d.state.get();
  const int32_t v = d.program.uniformLocation("v"), a = d.program.uniformLocation("a"), s = d.program.uniformLocation("s");
  EXPECT_TRUE(fails(lvm_uniform4f(st, v, 1, 2, 3, 4), LVM_ERROR_INVALID_OPERATION, "is a vec3"));
  EXPECT_TRUE(fails(lvm_uniform3i(st, v, 1, 2, 3), LVM_ERROR_INVALID_OPERATION, "is a vec3"));
  const float three[6] = {};
  EXPECT_TRUE(fails(lvm_uniform3fv(st, v, 2, three), LVM_ERROR_INVALID_OPERATION, "not an array"));
  EXPECT_TRUE(fails(lvm_uniform_matrix2fv(st, a, 1, 0, three), LVM_ERROR_INVALID_OPERATION, "vec4[2]"));
  EXPECT_TRUE(fails(lvm_uniform1f(st, s, 1), LVM_ERROR_INVALID_OPERATION, "texture unit"));
  EXPECT_TRUE(fails(lvm_uniform1i(st, s, 32), LVM_ERROR_OUT_OF_RANGE, "gl_MaxCombinedTextureImageUnits"));
  EXPECT_TRUE(fails(lvm_uniform1f(st, 1000, 1), LVM_ERROR_INVALID_OPERATION, "no uniform has location 1000"));
  EXPECT_TRUE(fails(lvm_uniform3fv(st, v, 1, nullptr), LVM_ERROR_INVALID_ARGUMENT, "NULL"));
  const double numbers[3] = {1, 2, 3};
  EXPECT_TRUE(fails(lvm_uniform_numbers(st, a, 3, numbers), LVM_ERROR_INVALID_OPERATION, "a multiple of 4"));
  EXPECT_EQ(lvm_uniform1f(st, -1, 1), LVM_OK);  // -1 is ignored, as GL ignores it
  EXPECT_EQ(d.program.uniformLocation("nothing"), -1);
  EXPECT_EQ(d.program.uniformLocation("a[2]"), -1);
  EXPECT_EQ(d.program.uniformLocation("v[0]"), -1);
}

TEST(Api, Std140BlocksFromACallerBuffer) {
  Draw d(R"(#version 300 es
struct S { float x; vec2 y; };
layout(std140) uniform Block {
  float a;       // offset 0
  vec3 b;        // 16
  vec2 c[2];     // 32, 48 (array elements take 16 each)
  mat3 m;        // 64, 80, 96 (columns take 16 each)
  S s;           // 112: x at 112, y at 120
  bool flag;     // 128
  layout(row_major) mat2x3 r;  // 144: rows of 2... three rows of 16 bytes
};
out vec4 o0; out vec4 o1; out vec4 o2; out vec4 o3;
void main() {
  o0 = vec4(a, b);
  o1 = vec4(c[0], c[1]);
  o2 = vec4(m[2], s.x + s.y.y);
  o3 = vec4(r[1], float(flag));
  gl_Position = vec4(0.0);
})");
  const int32_t block = d.program.blockIndex("Block");
  ASSERT_GE(block, 0);
  EXPECT_EQ(d.program.blockSize(uint32_t(block)), 192u);
  std::vector<float> buffer(48, 0.0f);
  auto at = [&](size_t offset) -> float& { return buffer[offset / 4]; };
  at(0) = 1;
  at(16) = 2;
  at(20) = 3;
  at(24) = 4;
  at(32) = 5;
  at(36) = 6;
  at(48) = 7;
  at(52) = 8;
  // column 2 of m
  at(96) = 9;
  at(100) = 10;
  at(104) = 11;
  // s.x, s.y.y
  at(112) = 12;
  at(124) = 13;
  uint32_t yes = 1;
  std::memcpy(&at(128), &yes, 4);
  // r = mat2x3 (2 columns of 3), row-major: row k holds r[0][k], r[1][k] at 144 + 16 k.
  at(144 + 4) = 14;
  at(160 + 4) = 15;
  at(176 + 4) = 16;
  d.state.uniformBlock("Block", buffer.data(), buffer.size() * 4);
  d.run(1);
  EXPECT_EQ(d.out("o0", 0), glm::vec4(1, 2, 3, 4));
  EXPECT_EQ(d.out("o1", 0), glm::vec4(5, 6, 7, 8));
  EXPECT_EQ(d.out("o2", 0), glm::vec4(9, 10, 11, 25));
  EXPECT_EQ(d.out("o3", 0), glm::vec4(14, 15, 16, 1));
  // A buffer shorter than the block is refused; members of a block have no location.
  EXPECT_TRUE(fails(lvm_uniform_block(d.state.get(), uint32_t(block), buffer.data(), 100), LVM_ERROR_OUT_OF_RANGE,
                    "takes 192 bytes"));
  EXPECT_TRUE(fails(lvm_uniform_block(d.state.get(), 5, buffer.data(), 1000), LVM_ERROR_NOT_FOUND));
  EXPECT_EQ(d.program.uniformLocation("Block.a"), -1);
}

TEST(Api, DepthRangeAndStatesOfOneProgram) {
  Context context(1, "scalar");
  const Program program(context, Shader::glsl("void main() { gl_Position = vec4(gl_DepthRange.near, gl_DepthRange.far, "
                                              "gl_DepthRange.diff, 1.0); }\n"));
  State a(program), b(program);
  b.depthRange(0.25f, 2.0f);  // clamped to [0, 1]
  float outA[4], outB[4];
  a.output(V, "gl_Position", outA, 0, sizeof outA);
  b.output(V, "gl_Position", outB, 0, sizeof outB);
  a.draw(V, 0, 1);
  b.draw(V, 0, 1);
  EXPECT_EQ(glm::make_vec4(outA), glm::vec4(0, 1, 1, 1));
  EXPECT_EQ(glm::make_vec4(outB), glm::vec4(0.25f, 1, 0.75f, 1));
}

// A 2x2 texture whose texels are 1, 2, 3, 4 (red channel) in each format.
struct FormatCase {
  lvm_texture_format format;
  std::vector<uint8_t> texels;
  glm::vec4 first;  // texel (0, 0), as the VM samples it
};

TEST(Api, EveryTextureFormat) {
  auto u16 = [](std::initializer_list<uint16_t> v) {
    std::vector<uint8_t> b;
    for (uint16_t x : v) {
    b.push_back(uint8_t(x));
    b.push_back(uint8_t(x >> 8));
  }
    return b;
  };
  std::vector<uint8_t> f32(64), f16 = u16({0x3c00, 0x3800, 0x3400, 0x3c00, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  const float rgba[4] = {0.25f, 0.5f, 0.75f, 1.0f};
  std::memcpy(f32.data(), rgba, 16);
  const FormatCase cases[] = {
      {LVM_RGBA8, {255, 51, 0, 102, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, {1, 0.2f, 0, 0.4f}},
      {LVM_RGB8, {255, 51, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, {1, 0.2f, 0, 1}},
      {LVM_RGB565, u16({0xf800 | (63 << 5), 0, 0, 0}), {1, 1, 0, 1}},
      {LVM_RGBA4, u16({0xf0f5, 0, 0, 0}), {1, 0, 1, 5.0f / 15.0f}},
      {LVM_RGB5_A1, u16({0x07c1, 0, 0, 0}), {0, 1, 0, 1}},
      {LVM_LUMINANCE, {51, 0, 0, 0}, {0.2f, 0.2f, 0.2f, 1}},
      {LVM_LUMINANCE_ALPHA, {51, 255, 0, 0, 0, 0, 0, 0}, {0.2f, 0.2f, 0.2f, 1}},
      {LVM_ALPHA, {51, 0, 0, 0}, {0, 0, 0, 0.2f}},
      {LVM_RGBA16F, f16, {1, 0.5f, 0.25f, 1}},
      {LVM_RGBA32F, f32, {0.25f, 0.5f, 0.75f, 1}},
  };
  for (const FormatCase& c : cases) {
    SCOPED_TRACE(int(c.format));
    Draw d("uniform sampler2D s;\nattribute vec2 uv;\nvarying vec4 v;\n"
           "void main() { v = texture2DLod(s, uv, 0.0); gl_Position = vec4(0.0); }\n");
    Texture tex(d.context, LVM_TEXTURE_2D);
    tex.image(LVM_FACE_2D, 0, c.format, 2, 2, c.texels.data(), c.texels.size());
    tex.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST);
    EXPECT_TRUE(tex.complete());
    d.state.bindTexture(0, tex);
    const float uv[2] = {0.25f, 0.25f};
    check(lvm_input_pointer(d.state.get(), V, d.input("uv"), 2, LVM_COMPONENT_FLOAT, 0, 0, uv, sizeof uv, 0));
    d.run(1);
    const glm::vec4 got = d.out("v", 0);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(got[k], c.first[k]) << "channel " << k;
  }
}

// Samples a 2D texture at `uv` with `lod`, through a vertex shader.
glm::vec4 sampleAt(Draw& d, const Texture& tex, glm::vec2 uv, float lod) {
  d.state.bindTexture(0, tex);
  const float data[3] = {uv.x, uv.y, lod};
  check(lvm_input_pointer(d.state.get(), V, d.input("a"), 3, LVM_COMPONENT_FLOAT, 0, 0, data, sizeof data, 0));
  d.run(1);
  return d.out("v", 0);
}

const char* const kSampler2D =
    "uniform sampler2D s;\nattribute vec3 a;\nvarying vec4 v;\n"
    "void main() { v = texture2DLod(s, a.xy, a.z); gl_Position = vec4(0.0); }\n";

TEST(Api, FiltersWrapModesAndMipmaps) {
  Draw d(kSampler2D);
  // A 4x1 texture of 0, 1, 2, 3 (in red).
  const float texels[16] = {0, 0, 0, 1, 1, 0, 0, 1, 2, 0, 0, 1, 3, 0, 0, 1};
  Texture tex(d.context, LVM_TEXTURE_2D);
  tex.image(LVM_FACE_2D, 0, LVM_RGBA32F, 4, 1, texels, sizeof texels);
  // The default minification filter wants mipmaps: incomplete until they are there.
  EXPECT_FALSE(tex.complete());
  EXPECT_EQ(sampleAt(d, tex, {0.5f, 0.5f}, 0), glm::vec4(0, 0, 0, 1));
  tex.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST);
  tex.parameter(LVM_TEXTURE_MAG_FILTER, LVM_NEAREST);
  EXPECT_EQ(sampleAt(d, tex, {0.375f, 0.5f}, 0).x, 1.0f);
  tex.parameter(LVM_TEXTURE_MAG_FILTER, LVM_LINEAR);
  EXPECT_EQ(sampleAt(d, tex, {0.5f, 0.5f}, 0).x, 1.5f);  // between texels 1 and 2
  // Wrap: 1.125 is texel 0 repeating, texel 3 clamped, texel 3 mirrored.
  tex.parameter(LVM_TEXTURE_MAG_FILTER, LVM_NEAREST);
  EXPECT_EQ(sampleAt(d, tex, {1.125f, 0.5f}, 0).x, 0.0f);
  tex.parameter(LVM_TEXTURE_WRAP_S, LVM_CLAMP_TO_EDGE);
  EXPECT_EQ(sampleAt(d, tex, {1.125f, 0.5f}, 0).x, 3.0f);
  tex.parameter(LVM_TEXTURE_WRAP_S, LVM_MIRRORED_REPEAT);
  EXPECT_EQ(sampleAt(d, tex, {1.125f, 0.5f}, 0).x, 3.0f);
  EXPECT_EQ(sampleAt(d, tex, {-0.125f, 0.5f}, 0).x, 0.0f);
  // Generated mipmaps: level 1 is 2x1 of 0.5 and 2.5, level 2 is 1x1 of 1.5.
  tex.generateMipmap();
  tex.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST_MIPMAP_NEAREST);
  EXPECT_TRUE(tex.complete());
  EXPECT_EQ(sampleAt(d, tex, {0.25f, 0.5f}, 1).x, 0.5f);
  EXPECT_EQ(sampleAt(d, tex, {0.75f, 0.5f}, 2).x, 1.5f);
  tex.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST_MIPMAP_LINEAR);
  EXPECT_EQ(sampleAt(d, tex, {0.25f, 0.5f}, 1.5f).x, 1.0f);  // halfway from 0.5 to 1.5
  // Uploaded levels replace generated ones; a level of the wrong size makes it incomplete.
  const float level1[8] = {7, 0, 0, 1, 8, 0, 0, 1};
  tex.image(LVM_FACE_2D, 1, LVM_RGBA32F, 2, 1, level1, sizeof level1);
  tex.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST_MIPMAP_NEAREST);
  EXPECT_EQ(sampleAt(d, tex, {0.75f, 0.5f}, 1).x, 8.0f);
  tex.image(LVM_FACE_2D, 1, LVM_RGBA32F, 1, 1, level1, sizeof level1);
  EXPECT_FALSE(tex.complete());
  EXPECT_EQ(sampleAt(d, tex, {0.75f, 0.5f}, 1), glm::vec4(0, 0, 0, 1));
}

// The *Offset lookups of GLSL ES 3.00 §8.8 move a lookup by whole texels in
// the texel space of the level sampled (GL ES 3.0 3.8.10), before wrapping;
// texelFetchOffset adds the offset to the texel's coordinates. A 4x4
// texture whose red is x + 4y, so that each texel names itself.
TEST(Api, TexelOffsetsMoveLookupsByWholeTexelsOfTheLevel) {
  Draw d("#version 300 es\nuniform sampler2D s;\nin vec3 a;\nout vec4 v0, v1, v2, v3, v4;\nvoid main() {\n"
         "  v0 = textureLodOffset(s, a.xy, a.z, ivec2(1, 0));\n"
         "  v1 = textureOffset(s, a.xy, ivec2(-1, 2));\n"
         "  v2 = texelFetchOffset(s, ivec2(a.xy * 4.0), 0, ivec2(1, 1));\n"
         "  v3 = textureGradOffset(s, a.xy, vec2(0.0), vec2(0.0), ivec2(0, -1));\n"
         "  v4 = textureProjOffset(s, vec3(a.xy * 2.0, 2.0), ivec2(2, 0));\n"
         "  gl_Position = vec4(0.0);\n}\n");
  float texels[16 * 4];
  for (int i = 0; i < 16; ++i) {
    const float texel[4] = {float(i), 0, 0, 1};
    std::memcpy(texels + 4 * i, texel, sizeof texel);
  }
  Texture tex(d.context, LVM_TEXTURE_2D);
  tex.image(LVM_FACE_2D, 0, LVM_RGBA32F, 4, 4, texels, sizeof texels);
  tex.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST);
  tex.parameter(LVM_TEXTURE_MAG_FILTER, LVM_NEAREST);
  d.state.bindTexture(0, tex);
  auto lookups = [&](glm::vec2 uv, float lod) {
    const float data[3] = {uv.x, uv.y, lod};
    check(lvm_input_pointer(d.state.get(), V, d.input("a"), 3, LVM_COMPONENT_FLOAT, 0, 0, data, sizeof data, 0));
    d.run(1);
    return std::vector<float>{d.out("v0", 0).x, d.out("v1", 0).x, d.out("v2", 0).x, d.out("v3", 0).x, d.out("v4", 0).x};
  };
  // From texel (1, 1): (2, 1), (0, 3), (2, 2) fetched, (1, 0), and (3, 1) after the divide.
  EXPECT_EQ(lookups({0.375f, 0.375f}, 0), (std::vector<float>{6, 12, 10, 1, 7}));
  // Past the edge the offset texel wraps: (3, 0) + (1, 0) repeats to (0, 0), clamps to (3, 0).
  EXPECT_EQ(lookups({0.875f, 0.125f}, 0)[0], 0.0f);
  tex.parameter(LVM_TEXTURE_WRAP_S, LVM_CLAMP_TO_EDGE);
  EXPECT_EQ(lookups({0.875f, 0.125f}, 0)[0], 3.0f);
  // texelFetchOffset past the level is 0, as texelFetch is.
  EXPECT_EQ(lookups({0.875f, 0.875f}, 0)[2], 0.0f);
  // Linear: the four texels around (0.5, 0.5), moved one to the right: 6, 7, 10 and 11.
  tex.parameter(LVM_TEXTURE_MAG_FILTER, LVM_LINEAR);
  EXPECT_EQ(lookups({0.5f, 0.5f}, 0)[0], 8.5f);
  // At level 1 (2x2 of box-filtered texels: 2.5, 4.5 / 10.5, 12.5) the
  // offset is one of that level's texels: (0, 0) + (1, 0) is 4.5.
  tex.generateMipmap();
  tex.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST_MIPMAP_NEAREST);
  EXPECT_EQ(lookups({0.375f, 0.375f}, 1)[0], 4.5f);

  // Offsets outside MIN_PROGRAM_TEXEL_OFFSET (-8) and MAX_PROGRAM_TEXEL_OFFSET (7) are compile errors.
  const std::string outside = "#version 300 es\nuniform sampler2D s;\nin vec2 a;\nout vec4 v;\n"
                              "void main() { v = textureOffset(s, a, ivec2(OFFSET)); gl_Position = vec4(0.0); }\n";
  for (const char* offset : {"-8, 7", "8, 0", "0, -9"}) {
    std::string source = outside;
    source.replace(source.find("OFFSET"), 6, offset);
    lvm_program* program = nullptr;
    lvm_program_desc desc{};
    desc.vertex.kind = LVM_SOURCE_GLSL;
    desc.vertex.data = source.data();
    desc.vertex.size = source.size();
    const lvm_status status = lvm_program_create(d.context.get(), &desc, &program);
    if (std::string(offset) == "-8, 7") {
      EXPECT_EQ(status, LVM_OK) << lvm_last_error();
    } else {
      EXPECT_TRUE(fails(status, LVM_ERROR_COMPILE, "texel offset")) << offset;
    }
    lvm_program_destroy(program);
  }
  // Every form compiles in a fragment shader too, where the implicit ones take the quad's derivatives.
  const Program fragment(d.context, Shader(),
                         Shader::glsl("#version 300 es\nprecision highp float;\nuniform sampler2D s;\nin vec2 uv;\n"
                                      "out vec4 color;\nvoid main() {\n"
                                      "  color = textureOffset(s, uv, ivec2(1, -2)) + textureOffset(s, uv, ivec2(1), 0.5)\n"
                                      "    + textureLodOffset(s, uv, 1.0, ivec2(7, -8)) + textureProjOffset(s, vec3(uv, 2.0), ivec2(0, 3))\n"
                                      "    + textureGradOffset(s, uv, vec2(0.1), vec2(0.2), ivec2(-1, 1))\n"
                                      "    + textureProjLodOffset(s, vec4(uv, 0.0, 2.0), 0.0, ivec2(1, 0))\n"
                                      "    + textureProjGradOffset(s, vec3(uv, 1.0), vec2(0.0), vec2(0.0), ivec2(0, 1))\n"
                                      "    + texelFetchOffset(s, ivec2(uv), 0, ivec2(2, 2));\n}\n",
                                      "offsets.frag"));
  EXPECT_TRUE(lvm_program_has_stage(fragment.get(), F));
}

// 3D textures and 2D arrays (GL ES 3.0 3.8.10): a 3D texture filters over
// x, y and z and halves in depth through its mipmaps; a 2D array's layer is
// floor(r + 0.5) clamped to its layers, each layer a 2D texture of its own.
// Texels name themselves: 3D red x + 2y + 4z, array red x + 10 * layer.
TEST(Api, ThreeDAndArrayTexturesSampleByTheirRules) {
  Draw d("#version 300 es\nuniform highp sampler3D s3;\nuniform highp sampler2DArray sa;\nin vec4 a;\n"
         "out vec4 v0, v1, v2, v3, v4;\nflat out ivec3 size3, sizeA;\nvoid main() {\n"
         "  v0 = textureLod(s3, a.xyz, a.w);\n"
         "  v1 = texelFetch(s3, ivec3(1, 1, 0), 0);\n"
         "  v2 = textureLodOffset(s3, a.xyz, a.w, ivec3(1, 1, 0));\n"
         "  v3 = textureLod(sa, a.xyz, a.w);\n"
         "  v4 = texelFetch(sa, ivec3(0, 0, 2), 0);\n"
         "  size3 = textureSize(s3, 0);\n  sizeA = textureSize(sa, 0);\n"
         "  gl_Position = vec4(0.0);\n}\n");
  float volume[8 * 4], layers[6 * 4];
  for (int i = 0; i < 8; ++i) {
    const float texel[4] = {float(i), 0, 0, 1};
    std::memcpy(volume + 4 * i, texel, sizeof texel);
  }
  for (int layer = 0; layer < 3; ++layer)
    for (int x = 0; x < 2; ++x) {
      const float texel[4] = {float(x + 10 * layer), 0, 0, 1};
      std::memcpy(layers + 4 * (2 * layer + x), texel, sizeof texel);
    }
  Texture t3(d.context, LVM_TEXTURE_3D), ta(d.context, LVM_TEXTURE_2D_ARRAY);
  t3.image3D(0, LVM_RGBA32F, 2, 2, 2, volume, sizeof volume);
  ta.image3D(0, LVM_RGBA32F, 2, 1, 3, layers, sizeof layers);
  for (Texture* t : {&t3, &ta}) {
    t->parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST);
    t->parameter(LVM_TEXTURE_MAG_FILTER, LVM_NEAREST);
  }
  d.state.bindTexture(0, t3);
  d.state.sampler("sa", 1);
  d.state.bindTexture(1, ta);
  auto at = [&](glm::vec4 a) {
    check(lvm_input_pointer(d.state.get(), V, d.input("a"), 4, LVM_COMPONENT_FLOAT, 0, 0, &a, sizeof a, 0));
    d.run(1);
  };
  at({0.75f, 0.25f, 0.75f, 0});
  EXPECT_EQ(d.out("v0", 0).x, 5.0f);  // texel (1, 0, 1)
  EXPECT_EQ(d.out("v1", 0).x, 3.0f);  // (1, 1, 0)
  EXPECT_EQ(d.out("v2", 0).x, 6.0f);  // (1, 0, 1) + (1, 1, 0) repeats to (0, 1, 1)
  EXPECT_EQ(d.out("v3", 0).x, 11.0f);  // layer floor(0.75 + 0.5) = 1, x = 1
  EXPECT_EQ(d.out("v4", 0).x, 20.0f);
  EXPECT_EQ(glm::ivec3(d.outI("size3", 0)), glm::ivec3(2, 2, 2));
  EXPECT_EQ(glm::ivec3(d.outI("sizeA", 0)), glm::ivec3(2, 1, 3));
  // The layer rounds to the nearest and clamps to the layers.
  const std::pair<float, float> layerOf[] = {{1.4f, 11}, {1.6f, 21}, {-3.0f, 1}, {7.0f, 21}, {0.49f, 1}};
  for (auto [r, want] : layerOf) {
    at({0.75f, 0.5f, r, 0});
    EXPECT_EQ(d.out("v3", 0).x, want) << "r = " << r;
  }
  // Trilinear: the middle of the volume is the mean of its eight texels.
  t3.parameter(LVM_TEXTURE_MAG_FILTER, LVM_LINEAR);
  at({0.5f, 0.5f, 0.5f, 0});
  EXPECT_EQ(d.out("v0", 0).x, 3.5f);
  // WRAP_R: r = 1.25 is slice 2, which repeats to slice 0 or clamps to slice 1.
  t3.parameter(LVM_TEXTURE_MAG_FILTER, LVM_NEAREST);
  at({0.75f, 0.25f, 1.25f, 0});
  EXPECT_EQ(d.out("v0", 0).x, 1.0f);
  t3.parameter(LVM_TEXTURE_WRAP_R, LVM_CLAMP_TO_EDGE);
  at({0.75f, 0.25f, 1.25f, 0});
  EXPECT_EQ(d.out("v0", 0).x, 5.0f);
  // Mipmaps: the 3D chain halves in depth (level 1 is one texel, the mean
  // 3.5); the array's layers keep their count (layer 1's level 1 is 10.5).
  t3.generateMipmap();
  ta.generateMipmap();
  for (Texture* t : {&t3, &ta}) t->parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST_MIPMAP_NEAREST);
  EXPECT_TRUE(t3.complete() && ta.complete());
  at({0.25f, 0.5f, 1.0f, 1.0f});
  EXPECT_EQ(d.out("v0", 0).x, 3.5f);
  EXPECT_EQ(d.out("v3", 0).x, 10.5f);
  // 2D calls on 3D targets and the other way round are refused; a 2D texture on a 3D sampler is incomplete.
  EXPECT_TRUE(fails(lvm_texture_image(t3.get(), LVM_FACE_2D, 0, LVM_RGBA32F, 1, 1, volume, sizeof volume),
                    LVM_ERROR_INVALID_OPERATION, "lvm_texture_image_3d"));
  Texture flat(d.context, LVM_TEXTURE_2D);
  EXPECT_TRUE(fails(lvm_texture_image_3d(flat.get(), 0, LVM_RGBA32F, 1, 1, 1, volume, sizeof volume),
                    LVM_ERROR_INVALID_OPERATION, "3D and 2D array"));
  EXPECT_TRUE(fails(lvm_texture_image_3d(t3.get(), 0, LVM_RGBA32F, 2, 2, 3, volume, sizeof volume),
                    LVM_ERROR_OUT_OF_RANGE, "2 x 2 x 3 texels take 192 bytes"));
  EXPECT_TRUE(fails(lvm_texture_image_3d(ta.get(), 0, LVM_RGBA32F, 1, 1, 257, nullptr, 0), LVM_ERROR_OUT_OF_RANGE,
                    "256 layers"));
  flat.image(LVM_FACE_2D, 0, LVM_RGBA32F, 1, 1, volume, 16);
  flat.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST);
  d.state.bindTexture(0, flat);
  d.run(1);
  EXPECT_EQ(d.out("v0", 0), glm::vec4(0, 0, 0, 1));
}

// Shadow samplers (GL ES 3.0 3.8.16): with TEXTURE_COMPARE_MODE on, each
// texel's depth is compared with the reference by TEXTURE_COMPARE_FUNC (1
// passes, 0 fails) and the results are filtered; a fixed-point depth
// format clamps the reference to [0, 1], a floating-point one does not;
// with the mode NONE a lookup gives the depth, and only NEAREST filters
// keep such a texture complete.
TEST(Api, ShadowSamplersCompareEachTexelThenFilter) {
  Draw d("#version 300 es\nuniform highp sampler2DShadow s;\nuniform highp samplerCubeShadow c;\n"
         "uniform highp sampler2DArrayShadow a2;\nin vec4 p;\nout float v0, v1, v2, v3, v4;\nvoid main() {\n"
         "  v0 = texture(s, p.xyz);\n"
         "  v1 = textureLodOffset(s, p.xyz, 0.0, ivec2(1, 0));\n"
         "  v2 = textureProj(s, vec4(p.xyz * 2.0, 2.0));\n"
         "  v3 = texture(c, vec4(1.0, 0.0, 0.0, p.z));\n"
         "  v4 = texture(a2, vec4(p.xy, 1.0, p.z));\n"
         "  gl_Position = vec4(0.0);\n}\n");
  const float depths[2] = {0.25f, 0.75f};
  Texture flat(d.context, LVM_TEXTURE_2D), cube(d.context, LVM_TEXTURE_CUBE_MAP), layers(d.context, LVM_TEXTURE_2D_ARRAY);
  flat.image(LVM_FACE_2D, 0, LVM_DEPTH_COMPONENT32F, 2, 1, depths, sizeof depths);
  for (int f = 0; f < 6; ++f) {
    const float depth = 0.1f * float(f) + 0.05f;
    cube.image(lvm_face(LVM_FACE_POSITIVE_X + f), 0, LVM_DEPTH_COMPONENT32F, 1, 1, &depth, 4);
  }
  const float layerDepths[4] = {0.1f, 0.1f, 0.9f, 0.9f};
  layers.image3D(0, LVM_DEPTH_COMPONENT32F, 2, 1, 2, layerDepths, sizeof layerDepths);
  for (Texture* t : {&flat, &cube, &layers}) {
    t->parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST);
    t->parameter(LVM_TEXTURE_MAG_FILTER, LVM_NEAREST);
    t->parameter(LVM_TEXTURE_COMPARE_MODE, LVM_COMPARE_REF_TO_TEXTURE);
  }
  d.state.bindTexture(0, flat);
  d.state.sampler("c", 1);
  d.state.bindTexture(1, cube);
  d.state.sampler("a2", 2);
  d.state.bindTexture(2, layers);
  auto at = [&](glm::vec4 p) {
    check(lvm_input_pointer(d.state.get(), V, d.input("p"), 4, LVM_COMPONENT_FLOAT, 0, 0, &p, sizeof p, 0));
    d.run(1);
    return std::vector<float>{d.out("v0", 0).x, d.out("v1", 0).x, d.out("v2", 0).x, d.out("v3", 0).x, d.out("v4", 0).x};
  };
  // LEQUAL, ref 0.5: texel 0 (0.25) fails, texel 1 (0.75) passes; +X's 0.05 fails; layer 1's 0.9 passes.
  EXPECT_EQ(at({0.25f, 0.5f, 0.5f, 0}), (std::vector<float>{0, 1, 0, 0, 1}));
  EXPECT_EQ(at({0.75f, 0.5f, 0.5f, 0})[0], 1.0f);
  // Each function, ref 0.5 at texel 0 (0.25).
  const std::pair<int32_t, float> funcs[] = {{LVM_LEQUAL, 0}, {LVM_GEQUAL, 1}, {LVM_LESS, 0}, {LVM_GREATER, 1},
                                             {LVM_EQUAL, 0},  {LVM_NOTEQUAL, 1}, {LVM_NEVER, 0}, {LVM_ALWAYS, 1}};
  for (auto [func, want] : funcs) {
    flat.parameter(LVM_TEXTURE_COMPARE_FUNC, func);
    EXPECT_EQ(at({0.25f, 0.5f, 0.5f, 0})[0], want) << "func " << func;
  }
  EXPECT_EQ(at({0.25f, 0.5f, 0.25f, 0})[0], 1.0f);  // ALWAYS; and EQUAL at the very depth:
  flat.parameter(LVM_TEXTURE_COMPARE_FUNC, LVM_EQUAL);
  EXPECT_EQ(at({0.25f, 0.5f, 0.25f, 0})[0], 1.0f);
  // LINEAR filters the compared results: halfway between a fail and a pass.
  flat.parameter(LVM_TEXTURE_COMPARE_FUNC, LVM_LEQUAL);
  flat.parameter(LVM_TEXTURE_MAG_FILTER, LVM_LINEAR);
  EXPECT_EQ(at({0.5f, 0.5f, 0.5f, 0})[0], 0.5f);
  // A floating-point depth keeps a reference past 1; a 16-bit one clamps it to 1.
  const float one = 1.0f;
  const uint16_t full = 65535;
  flat.parameter(LVM_TEXTURE_MAG_FILTER, LVM_NEAREST);
  flat.image(LVM_FACE_2D, 0, LVM_DEPTH_COMPONENT32F, 1, 1, &one, 4);
  EXPECT_EQ(at({0.5f, 0.5f, 1.5f, 0})[0], 0.0f);
  flat.image(LVM_FACE_2D, 0, LVM_DEPTH_COMPONENT16, 1, 1, &full, 2);
  EXPECT_EQ(at({0.5f, 0.5f, 1.5f, 0})[0], 1.0f);
  // 24 bits: the top 24 of a uint32, d / (2^24 - 1).
  const uint32_t half24 = (1u << 23) << 8;
  flat.image(LVM_FACE_2D, 0, LVM_DEPTH_COMPONENT24, 1, 1, &half24, 4);
  EXPECT_EQ(at({0.5f, 0.5f, 0.4999f, 0})[0], 1.0f);
  EXPECT_EQ(at({0.5f, 0.5f, 0.5001f, 0})[0], 0.0f);
  // The mode NONE gives the depth, as long as the filters are NEAREST.
  flat.image(LVM_FACE_2D, 0, LVM_DEPTH_COMPONENT32F, 2, 1, depths, sizeof depths);
  flat.parameter(LVM_TEXTURE_COMPARE_MODE, LVM_NONE);
  EXPECT_TRUE(flat.complete());
  EXPECT_EQ(at({0.75f, 0.5f, 0.5f, 0})[0], 0.75f);
  flat.parameter(LVM_TEXTURE_MAG_FILTER, LVM_LINEAR);
  EXPECT_FALSE(flat.complete());
  EXPECT_EQ(at({0.75f, 0.5f, 0.5f, 0})[0], 0.0f);  // incomplete
  EXPECT_TRUE(fails(lvm_texture_parameter(flat.get(), LVM_TEXTURE_COMPARE_FUNC, LVM_LINEAR), LVM_ERROR_INVALID_ARGUMENT));
  EXPECT_TRUE(fails(lvm_texture_parameter(flat.get(), LVM_TEXTURE_COMPARE_MODE, LVM_LEQUAL), LVM_ERROR_INVALID_ARGUMENT));
  // Reflected as GL names them, and every form compiles in a fragment shader.
  const auto uniforms = d.program.uniforms();
  EXPECT_EQ(std::count_if(uniforms.begin(), uniforms.end(), [](const lvm_variable_info& u) { return u.type == LVM_SAMPLER_2D_SHADOW; }), 1);
  EXPECT_EQ(std::string(lvm_type_name(LVM_SAMPLER_2D_ARRAY_SHADOW)), "sampler2DArrayShadow");
  const Program fragment(d.context, Shader(),
                         Shader::glsl("#version 300 es\nprecision highp float;\nuniform highp sampler2DShadow s;\n"
                                      "uniform highp samplerCubeShadow c;\nuniform highp sampler2DArrayShadow a;\n"
                                      "in vec4 p;\nout vec4 color;\nvoid main() {\n"
                                      "  color = vec4(texture(s, p.xyz) + texture(s, p.xyz, 0.5) + textureProj(s, p)\n"
                                      "    + textureLod(s, p.xyz, 1.0) + textureOffset(s, p.xyz, ivec2(1)) + textureLodOffset(s, p.xyz, 0.0, ivec2(-1))\n"
                                      "    + textureProjOffset(s, p, ivec2(2)) + textureProjLod(s, p, 0.0) + textureProjLodOffset(s, p, 0.0, ivec2(1))\n"
                                      "    + textureGrad(s, p.xyz, vec2(0.1), vec2(0.2)) + textureGradOffset(s, p.xyz, vec2(0.0), vec2(0.0), ivec2(1))\n"
                                      "    + textureProjGrad(s, p, vec2(0.0), vec2(0.0)) + textureProjGradOffset(s, p, vec2(0.0), vec2(0.0), ivec2(1))\n"
                                      "    + texture(c, p) + texture(c, p, 0.5) + textureGrad(c, p, vec3(0.1), vec3(0.2))\n"
                                      "    + texture(a, p) + textureGrad(a, p, vec2(0.1), vec2(0.2)) + textureGradOffset(a, p, vec2(0.0), vec2(0.0), ivec2(1)),\n"
                                      "    vec2(textureSize(s, 0) + textureSize(c, 0)), float(textureSize(a, 0).z));\n}\n",
                                      "shadow.frag"));
  EXPECT_TRUE(lvm_program_has_stage(fragment.get(), F));
}

// Integer textures for isampler and usampler (GL ES 3.0): the ints as
// uploaded, sign-extended, (0, 0, 0, 1) in the missing components; NEAREST
// only (a LINEAR filter leaves one incomplete, and incomplete is (0, 0, 0,
// 1) in ints), texelFetch outside the level 0, and no generated mipmaps.
TEST(Api, IntegerTexturesGiveTheirIntsUnconverted) {
  Draw d("#version 300 es\nuniform highp isampler2D si;\nuniform highp usampler3D su;\nuniform highp isamplerCube sc;\n"
         "uniform highp usampler2DArray sa;\nin vec3 p;\nflat out ivec4 vi, vfetch, vc;\nflat out uvec4 vu, va;\n"
         "void main() {\n  vi = texture(si, p.xy);\n  vfetch = texelFetch(si, ivec2(5, 0), 0);\n  vu = texture(su, p);\n"
         "  vc = texture(sc, vec3(1.0, 0.0, 0.0));\n  va = texture(sa, vec3(p.xy, 1.0));\n  gl_Position = vec4(0.0);\n}\n");
  Texture si(d.context, LVM_TEXTURE_2D), su(d.context, LVM_TEXTURE_3D), sc(d.context, LVM_TEXTURE_CUBE_MAP),
      sa(d.context, LVM_TEXTURE_2D_ARRAY);
  const int8_t bytes[2] = {-5, 7};
  si.image(LVM_FACE_2D, 0, LVM_R8I, 2, 1, bytes, sizeof bytes);
  const uint16_t shorts[4] = {65535, 1, 2, 3};
  su.image3D(0, LVM_RGBA16UI, 1, 1, 1, shorts, sizeof shorts);
  for (int f = 0; f < 6; ++f) {
    const int32_t ints[3] = {-100000 - f, 2, 3};
    sc.image(lvm_face(LVM_FACE_POSITIVE_X + f), 0, LVM_RGB32I, 1, 1, ints, sizeof ints);
  }
  const uint8_t pairs[4] = {200, 1, 250, 2};
  sa.image3D(0, LVM_RG8UI, 1, 1, 2, pairs, sizeof pairs);
  Texture* all[] = {&si, &su, &sc, &sa};
  for (uint32_t unit = 0; unit < 4; ++unit) {
    all[unit]->parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST);
    all[unit]->parameter(LVM_TEXTURE_MAG_FILTER, LVM_NEAREST);
    d.state.sampler(std::array{"si", "su", "sc", "sa"}[unit], unit);
    d.state.bindTexture(unit, *all[unit]);
  }
  auto at = [&](glm::vec3 p) {
    check(lvm_input_pointer(d.state.get(), V, d.input("p"), 3, LVM_COMPONENT_FLOAT, 0, 0, &p, sizeof p, 0));
    d.run(1);
  };
  at({0.25f, 0.5f, 0.5f});
  EXPECT_EQ(d.outI("vi", 0), glm::ivec4(-5, 0, 0, 1));
  EXPECT_EQ(d.outI("vfetch", 0), glm::ivec4(0, 0, 0, 0));
  EXPECT_EQ(glm::uvec4(d.outI("vu", 0)), glm::uvec4(65535, 1, 2, 3));
  EXPECT_EQ(d.outI("vc", 0), glm::ivec4(-100000, 2, 3, 1));  // +X
  EXPECT_EQ(glm::uvec4(d.outI("va", 0)), glm::uvec4(250, 2, 0, 1));  // layer 1
  at({0.75f, 0.5f, 0.5f});
  EXPECT_EQ(d.outI("vi", 0), glm::ivec4(7, 0, 0, 1));
  // LINEAR makes an integer texture incomplete: (0, 0, 0, 1) in ints; so does no texture at all.
  si.parameter(LVM_TEXTURE_MAG_FILTER, LVM_LINEAR);
  EXPECT_FALSE(si.complete());
  d.state.unbindTexture(1);
  at({0.75f, 0.5f, 0.5f});
  EXPECT_EQ(d.outI("vi", 0), glm::ivec4(0, 0, 0, 1));
  EXPECT_EQ(glm::uvec4(d.outI("vu", 0)), glm::uvec4(0, 0, 0, 1));
  EXPECT_TRUE(fails(lvm_texture_generate_mipmap(si.get()), LVM_ERROR_INVALID_OPERATION, "integer"));
  // Reflected by GL's numbers and names.
  for (const lvm_variable_info& u : d.program.uniforms())
    if (std::string(u.name) == "sa") {
      EXPECT_EQ(u.type, LVM_UNSIGNED_INT_SAMPLER_2D_ARRAY);
    }
  EXPECT_EQ(std::string(lvm_type_name(LVM_INT_SAMPLER_CUBE)), "isamplerCube");
}

TEST(Api, CubeMapsAndTargets) {
  Draw d("uniform samplerCube s;\nattribute vec3 a;\nvarying vec4 v;\n"
         "void main() { v = textureCubeLod(s, a, 0.0); gl_Position = vec4(0.0); }\n");
  Texture cube(d.context, LVM_TEXTURE_CUBE_MAP);
  for (int f = 0; f < 6; ++f) {
    const float face[4] = {float(f), 0, 0, 1};
    cube.image(lvm_face(LVM_FACE_POSITIVE_X + f), 0, LVM_RGBA32F, 1, 1, face, sizeof face);
  }
  cube.parameter(LVM_TEXTURE_MIN_FILTER, LVM_LINEAR);
  EXPECT_TRUE(cube.complete());
  d.state.bindTexture(0, cube);
  const float directions[] = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  check(lvm_input_pointer(d.state.get(), V, d.input("a"), 3, LVM_COMPONENT_FLOAT, 0, 0, directions, sizeof directions, 0));
  d.run(6);
  for (size_t f = 0; f < 6; ++f) EXPECT_EQ(d.out("v", f).x, float(f)) << "face " << f;
  // Cube faces are square; a 2D texture on a cube sampler samples as incomplete.
  const float texels[8] = {};
  EXPECT_TRUE(fails(lvm_texture_image(cube.get(), LVM_FACE_POSITIVE_X, 0, LVM_RGBA32F, 2, 1, texels, sizeof texels),
                    LVM_ERROR_INVALID_OPERATION, "square"));
  EXPECT_TRUE(fails(lvm_texture_image(cube.get(), LVM_FACE_2D, 0, LVM_RGBA32F, 1, 1, texels, sizeof texels),
                    LVM_ERROR_INVALID_ARGUMENT));
  Texture flat(d.context, LVM_TEXTURE_2D);
  flat.image(LVM_FACE_2D, 0, LVM_RGBA32F, 1, 1, texels, 16);
  flat.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST);
  d.state.bindTexture(0, flat);
  d.run(1);
  EXPECT_EQ(d.out("v", 0), glm::vec4(0, 0, 0, 1));
  EXPECT_TRUE(fails(lvm_texture_image(flat.get(), LVM_FACE_2D, 0, LVM_RGBA32F, 2, 2, texels, sizeof texels),
                    LVM_ERROR_OUT_OF_RANGE, "take 64 bytes"));
  EXPECT_TRUE(fails(lvm_texture_parameter(flat.get(), LVM_TEXTURE_WRAP_S, LVM_LINEAR), LVM_ERROR_INVALID_ARGUMENT));
}

// Seamless cube maps (GL ES 3.0 3.8.9.1): LINEAR taps past a face's edge
// come from the face beside it. Face f's texels are all f. Near +X's edge
// with +Z, at (1, 0, 0.9): s = 0.05 on a 2x2 face, so the left taps are
// one texel past the edge, their centres at directions (1, +-0.5, 1.5) on
// +Z (4), weighted 1 - 0.6 against +X's 0.
TEST(Api, CubeMapsFilterAcrossFaceEdges) {
  Draw d("uniform samplerCube s;\nattribute vec3 a;\nvarying vec4 v;\n"
         "void main() { v = textureCubeLod(s, a, 0.0); gl_Position = vec4(0.0); }\n");
  Texture cube(d.context, LVM_TEXTURE_CUBE_MAP);
  for (int f = 0; f < 6; ++f) {
    std::vector<float> face(2 * 2 * 4);
    for (size_t t = 0; t < 4; ++t) {
      face[t * 4] = float(f);
      face[t * 4 + 3] = 1;
    }
    cube.image(lvm_face(LVM_FACE_POSITIVE_X + f), 0, LVM_RGBA32F, 2, 2, face.data(), face.size() * 4);
  }
  cube.parameter(LVM_TEXTURE_MIN_FILTER, LVM_LINEAR);
  d.state.bindTexture(0, cube);
  auto at = [&](glm::vec3 r) {
    check(lvm_input_pointer(d.state.get(), V, d.input("a"), 3, LVM_COMPONENT_FLOAT, 0, 0, &r, sizeof r, 0));
    d.run(1);
    return d.out("v", 0).x;
  };
  const float a = (0.05f * 2.0f - 0.5f) + 1.0f;  // the left taps' weight is 1 - a
  EXPECT_FLOAT_EQ(at({1, 0, 0.9f}), 4.0f + a * (0.0f - 4.0f));
  EXPECT_EQ(at({1, 0, 0}), 0.0f);  // the middle of +X: its own texels
  // -Y's edge with +Z: (0, -1, 0.9) has tc = -rz = -0.9, t = 0.05: taps below on +Z (4) again.
  EXPECT_FLOAT_EQ(at({0, -1, 0.9f}), 4.0f + a * (3.0f - 4.0f));
  // Off: each face alone, clamped to its edges, as GL ES 2.0 samples.
  cube.parameter(LVM_TEXTURE_CUBE_MAP_SEAMLESS, 0);
  EXPECT_EQ(at({1, 0, 0.9f}), 0.0f);
  EXPECT_EQ(at({0, -1, 0.9f}), 3.0f);
  EXPECT_TRUE(fails(lvm_texture_parameter(cube.get(), LVM_TEXTURE_CUBE_MAP_SEAMLESS, 2), LVM_ERROR_INVALID_ARGUMENT));
}

// GL ES 3.0's level and LOD ranges, swizzles and sRGB: BASE_LEVEL moves
// level 0 (textureSize and the chain count from it), MAX_LEVEL ends the
// chain, MIN_LOD and MAX_LOD clamp the level of detail before magnify or
// minify is chosen, SWIZZLE_* pick components, and sRGB texels decode to
// linear by 3.8.15 before filtering. A 4x1 texture of red 0, 1, 2, 3 with
// generated mipmaps: level 1 is 0.5, 2.5, level 2 is 1.5.
TEST(Api, LevelRangesLodClampsSwizzlesAndSrgb) {
  Draw d("#version 300 es\nuniform highp sampler2D s;\nin vec3 a;\nout vec4 v;\nflat out ivec2 size;\n"
         "void main() { v = textureLod(s, a.xy, a.z); size = textureSize(s, 0); gl_Position = vec4(0.0); }\n");
  const float texels[16] = {0, 0, 0, 1, 1, 0, 0, 1, 2, 0, 0, 1, 3, 0, 0, 1};
  Texture tex(d.context, LVM_TEXTURE_2D);
  tex.image(LVM_FACE_2D, 0, LVM_RGBA32F, 4, 1, texels, sizeof texels);
  tex.generateMipmap();
  tex.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST_MIPMAP_NEAREST);
  tex.parameter(LVM_TEXTURE_MAG_FILTER, LVM_NEAREST);
  d.state.bindTexture(0, tex);
  auto at = [&](float s, float lod) {
    const float data[3] = {s, 0.5f, lod};
    check(lvm_input_pointer(d.state.get(), V, d.input("a"), 3, LVM_COMPONENT_FLOAT, 0, 0, data, sizeof data, 0));
    d.run(1);
    return d.out("v", 0);
  };
  EXPECT_EQ(at(0.25f, 0).x, 1.0f);
  tex.parameter(LVM_TEXTURE_BASE_LEVEL, 1);
  EXPECT_EQ(at(0.25f, 0).x, 0.5f);  // level 1 is level 0 now
  EXPECT_EQ(glm::ivec2(d.outI("size", 0)), glm::ivec2(2, 1));
  EXPECT_EQ(at(0.25f, 1).x, 1.5f);
  tex.parameter(LVM_TEXTURE_BASE_LEVEL, 0);
  tex.parameter(LVM_TEXTURE_MAX_LEVEL, 1);
  EXPECT_EQ(at(0.75f, 2).x, 2.5f);  // the chain ends at level 1
  tex.parameter(LVM_TEXTURE_MAX_LEVEL, 1000);
  tex.parameter(LVM_TEXTURE_MIN_LOD, 1);
  EXPECT_EQ(at(0.25f, 0).x, 0.5f);  // lod 0 clamped to 1: minified from level 1
  tex.parameter(LVM_TEXTURE_MIN_LOD, -1000);
  tex.parameter(LVM_TEXTURE_MAX_LOD, 0);
  EXPECT_EQ(at(0.25f, 2).x, 1.0f);  // lod 2 clamped to 0: magnified from level 0
  tex.parameter(LVM_TEXTURE_MAX_LOD, 1000);
  // A base level past the uploaded ones, or past MAX_LEVEL, is incomplete.
  tex.parameter(LVM_TEXTURE_BASE_LEVEL, 5);
  EXPECT_FALSE(tex.complete());
  tex.parameter(LVM_TEXTURE_BASE_LEVEL, 2);
  tex.parameter(LVM_TEXTURE_MAX_LEVEL, 1);
  EXPECT_FALSE(tex.complete());
  tex.parameter(LVM_TEXTURE_BASE_LEVEL, 0);
  tex.parameter(LVM_TEXTURE_MAX_LEVEL, 1000);
  EXPECT_TRUE(tex.complete());
  // Swizzles: (alpha, 0, 1, red) of texel 3.
  tex.parameter(LVM_TEXTURE_SWIZZLE_R, LVM_ALPHA);
  tex.parameter(LVM_TEXTURE_SWIZZLE_G, LVM_ZERO);
  tex.parameter(LVM_TEXTURE_SWIZZLE_B, LVM_ONE);
  tex.parameter(LVM_TEXTURE_SWIZZLE_A, LVM_RED);
  EXPECT_EQ(at(0.875f, 0), glm::vec4(1, 0, 1, 3));
  EXPECT_TRUE(fails(lvm_texture_parameter(tex.get(), LVM_TEXTURE_SWIZZLE_R, 7), LVM_ERROR_INVALID_ARGUMENT));
  EXPECT_TRUE(fails(lvm_texture_parameter(tex.get(), LVM_TEXTURE_BASE_LEVEL, -1), LVM_ERROR_INVALID_ARGUMENT));
  // sRGB: 0 and 255 are 0 and 1; 188 is ((188/255 + 0.055) / 1.055)^2.4, about 0.5029; alpha stays linear.
  Texture srgb(d.context, LVM_TEXTURE_2D);
  const uint8_t encoded[8] = {0, 188, 255, 128, 10, 10, 10, 255};
  srgb.image(LVM_FACE_2D, 0, LVM_SRGB8_ALPHA8, 2, 1, encoded, sizeof encoded);
  srgb.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST);
  srgb.parameter(LVM_TEXTURE_MAG_FILTER, LVM_NEAREST);
  d.state.bindTexture(0, srgb);
  const glm::vec4 linear = at(0.25f, 0);
  EXPECT_EQ(linear.x, 0.0f);
  EXPECT_NEAR(linear.y, 0.5029, 2e-4);
  EXPECT_EQ(linear.z, 1.0f);
  EXPECT_EQ(linear.w, 128.0f / 255.0f);
  EXPECT_NEAR(at(0.75f, 0).x, 10.0 / 255.0 / 12.92, 1e-7);  // the linear segment below 0.04045
}

TEST(Api, BuffersTooShortAndCountsThatOverflowFailBeforeTheDraw) {
  Draw d(kPassFloat);
  std::vector<float> a(4 * 4, 1.0f);
  check(lvm_input_pointer(d.state.get(), V, d.input("a"), 4, LVM_COMPONENT_FLOAT, 0, 20, a.data(), a.size() * 4, 0));
  std::vector<float> out(3 * 4, -7.0f);
  check(lvm_output_buffer(d.state.get(), V, uint32_t(d.program.outputLocation(V, "v")), out.data(), 0, out.size() * 4));
  // With a stride of 20, vertex 3 ends at byte 76, past the 64 bytes.
  EXPECT_TRUE(fails(lvm_draw(d.state.get(), V, 0, 4), LVM_ERROR_OUT_OF_RANGE, "vertex 3"));
  EXPECT_EQ(out[0], -7.0f);  // nothing ran
  // Tightly packed, the 4 vertices fit, but the output holds 3.
  check(lvm_input_pointer(d.state.get(), V, d.input("a"), 4, LVM_COMPONENT_FLOAT, 0, 0, a.data(), a.size() * 4, 0));
  EXPECT_TRUE(fails(lvm_draw(d.state.get(), V, 1, 3), LVM_ERROR_OUT_OF_RANGE, "output 'v'"));
  EXPECT_EQ(out[0], -7.0f);
  EXPECT_TRUE(fails(lvm_draw(d.state.get(), V, SIZE_MAX, 2), LVM_ERROR_OUT_OF_RANGE, "overflows"));
  EXPECT_EQ(lvm_draw(d.state.get(), V, 0, 3), LVM_OK);
  EXPECT_EQ(out[8], 1.0f);
  EXPECT_TRUE(fails(lvm_output_buffer(d.state.get(), V, 0, out.data(), 8, out.size() * 4), LVM_ERROR_OUT_OF_RANGE,
                    "would overlap"));
}

// Every backend name either makes a context that runs it or fails as a
// missing backend, never as an unknown name or a crash; scalar and generic
// are built everywhere, and no CPU has both x86's and ARM's backends.
TEST(Api, EveryBackendRunsOrIsAClearError) {
  const std::vector<std::string> names = backendNames();
  ASSERT_EQ(names.front(), "scalar");
  std::set<std::string> supported;
  for (const std::string& name : names) {
    lvm_context* c = nullptr;
    const lvm_context_desc desc{1, name.c_str()};
    if (lvm_context_create(&desc, &c) == LVM_OK) {
      EXPECT_EQ(lvm_context_backend(c), name);
      supported.insert(name);
      lvm_context_destroy(c);
    } else {
      EXPECT_TRUE(fails(lvm_context_create(&desc, &c), LVM_ERROR_UNSUPPORTED, "cannot run the " + name + " backend"));
    }
  }
  EXPECT_TRUE(supported.count("scalar") && supported.count("generic"));
  EXPECT_FALSE(supported.count("neon") && supported.count("sse4"));
#if defined(__x86_64__)
  EXPECT_FALSE(supported.count("neon"));
#endif
  EXPECT_EQ(lvm_backend_name(uint32_t(names.size())), nullptr);
}

TEST(Api, HandlesNamesAndEnumsMisused) {
  Context context(1, "scalar");
  EXPECT_TRUE(fails(lvm_context_create(nullptr, nullptr), LVM_ERROR_INVALID_ARGUMENT));
  lvm_context* c = nullptr;
  const lvm_context_desc bogus{1, "mmx"};
  EXPECT_TRUE(fails(lvm_context_create(&bogus, &c), LVM_ERROR_INVALID_ARGUMENT, "unknown backend 'mmx'"));
  EXPECT_EQ(c, nullptr);
  EXPECT_TRUE(fails(lvm_context_set_limit(context.get(), "gl_MaxVertexUniformVectors", 100), LVM_ERROR_OUT_OF_RANGE,
                    "below the OpenGL ES 2.0 minimum"));
  EXPECT_TRUE(fails(lvm_context_set_limit(context.get(), "noSuchLimit", 1), LVM_ERROR_INVALID_ARGUMENT, "no limit"));
  EXPECT_TRUE(fails(lvm_context_set_limit(nullptr, "maxLoopIterations", 1), LVM_ERROR_INVALID_ARGUMENT));
  lvm_program_desc desc{};
  lvm_program* p = nullptr;
  EXPECT_TRUE(fails(lvm_program_create(context.get(), &desc, &p), LVM_ERROR_INVALID_ARGUMENT, "a vertex or a fragment"));
  desc.vertex = {LVM_SOURCE_GLSL, nullptr, 0, nullptr};
  EXPECT_TRUE(fails(lvm_program_create(context.get(), &desc, &p), LVM_ERROR_INVALID_ARGUMENT, "NULL"));
  desc.vertex = {lvm_source_kind(9), "x", 1, nullptr};
  EXPECT_TRUE(fails(lvm_program_create(context.get(), &desc, &p), LVM_ERROR_INVALID_ARGUMENT, "unknown source kind"));
  const Program program(context, Shader::glsl(kPassFloat));
  State state(program);
  EXPECT_TRUE(fails(lvm_input_pointer(state.get(), V, 5, 4, LVM_COMPONENT_FLOAT, 0, 0, "x", 1, 0), LVM_ERROR_NOT_FOUND));
  EXPECT_TRUE(fails(lvm_input_pointer(state.get(), V, 0, 5, LVM_COMPONENT_FLOAT, 0, 0, "x", 1, 0), LVM_ERROR_OUT_OF_RANGE));
  EXPECT_TRUE(fails(lvm_input_pointer(state.get(), V, 0, 4, lvm_component_type(1), 0, 0, "x", 1, 0),
                    LVM_ERROR_INVALID_ARGUMENT, "unknown component type"));
  EXPECT_TRUE(fails(lvm_input_pointer(state.get(), lvm_stage(3), 0, 4, LVM_COMPONENT_FLOAT, 0, 0, "x", 1, 0),
                    LVM_ERROR_INVALID_ARGUMENT, "unknown stage"));
  EXPECT_TRUE(fails(lvm_input_pointer(state.get(), F, 0, 4, LVM_COMPONENT_FLOAT, 0, 0, "x", 1, 0),
                    LVM_ERROR_INVALID_OPERATION, "no fragment shader"));
  EXPECT_TRUE(fails(lvm_draw_indexed(state.get(), "x", lvm_index_type(0), 1), LVM_ERROR_INVALID_ARGUMENT));
  EXPECT_TRUE(fails(lvm_bind_texture(state.get(), 40, nullptr), LVM_ERROR_OUT_OF_RANGE));
  EXPECT_EQ(lvm_input_location(program.get(), V, "nothing"), -1);
  EXPECT_EQ(lvm_input_location(nullptr, V, "a"), -1);
  EXPECT_EQ(lvm_active_uniform_count(nullptr), 0u);
  EXPECT_EQ(lvm_program_disassembly(program.get(), F), nullptr);
  lvm_variable_info info;
  EXPECT_TRUE(fails(lvm_output(program.get(), V, 9, &info), LVM_ERROR_NOT_FOUND));
}

TEST(Api, LimitsAndTheirPresets) {
  // raylib's skinning example needs 260 uniform vectors: the default takes it.
  const std::string shader = "uniform vec4 u[260];\nattribute float i;\nvoid main() { gl_Position = u[int(i)]; }\n";
  Context context(1, "scalar");
  EXPECT_GE(context.limit("gl_MaxVertexUniformVectors"), 4096);
  EXPECT_NO_THROW(Program(context, Shader::glsl(shader)));
  context.useEs2MinimumLimits();
  EXPECT_EQ(context.limit("gl_MaxVertexUniformVectors"), 128);
  try {
    Program p(context, Shader::glsl(shader, "raylib.vert"));
    ADD_FAILURE() << "compiled over the ES 2.0 minimum";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), LVM_ERROR_COMPILE);
    EXPECT_NE(std::string(e.what()).find("gl_MaxVertexUniformVectors exceeded: the shader uses 260"), std::string::npos);
  }
  context.setLimit("maxLoopIterations", 7);
  EXPECT_EQ(context.limit("maxLoopIterations"), 7);
  // A GLSL limit goes up to the register file and no further (fuzz_api: its
  // component count, four times it, overflowed an int).
  context.setLimit("gl_MaxVertexUniformVectors", 65536);
  EXPECT_NO_THROW(Program(context, Shader::glsl(shader)));
  EXPECT_TRUE(fails(lvm_context_set_limit(context.get(), "gl_MaxVertexUniformVectors", int64_t(INT32_MAX) - 9),
                    LVM_ERROR_OUT_OF_RANGE, "takes 0 to 65536"));
}

// A .lvm file whose reflection claims a sampler array of 5,898,240 elements
// (found by fuzz_bytecode: building its locations took seconds and
// gigabytes) gets the size of its verified slots, one.
TEST(Api, ALvmFileCannotClaimMoreSamplersThanItsSlots) {
  std::ifstream in(std::string(LANEVM_SOURCE_DIR) + "/tests/data/huge_sampler_array.lvm", std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  ASSERT_GT(bytes.size(), 16u);
  Context context(1, "scalar");
  const Program program(context, Shader(), Shader::lvm(bytes.data(), bytes.size()));
  const int32_t location = program.uniformLocation("s_texture");
  ASSERT_GE(location, 0);
  for (const auto& u : program.uniforms())
    if (std::string(u.name) == "s_texture") {
      EXPECT_EQ(u.array_size, 0u);
    }
  EXPECT_EQ(program.uniformLocation("s_texture[1]"), -1);
}

// Two .lvm files whose reflections agree (so the GLSL link rules pass)
// while their bytecode binds a uniform at different sizes: setting the
// larger array's last element would write past the smaller binding, into
// another uniform or past the stage's uniforms. The link refuses them.
TEST(Api, LinkingTwoLvmFilesComparesTheirBindings) {
  const auto vs = compile("uniform vec4 u[4];\nuniform vec4 w;\nattribute vec4 a;\nvarying vec4 v;\n"
                          "void main() { v = u[int(a.x)] + w; gl_Position = a; }\n");
  const auto fs = compile("precision mediump float;\nuniform vec4 u[2];\nuniform vec4 w;\nvarying vec4 v;\n"
                          "void main() { gl_FragColor = v + u[1] + w; }\n",
                          Stage::Fragment);
  ASSERT_TRUE(compiles(vs));
  ASSERT_TRUE(compiles(fs));
  vm::StageCode fragment = fs.program->program();
  fragment.reflection.uniforms = vs.program->program().reflection.uniforms;
  const std::vector<uint8_t> vsFile = vm::writeProgram(vs.program->program()), fsFile = vm::writeProgram(fragment);
  Context context(1, "scalar");
  try {
    Program program(context, Shader::lvm(vsFile.data(), vsFile.size()), Shader::lvm(fsFile.data(), fsFile.size()));
    ADD_FAILURE() << "linked";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), LVM_ERROR_LINK);
    EXPECT_NE(std::string(e.what()).find("uniform 'u' is bound as vec4[4] by the vertex shader's bytecode and as vec4[2]"),
              std::string::npos)
        << e.what();
  }
}

TEST(Api, ProgramsFromSpirvAndLvmFilesAndLinking) {
  Context context(1, "scalar");
  const std::string vs = "uniform float k;\nattribute vec4 a;\nvarying vec4 v;\nvoid main() { v = a * k; gl_Position = a; }\n";
  const Program glsl(context, Shader::glsl(vs));
  const Program spirv(context, Shader::spirv(glsl.spirv(V)));
  const std::vector<uint8_t> file = glsl.lvmFile(V);
  const Program lvm(context, Shader::lvm(file.data(), file.size()));
  for (const Program* p : {&glsl, &spirv, &lvm}) {
    State s(*p);
    s.set("k", {3});
    const float a[4] = {1, 2, 3, 4};
    float v[4] = {};
    s.input(V, "a", a, sizeof a);
    s.output(V, "v", v, 0, sizeof v);
    s.draw(V, 0, 1);
    EXPECT_EQ(glm::make_vec4(v), glm::vec4(3, 6, 9, 12));
  }
  std::vector<uint8_t> corrupt = file;
  corrupt[corrupt.size() / 2] ^= 0x40;
  lvm_program_desc desc{};
  desc.vertex = {LVM_SOURCE_LVM, corrupt.data(), corrupt.size(), "corrupt.lvm"};
  lvm_program* p = nullptr;
  EXPECT_TRUE(fails(lvm_program_create(context.get(), &desc, &p), LVM_ERROR_INVALID_PROGRAM, "checksum"));
  desc.vertex = {LVM_SOURCE_SPIRV, file.data(), 8, "short.spv"};
  EXPECT_TRUE(fails(lvm_program_create(context.get(), &desc, &p), LVM_ERROR_COMPILE, "not a SPIR-V module"));
  // Linking: a varying of another type is a link error with its log.
  desc.vertex = {LVM_SOURCE_GLSL, vs.c_str(), 0, nullptr};
  const char* fs = "precision mediump float;\nvarying vec3 v;\nvoid main() { gl_FragColor = vec4(v, 1.0); }\n";
  desc.fragment = {LVM_SOURCE_GLSL, fs, 0, nullptr};
  EXPECT_TRUE(fails(lvm_program_create(context.get(), &desc, &p), LVM_ERROR_LINK, "varying 'v' has different types"));
  EXPECT_EQ(p, nullptr);
}

// GLSL ES 3.00's linking rules for what the reflection keeps of qualifiers:
// a varying's interpolation, a block's members and layout qualifiers.
TEST(Api, LinkingComparesInterpolationAndBlockDeclarations) {
  Context context(1, "scalar");
  // `use` is an expression of a float both shaders compute, so that what
  // it reads is active in both.
  auto link = [&](const std::string& vsDecl, const std::string& fsDecl, const std::string& use = "0.0") -> std::string {
    const std::string vs = "#version 300 es\n" + vsDecl + "\nin vec4 a;\nvoid main() { gl_Position = a * (" + use + "); }\n";
    const std::string fs = "#version 300 es\nprecision mediump float;\n" + fsDecl +
                           "\nout vec4 o;\nvoid main() { o = vec4(" + use + "); }\n";
    try {
      Program program(context, Shader::glsl(vs), Shader::glsl(fs));
      return "";
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), LVM_ERROR_LINK) << e.what();
      return e.what();
    }
  };
  EXPECT_NE(link("flat out float v;", "in float v;").find("flat in one shader"), std::string::npos);
  EXPECT_EQ(link("smooth out float v;", "centroid in float v;"), "") << "centroid is no interpolation qualifier";
  EXPECT_EQ(link("flat out int v;", "flat in int v;"), "");
  const std::string block = "uniform Block { highp vec4 x; };";
  EXPECT_NE(link(block, "uniform Block { highp vec4 x; highp uint y; };", "x.x").find("uniform 'Block' differs"),
            std::string::npos);
  EXPECT_NE(link("layout(std140) " + block, block, "x.x").find("layout qualifiers"), std::string::npos);
  EXPECT_NE(link("layout(row_major) " + block, "layout(column_major) " + block, "x.x").find("layout qualifiers"),
            std::string::npos);
  EXPECT_NE(link("uniform Block { layout(row_major) highp mat2 m; };", "uniform Block { highp mat2 m; };", "m[0].x")
                .find("differs"),
            std::string::npos);
  EXPECT_EQ(link("layout(std140) " + block, "layout(std140, column_major) " + block, "x.x"), "");
  // A struct uniform with a member only one shader has.
  EXPECT_NE(link("struct S { highp float a; }; uniform S s;", "struct S { highp float a; highp float b; }; uniform S s;",
                 "s.a")
                .find("differs"),
            std::string::npos);
}

TEST(Api, FragmentStageDraws) {
  Context context(1, "scalar");
  const Program program(
      context, Shader::glsl("attribute vec4 a;\nvarying vec4 v;\nvoid main() { v = a; gl_Position = a; }\n"),
      Shader::glsl("precision mediump float;\nvarying vec4 v;\nuniform float k;\n"
                   "void main() { if (v.x < 0.0) discard; gl_FragColor = v * k + vec4(float(gl_FrontFacing)); }\n"));
  State s(program);
  s.set("k", {2});
  const float v[8] = {1, 2, 3, 4, -1, 0, 0, 0};
  s.input(F, "v", v, sizeof v);
  check(lvm_input_value4f(s.get(), F, uint32_t(program.inputLocation(F, "gl_FrontFacing")), 1, 0, 0, 0));
  float color[8] = {};
  uint8_t discarded[2] = {7, 7};
  s.output(F, "gl_FragColor", color, 0, sizeof color);
  s.discards(discarded, sizeof discarded);
  s.draw(F, 0, 2);
  EXPECT_EQ(glm::make_vec4(color), glm::vec4(3, 5, 7, 9));
  EXPECT_EQ(discarded[0], 0);
  EXPECT_EQ(discarded[1], 1);
}

// The three output layouts (a buffer per output, one interleaved vertex,
// planes of components) hold the same values, on every backend, for
// direct and indexed draws; planes that would run into each other fail.
TEST(Api, PlanarInterleavedAndSeparateOutputsAgree) {
  const std::string source =
      "#version 300 es\nin vec4 a;\nout vec3 n;\nout float s;\n"
      "void main() { n = a.xyz * 2.0; s = a.w - 1.0; gl_Position = a.wzyx; }\n";
  constexpr size_t kFirst = 3, kCount = 100, kTotal = kFirst + kCount;
  std::vector<float> a(kTotal * 4);
  for (size_t i = 0; i < a.size(); ++i) a[i] = float(i) * 0.25f;
  std::vector<uint16_t> indices;
  for (size_t i = 0; i < kCount; ++i) indices.push_back(uint16_t(kTotal - 1 - (i * 7) % kCount));
  // Expected component c of output o for vertex v.
  auto expected = [&](int o, int c, size_t v) {
    const float* x = &a[v * 4];
    return o == 0 ? x[c] * 2.0f : o == 1 ? x[3] - 1.0f : x[3 - c];
  };
  const int components[3] = {3, 1, 4};
  for (const std::string& backend : backendNames()) {
    std::optional<Context> context = contextOn(backend);
    if (!context) continue;  // this CPU lacks the backend
    const Program program(*context, Shader::glsl(source));
    State state(program);
    state.input(V, "a", a.data(), a.size() * 4);
    const char* names[3] = {"n", "s", "gl_Position"};
    for (bool indexed : {false, true}) {
      SCOPED_TRACE(std::string(backend) + (indexed ? " indexed" : " direct"));
      auto draw = [&] {
        if (indexed) state.drawIndexed(indices.data(), LVM_INDEX_UINT16, indices.size());
        else state.draw(V, kFirst, kCount);
      };
      auto shaded = [&](size_t v) {
        return indexed ? std::find(indices.begin(), indices.end(), uint16_t(v)) != indices.end() : v >= kFirst;
      };
      // Separate, tightly packed.
      std::vector<float> separate[3];
      for (int o = 0; o < 3; ++o) {
        separate[o].assign(kTotal * size_t(components[o]), -7.0f);
        state.output(V, names[o], separate[o].data(), 0, separate[o].size() * 4);
      }
      draw();
      // Interleaved: n, s, gl_Position and a float of padding, 36 bytes a vertex.
      std::vector<float> interleaved(kTotal * 9, -7.0f);
      const size_t offsets[3] = {0, 3, 4};
      for (int o = 0; o < 3; ++o)
        state.output(V, names[o], interleaved.data() + offsets[o], 36, interleaved.size() * 4 - offsets[o] * 4);
      draw();
      // Planes: each output's components kTotal + 5 words apart.
      constexpr size_t kPlane = kTotal + 5;
      std::vector<float> planes[3];
      for (int o = 0; o < 3; ++o) {
        planes[o].assign(kPlane * size_t(components[o]), -7.0f);
        state.outputPlanes(V, names[o], planes[o].data(), kPlane * 4, planes[o].size() * 4);
      }
      draw();
      for (int o = 0; o < 3; ++o)
        for (size_t v = 0; v < kTotal; ++v)
          for (int c = 0; c < components[o]; ++c) {
            const float want = shaded(v) ? expected(o, c, v) : -7.0f;
            ASSERT_EQ(separate[o][v * size_t(components[o]) + size_t(c)], want) << names[o] << " vertex " << v;
            ASSERT_EQ(interleaved[v * 9 + offsets[o] + size_t(c)], want) << names[o] << " vertex " << v;
            ASSERT_EQ(planes[o][size_t(c) * kPlane + v], want) << names[o] << " vertex " << v;
          }
      for (int o = 0; o < 3; ++o) state.output(V, names[o], nullptr, 0, 0);
    }
    // Planes 40 bytes apart hold 10 vertices: vertex 10 would write into the next plane.
    std::vector<float> small(40, -7.0f);
    check(lvm_output_planes(state.get(), V, uint32_t(program.outputLocation(V, "n")), small.data(), 40, 160));
    EXPECT_TRUE(fails(lvm_draw(state.get(), V, 0, 11), LVM_ERROR_OUT_OF_RANGE, "planes 40 bytes apart hold 10"));
    EXPECT_EQ(lvm_draw(state.get(), V, 0, 10), LVM_OK);
    EXPECT_EQ(small[10], a[1] * 2.0f);  // vertex 0's y, in the second plane
    EXPECT_TRUE(fails(lvm_output_planes(state.get(), V, uint32_t(program.outputLocation(V, "n")), small.data(), 2, 160),
                      LVM_ERROR_OUT_OF_RANGE, "at least one word"));
  }
}

// Attributes side by side in one buffer move as one row (the runtime merges
// their streams), four words at a time with the last group overlapping
// when a row is not a multiple of four: rows of 10 and 5 words, and the
// same attributes in an order their registers do not follow, on every
// backend, direct and indexed, whole batches and a partial last one.
TEST(Api, InterleavedRowsOfAnyWidthAgreeWithTheShader) {
  const std::string source =
      "#version 300 es\nin vec3 a;\nin vec2 b;\nin vec4 c;\nin float d;\n"
      "out vec3 va;\nout vec2 vb;\nout float vd;\n"
      "void main() { va = a * 2.0; vb = b + d; vd = d * 3.0; gl_Position = c.wzyx; }\n";
  constexpr size_t kCount = 203;  // six batches of 32 and a partial one
  std::vector<uint16_t> indices;
  for (size_t i = 0; i < 150; ++i) indices.push_back(uint16_t((i * 37) % kCount));
  const char* inputNames[4] = {"a", "b", "c", "d"};
  const int inputWidth[4] = {3, 2, 4, 1};
  const char* outputNames[4] = {"va", "vb", "vd", "gl_Position"};
  const int outputWidth[4] = {3, 2, 1, 4};
  for (const std::string& backend : backendNames()) {
    std::optional<Context> context = contextOn(backend);
    if (!context) continue;  // this CPU lacks the backend
    const Program program(*context, Shader::glsl(source));
    State state(program);
    // Three layouts of one vertex's 10 floats: a, b, d, c (the order of
    // their registers: one row of 10), a, b, c, d, and d, c, b, a.
    const int orders[3][4] = {{0, 1, 3, 2}, {0, 1, 2, 3}, {3, 2, 1, 0}};
    for (const auto& order : orders) {
      size_t offset[4];
      for (int k = 0, at = 0; k < 4; ++k) {
        offset[order[k]] = size_t(at);
        at += inputWidth[order[k]];
      }
      std::vector<float> vertices(kCount * 10);
      for (size_t i = 0; i < vertices.size(); ++i) vertices[i] = float(i % 977) * 0.125f - 20.0f;
      for (int i = 0; i < 4; ++i)
        state.input(V, inputNames[i], vertices.data(), vertices.size() * 4,
                    {inputWidth[i], LVM_COMPONENT_FLOAT, false, 40, offset[i] * 4});
      auto in = [&](int i, size_t v, int c) { return vertices[v * 10 + offset[i] + size_t(c)]; };
      auto expected = [&](int o, size_t v, int c) {
        switch (o) {
          case 0: return in(0, v, c) * 2.0f;
          case 1: return in(1, v, c) + in(3, v, 0);
          case 2: return in(3, v, 0) * 3.0f;
          default: return in(2, v, 3 - c);
        }
      };
      // Outputs side by side, 10 words and a word of padding a vertex (an
      // 11-word row: one group of 4 and an overlapping one, then 3 words).
      std::vector<float> outputs(kCount * 11);
      const size_t outputOffset[4] = {0, 3, 5, 6};
      for (int o = 0; o < 4; ++o)
        state.output(V, outputNames[o], outputs.data() + outputOffset[o], 44, outputs.size() * 4 - outputOffset[o] * 4);
      for (bool indexed : {false, true}) {
        SCOPED_TRACE(backend + " order " + std::to_string(order[0]) + std::to_string(order[1]) + std::to_string(order[2]) +
                     std::to_string(order[3]) + (indexed ? " indexed" : " direct"));
        std::fill(outputs.begin(), outputs.end(), -7.0f);
        if (indexed) state.drawIndexed(indices.data(), LVM_INDEX_UINT16, indices.size());
        else state.draw(V, 0, kCount);
        for (size_t v = 0; v < kCount; ++v) {
          const bool shaded = !indexed || std::find(indices.begin(), indices.end(), uint16_t(v)) != indices.end();
          for (int o = 0; o < 4; ++o)
            for (int c = 0; c < outputWidth[o]; ++c)
              ASSERT_EQ(outputs[v * 11 + outputOffset[o] + size_t(c)], shaded ? expected(o, v, c) : -7.0f)
                  << outputNames[o] << "[" << c << "] of vertex " << v;
          ASSERT_EQ(outputs[v * 11 + 10], -7.0f) << "the padding of vertex " << v;
        }
      }
    }
  }
}

// LVM_PROGRAM_TRACE keeps each pass's output: the passes that ran, by
// name, and none without the flag or for a pass that did not run.
TEST(Api, TracedProgramsKeepEachPassOutput) {
  Context context(1, "scalar");
  const Shader vs = Shader::glsl("#define SCALE 2.0\nattribute vec4 p;\nvoid main() { gl_Position = p * SCALE; }\n");
  const Program traced(context, vs, {}, LVM_MODE_AUTO, LVM_PROGRAM_TRACE);
  std::vector<std::string> passes;
  for (uint32_t i = 0; const char* pass = lvm_compiler_pass(i); ++i) passes.push_back(pass);
  ASSERT_EQ(passes.front(), "preprocess");
  for (const auto& pass : passes) EXPECT_FALSE(traced.trace(V, pass.c_str()).empty()) << pass;
  EXPECT_NE(traced.trace(V, "preprocess").find("p * 2.0"), std::string::npos);
  EXPECT_NE(traced.trace(V, "lower").find("fmul %"), std::string::npos);
  EXPECT_EQ(traced.trace(V, "no-such-pass"), "");
  EXPECT_EQ(traced.trace(F, "lower"), "");
  const Program plain(context, vs);  // the cache keeps the two apart
  EXPECT_EQ(plain.trace(V, "lower"), "");
  const Program unoptimised(context, vs, {}, LVM_MODE_AUTO, LVM_PROGRAM_TRACE | LVM_PROGRAM_NO_OPTIMIZE);
  EXPECT_EQ(unoptimised.trace(V, "spirv-opt"), "");
  EXPECT_FALSE(unoptimised.trace(V, "spirv").empty());
  EXPECT_EQ(lvm_program_trace(traced.get(), V, nullptr), nullptr);
  EXPECT_TRUE(fails(LVM_ERROR_INVALID_ARGUMENT, LVM_ERROR_INVALID_ARGUMENT, "the pass"));
}

TEST(Api, OutputsAreWhatTheShaderWrites) {
  Context context(1, "scalar");
  const Program program(context, Shader::glsl("#version 330\nin vec4 p;\nvoid main() { gl_Position = p; }\n"));
  const auto outputs = program.outputs(V);
  ASSERT_EQ(outputs.size(), 1u);  // not glslang's gl_PointSize and gl_ClipDistance
  EXPECT_STREQ(outputs[0].name, "gl_Position");
  const Program sized(context, Shader::glsl("#version 330\nin vec4 p;\nvoid main() { gl_Position = p; gl_PointSize = 2.0; }\n"));
  EXPECT_EQ(sized.outputs(V).size(), 2u);
}

// A skinned draw of a million vertices is the same bits on one thread and
// on two, on every backend this CPU has.
TEST(Api, AThreadedDrawIsBitIdenticalToOneThread) {
  std::ifstream in(std::string(LANEVM_SOURCE_DIR) + "/samples/shaders/skinning.vert");
  std::stringstream source;
  source << in.rdbuf();
  constexpr size_t kCount = 1000000;
  std::mt19937 gen(11);
  std::uniform_real_distribution<float> d(-1, 1);
  std::vector<float> position(kCount * 4), normal(kCount * 3), indices(kCount * 4), weights(kCount * 4);
  for (auto& x : position) x = d(gen);
  for (auto& x : normal) x = d(gen);
  for (auto& x : indices) x = float(gen() % 40);  // past the 32-bone palette now and then
  for (auto& x : weights) x = d(gen);
  std::vector<double> palette(32 * 12);
  for (auto& x : palette) x = d(gen);
  std::vector<float> reference;
  for (const std::string& backend : backendNames()) {
    std::vector<float> results[2];
    for (uint32_t threads : {1u, 2u}) {
      std::optional<Context> context;
      try {
        context.emplace(threads, backend.c_str());
      } catch (const Error&) {
        continue;  // this CPU lacks the backend
      }
      const Program p(*context, Shader::glsl(source.str()));
      State s(p);
      s.set("matrix_palette", palette.data(), palette.size());
      s.set("u_mvp_matrix", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
      s.input(V, "a_position", position.data(), position.size() * 4);
      s.input(V, "a_normal", normal.data(), normal.size() * 4, {3});
      s.input(V, "a_matrix_indices", indices.data(), indices.size() * 4);
      s.input(V, "a_matrix_weights", weights.data(), weights.size() * 4);
      std::vector<float>& out = results[threads - 1];
      out.assign(kCount * 8, 0.0f);
      s.output(V, "gl_Position", out.data(), 32, out.size() * 4);
      s.output(V, "v_normal", out.data() + 4, 32, out.size() * 4 - 16);
      s.draw(V, 0, kCount);
      EXPECT_EQ(context->threads(), threads);
    }
    if (results[0].empty()) continue;
    EXPECT_EQ(std::memcmp(results[0].data(), results[1].data(), results[0].size() * 4), 0) << backend;
    if (reference.empty()) reference = results[0];
    EXPECT_EQ(std::memcmp(reference.data(), results[0].data(), reference.size() * 4), 0) << backend << " against scalar";
  }
}

// GL's rule for names: a declared name the optimiser removed is accepted
// and ignored; a name no shader declares is an error that says so, by name
// in C++ and through the -1 location in C.
TEST(Api, InactiveNamesAreIgnoredAndUnknownOnesRefused) {
  Context context(1, "scalar");
  const Program program(context, Shader::glsl("uniform vec4 u_unused;\nuniform vec4 u_used;\nattribute vec4 a_unused;\n"
                                              "attribute vec4 a;\nvarying vec4 v;\n"
                                              "void main() { v = a * u_used; gl_Position = vec4(0.0); }\n"));
  State state(program);
  const float a[4] = {1, 2, 3, 4};
  EXPECT_EQ(program.inputLocation(V, "a_unused"), -1);
  EXPECT_TRUE(program.declaresInput(V, "a_unused"));
  EXPECT_NO_THROW(state.input(V, "a_unused", a, sizeof a));
  EXPECT_NO_THROW(state.set("u_unused", {1, 2, 3, 4}));
  EXPECT_NO_THROW(state.uniform("u_unused", {1.0f, 2.0f, 3.0f, 4.0f}));
  auto refused = [](const std::function<void()>& call, const char* text) {
    try {
      call();
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), LVM_ERROR_NOT_FOUND);
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  refused([&] { state.input(V, "a_nothing", a, sizeof a); }, "declares an input named 'a_nothing'");
  refused([&] { state.set("u_nothing", {1}); }, "declares a uniform named 'u_nothing'");
  float out[4];
  refused([&] { state.output(V, "v_nothing", out, 0, sizeof out); }, "declares an output named 'v_nothing'");
  // C: the -1 of an inactive name is accepted and ignored by every setter that takes an index.
  const uint32_t inactive = uint32_t(lvm_input_location(program.get(), V, "a_unused"));
  EXPECT_EQ(lvm_input_pointer(state.get(), V, inactive, 4, LVM_COMPONENT_FLOAT, 0, 0, a, sizeof a, 0), LVM_OK);
  EXPECT_EQ(lvm_input_value4f(state.get(), V, inactive, 1, 2, 3, 4), LVM_OK);
  EXPECT_EQ(lvm_disable_input(state.get(), V, inactive), LVM_OK);
  EXPECT_EQ(lvm_output_buffer(state.get(), V, inactive, out, 0, sizeof out), LVM_OK);
  EXPECT_EQ(lvm_output_rgba8(state.get(), V, inactive, out, 0, 0, sizeof out), LVM_OK);
  EXPECT_EQ(lvm_input_pointer(state.get(), V, 7, 4, LVM_COMPONENT_FLOAT, 0, 0, a, sizeof a, 0), LVM_ERROR_NOT_FOUND);
  EXPECT_EQ(lvm_declares_output(program.get(), V, "v"), 1);
  EXPECT_EQ(lvm_declares_output(program.get(), V, "w"), 0);
}

// glVertexAttribPointer takes 1 to 4 components for any input: a vec2 fed
// 4 a vertex keeps the first two; a vec4 fed 2 takes (z, w) = (0, 1). In
// place (float32) and converted (int16).
TEST(Api, AnyInputTakesOneToFourComponents) {
  Context context(1, "scalar");
  const Program program(context, Shader::glsl("attribute vec2 a_pair;\nattribute vec4 a_quad;\nvarying vec4 v;\n"
                                              "void main() { v = vec4(a_pair, 0.0, 0.0) + a_quad; gl_Position = vec4(0.0); }\n"));
  State state(program);
  const float four[8] = {1, 2, 30, 40, 5, 6, 70, 80};
  const int16_t two[4] = {100, 200, 300, 400};
  float out[8];
  state.output(V, "v", out, 0, sizeof out);
  state.input(V, "a_pair", four, sizeof four, {4});
  state.input(V, "a_quad", two, sizeof two, {2, LVM_COMPONENT_SHORT});
  state.draw(V, 0, 2);
  EXPECT_EQ(std::vector<float>(out, out + 8), (std::vector<float>{101, 202, 0, 1, 305, 406, 0, 1}));
  const int16_t wide[8] = {1, 2, 30, 40, 5, 6, 70, 80};
  state.input(V, "a_pair", wide, sizeof wide, {4, LVM_COMPONENT_SHORT});
  state.draw(V, 0, 2);
  EXPECT_EQ(out[4], 305.0f);
  EXPECT_EQ(out[5], 406.0f);
  EXPECT_EQ(lvm_input_pointer(state.get(), V, 0, 5, LVM_COMPONENT_FLOAT, 0, 0, four, sizeof four, 0),
            LVM_ERROR_OUT_OF_RANGE);
}

// A 0 x 0 image is accepted, as glTexImage2D accepts it, and leaves the
// texture incomplete: it samples (0, 0, 0, 1).
TEST(Api, AnEmptyTextureImageIsAcceptedAndIncomplete) {
  Context context(1, "scalar");
  Texture texture(context, LVM_TEXTURE_2D);
  texture.parameter(LVM_TEXTURE_MIN_FILTER, 0x2601);  // GL_LINEAR: no mipmaps needed
  texture.image(LVM_FACE_2D, 0, LVM_RGBA8, 0, 0, nullptr, 0);
  EXPECT_FALSE(texture.complete());
  const uint8_t texel[4] = {255, 255, 255, 255};
  texture.image(LVM_FACE_2D, 0, LVM_RGBA8, 1, 1, texel, 4);
  EXPECT_TRUE(texture.complete());
  texture.image(LVM_FACE_2D, 0, LVM_RGBA8, 4, 0, nullptr, 0);
  EXPECT_FALSE(texture.complete());
  Texture cube(context, LVM_TEXTURE_CUBE_MAP);
  EXPECT_NO_THROW(cube.image(LVM_FACE_POSITIVE_X, 0, LVM_RGBA8, 0, 0, nullptr, 0));
  EXPECT_EQ(lvm_texture_image(texture.get(), LVM_FACE_2D, 0, LVM_RGBA8, 2, 2, nullptr, 16), LVM_ERROR_INVALID_ARGUMENT);
}

// A fragment draw need not be a multiple of 4: the pixels a partial quad
// lacks count as fragments that discarded, so a derivative across one is
// 0, on every backend.
TEST(Api, APartialQuadsMissingPixelsGiveNoDerivative) {
  const char* fs = "#version 300 es\nprecision highp float;\nin float v;\nout vec4 o;\n"
                   "void main() { o = vec4(dFdx(v), dFdy(v), v, 1.0); }\n";
  const float v[6] = {1, 3, 10, 30, 100, 300};  // a whole quad, then lanes 0 and 1 of one
  for (const std::string& backend : backendNames()) {
    std::optional<Context> context;
    try {
      context.emplace(1, backend.c_str());
    } catch (const Error&) {
      continue;
    }
    const Program program(*context, Shader::glsl("#version 300 es\nin float a;\nout float v;\n"
                                                 "void main() { v = a; gl_Position = vec4(0.0); }\n"),
                          Shader::glsl(fs));
    State state(program);
    state.input(F, "v", v, sizeof v, {1});
    float out[6][4] = {};
    state.output(F, "o", out, 0, sizeof out);
    state.draw(F, 0, 6);
    EXPECT_EQ(out[0][0], 2.0f) << backend;
    EXPECT_EQ(out[0][1], 9.0f) << backend;
    EXPECT_EQ(out[4][0], 200.0f) << backend << ": the partial quad's row has both pixels";
    EXPECT_EQ(out[4][1], 0.0f) << backend << ": its upper pixel is missing";
    EXPECT_EQ(out[5][1], 0.0f) << backend;
  }
}

// The C++ setters: typed by the uniform (floats, ints, uints; a matrix's
// columns; an array's elements from a location), samplers by unit, and
// whole elements only.
TEST(Api, TypedUniformSettersFollowTheUniformsType) {
  Context context(1, "scalar");
  const Program program(context, Shader::glsl("#version 300 es\nuniform mat2 m;\nuniform ivec2 i;\nuniform uint u[3];\n"
                                              "uniform sampler2D s;\nout vec4 v;\n"
                                              "void main() { v = vec4(m[1], vec2(i)) + float(u[2]) + texture(s, vec2(0.5)); "
                                              "gl_Position = vec4(0.0); }\n"));
  State state(program);
  state.uniform("m", {1.0f, 2.0f, 3.0f, 4.0f});
  const std::vector<int32_t> ints = {5, 6};
  state.uniform("i", ints);
  const uint32_t uints[2] = {7, 8};
  state.uniform(program.uniformLocation("u[1]"), uints);  // elements 1 and 2
  Texture texture(context, LVM_TEXTURE_2D);
  const uint8_t texel[4] = {0, 0, 0, 0};
  texture.parameter(LVM_TEXTURE_MIN_FILTER, 0x2600);  // GL_NEAREST
  texture.image(LVM_FACE_2D, 0, LVM_RGBA8, 1, 1, texel, 4);
  state.sampler("s", 3);
  state.bindTexture(3, texture);
  float out[4];
  state.output(V, "v", out, 0, sizeof out);
  state.draw(V, 0, 1);
  EXPECT_EQ(std::vector<float>(out, out + 4), (std::vector<float>{11, 12, 13, 14}));
  lvm_variable_info info{};
  uint32_t element = 0;
  ASSERT_EQ(lvm_uniform_at(program.get(), program.uniformLocation("u[2]"), &info, &element), LVM_OK);
  EXPECT_EQ(std::string(info.name), "u");
  EXPECT_EQ(element, 2u);
  EXPECT_THROW(state.uniform("m", {1.0f, 2.0f, 3.0f}), Error) << "three floats are no whole mat2";
  EXPECT_THROW(state.uniform("i", {1.0f, 2.0f}), Error) << "floats for an ivec2";
  EXPECT_NO_THROW(state.uniform(-1, {1.0f}));
}

// Shipping ahead of time: a linked program saved as one .lvm file draws as
// the GLSL program does; stripped, it lacks the source and line table and
// still draws the same; the file says which stages it holds; and the
// reserved header bytes must be zero.
TEST(Api, ALinkedProgramShipsAsOneLvmFile) {
  Context context(1, "scalar");
  const char* vs = "uniform float k;\nattribute vec4 a;\nvarying vec4 v;\nvoid main() { v = a * k; gl_Position = a; }\n";
  const char* fs = "precision mediump float;\nvarying vec4 v;\nvoid main() { gl_FragColor = v + 0.25; }\n";
  const Program glsl(context, Shader::glsl(vs, "ship.vert"), Shader::glsl(fs, "ship.frag"));
  const std::vector<uint8_t> whole = glsl.save(), stripped = glsl.save(true);
  EXPECT_LT(stripped.size(), whole.size());
  uint32_t stages = 0;
  ASSERT_EQ(lvm_lvm_stages(whole.data(), whole.size(), &stages), LVM_OK);
  EXPECT_EQ(stages, 3u);
  const std::vector<uint8_t> vertexOnly = glsl.lvmFile(V);
  ASSERT_EQ(lvm_lvm_stages(vertexOnly.data(), vertexOnly.size(), &stages), LVM_OK);
  EXPECT_EQ(stages, 1u);
  const Program fromFile(context, Shader::lvm(whole.data(), whole.size())), fromStripped(context, Shader::lvm(stripped.data(), stripped.size()));
  EXPECT_NE(fromFile.disassembly(V).find("line 4: void main()"), std::string::npos) << fromFile.disassembly(V);
  EXPECT_EQ(fromStripped.disassembly(V).find("line "), std::string::npos) << fromStripped.disassembly(V);
  EXPECT_EQ(fromStripped.disassembly(V).find("ship.vert"), std::string::npos);
  auto drawn = [&](const Program& p) {
    State s(p);
    s.uniform("k", {2.0f});
    const float a[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    s.input(V, "a", a, sizeof a);
    float v[8], color[8];
    s.output(V, "v", v, 0, sizeof v);
    s.draw(V, 0, 2);
    s.input(F, "v", v, sizeof v);
    s.output(F, "gl_FragColor", color, 0, sizeof color);
    s.draw(F, 0, 2);
    return std::vector<float>(color, color + 8);
  };
  const std::vector<float> want = {2.25f, 4.25f, 6.25f, 8.25f, 10.25f, 12.25f, 14.25f, 16.25f};
  EXPECT_EQ(drawn(glsl), want);
  EXPECT_EQ(drawn(fromFile), want);
  EXPECT_EQ(drawn(fromStripped), want);
  // A linked file is the vertex shader's data, with no fragment shader.
  auto refused = [&](const Shader& vertex, const Shader& fragment, const char* text) {
    try {
      Program p(context, vertex, fragment);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  refused(Shader(), Shader::lvm(whole.data(), whole.size()), "given as the vertex shader");
  refused(Shader::lvm(whole.data(), whole.size()), Shader::glsl(fs), "give no fragment shader");
  // Reserved bytes 6 and 7, of a one-stage file and of a linked one.
  for (std::vector<uint8_t> file : {vertexOnly, whole}) {
    file[6] = 1;
    EXPECT_EQ(lvm_lvm_stages(file.data(), file.size(), &stages), LVM_ERROR_INVALID_PROGRAM);
    EXPECT_NE(std::string(lvm_last_error()).find("reserved bytes 6-7 are not 0"), std::string::npos) << lvm_last_error();
  }
  std::vector<uint8_t> truncated(whole.begin(), whole.end() - 3);
  EXPECT_EQ(lvm_lvm_stages(truncated.data(), truncated.size(), &stages), LVM_ERROR_INVALID_PROGRAM);
  const char junk[] = "not a program";
  EXPECT_EQ(lvm_lvm_stages(junk, sizeof junk, &stages), LVM_ERROR_INVALID_PROGRAM);
  size_t size = 0;
  EXPECT_EQ(lvm_program_save(glsl.get(), 8, &size), nullptr);
}

// docs/embedding.md's fragment draw, as written there: quad order, the
// built-ins as rows, a discard, a helper pixel, derivatives within the quad.
TEST(Api, TheEmbeddingGuidesFragmentExampleRuns) {
  Context context(1);
  lanevm::Program program(context, lanevm::Shader::glsl("#version 300 es\nout float v_u;\nvoid main() { v_u = 0.0; gl_Position = vec4(0.0); }\n"),
                          lanevm::Shader::glsl(R"(#version 300 es
precision highp float;
in float v_u;
out vec4 o_color;
void main() {
  if (v_u < 0.0) discard;
  o_color = vec4(v_u, dFdx(v_u), gl_FragCoord.y / 8.0, gl_FrontFacing ? 1.0 : 0.0);
})"));
  lanevm::State state(program);
  const float u[4] = {0.25f, 0.5f, -1.0f, 0.75f};
  const float coord[4][4] = {{0.5f, 0.5f, 0.5f, 1}, {1.5f, 0.5f, 0.5f, 1}, {0.5f, 1.5f, 0.5f, 1}, {1.5f, 1.5f, 0.5f, 1}};
  const uint32_t facing[4] = {~0u, ~0u, ~0u, ~0u};
  state.input(LVM_STAGE_FRAGMENT, "v_u", u, sizeof u, {1});
  state.input(LVM_STAGE_FRAGMENT, "gl_FragCoord", coord, sizeof coord);
  state.input(LVM_STAGE_FRAGMENT, "gl_FrontFacing", facing, sizeof facing, {1, LVM_COMPONENT_UNSIGNED_INT});
  float color[4][4] = {};
  uint8_t discarded[4];
  state.output(LVM_STAGE_FRAGMENT, "o_color", color, 0, sizeof color);
  state.discards(discarded, sizeof discarded);
  state.draw(LVM_STAGE_FRAGMENT, 0, 4);
  EXPECT_EQ(std::vector<uint8_t>(discarded, discarded + 4), (std::vector<uint8_t>{0, 0, 1, 0}));
  EXPECT_EQ(std::vector<float>(color[0], color[0] + 4), (std::vector<float>{0.25f, 0.25f, 0.0625f, 1.0f}));
}

}  // namespace
}  // namespace lanevm::test
