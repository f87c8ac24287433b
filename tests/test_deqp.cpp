// The dEQP shader-library format and the runner, on cases written here:
// every part of the format parses, syntax errors name their line, a right
// case passes, and a wrong expectation or a wrong result fails.
#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "conform/DeqpRunner.h"

namespace lanevm::test {
namespace {

using conform::CaseResult;
using conform::DeqpCase;
using conform::DeqpValue;

std::vector<DeqpCase> parse(const std::string& text) {
  std::vector<DeqpCase> cases;
  std::string error;
  EXPECT_TRUE(conform::parseDeqp(text, "inline.test", cases, error)) << error;
  return cases;
}

const char* kLibrary = R"(
# a comment
group outer "Outer"
    group inner "Inner"
        case sums
            desc "a description"
            values
            {
                input vec2 in0 = [ vec2(1.0, 2.0) | vec2(-0.5) ];
                input int in1 = [ 3 | -4 ];
                input bvec2 in2 = [ bvec2(true, false) | bvec2(false) ];
                uniform mat2 u_m = mat2(2.0);
                output float out0 = [ 9.0 | -9.0 ];
                output ivec2 out1 = [ ivec2(3, 1) | ivec2(-4, 0) ];
            }
            both ""
                precision mediump float;
                ${DECLARATIONS}
                uniform mat2 u_m;
                void main()
                {
                    ${SETUP}
                    // (2, 4): 6 + 3 = 9; (-1, -1): -2 - 4 - 3 = -9
                    out0 = (u_m * in0).x + (u_m * in0).y + float(in1) - 3.0 * float(in0.x < 0.0);
                    out1 = ivec2(in1, in2.x ? 1 : 0);
                    ${OUTPUT}
                }
            ""
        end
    end
    case bad_syntax
        expect compile_fail
        both ""
            precision mediump float;
            ${DECLARATIONS}
            void main() { float x = ; ${OUTPUT} }
        ""
    end
    case program
        version 100 es
        require full_glsl_es_100_support
        values { uniform bool u_b = true; output float out0 = 4.0; }
        vertex ""
            ${VERTEX_DECLARATIONS}
            varying mediump float v;
            void main() { v = u_b ? 4.0 : 0.0; ${VERTEX_OUTPUT} }
        ""
        fragment ""
            precision mediump float;
            ${FRAGMENT_DECLARATIONS}
            varying mediump float v;
            void main() { out0 = v; ${FRAGMENT_OUTPUT} }
        ""
    end
    case mismatch
        expect link_fail
        vertex ""
            ${VERTEX_DECLARATIONS}
            varying mediump float v;
            void main() { v = 1.0; ${VERTEX_OUTPUT} }
        ""
        fragment ""
            precision mediump float;
            varying mediump vec2 v;
            void main() { gl_FragColor = vec4(v, 0.0, 1.0); }
        ""
    end
end
)";

TEST(DeqpFormat, ParsesGroupsValuesSourcesAndExpectations) {
  const auto cases = parse(kLibrary);
  ASSERT_EQ(cases.size(), 4u);
  const DeqpCase& sums = cases[0];
  EXPECT_EQ(sums.name, "outer.inner.sums");
  EXPECT_EQ(sums.description, "a description");
  ASSERT_EQ(sums.values.size(), 6u);
  EXPECT_EQ(sums.values[0].samples, (std::vector<std::vector<double>>{{1.0, 2.0}, {-0.5, -0.5}}));
  EXPECT_EQ(sums.values[2].samples[0], (std::vector<double>{1.0, 0.0}));
  EXPECT_EQ(sums.values[3].storage, DeqpValue::Storage::Uniform);
  EXPECT_EQ(sums.values[3].samples[0], (std::vector<double>{2.0, 0.0, 0.0, 2.0}));  // mat2(2.0): the diagonal
  EXPECT_TRUE(sums.both.has_value());
  EXPECT_EQ(cases[1].expect, DeqpCase::Expect::CompileFail);
  EXPECT_EQ(cases[2].version, "100 es");
  EXPECT_EQ(cases[2].requirements, std::vector<std::string>{"full_glsl_es_100_support"});
  EXPECT_TRUE(cases[2].vertex.size() == 1 && cases[2].fragment.size() == 1);
  EXPECT_EQ(cases[3].expect, DeqpCase::Expect::LinkFail);
}

// A mistake inside a case fails that case with its line, and the cases
// after it still parse; one outside any case stops the file.
TEST(DeqpFormat, SyntaxErrorsFailTheirCaseWithTheLine) {
  std::vector<DeqpCase> cases;
  std::string error;
  ASSERT_TRUE(conform::parseDeqp("case a\n  values { input float x = [ 1.0 | ]; }\n  both \"\"x\"\"\nend\n"
                                 "case b\nvalues { input vec3 x = vec2(1.0, 2.0); }\nboth \"\"x\"\"\nend\n"
                                 "case c\n  frobnicate { \"end\" }\n  both \"\"\n  end\n  \"\"\nend\n"
                                 "case d\nboth \"\"x\"\"\nend\n",
                                 "f.test", cases, error))
      << error;
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_NE(cases[0].malformed.find("f.test:2: expected a number"), std::string::npos) << cases[0].malformed;
  EXPECT_NE(cases[1].malformed.find("f.test:6: a vec2 value for a vec3"), std::string::npos) << cases[1].malformed;
  EXPECT_NE(cases[2].malformed.find("f.test:10: unknown case item 'frobnicate'"), std::string::npos) << cases[2].malformed;
  EXPECT_EQ(cases[3].name, "d");  // parsing went on past c's end, not the "end" in its strings
  EXPECT_TRUE(cases[3].malformed.empty()) << cases[3].malformed;
  const auto results = conform::runCase(cases[2], *std::make_unique<Context>(1, "scalar"));
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].outcome, CaseResult::Outcome::Fail);
  EXPECT_NE(results[0].reason.find("unknown case item"), std::string::npos) << results[0].reason;
  EXPECT_FALSE(conform::parseDeqp("group g \"G\"\ncase a\nboth \"\"x\"\"\nend\n", "f.test", cases, error));
  EXPECT_NE(error.find("group 'g' has no end"), std::string::npos) << error;
}

