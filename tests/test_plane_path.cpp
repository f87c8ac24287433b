// The plane path (vm/Streams.h): fragments as quads whose inputs the VM
// evaluates from their primitive's planes. Every backend against the scalar
// reference, bit for bit, over random primitives and quads (partly covered,
// several primitives in one batch or one, discards, divergent flow,
// derivatives), and the scalar reference against the formula by hand.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <random>

#include "TestUtil.h"
#include "vm/Backend.h"

namespace lanevm::test {
namespace {

using vm::Backend;

// Random primitives and quads. Each primitive has planes for every input
// (flat ones hold words), a positive 1/w plane, and is a point or not; the
// quads come in runs of one primitive, so that batches hold one or several.
struct Scene {
  std::vector<std::vector<vm::Plane>> planes;
  std::vector<vm::QuadPrimitive> primitives;
  std::vector<vm::Quad> quads;
};

Scene randomScene(const vm::StageCode& p, size_t quadCount, uint32_t seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<float> coefficient(-2.0f, 2.0f), slope(-0.05f, 0.05f), origin(0.0f, 64.0f);
  uint32_t planeCount = 0;
  const std::vector<vm::PlaneInput> inputs = vm::planeInputs(p, planeCount);
  Scene s;
  const size_t primitiveCount = 1 + gen() % 5;
  s.planes.resize(primitiveCount);
  for (size_t k = 0; k < primitiveCount; ++k) {
    s.planes[k].resize(planeCount);
    for (vm::Plane& plane : s.planes[k]) plane = {coefficient(gen), slope(gen), slope(gen)};
    for (size_t i = 0; i < inputs.size(); ++i)  // an integer input's words
      if (inputs[i].kind == vm::PlaneInput::Kind::Flat && p.inputs[i].type.kind != ScalarKind::Float)
        for (uint32_t c = 0; c < inputs[i].components; ++c)
          s.planes[k][inputs[i].plane + c].a0 = std::bit_cast<float>(uint32_t(int32_t(gen() % 200) - 100));
    vm::QuadPrimitive prim;
    prim.originX = origin(gen);
    prim.originY = origin(gen);
    prim.invW = {0.5f + std::fabs(coefficient(gen)), 0.01f * slope(gen), 0.01f * slope(gen)};
    prim.z = {0.5f + 0.2f * coefficient(gen), 0.01f * slope(gen), 0.01f * slope(gen)};
    prim.frontFacing = gen() & 1 ? vm::kTrue : 0;
    if (gen() % 3 == 0) {
      prim.pointX = origin(gen);
      prim.pointY = origin(gen);
      prim.pointSize = 1.0f + origin(gen);
    }
    s.primitives.push_back(prim);
  }
  for (size_t k = 0; k < primitiveCount; ++k) s.primitives[k].planes = s.planes[k].data();
  uint32_t primitive = 0;
  for (size_t q = 0; q < quadCount; ++q) {
    if (gen() % 4 == 0) primitive = uint32_t(gen() % primitiveCount);
    s.quads.push_back({int32_t(gen() % 80) - 10, int32_t(gen() % 80) - 10, primitive, uint32_t(gen() % 16)});
  }
  return s;
}

struct Outcome {
  std::vector<uint32_t> words, rgba;
  std::vector<uint8_t> coverage, killed;
  vm::ExecResult result;
};

constexpr uint32_t kUntouched = 0xdeadbeef;

// The scene's quads on `backend`: every output as rows of words, and the
// first output also packed as RGBA8.
Outcome runQuads(Backend backend, const vm::VerifiedCode& program, const Scene& s) {
  const vm::StageCode& p = program.program();
  uint32_t planes = 0;
  const std::vector<vm::PlaneInput> inputs = vm::planeInputs(p, planes);
  const vm::QuadInputs quads{s.quads.data(), s.primitives.data(), inputs.data(), inputs.size(), nullptr};
  const size_t count = 4 * s.quads.size();
  Outcome o;
  o.words.assign(count * p.layout.outputs, kUntouched);
  o.rgba.assign(count, kUntouched);
  o.coverage.assign(s.quads.size(), 0xee);
  o.killed.assign(count, 7);
  vm::QuadInputs withCoverage = quads;
  withCoverage.coverage = o.coverage.data();
  const vm::OutputStream outputs[2] = {
      {o.words.data(), size_t(p.layout.outputs) * 4, nullptr, 0, p.layout.outputs},
      {o.rgba.data(), 4, nullptr, p.outputs[0].first, std::min(4u, p.outputs[0].registers()), 4,
       vm::OutputFormat::Rgba8}};
  vm::Invocations calls{count, nullptr, 0, outputs, 2, o.killed.data(), &withCoverage};
  const std::vector<uint32_t> uniforms(p.layout.uniforms, 0);
  const auto plan = vm::makeDrawPlan(backend, program, uniforms.data());
  vm::Executor executor(backend);
  o.result = executor.run(*plan, vm::DrawResources{}, calls);
  return o;
}

const char* const kInterpolation = R"(#version 300 es
precision highp float;
in vec4 v_c;
in vec2 v_t;
flat in ivec2 v_i;
flat in float v_f;
layout(location = 0) out vec4 o_color;
layout(location = 1) out vec4 o_more;
layout(location = 2) out vec4 o_coord;
void main() {
  o_color = v_c;
  o_more = vec4(v_t, float(v_i.x - v_i.y) + v_f, gl_FrontFacing ? 1.0 : -1.0);
  o_coord = vec4(gl_FragCoord.xy + gl_PointCoord, gl_FragCoord.zw);
  if (v_c.x > 1.0 && gl_FragCoord.x > 20.0) discard;
}
)";

const char* const kDerivatives = R"(#version 300 es
precision highp float;
in vec4 v_c;
in vec2 v_t;
layout(location = 0) out vec4 o_color;
void main() {
  o_color = vec4(dFdx(v_t.x * v_c.y), dFdy(v_t.y), fwidth(v_c.z), 0.0);
  if (v_c.w > 0.0) {
    o_color.w = dFdx(v_c.x) + dFdy(gl_FragCoord.x * v_c.x);
  } else {
    if (v_t.x < -1.0) discard;
    o_color.w = fwidth(v_t.y);
  }
}
)";

