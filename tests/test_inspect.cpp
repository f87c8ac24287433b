// The tools for shader authors on shaders with known answers: the
// divergence profiler (lvm_profile_*) counts a branch built to diverge in
// exactly half the batches, loops of known trip counts, uniform branches
// and a loop budget hit, on every SIMD backend this CPU has; the tracer
// (lvm_state_set_trace) reports values computed by hand, the branch each
// invocation took, loop iterations and the stretches its lane sat out.
#include <lanevm/lanevm.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace lanevm;
using Json = nlohmann::json;

// Every SIMD backend this CPU runs: the profiler and the tracer watch batches.
std::vector<std::string> simdBackends() {
  std::vector<std::string> names;
  for (uint32_t i = 0; const char* b = lvm_backend_name(i); ++i) {
    lvm_context* probe = nullptr;
    const lvm_context_desc desc{1, b};
    if (std::string(b) != "scalar" && lvm_context_create(&desc, &probe) == LVM_OK) names.push_back(b);
    lvm_context_destroy(probe);
  }
  return names;
}

// One vertex shader's draw of a float attribute a_x per vertex.
struct Draw {
  Context context;
  Program program;
  State state;
  std::vector<float> x;
  Draw(const std::string& backend, const char* source, std::vector<float> values, uint32_t flags = 0,
       lvm_mode mode = LVM_MODE_AUTO)
      : context(1, backend.c_str()), program(context, Shader::glsl(source), Shader(), mode, flags), state(program),
        x(std::move(values)) {
    state.input(LVM_STAGE_VERTEX, "a_x", x.data(), x.size() * 4, {1});
  }
  void draw() { state.draw(LVM_STAGE_VERTEX, 0, x.size()); }
};

const Json* lineEntry(const Json& list, uint32_t line) {
  for (const Json& e : list)
    if (e["line"] == line) return &e;
  return nullptr;
}

// Batches are at most 32 lanes, and every width divides 32: a block of 32
// vertices is whole batches on every backend.
const char* const kBranchy =
    "attribute float a_x;\n"          // 1
    "uniform bool u_flag;\n"          // 2
    "varying float v;\n"              // 3
    "void main() {\n"                 // 4
    "  float s = 1.0;\n"              // 5
    "  if (a_x > 0.5) {\n"            // 6: divergent in the even blocks
    "    s = a_x * 3.0;\n"            // 7
    "  }\n"                           // 8
    "  if (u_flag) s += 100.0;\n"     // 9: uniform
    "  v = s;\n"                      // 10
    "  gl_Position = vec4(s);\n"      // 11
    "}\n";