// Sources as dEQP normalises them: the first line if empty goes, and the
// first line's indentation (a tab as 4) comes off every line; escapes in
// sources and strings are decoded.
TEST(DeqpFormat, SourcesLoseTheirFirstNewlineAndCommonIndentation) {
  const auto cases = parse("case a\n    desc \"tab\\there\"\n    both \"\"\n        #version 300 es\n"
                           "        void main()\n\t\t{ x\\ny; }\n    \"\"\nend\n");
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_EQ(cases[0].description, "tab\there");
  EXPECT_EQ(*cases[0].both, "#version 300 es\nvoid main()\n{ x\ny; }\n");
}

// Every expectation, output_color, requirements as written, string-named
// values, and the stages lanevm does not run (skipped with the reason).
TEST(DeqpFormat, ReadsEveryExpectationAndItem) {
  const auto cases = parse(R"(
case a
    expect compile_or_link_fail
    output_color vec4
    require extension { "GL_OES_standard_derivatives" | "GL_EXT_x" } in { fragment }
    require limit "GL_MAX_VERTEX_IMAGE_UNIFORMS" > 0
    values { uniform float "s.member" = 1.0; }
    vertex ""x""
    fragment ""y""
end
case b
    expect build_successful
    both ""x""
end
case c
    expect validation_fail
    pipeline_program
        active_stages { vertex, fragment }
        vertex ""x""
        fragment ""y""
    end
end
case d
    vertex ""x""
    geometry ""g""
    fragment ""y""
end
)");
  ASSERT_EQ(cases.size(), 4u);
  using E = DeqpCase::Expect;
  EXPECT_EQ(cases[0].expect, E::CompileOrLinkFail);
  EXPECT_EQ(cases[0].outputColor, "vec4");
  EXPECT_EQ(cases[0].requirements[0], R"(extension { "GL_OES_standard_derivatives" | "GL_EXT_x" } in { fragment })");
  EXPECT_EQ(cases[0].requirements[1], R"(limit "GL_MAX_VERTEX_IMAGE_UNIFORMS" > 0)");
  EXPECT_EQ(cases[0].values[0].name, "s.member");
  EXPECT_EQ(cases[1].expect, E::BuildSuccessful);
  EXPECT_EQ(cases[2].expect, E::ValidationFail);
  EXPECT_NE(cases[2].unsupported.find("pipeline_program"), std::string::npos);
  EXPECT_NE(cases[3].unsupported.find("geometry shaders"), std::string::npos);
  for (const auto& c : cases) EXPECT_TRUE(c.malformed.empty()) << c.name << ": " << c.malformed;
}

