// GLSL ES 1.00 Appendix A, enforced in strict mode (the default for ES 1.00):
// each rule accepts its legal form and rejects the illegal one at its line
// and column.
#include <lanevm/lanevm.hpp>

#include "ShaderRun.h"
#include "TestUtil.h"

namespace lanevm::test {
namespace {

using compiler::Mode;

std::string vertexMain(const std::string& globals, const std::string& body) {
  return globals + "void main() {\n" + body + "  gl_Position = vec4(0.0);\n}\n";
}

TEST(AppendixA, ForLoopWithConstantBoundsIsLegal) {
  EXPECT_TRUE(compiles(compile(vertexMain("", "  for (int i = 0; i < 4; i++) {}\n"))));
  EXPECT_TRUE(compiles(compile(vertexMain("", "  for (float f = 0.0; f <= 2.0; f += 0.5) {}\n"))));
  EXPECT_TRUE(compiles(compile(vertexMain("const int N = 3;\n", "  for (int i = N; i != 0; i -= 1) {}\n"))));
  EXPECT_TRUE(compiles(compile(vertexMain("", "  for (int i = 8; i >= 0; i--) {}\n"))));
}

TEST(AppendixA, ConditionMustCompareTheIndexWithAConstant) {
  const auto shader = compile(vertexMain("uniform int n;\n", "  for (int i = 0; i < n; i++) {}\n"));
  EXPECT_TRUE(failsAt(shader, 3, 3, "inductive-loop condition"));
  EXPECT_TRUE(failsAt(compile(vertexMain("", "  for (int i = 0; 4 > i; i++) {}\n")), 2, 3,
                      "inductive-loop condition"));
}

TEST(AppendixA, InitMustDeclareOneIndexWithAConstant) {
  EXPECT_TRUE(failsAt(compile(vertexMain("uniform int u;\n", "  for (int i = u; i < 4; i++) {}\n")), 3, 3,
                      "init-declaration"));
  EXPECT_TRUE(failsAt(compile(vertexMain("", "  int i;\n  for (i = 0; i < 4; i++) {}\n")), 3, 3,
                      "init-declaration"));
  EXPECT_TRUE(failsAt(compile(vertexMain("", "  for (int i = 0, j = 0; i < 4; i++) {}\n")), 2, 3,
                      "init-declaration"));
}

TEST(AppendixA, UpdateMustStepByAConstant) {
  EXPECT_TRUE(failsAt(compile(vertexMain("", "  for (int i = 1; i < 64; i *= 2) {}\n")), 2, 3,
                      "inductive-loop termination"));
  EXPECT_TRUE(failsAt(compile(vertexMain("uniform int s;\n", "  for (int i = 0; i < 64; i += s) {}\n")), 3, 3,
                      "inductive-loop termination"));
}

// Appendix A lists the postfix forms only; ANGLE, and so every WebGL
// browser, accepts the prefix ones too, and so does lanevm. The loop runs
// as its postfix form would.
TEST(AppendixA, PrefixUpdatesAreAcceptedAsAngleDoes) {
  EXPECT_TRUE(compiles(compile(vertexMain("", "  for (int i = 8; i >= 0; --i) {}\n"))));
  EXPECT_TRUE(compiles(compile(vertexMain("uniform vec4 u[4];\n",
                                          "  vec4 s = vec4(0.0);\n  for (int i = 0; i < 4; ++ i) { s += u[i]; }\n"))));
  ShaderRun run(vertexMain("attribute float a;\nvarying float v;\n",
                           "  float s = 0.0;\n  for (int i = 0; i < 5; ++i) { s += a * float(i); }\n  v = s;\n"), 2);
  run.input("a", {{1.0}, {2.0}});
  ASSERT_TRUE(run.run()) << run.error();
  EXPECT_EQ(run.f("v", 0), 10.0f);
  EXPECT_EQ(run.f("v", 1), 20.0f);
  // The index written in the body is still refused, and in a prefix form's place too.
  EXPECT_TRUE(failsAt(compile(vertexMain("", "  for (int i = 0; i < 4; ++i) {\n      ++i;\n  }\n")), 3, 7,
                      "inductive loop index modified"));
}

TEST(AppendixA, Es100RulesGlslangMisses) {
  const auto invariant = compile("precision mediump float;\ninvariant gl_FrontFacing;\nvoid main() { gl_FragColor = vec4(1.0); }\n",
                                 Stage::Fragment);
  EXPECT_TRUE(failsAt(invariant, 2, 1, "cannot be declared invariant"));
  EXPECT_TRUE(compiles(compile("invariant gl_Position;\nvoid main() { gl_Position = vec4(0.0); }\n")));
  const auto selection = compile(vertexMain("uniform bool b;\n",
                                            "  float x[2];\n  float y[2];\n  float z = (b ? x : y)[0];\n"));
  EXPECT_TRUE(failsAt(selection, 5, 16, "cannot select arrays"));  // at the ?
  const auto escaping = compile("float f(struct S { float x; } s) { return s.x; }\nS g;\n"
                                "void main() { gl_Position = vec4(g.x); }\n");
  EXPECT_TRUE(failsAt(escaping, 2, 1, "parameter list belongs to that function's scope"));
  EXPECT_TRUE(compiles(compile("float f(struct S { float x; } s) { S t = s; return t.x; }\n"
                               "void main() { gl_Position = vec4(0.0); }\n")));
  // The sequence operator on constant expressions is one in ES 1.00 (§4.3.3).
  ShaderRun sequence("const float a = 2.0;\nconst vec2 c = (vec2(0.0), a * vec2(1.0, 3.0));\n"
                     "const float d = ((1.0, 2.0), (a, 4.0));\nvarying vec3 v;\n"
                     "void main() { v = vec3(c, d); gl_Position = vec4(0.0); }\n",
                     1);
  ASSERT_TRUE(sequence.run()) << sequence.error();
  EXPECT_EQ(sequence.f("v", 0, 0), 2.0f);
  EXPECT_EQ(sequence.f("v", 0, 1), 6.0f);
  EXPECT_EQ(sequence.f("v", 0, 2), 4.0f);
  // As an array's size too, in either stage.
  for (const Stage stage : {Stage::Vertex, Stage::Fragment}) {
    const std::string body = "float a[(2, 3)];\n  a[2] = 1.5;\n  float b[(1, 2)];\n  b[1] = a[2];\n";
    EXPECT_TRUE(compiles(compile(stage == Stage::Vertex
                                     ? vertexMain("", "  " + body)
                                     : "precision mediump float;\nvoid main() {\n  " + body + "  gl_FragColor = vec4(a[2]);\n}\n",
                                 stage)))
        << int(stage);
  }
  // A function's body is a scope nested in its parameters' in ES 1.00
  // (§4.2.2; dEQP GLES2's scoping.valid.local_variable_hides_function_parameter),
  // and one scope with them in ES 3.00 (§4.2.2; dEQP GLES3's
  // scoping.invalid.local_variable_hides_function_parameter).
  const std::string hides = "int f(int k) { int k = 5; return k; }\n";
  ShaderRun shadowed(hides + "attribute float a;\nvarying float v;\nvoid main() { v = float(f(1)); gl_Position = vec4(a); }\n", 1);
  ASSERT_TRUE(shadowed.run()) << shadowed.error();
  EXPECT_EQ(shadowed.f("v", 0), 5.0f);
  EXPECT_TRUE(failsAt(compile("#version 300 es\n" + hides + "void main() { gl_Position = vec4(f(1)); }\n"), 2, 11,
                      "'k' : redefinition"));
  // Not when an operand is not constant.
  EXPECT_TRUE(failsAt(compile("uniform float u;\nconst float c = (u, 1.0);\nvoid main() { gl_Position = vec4(c); }\n"), 2,
                      15, "must be constant"));
  // Both are legal in ES 3.00.
  EXPECT_TRUE(compiles(compile("#version 300 es\nuniform bool b;\nvoid main() {\n  float x[2] = float[2](1.0, 2.0);\n"
                               "  float y[2] = float[2](3.0, 4.0);\n  gl_Position = vec4((b ? x : y)[0]);\n}\n")));
}

TEST(AppendixA, IndexMustNotBeWrittenInTheBody) {
  const auto shader = compile(vertexMain("", "  for (int i = 0; i < 4; i++) {\n    i = 2;\n  }\n"));
  EXPECT_TRUE(failsAt(shader, 3, 5, "inductive loop index modified"));
  EXPECT_TRUE(failsAt(compile(vertexMain("", "  for (int i = 0; i < 4; i++) {\n      ++i;\n  }\n")), 3, 7,
                      "inductive loop index modified"));
}

TEST(AppendixA, IndexPassesToFunctionsOnlyAsIn) {
  EXPECT_TRUE(compiles(compile(vertexMain("float f(in int x) { return float(x); }\n",
                                          "  float s = 0.0;\n  for (int i = 0; i < 4; i++) { s += f(i); }\n"))));
  const std::string outFn = "void g(out int x) { x = 1; }\n";
  EXPECT_TRUE(failsAt(compile(vertexMain(outFn, "  for (int i = 0; i < 4; i++) {\n    g(i);\n  }\n")), 4, 7,
                      "inductive loop index modified"));
  const std::string inoutFn = "void g(inout int x) { x += 1; }\n";
  EXPECT_TRUE(failsAt(compile(vertexMain(inoutFn, "  for (int i = 0; i < 4; i++) {\n    g(i);\n  }\n")), 4, 7,
                      "inductive loop index modified"));
}

TEST(AppendixA, WhileAndDoWhileOnlyInRelaxedMode) {
  const std::string whileLoop = vertexMain("", "  int i = 0;\n  while (i < 3) { i++; }\n");
  EXPECT_TRUE(failsAt(compile(whileLoop), 3, 3, "while loops not available"));
  EXPECT_TRUE(compiles(compile(whileLoop, Stage::Vertex, Mode::Relaxed)));

  const std::string doWhile = vertexMain("", "  int i = 0;\n  do { i++; } while (i < 3);\n");
  EXPECT_TRUE(failsAt(compile(doWhile), 3, 3, "do-while loops not available"));
  EXPECT_TRUE(compiles(compile(doWhile, Stage::Vertex, Mode::Relaxed)));

  const std::string general = vertexMain("uniform int n;\n", "  for (int i = 0; i < n; i++) {}\n");
  EXPECT_TRUE(compiles(compile(general, Stage::Vertex, Mode::Relaxed)));
}

TEST(AppendixA, StrictIsTheDefaultOnlyForEs100) {
  const std::string es300 = "#version 300 es\nvoid main() {\n  int i = 0;\n  while (i < 3) { i++; }\n"
                            "  gl_Position = vec4(0.0);\n}\n";
  EXPECT_TRUE(compiles(compile(es300)));
  EXPECT_TRUE(failsAt(compile(es300, Stage::Vertex, Mode::Strict), 4, 3, "while loops"));
  const std::string es100 = "#version 100\n" + vertexMain("", "  int i = 0;\n  while (i < 3) { i++; }\n");
  EXPECT_TRUE(failsAt(compile(es100), 4, 3, "while loops"));
}

TEST(AppendixA, SamplersOnlyByConstantIndexExpressions) {
  const std::string samplers = "uniform sampler2D s[2];\nuniform int k;\n";
  // A literal, a const variable and a loop index are constant-index expressions.
  EXPECT_TRUE(compiles(compile(vertexMain(samplers, "  vec4 c = texture2DLod(s[1], vec2(0.0), 0.0);\n"))));
  EXPECT_TRUE(compiles(compile(vertexMain(samplers + "const int one = 1;\n",
                                          "  vec4 c = texture2DLod(s[one], vec2(0.0), 0.0);\n"))));
  EXPECT_TRUE(compiles(compile(vertexMain(
      samplers, "  vec4 c = vec4(0.0);\n  for (int i = 0; i < 2; i++) c += texture2DLod(s[i], vec2(0.0), 0.0);\n"))));
  EXPECT_TRUE(failsAt(compile(vertexMain(samplers, "  vec4 c = texture2DLod(s[k], vec2(0.0), 0.0);\n")), 4, 27,
                      "Non-constant-index-expression"));
}

// A loop index is a constant-index expression even where the loop does not
// unroll (a data-dependent break): lanevm samples each slot of the array
// and the index selects, instead of refusing an implementation limit.
TEST(AppendixA, SamplerArraysByTheIndexOfALoopThatDoesNotUnroll) {
  Context context(1, "scalar");
  const char* vs = "attribute vec4 a;\nvarying float v_limit;\nvoid main() { v_limit = a.x; gl_Position = a; }\n";
  const char* fs = "precision mediump float;\nuniform sampler2D uni[3];\nvarying float v_limit;\nvoid main() {\n"
                   "  vec4 c = vec4(0.0);\n  for (int i = 1; i < 4; i++) {\n    if (float(i) > v_limit) break;\n"
                   "    c += texture2D(uni[i - 1], vec2(0.5));\n  }\n  gl_FragColor = c;\n}\n";
  const Program program(context, Shader::glsl(vs), Shader::glsl(fs));
  State state(program);
  std::vector<Texture> textures;
  for (int t = 0; t < 3; ++t) {
    const uint8_t texel[4] = {uint8_t(10 << t), 0, 0, 255};  // 10, 20, 40
    Texture& tex = textures.emplace_back(context, LVM_TEXTURE_2D);
    tex.image(LVM_FACE_2D, 0, LVM_RGBA8, 1, 1, texel, 4);
    tex.parameter(LVM_TEXTURE_MIN_FILTER, LVM_NEAREST);
    state.set(("uni[" + std::to_string(t) + "]").c_str(), {double(t)});
    state.bindTexture(uint32_t(t), tex);
  }
  const float limits[4] = {0, 1, 2, 3};
  float color[4][4] = {};
  state.input(LVM_STAGE_FRAGMENT, "v_limit", limits, sizeof limits, {1});
  state.output(LVM_STAGE_FRAGMENT, "gl_FragColor", color, 0, sizeof color);
  state.draw(LVM_STAGE_FRAGMENT, 0, 4);
  const float sums[4] = {0, 10, 30, 70};
  for (int f = 0; f < 4; ++f) EXPECT_NEAR(color[f][0] * 255, sums[f], 0.01) << "the loop ran " << f << " times";
}

TEST(AppendixA, AttributesOnlyByConstantIndexExpressions) {
  const std::string attrs = "attribute mat4 m;\nattribute vec4 v;\nuniform int k;\n";
  EXPECT_TRUE(compiles(compile(vertexMain(attrs, "  vec4 c = m[2] + vec4(v[3]);\n"))));
  EXPECT_TRUE(compiles(compile(vertexMain(attrs, "  vec4 c = vec4(0.0);\n  for (int i = 0; i < 4; i++) c += m[i];\n"))));
  // A matrix column and a vector component alike.
  EXPECT_TRUE(failsAt(compile(vertexMain(attrs, "  vec4 c = m[k];\n")), 5, 14, "Non-constant-index-expression"));
  EXPECT_TRUE(failsAt(compile(vertexMain(attrs, "  float c = v[k];\n")), 5, 15, "Non-constant-index-expression"));
}

TEST(AppendixA, UniformsMayBeIndexedDynamically) {
  const std::string uniforms = "uniform vec4 palette[8];\nuniform mat4 m;\nuniform int k;\nattribute float a;\n";
  EXPECT_TRUE(compiles(compile(vertexMain(uniforms, "  vec4 c = palette[k] + palette[int(a)] + m[k];\n"))));
}

TEST(AppendixA, TextureEnableExampleInBothForms) {
  EXPECT_TRUE(compiles(compile(readSample("texture_enable.vert"))));
  EXPECT_TRUE(compiles(compile(readSample("texture_enable_const.vert"))));
  // The second form's point: a const int is a constant-index expression, a
  // plain int variable is not, for the attribute-like rule it would break.
  const std::string withVariable = "uniform sampler2D tex[2];\nvoid main() {\n  int c_zero = 0;\n"
                                   "  gl_Position = texture2DLod(tex[c_zero], vec2(0.0), 0.0);\n}\n";
  EXPECT_TRUE(failsAt(compile(withVariable), 4, 34, "Non-constant-index-expression"));
}

}  // namespace
}  // namespace lanevm::test