TEST(Profiler, BranchDivergesInExactlyHalfTheBatches) {
  // Block k of 32: alternate lanes 0 and 1 when k is even, all 1 when odd.
  std::vector<float> x(8 * 32);
  for (size_t v = 0; v < x.size(); ++v) x[v] = (v / 32) % 2 == 0 ? float(v % 2) : 1.0f;
  for (const std::string& backend : simdBackends()) {
    SCOPED_TRACE(backend);
    Draw d(backend, kBranchy, x);
    Profile profile(d.program, LVM_STAGE_VERTEX);
    d.state.profile(LVM_STAGE_VERTEX, &profile);
    d.state.set("u_flag", {1.0});
    d.draw();
    d.state.set("u_flag", {0.0});
    d.draw();
    d.draw();
    const Json p = Json::parse(profile.json());
    EXPECT_EQ(p["backend"], backend);
    const uint64_t lanes = p["lanes"], batches = p["batches"];
    ASSERT_TRUE(lanes == 4 || lanes == 8 || lanes == 16 || lanes == 32) << lanes;
    EXPECT_EQ(p["draws"], 3u);
    EXPECT_EQ(batches, 3 * x.size() / lanes);
    EXPECT_EQ(p["invocations"], 3 * x.size());
    // The if on a_x: half the batches divergent, the other half coherent and
    // taken. The if on u_flag: decided once per draw, taken in one of three.
    ASSERT_EQ(p["branches"].size(), 2u);
    const Json& diverging = p["branches"][0];
    EXPECT_EQ(diverging["line"], 6u);
    EXPECT_EQ(diverging["divergent"], batches / 2);
    EXPECT_EQ(diverging["coherent_taken"], batches / 2);
    EXPECT_EQ(diverging["coherent_not_taken"], 0u);
    EXPECT_EQ(diverging["uniform_taken"], 0u);
    const Json& uniform = p["branches"][1];
    EXPECT_EQ(uniform["uniform_taken"], 1u);
    EXPECT_EQ(uniform["uniform_not_taken"], 2u);
    EXPECT_EQ(uniform["divergent"].get<uint64_t>() + uniform["coherent_taken"].get<uint64_t>() +
                  uniform["coherent_not_taken"].get<uint64_t>(),
              0u);
    // a_x * 3.0 runs in every batch, with all lanes in the odd blocks and
    // half in the even: three quarters of the lanes. The uniform side's add
    // runs in the one draw that takes it.
    auto instruction = [&](const char* opcode) -> const Json& {
      for (const Json& i : p["instructions"])
        if (i["opcode"] == opcode) return i;
      static const Json none;
      ADD_FAILURE() << "no " << opcode;
      return none;
    };
    EXPECT_EQ(instruction("fmul")["executed"], batches);
    EXPECT_EQ(instruction("fmul")["active_lanes"], batches * lanes * 3 / 4);
    EXPECT_EQ(instruction("fadd")["executed"], batches / 3);
    // Line 11, outside every branch, runs once a batch with every lane.
    const Json* last = lineEntry(p["lines"], 11);
    ASSERT_NE(last, nullptr);
    EXPECT_EQ((*last)["active_lanes"].get<uint64_t>(), (*last)["executed"].get<uint64_t>() * lanes);
    EXPECT_DOUBLE_EQ((*last)["utilisation"].get<double>(), 1.0);
    // Per instruction and per opcode, the same sums.
    uint64_t byInstruction = 0, byOpcode = 0;
    for (const Json& i : p["instructions"]) byInstruction += i["executed"].get<uint64_t>();
    for (const Json& o : p["opcodes"]) byOpcode += o["executed"].get<uint64_t>();
    EXPECT_EQ(byInstruction, p["executed"].get<uint64_t>());
    EXPECT_EQ(byOpcode, byInstruction);
  }
}

TEST(Profiler, LoopTripCountsAndTheBudget) {
  const char* const source =
      "attribute float a_x;\nvarying float v;\nvoid main() {\n"
      "  float s = 0.0;\n"
      "  for (int i = 0; i < 10; i++) {\n"  // line 5
      "    if (float(i) >= a_x) break;\n"
      "    s += 1.0;\n"
      "  }\n"
      "  v = s;\n  gl_Position = vec4(s);\n}\n";
  // Vertex v runs v % 7 iterations: 0 .. 6, mean over 70 vertices 3.
  std::vector<float> x(70);
  for (size_t v = 0; v < x.size(); ++v) x[v] = float(v % 7);
  for (const std::string& backend : simdBackends()) {
    SCOPED_TRACE(backend);
    Draw d(backend, source, x);
    Profile profile(d.program, LVM_STAGE_VERTEX);
    d.state.profile(LVM_STAGE_VERTEX, &profile);
    std::vector<float> out(x.size());
    d.state.output(LVM_STAGE_VERTEX, "v", out.data(), 0, out.size() * 4);
    d.draw();
    for (size_t v = 0; v < x.size(); ++v) EXPECT_EQ(out[v], float(v % 7)) << v;  // profiled, still right
    const Json p = Json::parse(profile.json());
    ASSERT_EQ(p["loops"].size(), 1u);
    const Json& loop = p["loops"][0];
    EXPECT_EQ(loop["line"], 5u);
    EXPECT_EQ(loop["invocations"], x.size());
    EXPECT_EQ(loop["batch_entries"], p["batches"]);
    EXPECT_EQ(loop["trips"]["min"], 0u);
    EXPECT_EQ(loop["trips"]["max"], 6u);
    EXPECT_DOUBLE_EQ(loop["trips"]["mean"].get<double>(), 3.0);
    EXPECT_EQ(loop["budget_hit"], 0u);
  }
  const char* const runaway =
      "attribute float a_x;\nvarying float v;\nvoid main() {\n"
      "  float t = 0.0;\n"
      "  while (t >= 0.0 && a_x > 0.5) { t += 1.0; }\n"  // line 5: never ends for a_x > 0.5
      "  v = t;\n  gl_Position = vec4(t);\n}\n";
  for (const std::string& backend : simdBackends()) {
    SCOPED_TRACE(backend);
    Draw d(backend, runaway, {0.0f, 1.0f}, 0, LVM_MODE_RELAXED);
    d.context.setLimit("maxLoopIterations", 1000);
    Profile profile(d.program, LVM_STAGE_VERTEX);
    d.state.profile(LVM_STAGE_VERTEX, &profile);
    try {
      d.draw();
      ADD_FAILURE() << "the loop budget did not stop the draw";
    } catch (const Error& e) {
      EXPECT_EQ(e.status(), LVM_ERROR_EXECUTION);
    }
    const Json p = Json::parse(profile.json());
    ASSERT_EQ(p["loops"].size(), 1u);
    EXPECT_EQ(p["loops"][0]["line"], 5u);
    EXPECT_EQ(p["loops"][0]["budget_hit"], 1u);
  }
}