// import reads a file beside the importing one, its cases in the importing group.
TEST(DeqpFormat, ImportReadsAFileBesideTheImportingOne) {
  static std::map<std::string, std::string> files;
  files = {{"dir/other.test", "case imported\nboth \"\"x\"\"\nend\n"}, {"dir/self.test", "import \"self.test\"\n"}};
  const conform::FileReader read = [](const std::string& path, std::string& text) {
    const auto it = files.find(path);
    if (it == files.end()) return false;
    text = it->second;
    return true;
  };
  std::vector<DeqpCase> cases;
  std::string error;
  ASSERT_TRUE(conform::parseDeqp("group g \"G\"\n  import \"other.test\"\nend\n", "dir/main.test", cases, error, read))
      << error;
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_EQ(cases[0].name, "g.imported");
  EXPECT_FALSE(conform::parseDeqp("import \"missing.test\"\n", "dir/main.test", cases, error, read));
  EXPECT_NE(error.find("cannot import 'dir/missing.test'"), std::string::npos) << error;
  EXPECT_FALSE(conform::parseDeqp(files["dir/self.test"], "dir/self.test", cases, error, read));
  EXPECT_NE(error.find("imports nest deeper"), std::string::npos) << error;
}

std::vector<CaseResult> runAll(const std::string& text, const char* backend = "scalar") {
  Context context(1, backend);
  std::vector<CaseResult> all;
  for (const auto& c : parse(text))
    for (const auto& r : conform::runCase(c, context)) all.push_back(r);
  return all;
}

TEST(DeqpRunner, RightCasesPassInEveryVariant) {
  const auto results = runAll(kLibrary);
  ASSERT_EQ(results.size(), 6u);  // sums and bad_syntax twice (vertex, fragment), program, mismatch
  for (const auto& r : results) EXPECT_EQ(r.outcome, CaseResult::Outcome::Pass) << r.name << ": " << r.reason;
  EXPECT_EQ(results[0].name, "outer.inner.sums.vertex");
  EXPECT_EQ(results[1].name, "outer.inner.sums.fragment");
}

// The observer sees every program a case builds, by variant (what
// `lanevm conform --dump-bytecode` writes), and none for a case whose
// shaders are expected not to compile.
TEST(DeqpRunner, TheObserverSeesEachProgramByVariant) {
  Context context(1, "scalar");
  std::vector<std::string> seen;
  for (const auto& c : parse(kLibrary))
    conform::runCase(c, context,
                     {[&](const std::string& variant, const Program& program) {
                        seen.push_back(variant + (program.hasStage(LVM_STAGE_FRAGMENT) ? "+frag" : ""));
                        EXPECT_FALSE(program.lvmFile(LVM_STAGE_VERTEX).empty());
                      },
                      {}});
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen[0], "outer.inner.sums.vertex");
  EXPECT_EQ(seen[1], "outer.inner.sums.fragment+frag");
  for (const auto& v : seen) EXPECT_EQ(v.find("bad_syntax"), std::string::npos) << v;
}

// The draw observer sees what each draw was given, as `lanevm run`'s data:
// the vertex stage's attributes and uniforms, and the fragment stage's
// inputs, which are the vertex stage's outputs.
TEST(DeqpRunner, TheDrawObserverSeesEachDrawsData) {
  Context context(1, "scalar");
  std::map<std::string, nlohmann::json> seen;
  conform::CaseObservers observe;
  observe.draw = [&](const std::string& variant, lvm_stage stage, size_t sample, const std::string& data) {
    seen[variant + (stage == LVM_STAGE_VERTEX ? ".vert" : ".frag") + std::to_string(sample)] = nlohmann::json::parse(data);
  };
  conform::runCase(parse(kLibrary).front(), context, observe);
  const nlohmann::json& vertex = seen["outer.inner.sums.vertex.vert1"];
  EXPECT_EQ(vertex["count"], 1);
  EXPECT_EQ(vertex["attributes"]["in0"], nlohmann::json::parse("[[-0.5, -0.5]]"));
  EXPECT_EQ(vertex["attributes"]["a_in1"], nlohmann::json::parse("[[-4.0]]"));
  EXPECT_EQ(vertex["uniforms"]["u_m"], nlohmann::json::parse("[2.0, 0.0, 0.0, 2.0]"));
  ASSERT_TRUE(seen.count("outer.inner.sums.fragment.frag0"));
  const nlohmann::json& fragment = seen["outer.inner.sums.fragment.frag0"];
  EXPECT_EQ(fragment["inputs"]["in0"], nlohmann::json::parse("[[1.0, 2.0]]"));
  EXPECT_EQ(fragment["uniforms"]["ref_out0"], nlohmann::json::parse("[9.0]"));
}

