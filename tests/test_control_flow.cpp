// Control flow and indexing through the whole compiler: nested if/else,
// loops with data-dependent trip counts, break and continue, early return,
// switch with fall-through, a loop that swaps two values (parallel copies),
// discard, dynamic uniform and local array indexing in and out of range,
// and the loop budget. Each result is checked against the same logic in C++.
#include <gtest/gtest.h>

#include <algorithm>

#include "ShaderRun.h"

namespace lanevm::test {
namespace {

std::vector<std::vector<double>> scalars(const std::vector<double>& values) {
  std::vector<std::vector<double>> rows;
  for (double v : values) rows.push_back({v});
  return rows;
}

std::vector<double> range(double lo, double hi, double step) {
  std::vector<double> v;
  for (double x = lo; x <= hi; x += step) v.push_back(x);
  return v;
}

// Runs a vertex shader with one float attribute a_x over `xs`; returns v_r.
std::vector<float> runOnX(const std::string& body, const std::vector<double>& xs,
                          const std::function<void(ShaderRun&)>& uniforms = {}) {
  const std::string source = "#version 300 es\nin float a_x;\nout float v_r;\n" + body;
  ShaderRun run(source, xs.size());
  if (uniforms) uniforms(run);
  run.input("a_x", scalars(xs));
  std::vector<float> out;
  if (!run.run()) return out;
  for (size_t v = 0; v < xs.size(); ++v) out.push_back(run.f("v_r", v));
  return out;
}

void expectEach(const std::vector<double>& xs, const std::vector<float>& got, const std::function<float(float)>& want) {
  ASSERT_EQ(got.size(), xs.size());
  for (size_t i = 0; i < xs.size(); ++i) EXPECT_EQ(got[i], want(float(xs[i]))) << "x = " << xs[i];
}

TEST(ControlFlow, NestedIfElse) {
  const auto xs = range(-3, 3, 0.25);
  const auto got = runOnX(R"(
void main() {
  float r;
  if (a_x > 0.0) {
    if (a_x > 1.5) r = 1.0; else if (a_x > 0.75) r = 2.0; else r = 3.0;
  } else {
    if (a_x < -2.0) { r = 4.0; } else { r = a_x < -1.0 ? 5.0 : 6.0; }
  }
  v_r = r;
})", xs);
  expectEach(xs, got, [](float x) {
    if (x > 0) return x > 1.5f ? 1.0f : x > 0.75f ? 2.0f : 3.0f;
    return x < -2.0f ? 4.0f : x < -1.0f ? 5.0f : 6.0f;
  });
}

TEST(ControlFlow, LoopsWithDataDependentTripCountsBreakAndContinue) {
  const auto xs = range(0, 20, 1);
  const auto got = runOnX(R"(
void main() {
  float sum = 0.0;
  int n = int(a_x);
  for (int i = 0; i < n; i++) {
    if (i % 3 == 1) continue;
    if (i > 12) break;
    sum += float(i);
  }
  v_r = sum;
})", xs);
  expectEach(xs, got, [](float x) {
    float sum = 0;
    for (int i = 0; i < int(x); i++) {
      if (i % 3 == 1) continue;
      if (i > 12) break;
      sum += float(i);
    }
    return sum;
  });
}

TEST(ControlFlow, NestedLoopsBreakOnlyTheInnerOne) {
  const auto xs = range(0, 6, 1);
  const auto got = runOnX(R"(
void main() {
  float count = 0.0;
  for (int i = 0; i < int(a_x); i++)
    for (int j = 0; j < 10; j++) {
      if (j >= i) break;
      count += 1.0;
    }
  v_r = count;
})", xs);
  expectEach(xs, got, [](float x) {
    const int n = int(x);
    return float(n * (n - 1) / 2);
  });
}

TEST(ControlFlow, WhileAndDoWhile) {
  const auto xs = range(1, 40, 3);
  const auto got = runOnX(R"(
void main() {
  float x = a_x;
  int steps = 0;
  while (x > 1.0) { x = x / 2.0; steps++; }
  do { steps += 10; } while (steps < 3);
  v_r = float(steps) + x;
})", xs);
  expectEach(xs, got, [](float x) {
    int steps = 0;
    while (x > 1.0f) {
      x = x / 2.0f;
      steps++;
    }
    do steps += 10; while (steps < 3);
    return float(steps) + x;
  });
}

TEST(ControlFlow, EarlyReturnFromMain) {
  const auto xs = range(-2, 2, 0.5);
  const auto got = runOnX(R"(
void main() {
  v_r = 1.0;
  if (a_x < 0.0) return;
  v_r = 2.0;
  if (a_x > 1.0) { v_r = 3.0; return; }
  v_r += 0.5;
})", xs);
  expectEach(xs, got, [](float x) { return x < 0 ? 1.0f : x > 1 ? 3.0f : 2.5f; });
}

// The loop header's phis swap a and b: the copies on the back edge must not
// overwrite a before b reads it.
TEST(ControlFlow, ALoopThatSwapsTwoValues) {
  const auto xs = range(0, 9, 1);
  const auto got = runOnX(R"(
void main() {
  float a = 1.0, b = 2.0, c = 3.0;
  for (int i = 0; i < int(a_x); i++) { float t = a; a = b; b = c; c = t; }
  v_r = a * 100.0 + b * 10.0 + c;
})", xs);
  expectEach(xs, got, [](float x) {
    float a = 1, b = 2, c = 3;
    for (int i = 0; i < int(x); i++) {
      float t = a;
      a = b;
      b = c;
      c = t;
    }
    return a * 100 + b * 10 + c;
  });
}

TEST(ControlFlow, SwitchWithFallThroughAndDefault) {
  const auto xs = range(-1, 6, 1);
  const auto got = runOnX(R"(
void main() {
  float r = 0.0;
  switch (int(a_x)) {
    case 0: r += 1.0;
    case 1: r += 10.0; break;
    case 2:
    case 3: r += 100.0; if (a_x > 2.5) break; r += 1000.0; break;
    default: r = -1.0;
  }
  v_r = r;
})", xs);
  expectEach(xs, got, [](float x) {
    switch (int(x)) {
      case 0: return 11.0f;
      case 1: return 10.0f;
      case 2: return 1100.0f;
      case 3: return 100.0f;
      default: return -1.0f;
    }
  });
}

TEST(ControlFlow, ContinueFromInsideASwitch) {
  const auto xs = range(0, 10, 1);
  const auto got = runOnX(R"(
void main() {
  float r = 0.0;
  for (int i = 0; i < int(a_x); i++) {
    switch (i % 3) {
      case 0: continue;
      case 1: r += 1.0; break;
      default: r += 10.0;
    }
    r += 100.0;
  }
  v_r = r;
})", xs);
  expectEach(xs, got, [](float x) {
    float r = 0;
    for (int i = 0; i < int(x); i++) {
      if (i % 3 == 0) continue;
      r += i % 3 == 1 ? 1.0f : 10.0f;
      r += 100.0f;
    }
    return r;
  });
}

TEST(ControlFlow, DynamicUniformIndexingIsClampedInAndOutOfRange) {
  const std::vector<double> xs = {-100, -1, 0, 1, 2, 3, 4, 5, 1000, 2147483647.0};
  const auto got = runOnX(R"(
uniform vec4 u_table[4];
void main() { v_r = u_table[int(a_x)].y; })",
                          xs, [](ShaderRun& run) {
                            run.uniform("u_table", std::vector<double>{0, 10, 0, 0, 0, 11, 0, 0, 0, 12, 0, 0, 0, 13, 0, 0});
                          });
  expectEach(xs, got, [](float x) { return 10.0f + float(std::clamp(int(std::min(x, 2e9f)), 0, 3)); });
}

TEST(ControlFlow, DynamicUniformIndexingOfStructArrays) {
  const std::vector<double> xs = {-1, 0, 1, 2, 7};
  const auto got = runOnX(R"(
struct Light { vec3 color; float power; };
uniform Light u_lights[3];
void main() { int i = int(a_x); v_r = u_lights[i].power + u_lights[i].color.z; })",
                          xs, [](ShaderRun& run) {
                            for (int i = 0; i < 3; ++i) {
                              run.uniform("u_lights[" + std::to_string(i) + "].power", float(i + 1));
                              run.uniform("u_lights[" + std::to_string(i) + "].color", glm::vec3(0, 0, 10 * (i + 1)));
                            }
                          });
  expectEach(xs, got, [](float x) { return 11.0f * float(std::clamp(int(x), 0, 2) + 1); });
}

