// Vertex fetch (runtime/VertexFetch.h): every attribute format converts by
// GL ES 3.0's rules, strides and offsets interleave, and a buffer too short
// for the draw, or a format that does not fit the input, is refused with
// nothing written.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <limits>

#include "TestUtil.h"
#include "runtime/VertexFetch.h"

namespace lanevm {
namespace {

using runtime::AttributeFormat;
using runtime::ComponentType;

const vm::StageCode& program() {
  static const compiler::CompiledShader shader = test::compile(
      "#version 300 es\nin vec4 a_float;\nin vec2 a_pair;\nin ivec3 a_int;\nin uvec2 a_uint;\nin mat2 a_matrix;\n"
      "in vec4 a_unused;\nout vec4 v_out;\n"
      "void main() { v_out = vec4(a_int.xy, a_uint) + vec4(a_pair, a_matrix[1]); gl_Position = a_float; }\n");
  EXPECT_TRUE(test::compiles(shader));
  return shader.program->program();
}

const vm::Binding& input(const char* name) {
  for (const auto& b : program().inputs)
    if (b.name == name) return b;
  ADD_FAILURE() << "no input " << name;
  return program().inputs.front();
}

AttributeFormat format(ComponentType type, int components, bool normalized = false, size_t stride = 0,
                       size_t offset = 0) {
  AttributeFormat f;
  f.type = type;
  f.components = components;
  f.normalized = normalized;
  f.stride = stride;
  f.offset = offset;
  return f;
}

// The components of `name` for each vertex after fetching `data`.
// (Components a format does not give keep what the rows held: 0xdead.)
template <typename T>
std::vector<std::vector<uint32_t>> fetched(const char* name, const AttributeFormat& f, const std::vector<T>& data,
                                           size_t count) {
  std::vector<uint32_t> words(count * program().layout.inputs, 0xdeadu);
  std::string error;
  EXPECT_TRUE(runtime::fetchAttribute(input(name), program().layout.inputs, f, data.data(), data.size() * sizeof(T),
                                      count, words.data(), error))
      << error;
  const vm::Binding& b = input(name);
  std::vector<std::vector<uint32_t>> rows;
  for (size_t v = 0; v < count; ++v) {
    const uint32_t* row = words.data() + v * program().layout.inputs + b.first;
    rows.emplace_back(row, row + b.registers());
  }
  return rows;
}

uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }

TEST(VertexFetch, FloatFormatsAndTheDefaultComponents) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto rows = fetched("a_float", format(ComponentType::Float32, 4), std::vector<float>{1.5f, -0.0f, nan, 1e-40f}, 1);
  EXPECT_EQ(rows[0], (std::vector<uint32_t>{bits(1.5f), bits(-0.0f), bits(nan), bits(1e-40f)}));
  // Two components given: the rest are not touched (a draw gives them (0, 0, 0, 1): Api.* tests that).
  rows = fetched("a_float", format(ComponentType::Float32, 2), std::vector<float>{3, 4, 5, 6}, 2);
  EXPECT_EQ(rows[1], (std::vector<uint32_t>{bits(5), bits(6), 0xdeadu, 0xdeadu}));
  // Half floats: 1, -2, 65504 (the largest), and the smallest subnormal.
  rows = fetched("a_float", format(ComponentType::Float16, 4), std::vector<uint16_t>{0x3c00, 0xc000, 0x7bff, 0x0001}, 1);
  EXPECT_EQ(rows[0], (std::vector<uint32_t>{bits(1), bits(-2), bits(65504), bits(0x1p-24f)}));
}

TEST(VertexFetch, NormalizedIntegersByTheEs30Rules) {
  auto rows = fetched("a_float", format(ComponentType::UInt8, 4, true), std::vector<uint8_t>{0, 255, 128, 1}, 1);
  EXPECT_EQ(rows[0], (std::vector<uint32_t>{bits(0), bits(1), bits(128.0f / 255.0f), bits(1.0f / 255.0f)}));
  // Signed: c / 127, with -128 clamped to -1.
  rows = fetched("a_float", format(ComponentType::Int8, 4, true), std::vector<int8_t>{-128, -127, 127, 64}, 1);
  EXPECT_EQ(rows[0], (std::vector<uint32_t>{bits(-1), bits(-1), bits(1), bits(64.0f / 127.0f)}));
  rows = fetched("a_float", format(ComponentType::UInt16, 2, true), std::vector<uint16_t>{65535, 1000}, 1);
  EXPECT_EQ(rows[0], (std::vector<uint32_t>{bits(1), bits(1000.0f / 65535.0f), 0xdeadu, 0xdeadu}));
  rows = fetched("a_float", format(ComponentType::Int16, 2, true), std::vector<int16_t>{-32768, -16384}, 1);
  EXPECT_EQ(rows[0][0], bits(-1));
  EXPECT_EQ(rows[0][1], bits(-16384.0f / 32767.0f));
  rows = fetched("a_float", format(ComponentType::UInt32, 1, true), std::vector<uint32_t>{0xffffffffu}, 1);
  EXPECT_EQ(rows[0][0], bits(1));
  rows = fetched("a_float", format(ComponentType::Int32, 1, true), std::vector<int32_t>{std::numeric_limits<int32_t>::min()}, 1);
  EXPECT_EQ(rows[0][0], bits(-1));
}

