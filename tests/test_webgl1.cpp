// The WebGL 1.0 profile (compiler/WebGl1Profile.h): each rule accepts what
// WebGL accepts and refuses the rest at its line and column, through the
// compiler and through the API's LVM_PROGRAM_WEBGL1.
#include <lanevm/lanevm.hpp>

#include "TestUtil.h"

namespace lanevm::test {
namespace {

compiler::CompiledShader webgl(const std::string& source, Stage stage = Stage::Vertex) {
  compiler::CompileOptions options;
  options.stage = stage;
  options.profile = compiler::Profile::WebGl1;
  options.fileName = "test.glsl";
  return compiler::compileGlsl(source, options);
}

const std::string kMain = "void main() { gl_Position = vec4(0.0); }\n";

TEST(WebGl1, OnlyGlslEs100) {
  EXPECT_TRUE(compiles(webgl(kMain)));
  EXPECT_TRUE(compiles(webgl("#version 100\n" + kMain)));
  EXPECT_TRUE(failsAt(webgl("#version 300 es\n" + kMain), 1, 10, "only GLSL ES 1.00"));
  EXPECT_TRUE(compiles(compile("#version 300 es\n" + kMain))) << "the ES profile takes it";
}

TEST(WebGl1, ReservedIdentifiers) {
  EXPECT_TRUE(failsAt(webgl("attribute vec4 webgl_a;\n" + kMain), 1, 16, "reserved"));
  EXPECT_TRUE(failsAt(webgl("#define _webgl_x 1.0\n" + kMain), 1, 9, "reserved"));
  EXPECT_TRUE(compiles(webgl("attribute vec4 my_webgl_a;\n" + kMain)));
  EXPECT_TRUE(compiles(compile("attribute vec4 webgl_a;\n" + kMain)));
}

TEST(WebGl1, IdentifiersOf256CharactersAtMost) {
  const std::string ok(256, 'a'), tooLong(257, 'b');
  EXPECT_TRUE(compiles(webgl("uniform float " + ok + ";\n" + kMain)));
  EXPECT_TRUE(failsAt(webgl("uniform float " + tooLong + ";\n" + kMain), 1, 15, "at most 256"));
  EXPECT_TRUE(failsAt(webgl("#define " + tooLong + " 1\n" + kMain), 1, 9, "at most 256"));
}

TEST(WebGl1, StructsNestFourDeep) {
  const std::string four = "struct A { float x; };\nstruct B { A a; };\nstruct C { B b; };\nstruct D { C c; };\n";
  EXPECT_TRUE(compiles(webgl(four + "uniform D d;\nvoid main() { gl_Position = vec4(d.c.b.a.x); }\n")));
  EXPECT_TRUE(failsAt(webgl(four + "struct E { D d; };\nuniform E e;\nvoid main() { gl_Position = vec4(e.d.c.b.a.x); }\n"),
                      7, 0, "nested 5 deep"));  // at the first use, by line
}

TEST(WebGl1, OnlyWebGlExtensions) {
  EXPECT_TRUE(compiles(webgl("#extension GL_OES_standard_derivatives : enable\nprecision mediump float;\n"
                             "varying vec2 v;\nvoid main() { gl_FragColor = vec4(fwidth(v), 0.0, 1.0); }\n",
                             Stage::Fragment)));
  EXPECT_TRUE(failsAt(webgl("#extension GL_OES_texture_3D : require\n" + kMain), 1, 12, "not a WebGL extension"));
  const auto warned = webgl("#extension GL_OES_texture_3D : enable\n" + kMain);
  EXPECT_TRUE(compiles(warned));
  bool warning = false;
  for (const auto& d : warned.diagnostics) warning = warning || d.message.find("not a WebGL extension") != std::string::npos;
  EXPECT_TRUE(warning);
}

TEST(WebGl1, LineContinuation) {
  const std::string source = "#define ADD(a, b) \\\n  ((a) + (b))\nvoid main() { gl_Position = vec4(ADD(1.0, 2.0)); }\n";
  EXPECT_TRUE(compiles(webgl(source)));
  EXPECT_FALSE(compiles(compile(source))) << "GLSL ES 1.00 has no line continuation";
}

TEST(WebGl1, AlwaysStrict) {
  const std::string loop = "void main() { float s = 0.0; int i = 0; while (i < 3) { s += 1.0; i++; } gl_Position = vec4(s); }\n";
  EXPECT_TRUE(compiles(compile(loop, Stage::Vertex, compiler::Mode::Relaxed)));
  compiler::CompileOptions options;
  options.profile = compiler::Profile::WebGl1;
  options.mode = compiler::Mode::Relaxed;
  EXPECT_FALSE(compiles(compiler::compileGlsl(loop, options)));
}

bool warns(const compiler::CompiledShader& shader, const std::string& text, int line) {
  for (const auto& d : shader.diagnostics)
    if (d.severity == compiler::Diagnostic::Severity::Warning && d.line == line && d.message.find(text) != std::string::npos)
      return true;
  return false;
}

// GLSL ES 1.00 §4.3 asks a global's initializer to be a constant
// expression; WebGL implementations accept another global's value with a
// warning, and so does the profile. The ES profile keeps the rule.
TEST(WebGl1, NonConstantGlobalInitializersCompileWithAWarning) {
  const std::string source = "uniform float u;\nfloat c = 1.5;\nfloat f = c * 2.0;\nfloat g = u + f;\n"
                             "void main() { gl_Position = vec4(f, g, 0.0, 1.0); }\n";
  const auto shader = webgl(source);
  ASSERT_TRUE(compiles(shader));
  EXPECT_TRUE(warns(shader, "WebGL 1.0: a global initialised by a non-constant expression", 3));
  EXPECT_FALSE(compiles(compile(source)));
  Context context(1, "scalar");
  Program program(context, Shader::glsl(source), Shader(), LVM_MODE_AUTO, LVM_PROGRAM_WEBGL1);
  State state(program);
  state.set("u", {0.25});
  float position[4];
  state.output(LVM_STAGE_VERTEX, "gl_Position", position, 0, sizeof position);
  state.draw(LVM_STAGE_VERTEX, 0, 1);
  EXPECT_EQ(position[0], 3.0f);
  EXPECT_EQ(position[1], 3.25f);
}

// GLSL ES 3.00 §3.8 reads the reservation of names with "__" as no error
// by itself, and WebGL's conformance tests ask the same of 1.00 shaders.
// (glslang takes them under GL_EXT_spirv_intrinsics, which would also let a
// shader declare gl_ names and write spirv_ keywords: both stay refused.)
TEST(WebGl1, IdentifiersWithTwoUnderscores) {
  EXPECT_TRUE(compiles(webgl("attribute vec4 a__position;\nfloat twice__(float x) { return 2.0 * x; }\n"
                             "void main() { float b__ = twice__(1.0); gl_Position = a__position * b__; }\n")));
  EXPECT_FALSE(compiles(compile("float a__b = 1.0;\n" + kMain))) << "GLSL ES 1.00 refuses them";
  EXPECT_TRUE(failsAt(webgl("float a__b = 1.0;\nfloat gl_x = 2.0;\n" + kMain), 2, 7, "names beginning with gl_ are reserved"));
  EXPECT_TRUE(failsAt(webgl("float a__b = 1.0;\nfloat spirv_type = 2.0;\n" + kMain), 2, 7, "'spirv_type' is reserved"));
  EXPECT_TRUE(compiles(webgl("float a__b = 1.0;\ninvariant gl_Position;\n"
                             "void main() { if (a__b > 0.0) gl_Position = vec4(a__b); else gl_Position = vec4(0.0); }\n")));
  // An extension WebGL lacks is never turned on, whatever the shader asks.
  EXPECT_TRUE(failsAt(webgl("#extension GL_EXT_spirv_intrinsics : enable\nfloat gl_x = 2.0;\n" + kMain), 2, 7,
                      "identifiers starting with \"gl_\" are reserved"));
}

// The sequence operator on constant expressions is a constant expression in
// GLSL ES 1.00 (§4.3.3), so it may size an array, in either stage.
TEST(WebGl1, ConstantSequenceAsAnArraySize) {
  EXPECT_TRUE(compiles(webgl("void main() { float a[(2, 3)]; a[2] = 1.0; gl_Position = vec4(a[2]); }\n")));
  EXPECT_TRUE(compiles(webgl("precision mediump float;\nvoid main() { float a[(2, 3)]; a[2] = 1.0; gl_FragColor = vec4(a[2]); }\n",
                             Stage::Fragment)));
}

TEST(WebGl1, ThroughTheApi) {
  Context context(1, "scalar");
  const std::string vs = "attribute vec4 webgl_a;\nvoid main() { gl_Position = webgl_a; }\n";
  EXPECT_NO_THROW(Program(context, Shader::glsl(vs)));
  try {
    Program program(context, Shader::glsl(vs), Shader(), LVM_MODE_AUTO, LVM_PROGRAM_WEBGL1);
    ADD_FAILURE() << "a reserved identifier compiled";
  } catch (const Error& e) {
    EXPECT_EQ(e.status(), LVM_ERROR_COMPILE);
    EXPECT_NE(std::string(e.what()).find("Reserved Identifiers"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace lanevm::test
