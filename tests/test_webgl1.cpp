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