class PlanePath : public ::testing::TestWithParam<Backend> {
 protected:
  void SetUp() override {
    if (!vm::cpuSupports(GetParam())) GTEST_SKIP() << "this CPU has no " << vm::backendName(GetParam());
  }

  void expectSameAsScalar(const char* source) {
    const auto shader = compile(source, Stage::Fragment);
    ASSERT_TRUE(compiles(shader));
    const vm::VerifiedCode& program = *shader.program;
    uint32_t seed = 1;
    for (size_t quads : {size_t(1), size_t(2), size_t(3), size_t(4), size_t(5), size_t(8), size_t(9), size_t(17), size_t(40)})
      for (int repeat = 0; repeat < 3; ++repeat, ++seed) {
        SCOPED_TRACE("quads " + std::to_string(quads) + ", seed " + std::to_string(seed));
        const Scene scene = randomScene(program.program(), quads, seed);
        const Outcome want = runQuads(Backend::Scalar, program, scene), got = runQuads(GetParam(), program, scene);
        ASSERT_TRUE(want.result.ok) << want.result.error;
        ASSERT_TRUE(got.result.ok) << got.result.error;
        const uint32_t perLane = program.program().layout.outputs;
        for (size_t i = 0; i < want.words.size(); ++i)
          ASSERT_EQ(got.words[i], want.words[i]) << "lane " << i / perLane << ", output register " << i % perLane
                                                 << ": " << std::bit_cast<float>(got.words[i]) << " against "
                                                 << std::bit_cast<float>(want.words[i]);
        EXPECT_EQ(got.rgba, want.rgba);
        EXPECT_EQ(got.coverage, want.coverage);
        EXPECT_EQ(got.killed, want.killed);
      }
  }
};

INSTANTIATE_TEST_SUITE_P(Forced, PlanePath, ::testing::ValuesIn(vm::kAllBackends),
                         [](const auto& info) { return std::string(vm::backendName(info.param)); });

TEST_P(PlanePath, InterpolationFlatInputsAndBuiltIns) { expectSameAsScalar(kInterpolation); }
TEST_P(PlanePath, DerivativesInUniformAndDivergentFlow) { expectSameAsScalar(kDerivatives); }

