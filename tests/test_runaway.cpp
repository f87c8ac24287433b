// A runaway loop, as an embedder meets it: the invocation the error names,
// the outputs a failing draw writes, and the budget counted per invocation,
// the same on every backend this CPU has and on any number of threads.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lanevm/lanevm.hpp"

namespace lanevm::test {
namespace {

constexpr lvm_stage V = LVM_STAGE_VERTEX;
constexpr float kUntouched = -7.0f;

// Vertex i loops a[i].x times through one loop and a[i].y times through a
// second; a negative x loops forever.
const char* const kLoops = R"(#version 300 es
in vec4 a;
out vec4 v;
void main() {
  float n = 0.0;
  if (a.x < 0.0) { while (a.x < 0.0) { n += 1.0; } }
  for (float i = 0.0; i < a.x; i += 1.0) n += 1.0;
  for (float i = 0.0; i < a.y; i += 1.0) n += 2.0;
  v = vec4(n, a.x, a.y, 1.0);
  gl_Position = vec4(0.0);
}
)";

std::vector<std::string> backends() {
  std::vector<std::string> names;
  for (uint32_t i = 0; lvm_backend_name(i); ++i) {
    lvm_context* c = nullptr;
    const lvm_context_desc desc{1, lvm_backend_name(i)};
    if (lvm_context_create(&desc, &c) == LVM_OK) {
      names.push_back(lvm_backend_name(i));
      lvm_context_destroy(c);
    }
  }
  return names;
}

struct Draw {
  lvm_status status;
  std::string error;
  std::vector<float> out;  // 4 a vertex
};

Draw draw(const std::string& backend, uint32_t threads, const std::vector<float>& a, size_t first, size_t count,
          int64_t budget) {
  Context context(threads, backend.c_str());
  context.setLimit("maxLoopIterations", budget);
  Program program(context, Shader::glsl(kLoops));
  State state(program);
  state.input(V, "a", a.data(), a.size() * 4);
  Draw d{LVM_OK, "", std::vector<float>(a.size(), kUntouched)};
  state.output(V, "v", d.out.data(), 0, d.out.size() * 4);
  d.status = lvm_draw(state.get(), V, first, count);
  if (d.status != LVM_OK) d.error = lvm_last_error();
  return d;
}

// The first runaway invocation is named, not its batch's first, wherever
// the draw starts.
TEST(Runaway, TheErrorNamesTheInvocationThatRanAway) {
  std::vector<float> a(4 * 100, 0.0f);
  a[4 * 37] = -1.0f;  // vertex 37 loops forever
  a[4 * 61] = -1.0f;  // and so does vertex 61, later
  for (const std::string& backend : backends())
    for (size_t first : {size_t(0), size_t(30)}) {
      const Draw d = draw(backend, 1, a, first, 100 - first, 1000);
      EXPECT_EQ(d.status, LVM_ERROR_EXECUTION) << backend;
      EXPECT_NE(d.error.find("vertex 37: ran more than 1000"), std::string::npos) << backend << ", first " << first << ": "
                                                                                 << d.error;
    }
}

// A failing draw writes every invocation that stayed within the budget and
// none that did not, the same bits on every backend and thread count.
TEST(Runaway, AFailingDrawWritesExactlyTheInvocationsThatFinished) {
  const size_t n = 2048;
  std::vector<float> a(4 * n);
  for (size_t i = 0; i < n; ++i) {
    a[4 * i] = float(i % 7);
    a[4 * i + 1] = float(i % 5);
  }
  a[4 * 2000] = -1.0f;
  std::vector<float> reference;
  for (const std::string& backend : backends())
    for (uint32_t threads : {1u, 2u}) {
      const Draw d = draw(backend, threads, a, 0, n, 1000);
      EXPECT_EQ(d.status, LVM_ERROR_EXECUTION) << backend;
      EXPECT_NE(d.error.find("vertex 2000: "), std::string::npos) << backend << ": " << d.error;
      for (size_t i = 0; i < n; ++i) {
        const float want = i == 2000 ? kUntouched : float(i % 7) + 2.0f * float(i % 5);
        ASSERT_EQ(d.out[4 * i], want) << backend << ", " << threads << " threads, vertex " << i;
      }
      if (reference.empty()) reference = d.out;
      EXPECT_EQ(d.out, reference) << backend << ", " << threads << " threads";
    }
}

// The budget is each invocation's own: two vertices of one batch that loop
// 900 times each, in different loops, are within a budget of 1000 although
// their batch went round 1800 times; 1001 times is over it.
TEST(Runaway, TheBudgetIsEachInvocationsOwn) {
  std::vector<float> a(4 * 40, 0.0f);
  a[4 * 5] = 900.0f;      // 900 times round the first loop
  a[4 * 6 + 1] = 900.0f;  // and vertex 6 900 times round the second
  for (const std::string& backend : backends()) {
    const Draw d = draw(backend, 1, a, 0, 40, 1000);
    EXPECT_EQ(d.status, LVM_OK) << backend << ": " << d.error;
    EXPECT_EQ(d.out[4 * 5], 900.0f) << backend;
    EXPECT_EQ(d.out[4 * 6], 1800.0f) << backend;
    std::vector<float> over = a;
    // 1001 in all
    over[4 * 9] = 600.0f;
    over[4 * 9 + 1] = 401.0f;
    const Draw e = draw(backend, 1, over, 0, 40, 1000);
    EXPECT_NE(e.error.find("vertex 9: ran more than 1000"), std::string::npos) << backend << ": " << e.error;
  }
}

TEST(Runaway, TheBudgetTakesOneToTwoBillion) {
  Context context(1, "scalar");
  EXPECT_THROW(context.setLimit("maxLoopIterations", 0), Error);
  EXPECT_THROW(context.setLimit("maxLoopIterations", int64_t(1) << 31), Error);
  context.setLimit("maxLoopIterations", (int64_t(1) << 31) - 1);
  EXPECT_EQ(context.limit("maxLoopIterations"), (int64_t(1) << 31) - 1);
}

}  // namespace
}  // namespace lanevm::test