TEST(ControlFlow, DynamicLocalArrayIndexing) {
  const std::vector<double> xs = {-3, 0, 2, 4, 9};
  const auto got = runOnX(R"(
void main() {
  float table[5];
  for (int i = 0; i < 5; i++) table[i] = float(i * i);
  int k = int(a_x);
  table[k] += 100.0;
  v_r = table[k] + table[4 - int(clamp(a_x, 0.0, 4.0))] * 1000.0;
})", xs);
  expectEach(xs, got, [](float x) {
    float table[5];
    for (int i = 0; i < 5; i++) table[i] = float(i * i);
    const int k = std::clamp(int(x), 0, 4);
    table[k] += 100.0f;
    return table[k] + table[4 - int(std::clamp(x, 0.0f, 4.0f))] * 1000.0f;
  });
}

TEST(ControlFlow, DynamicVectorComponentIndexing) {
  const std::vector<double> xs = {-1, 0, 1, 2, 3, 8};
  const auto got = runOnX(R"(
void main() { vec4 v = vec4(5.0, 6.0, 7.0, 8.0); int i = int(a_x); v[i] = v[i] * 10.0; v_r = v[i] + v.x; })", xs);
  expectEach(xs, got, [](float x) {
    float v[4] = {5, 6, 7, 8};
    const int i = std::clamp(int(x), 0, 3);
    v[i] *= 10;
    return v[i] + v[0];
  });
}

TEST(ControlFlow, DiscardInAFragmentShader) {
  ShaderRun run(R"(#version 100
precision mediump float;
varying float v_x;
void main() {
  if (v_x > 0.5) discard;
  gl_FragColor = vec4(v_x, 0.0, 0.0, 1.0);
})", 3, Stage::Fragment);
  run.input("v_x", scalars({0.25, 0.75, 0.5}));
  ASSERT_TRUE(run.run());
  EXPECT_FALSE(run.killed(0));
  EXPECT_TRUE(run.killed(1));
  EXPECT_FALSE(run.killed(2));
  EXPECT_EQ(run.f("gl_FragColor", 0, 0), 0.25f);
  EXPECT_EQ(run.f("gl_FragColor", 2, 3), 1.0f);
}

TEST(ControlFlow, ARunawayLoopStopsAtTheBudgetWithAnError) {
  ShaderRun run("#version 300 es\nin float a_x;\nout float v_r;\n"
                "void main() { float x = a_x; while (x >= 0.0) { x += 1.0; if (x > 1e30) x = 0.0; } v_r = x; }",
                2);
  run.input("a_x", scalars({-1.0, 1.0}));
  EXPECT_FALSE(run.run(5000));
  EXPECT_NE(run.error().find("vertex 1: ran more than 5000 loop iterations"), std::string::npos) << run.error();
}

}  // namespace
}  // namespace lanevm::test