TEST(VertexFetch, IntegersUnnormalizedAndIntegerInputs) {
  auto rows = fetched("a_float", format(ComponentType::Int16, 3), std::vector<int16_t>{-5, 300, 0}, 1);
  EXPECT_EQ(rows[0], (std::vector<uint32_t>{bits(-5), bits(300), bits(0), 0xdeadu}));
  // An int input keeps the value, sign-extended; a uint input keeps the bits.
  rows = fetched("a_int", format(ComponentType::Int8, 3), std::vector<int8_t>{-3, 7, -128}, 1);
  EXPECT_EQ(rows[0], (std::vector<uint32_t>{uint32_t(-3), 7u, uint32_t(-128)}));
  rows = fetched("a_uint", format(ComponentType::UInt32, 2), std::vector<uint32_t>{0xfffffffeu, 9}, 1);
  EXPECT_EQ(rows[0], (std::vector<uint32_t>{0xfffffffeu, 9u}));
}

TEST(VertexFetch, InterleavedBuffersAndMatrixColumns) {
  // Per vertex: 2 bytes of padding, a float vec2 at offset 2, a ushort pair at 10; stride 16.
  std::vector<unsigned char> buffer(3 * 16, 0);
  for (int v = 0; v < 3; ++v) {
    const float pair[2] = {float(v), float(v) + 0.5f};
    const uint16_t ints[2] = {uint16_t(100 + v), uint16_t(200 + v)};
    std::memcpy(buffer.data() + v * 16 + 2, pair, 8);
    std::memcpy(buffer.data() + v * 16 + 10, ints, 4);
  }
  auto pairs = fetched("a_pair", format(ComponentType::Float32, 2, false, 16, 2), buffer, 3);
  auto uints = fetched("a_uint", format(ComponentType::UInt16, 2, false, 16, 10), buffer, 3);
  for (int v = 0; v < 3; ++v) {
    EXPECT_EQ(pairs[v], (std::vector<uint32_t>{bits(float(v)), bits(float(v) + 0.5f)}));
    EXPECT_EQ(uints[v], (std::vector<uint32_t>{uint32_t(100 + v), uint32_t(200 + v)}));
  }
  // More components than the input has, as glVertexAttribPointer allows:
  // the extra ones are dropped, and the vertices keep their stride.
  auto wide = fetched("a_pair", format(ComponentType::Float32, 4), std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8}, 2);
  EXPECT_EQ(wide[1], (std::vector<uint32_t>{bits(5), bits(6)}));
  // A matrix: both columns from each vertex, one after the other.
  auto m = fetched("a_matrix", format(ComponentType::Float32, 2), std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8}, 2);
  EXPECT_EQ(m[1], (std::vector<uint32_t>{bits(5), bits(6), bits(7), bits(8)}));
}

// Refused, with the reason, and the inputs left as they were.
void expectRefused(const char* name, const AttributeFormat& f, size_t bufferBytes, size_t count, const std::string& text) {
  std::vector<uint32_t> words(count * program().layout.inputs, 0xdeadu);
  const std::vector<uint32_t> before = words;
  std::vector<unsigned char> buffer(bufferBytes, 0x7f);
  std::string error;
  EXPECT_FALSE(runtime::fetchAttribute(input(name), program().layout.inputs, f, buffer.data(), buffer.size(), count,
                                       words.data(), error))
      << name;
  EXPECT_NE(error.find(text), std::string::npos) << error;
  EXPECT_EQ(words, before);
}

TEST(VertexFetch, ShortBuffersAndMismatchedFormatsAreRefused) {
  // 4 vertices of float32x4 need exactly 64 bytes.
  EXPECT_EQ(fetched("a_float", format(ComponentType::Float32, 4), std::vector<float>(16, 1.0f), 4).size(), 4u);
  expectRefused("a_float", format(ComponentType::Float32, 4), 63, 4, "need more than the buffer's 63 bytes");
  // The last vertex with a stride: offset 8 + 3 * 20 + 16 = 84 bytes.
  expectRefused("a_float", format(ComponentType::Float32, 4, false, 20, 8), 83, 4, "stride 20");
  expectRefused("a_float", format(ComponentType::Float32, 4, false, 0, 1000), 64, 1, "offset 1000");
  // A count whose byte size overflows is refused, not wrapped.
  expectRefused("a_float", format(ComponentType::Float32, 4, false, size_t(1) << 62), 64, 8, "need more");
  expectRefused("a_float", format(ComponentType::Float32, 5), 1024, 1, "1 to 4 components a column, not 5");
  expectRefused("a_float", format(ComponentType::Float32, 0), 1024, 1, "1 to 4 components a column, not 0");
  expectRefused("a_int", format(ComponentType::Float32, 3), 1024, 1, "integer formats only");
  expectRefused("a_int", format(ComponentType::Int8, 3, true), 1024, 1, "not normalized");
}

}  // namespace
}  // namespace lanevm