// The scalar reference itself, against the formula of vm/Streams.h worked
// out here: perspective-correct smooth inputs, flat words, the built-ins,
// coverage less the discards, and the covered lanes alone written.
TEST(PlanePath, TheReferenceEvaluatesThePlanesAsDocumented) {
  const auto shader = compile(kInterpolation, Stage::Fragment);
  ASSERT_TRUE(compiles(shader));
  const vm::StageCode& p = shader.program->program();
  const Scene scene = randomScene(p, 64, 99);
  const Outcome o = runQuads(Backend::Scalar, *shader.program, scene);
  ASSERT_TRUE(o.result.ok) << o.result.error;
  uint32_t planes = 0;
  std::vector<int32_t> first;
  vm::planeInputs(p, planes, &first);
  auto input = [&](const char* name) {
    for (size_t k = 0; k < p.inputs.size(); ++k)
      if (p.inputs[k].name == name) return first[k];
    return -1;
  };
  auto output = [&](size_t lane, const char* name, uint32_t c) {
    return std::bit_cast<float>(o.words[lane * p.layout.outputs + p.findOutput(name)->first + c]);
  };
  size_t checked = 0, discarded = 0;
  for (size_t q = 0; q < scene.quads.size(); ++q) {
    const vm::Quad& quad = scene.quads[q];
    const vm::QuadPrimitive& prim = scene.primitives[quad.primitive];
    const std::vector<vm::Plane>& planes = scene.planes[quad.primitive];
    uint8_t kept = 0;
    for (uint32_t l = 0; l < 4; ++l) {
      const size_t lane = 4 * q + l;
      const float px = float(quad.x + int32_t(l & 1)) + 0.5f, py = float(quad.y + int32_t(l >> 1)) + 0.5f;
      const float x = px - prim.originX, y = py - prim.originY;
      auto at = [&](const vm::Plane& plane) { return (plane.a0 + plane.dx * x) + plane.dy * y; };
      const float w = at(prim.invW), clipW = 1.0f / w;
      const float c0 = at(planes[input("v_c")]) * clipW;
      const bool killedHere = c0 > 1.0f && px > 20.0f;
      EXPECT_EQ(o.killed[lane], killedHere ? 1 : 0) << lane;
      if (!((quad.coverage >> l) & 1) || killedHere) {
        for (uint32_t r = 0; r < p.layout.outputs; ++r) EXPECT_EQ(o.words[lane * p.layout.outputs + r], kUntouched);
        EXPECT_EQ(o.rgba[lane], kUntouched);
        discarded += killedHere;
        continue;
      }
      kept |= uint8_t(1u << l);
      ++checked;
      for (uint32_t c = 0; c < 4; ++c) EXPECT_EQ(output(lane, "o_color", c), at(planes[input("v_c") + c]) * clipW);
      EXPECT_EQ(output(lane, "o_more", 0), at(planes[input("v_t")]) * clipW);
      const int32_t i0 = std::bit_cast<int32_t>(planes[input("v_i")].a0);
      const int32_t i1 = std::bit_cast<int32_t>(planes[input("v_i") + 1].a0);
      EXPECT_EQ(output(lane, "o_more", 2), float(i0 - i1) + planes[input("v_f")].a0);
      EXPECT_EQ(output(lane, "o_more", 3), prim.frontFacing ? 1.0f : -1.0f);
      const float pointS = prim.pointSize > 0 ? 0.5f + (px - prim.pointX) / prim.pointSize : 0.0f;
      EXPECT_EQ(output(lane, "o_coord", 0), px + pointS);
      EXPECT_EQ(output(lane, "o_coord", 2), at(prim.z));
      EXPECT_EQ(output(lane, "o_coord", 3), w);
      // RGBA8: each byte floor(clamp(v, 0, 1) * 255 + 0.5).
      uint32_t packed = 0;
      for (uint32_t c = 0; c < 4; ++c)
        packed |= uint32_t(std::floor(std::clamp(output(lane, "o_color", c), 0.0f, 1.0f) * 255.0f + 0.5f)) << (8 * c);
      EXPECT_EQ(o.rgba[lane], packed);
    }
    EXPECT_EQ(o.coverage[q], kept) << q;
  }
  EXPECT_GT(checked, 50u);
  EXPECT_GT(discarded, 0u);
}

}  // namespace
}  // namespace lanevm::test
