// The GLSL front end: every version and stage lanevm accepts reaches valid
// SPIR-V, precision rules hold, and the seed's shaders all compile.
#include "TestUtil.h"

#include "compiler/spirv/SpirvEmitter.h"

namespace lanevm::test {
namespace {

using compiler::Mode;

TEST(FrontEnd, EverySeedShaderCompilesToValidSpirv) {
  for (const char* name : kSeedShaders) {
    SCOPED_TRACE(name);
    Stage stage;
    ASSERT_TRUE(compiler::stageFromFileName(name, stage));
    const std::string source = readSample(name);
    ASSERT_FALSE(source.empty());
    for (bool optimize : {true, false}) {
      compiler::CompileOptions options;
      options.stage = stage;
      options.optimize = optimize;
      const auto shader = compiler::compileGlsl(source, options);
      ASSERT_TRUE(compiles(shader));
      EXPECT_EQ(compiler::validateSpirv(shader.spirv), "");
      EXPECT_EQ(shader.spirv[0], 0x07230203u);  // the SPIR-V magic number
    }
  }
}

TEST(FrontEnd, OptimisationInlinesAndCanBeSwitchedOff) {
  const std::string source = readSample("spot_light.vert");
  compiler::CompileOptions options;
  const auto optimised = compiler::compileGlsl(source, options);
  options.optimize = false;
  const auto plain = compiler::compileGlsl(source, options);
  ASSERT_TRUE(compiles(optimised));
  ASSERT_TRUE(compiles(plain));
  // spot_light_color() is a function of its own before optimisation and
  // inlined into main after it.
  auto functions = [](const std::string& text) {
    size_t n = 0;
    for (size_t p = text.find("OpFunction "); p != std::string::npos; p = text.find("OpFunction ", p + 1)) ++n;
    return n;
  };
  EXPECT_EQ(functions(compiler::disassembleSpirv(plain.spirv)), 2u);
  EXPECT_EQ(functions(compiler::disassembleSpirv(optimised.spirv)), 1u);
}

// Whether the optimised SPIR-V of `source` still has a loop.
bool keepsALoop(const std::string& source) {
  const auto shader = compile(source);
  EXPECT_TRUE(compiles(shader));
  return compiler::disassembleSpirv(shader.spirv).find("OpLoopMerge") != std::string::npos;
}

std::string sumLoop(int trips) {
  return "uniform vec4 u[4];\nvoid main() {\n  vec4 s = vec4(0.0);\n  for (int i = 0; i < " +
         std::to_string(trips) + "; i++) s += u[0] * float(i);\n  gl_Position = s;\n}\n";
}

TEST(FrontEnd, ConstantTripLoopsAreUnrolled) {
  EXPECT_FALSE(keepsALoop(sumLoop(4)));
  EXPECT_FALSE(keepsALoop(readSample("fixed_function.vert")));  // its 8-light loop
}

TEST(FrontEnd, LongLoopsStayLoops) {
  // 20,000 copies of the body would be worse than the loop.
  EXPECT_TRUE(keepsALoop(sumLoop(20000)));
}

TEST(FrontEnd, AcceptsEveryVersion) {
  const std::string es100body = "attribute vec4 p;\nvoid main() { gl_Position = p; }\n";
  const std::string inOutBody = "in vec4 p;\nvoid main() { gl_Position = p; }\n";
  EXPECT_TRUE(compiles(compile(es100body)));
  EXPECT_TRUE(compiles(compile("#version 100\n" + es100body)));
  EXPECT_TRUE(compiles(compile("#version 300 es\n" + inOutBody)));
  for (int v : {110, 120}) EXPECT_TRUE(compiles(compile("#version " + std::to_string(v) + "\n" + es100body))) << v;
  for (int v : {130, 140, 150, 330, 400, 410, 420, 430, 440, 450})
    EXPECT_TRUE(compiles(compile("#version " + std::to_string(v) + "\n" + inOutBody))) << v;
}

TEST(FrontEnd, ReflectionRecordsTheVersion) {
  auto shader = compile("#version 300 es\nin vec4 p;\nvoid main() { gl_Position = p; }\n");
  ASSERT_TRUE(compiles(shader));
  EXPECT_EQ(shader.reflection.glslVersion, 300);
  EXPECT_TRUE(shader.reflection.es);
  shader = compile("#version 330\nin vec4 p;\nvoid main() { gl_Position = p; }\n");
  ASSERT_TRUE(compiles(shader));
  EXPECT_EQ(shader.reflection.glslVersion, 330);
  EXPECT_FALSE(shader.reflection.es);
}

TEST(FrontEnd, FragmentShaderNeedsADefaultFloatPrecision) {
  const std::string body = "varying vec4 v;\nvoid main() { gl_FragColor = v; }\n";
  const auto missing = compile(body, Stage::Fragment);
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(compiler::format(missing.diagnostics).find("test.glsl:1:"), std::string::npos)
      << compiler::format(missing.diagnostics);
  EXPECT_TRUE(compiles(compile("precision mediump float;\n" + body, Stage::Fragment)));
  // A qualifier on the declaration itself is enough.
  EXPECT_TRUE(compiles(compile("varying lowp vec4 v;\nvoid main() { gl_FragColor = v; }\n", Stage::Fragment)));
}

TEST(FrontEnd, VertexShadersDefaultToHighp) {
  const auto shader = compile("attribute vec4 p;\nattribute mediump vec4 c;\nvarying lowp vec4 v;\n"
                              "void main() { v = c; gl_Position = p; }\n");
  ASSERT_TRUE(compiles(shader));
  EXPECT_EQ(shader.reflection.attributes[0].precision, Precision::High);
  EXPECT_EQ(shader.reflection.attributes[1].precision, Precision::Medium);
  EXPECT_EQ(shader.reflection.varyingsOut[0].precision, Precision::Low);
}

TEST(FrontEnd, WrongStageIsAnError) {
  // gl_FragColor does not exist in a vertex shader.
  const auto shader = compile("void main() {\n  gl_FragColor = vec4(1.0);\n}\n");
  EXPECT_TRUE(failsAt(shader, 2, 3, "gl_FragColor"));
}

TEST(FrontEnd, SyntaxErrorsHaveLineAndColumn) {
  EXPECT_TRUE(failsAt(compile("void main() {\n  gl_Position = vec4(0.0) +;\n}\n"), 2, 28, "syntax error"));
  EXPECT_TRUE(failsAt(compile("void main() {\n  gl_Position = undeclared;\n}\n"), 2, 17, "undeclared"));
}

TEST(FrontEnd, StageFromFileName) {
  Stage stage;
  EXPECT_TRUE(compiler::stageFromFileName("a/b.vert", stage));
  EXPECT_EQ(stage, Stage::Vertex);
  EXPECT_TRUE(compiler::stageFromFileName("x.frag", stage));
  EXPECT_EQ(stage, Stage::Fragment);
  EXPECT_FALSE(compiler::stageFromFileName("x.glsl", stage));
}

}  // namespace
}  // namespace lanevm::test