TEST(Profiler, LeavesTheResultsAsTheyWere) {
  std::vector<float> x(100);
  for (size_t v = 0; v < x.size(); ++v) x[v] = float(v % 3) * 0.4f;
  for (const std::string& backend : simdBackends()) {
    SCOPED_TRACE(backend);
    std::vector<float> plain(x.size()), profiled(x.size());
    Draw d(backend, kBranchy, x);
    d.state.output(LVM_STAGE_VERTEX, "v", plain.data(), 0, plain.size() * 4);
    d.draw();
    Profile profile(d.program, LVM_STAGE_VERTEX);
    d.state.profile(LVM_STAGE_VERTEX, &profile);
    d.state.output(LVM_STAGE_VERTEX, "v", profiled.data(), 0, profiled.size() * 4);
    d.draw();
    EXPECT_EQ(std::memcmp(plain.data(), profiled.data(), plain.size() * 4), 0);
    profile.reset();
    EXPECT_EQ(Json::parse(profile.json())["draws"], 0u);
  }
}

TEST(Profiler, MisuseIsAnError) {
  Context scalar(1, "scalar");
  Program program(scalar, Shader::glsl(kBranchy));
  State state(program);
  std::vector<float> x(4, 1.0f);
  state.input(LVM_STAGE_VERTEX, "a_x", x.data(), 16, {1});
  Profile profile(program, LVM_STAGE_VERTEX);
  state.profile(LVM_STAGE_VERTEX, &profile);
  try {
    state.draw(LVM_STAGE_VERTEX, 0, 4);
    ADD_FAILURE() << "the scalar backend has no batches to profile";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), LVM_ERROR_UNSUPPORTED);
  }
  Program other(scalar, Shader::glsl(kBranchy));
  Profile foreign(other, LVM_STAGE_VERTEX);
  EXPECT_EQ(lvm_state_set_profile(state.get(), LVM_STAGE_VERTEX, foreign.get()), LVM_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(lvm_state_set_profile(state.get(), LVM_STAGE_FRAGMENT, nullptr), LVM_ERROR_INVALID_OPERATION);
  EXPECT_EQ(lvm_state_set_trace(state.get(), LVM_STAGE_VERTEX, 0, [](void*, const lvm_trace_line*) {}, nullptr),
            LVM_ERROR_INVALID_OPERATION);  // profiled already
  lvm_profile* none = nullptr;
  EXPECT_EQ(lvm_profile_create(program.get(), LVM_STAGE_FRAGMENT, &none), LVM_ERROR_INVALID_ARGUMENT);
  EXPECT_EQ(none, nullptr);
  EXPECT_EQ(lvm_profile_json(nullptr), nullptr);
  EXPECT_EQ(lvm_profile_reset(nullptr), LVM_ERROR_INVALID_ARGUMENT);
}

// A traced line, copied out of the callback.
struct Line {
  uint32_t line;
  bool active;
  uint32_t iteration;
  int branch;
  std::vector<std::pair<std::string, std::vector<float>>> values;
};

std::vector<Line> trace(Draw& d, size_t invocation) {
  std::vector<Line> lines;
  d.state.trace(LVM_STAGE_VERTEX, invocation, [&](const lvm_trace_line& l) {
    Line copy{l.line, l.active != 0, l.iteration, l.branch, {}};
    for (uint32_t i = 0; i < l.value_count; ++i) {
      std::vector<float> words(l.values[i].word_count);
      std::memcpy(words.data(), l.values[i].words, words.size() * 4);
      copy.values.push_back({l.values[i].name, words});
    }
    lines.push_back(copy);
  });
  d.draw();
  d.state.trace(LVM_STAGE_VERTEX, invocation, nullptr);
  return lines;
}