// A case without a `version` line takes its sources' #version, as dEQP
// reads it: this ES 3.00 pair writes dEQP_FragColor, not gl_FragColor.
TEST(DeqpRunner, TheVersionComesFromTheSourcesWithoutAVersionLine) {
  const char* library = R"(
case es3_pipeline
    values { output float out0 = 2.0; }
    vertex ""
        #version 300 es
        ${VERTEX_DECLARATIONS}
        out mediump float v;
        void main() { v = 2.0; ${VERTEX_OUTPUT} }
    ""
    fragment ""
        #version 300 es
        precision mediump float;
        ${FRAGMENT_DECLARATIONS}
        in mediump float v;
        void main() { out0 = v; ${FRAGMENT_OUTPUT} }
    ""
end
case es3_own_colour
    vertex ""
        #version 300 es
        in highp vec4 dEQP_Position;
        void main() { gl_Position = dEQP_Position; }
    ""
    fragment ""
          #  version   300 es
        layout(location = 0) out mediump vec4 dEQP_FragColor;
        void main() { dEQP_FragColor = vec4(1.0); }
    ""
end
case stated
    version 100
    both ""
        precision mediump float;
        ${DECLARATIONS}
        void main() { ${OUTPUT} }
    ""
end
)";
  const auto cases = parse(library);
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases[0].version, "300 es");
  EXPECT_EQ(cases[1].version, "300 es");
  EXPECT_EQ(cases[2].version, "100");
  const auto results = runAll(library);
  ASSERT_EQ(results.size(), 4u);
  for (const auto& r : results) EXPECT_EQ(r.outcome, CaseResult::Outcome::Pass) << r.name << ": " << r.reason;
}

TEST(DeqpRunner, WrongResultsAndWrongExpectationsFail) {
  const auto results = runAll(R"(
case wrong_value
    values { input float in0 = [ 1.0 | 2.0 ]; output float out0 = [ 2.0 | 9.0 ]; }
    both ""
        precision mediump float;
        ${DECLARATIONS}
        void main() { out0 = in0 * 2.0; ${OUTPUT} }
    ""
end
case compiles_after_all
    expect compile_fail
    both ""
        precision mediump float;
        ${DECLARATIONS}
        void main() { ${OUTPUT} }
    ""
end
)");
  ASSERT_EQ(results.size(), 4u);
  for (const auto& r : results) EXPECT_EQ(r.outcome, CaseResult::Outcome::Fail) << r.name;
  EXPECT_NE(results[0].reason.find("sample 1: out0 is (4.000000), expected (9.000000)"), std::string::npos)
      << results[0].reason;
  EXPECT_NE(results[2].reason.find("expected compilation to fail"), std::string::npos) << results[2].reason;
}

TEST(DeqpRunner, ValuesTheRunnerCannotUseSkipTheCaseNotTheFile) {
  const auto results = runAll(R"(
case arrays
    values { uniform float u_a[2] = [ 1.0 | 2.0 ]; output float out0 = 1.0; }
    both ""x""
end
case samplers
    values { uniform sampler2D s = 0; }
    both ""x""
end
case fine
    values { output float out0 = 1.0; }
    both ""
        precision mediump float;
        ${DECLARATIONS}
        void main() { out0 = 1.0; ${OUTPUT} }
    ""
end
)");
  ASSERT_EQ(results.size(), 6u);
  EXPECT_EQ(results[0].outcome, CaseResult::Outcome::Skip);
  EXPECT_NE(results[0].reason.find("array values ('u_a[...]')"), std::string::npos) << results[0].reason;
  EXPECT_EQ(results[2].outcome, CaseResult::Outcome::Skip);
  EXPECT_NE(results[2].reason.find("type 'sampler2D'"), std::string::npos) << results[2].reason;
  EXPECT_EQ(results[4].outcome, CaseResult::Outcome::Pass) << results[4].reason;
}

TEST(DeqpRunner, UnmetRequirementsSkipWithTheReason) {
  const auto results = runAll("case a\nrequire exactly_one_draw_buffer\nvertex \"\"void main() {}\"\"\n"
                              "fragment \"\"void main() { gl_FragColor = vec4(1.0); }\"\"\nend\n");
  ASSERT_EQ(results.size(), 1u);
  EXPECT_EQ(results[0].outcome, CaseResult::Outcome::Skip);
  EXPECT_EQ(results[0].reason, "lanevm has 4 draw buffers");
}

}  // namespace
}  // namespace lanevm::test