const char* const kTraced =
    "attribute float a_x;\n"           // 1
    "varying float v;\n"               // 2
    "void main() {\n"                  // 3
    "  float a = a_x * 2.0;\n"         // 4
    "  float b = a + 1.0;\n"           // 5
    "  if (b > 4.0) {\n"               // 6
    "    b = b * 10.0;\n"              // 7
    "  }\n"                            // 8
    "  for (int i = 0; i < 3; i++) {\n"  // 9
    "    b += float(i);\n"             // 10
    "  }\n"                            // 11
    "  v = b;\n"                       // 12
    "  gl_Position = vec4(a, b, 0.0, 1.0);\n"  // 13
    "}\n";

TEST(Tracer, ValuesComputedByHand) {
  for (const std::string& backend : simdBackends()) {
    SCOPED_TRACE(backend);
    // Vertex 1 (a_x 3): a = 6, b = 7, then b = 70, then 70 + 0 + 1 + 2 = 73.
    Draw d(backend, kTraced, {1.0f, 3.0f, 0.5f, 2.5f}, LVM_PROGRAM_NAME_LOCALS);
    const std::vector<Line> lines = trace(d, 1);
    ASSERT_GE(lines.size(), 6u);
    auto value = [&](uint32_t line, const char* name, size_t visit = 0) -> std::vector<float> {
      for (const Line& l : lines)
        if (l.line == line && l.active)
          for (const auto& [n, v] : l.values)
            if (n == name && visit-- == 0) return v;
      return {};
    };
    EXPECT_EQ(value(4, "a"), std::vector<float>{6.0f});
    EXPECT_EQ(value(5, "b"), std::vector<float>{7.0f});
    EXPECT_EQ(value(7, "b"), std::vector<float>{70.0f});
    EXPECT_EQ(value(10, "b", 0), std::vector<float>{70.0f});
    EXPECT_EQ(value(10, "b", 1), std::vector<float>{71.0f});
    EXPECT_EQ(value(10, "b", 2), std::vector<float>{73.0f});
    EXPECT_EQ(value(12, "v"), std::vector<float>{73.0f});
    EXPECT_EQ(value(13, "gl_Position"), (std::vector<float>{6.0f, 73.0f, 0.0f, 1.0f}));
    bool sawIf = false;
    for (const Line& l : lines)
      if (l.line == 6 && l.branch >= 0) {
        sawIf = true;
        EXPECT_EQ(l.branch, 1);
      }
    EXPECT_TRUE(sawIf);
    // The loop body's visits: iterations 1, 2, 3.
    std::vector<uint32_t> iterations;
    for (const Line& l : lines)
      if (l.line == 10 && l.active) iterations.push_back(l.iteration);
    EXPECT_EQ(iterations, (std::vector<uint32_t>{1, 2, 3}));

    // Vertex 0 (a_x 1): b = 3, the if not taken; its lane sits out line 7,
    // which the batch runs for vertices 1 and 3.
    const std::vector<Line> other = trace(d, 0);
    bool skipped = false;
    for (const Line& l : other) {
      if (l.line == 6 && l.branch >= 0) {
        EXPECT_EQ(l.branch, 0);
      }
      if (l.line == 7) {
        skipped = true;
        EXPECT_FALSE(l.active);
      }
    }
    EXPECT_TRUE(skipped);
  }
}

TEST(Tracer, OnlyTheDrawsThatRunTheInvocation) {
  const std::string backend = simdBackends().front();
  Draw d(backend, kTraced, {1.0f, 3.0f}, LVM_PROGRAM_NAME_LOCALS);
  size_t calls = 0;
  d.state.trace(LVM_STAGE_VERTEX, 5, [&](const lvm_trace_line&) { ++calls; });
  d.draw();  // vertices 0 and 1 only
  EXPECT_EQ(calls, 0u);
  // Without LVM_PROGRAM_NAME_LOCALS only the outputs have names.
  Draw optimised(backend, kTraced, {1.0f, 3.0f});
  for (const Line& l : trace(optimised, 1))
    for (const auto& [name, v] : l.values) EXPECT_TRUE(name == "v" || name == "gl_Position") << name;
}

}  // namespace
