// Resource limits: the built-in constants carry the configured values, and a
// shader over a limit fails with the limit's name, the count and the maximum.
#include "TestUtil.h"

namespace lanevm::test {
namespace {

TEST(Limits, DefaultsAreAtLeastTheEs2Minimums) {
  compiler::Limits limits;
  EXPECT_EQ(limits.validate(), "");
  EXPECT_GE(limits.maxVertexAttribs, 8);
  EXPECT_GE(limits.maxVertexUniformVectors, 128);
  EXPECT_GE(limits.maxVaryingVectors, 8);
  EXPECT_GE(limits.maxCombinedTextureImageUnits, 8);
  EXPECT_GE(limits.maxTextureImageUnits, 8);
  EXPECT_GE(limits.maxFragmentUniformVectors, 16);
}

TEST(Limits, BelowTheEs2MinimumIsRejected) {
  compiler::Limits limits;
  limits.maxVertexUniformVectors = 127;
  EXPECT_NE(limits.validate().find("gl_MaxVertexUniformVectors is 127"), std::string::npos);
  const auto shader = compile("void main() { gl_Position = vec4(0.0); }", Stage::Vertex,
                              compiler::Mode::Auto, limits);
  ASSERT_FALSE(shader.ok());
  EXPECT_NE(compiler::format(shader.diagnostics).find("invalid limits"), std::string::npos);
}

TEST(Limits, BuiltInConstantsHaveTheConfiguredValues) {
  compiler::Limits limits;
  limits.maxVertexAttribs = 11;
  limits.maxVertexUniformVectors = 200;
  limits.maxVaryingVectors = 9;
  limits.maxVertexTextureImageUnits = 3;
  limits.maxCombinedTextureImageUnits = 12;
  const auto shader = compile(
      "uniform vec4 a[gl_MaxVertexAttribs];\n"
      "uniform vec4 b[gl_MaxVertexUniformVectors - 190];\n"
      "uniform vec4 c[gl_MaxVaryingVectors];\n"
      "uniform vec4 d[gl_MaxVertexTextureImageUnits];\n"
      "uniform vec4 e[gl_MaxCombinedTextureImageUnits];\n"
      "void main() { gl_Position = a[0] + b[0] + c[0] + d[0] + e[0]; }\n",
      Stage::Vertex, compiler::Mode::Auto, limits);
  ASSERT_TRUE(compiles(shader));
  const auto& u = shader.reflection.uniforms;
  ASSERT_EQ(u.size(), 5u);
  EXPECT_EQ(u[0].arraySize, 11u);
  EXPECT_EQ(u[1].arraySize, 10u);
  EXPECT_EQ(u[2].arraySize, 9u);
  EXPECT_EQ(u[3].arraySize, 3u);
  EXPECT_EQ(u[4].arraySize, 12u);
}

TEST(Limits, FragmentConstants) {
  compiler::Limits limits;
  limits.maxTextureImageUnits = 9;
  limits.maxFragmentUniformVectors = 17;
  const auto shader = compile(
      "precision mediump float;\nuniform vec4 a[gl_MaxTextureImageUnits];\n"
      "uniform vec4 b[gl_MaxFragmentUniformVectors - 9];\n"
      "void main() { gl_FragColor = a[0] + b[0]; }\n",
      Stage::Fragment, compiler::Mode::Auto, limits);
  ASSERT_TRUE(compiles(shader));
  EXPECT_EQ(shader.reflection.uniforms[0].arraySize, 9u);
  EXPECT_EQ(shader.reflection.uniforms[1].arraySize, 8u);
}

TEST(Limits, AttributeSlotsCountMatrixColumns) {
  compiler::Limits limits;
  limits.maxVertexAttribs = 8;
  const std::string fits = "attribute mat4 m;\nattribute vec4 a, b, c, d;\n"
                           "void main() { gl_Position = m * a + b + c + d; }\n";
  EXPECT_TRUE(compiles(compile(fits, Stage::Vertex, compiler::Mode::Auto, limits)));
  const std::string over = "attribute mat4 m;\nattribute vec4 a, b, c;\nattribute mat2 n;\n"
                           "void main() { gl_Position = m * a + b + c + vec4(n[0], n[1]); }\n";
  EXPECT_TRUE(failsAt(compile(over, Stage::Vertex, compiler::Mode::Auto, limits), 3, 16,
                      "gl_MaxVertexAttribs exceeded: the shader uses 9 attribute slots, the maximum is 8"));
}

TEST(Limits, UnusedAttributesDoNotCount) {
  compiler::Limits limits;
  limits.maxVertexAttribs = 8;
  const std::string source = "attribute mat4 m, n, unused;\nvoid main() { gl_Position = m[0] + n[0]; }\n";
  const auto shader = compile(source, Stage::Vertex, compiler::Mode::Auto, limits);
  ASSERT_TRUE(compiles(shader));
  ASSERT_EQ(shader.reflection.attributes.size(), 3u);
  EXPECT_FALSE(shader.reflection.attributes[2].staticallyUsed);
}

TEST(Limits, UniformVectorsArePacked) {
  // 126 vec4 rows + 8 separate floats in two rows = 128 rows: fits the minimum.
  const std::string fits = "uniform vec4 big[126];\nuniform float f0, f1, f2, f3, f4, f5, f6, f7;\n"
                           "void main() { gl_Position = big[0] + vec4(f0 + f1 + f2 + f3 + f4 + f5 + f6 + f7); }\n";
  compiler::Limits limits;
  limits.maxVertexUniformVectors = 128;
  EXPECT_TRUE(compiles(compile(fits, Stage::Vertex, compiler::Mode::Auto, limits)));
  // An array is never split: 8 floats in an array take 8 rows of one column.
  const std::string arrayOver = "uniform vec4 big[126];\nuniform float f[8];\n"
                                "void main() { gl_Position = big[0] + vec4(f[0]); }\n";
  EXPECT_TRUE(failsAt(compile(arrayOver, Stage::Vertex, compiler::Mode::Auto, limits), 2, 15,
                      "the shader uses 134 uniform vectors, the maximum is 128"));
  const std::string over = "uniform vec4 big[126];\nuniform vec3 v[3];\n"
                           "void main() { gl_Position = big[0] + vec4(v[0], 1.0); }\n";
  EXPECT_TRUE(failsAt(compile(over, Stage::Vertex, compiler::Mode::Auto, limits), 2, 14,
                      "gl_MaxVertexUniformVectors exceeded: the shader uses 129 uniform vectors, the maximum is 128"));
}

TEST(Limits, VaryingVectorsArePacked) {
  compiler::Limits limits;
  limits.maxVaryingVectors = 8;
  // Eight floats pack into two rows; seven vec4 and two rows make nine.
  std::string source = "varying vec4 a[7];\nvarying float f0, f1, f2, f3, f4;\n"
                       "void main() { a[0] = vec4(0.0); f0 = f1 = f2 = f3 = f4 = 0.0; gl_Position = vec4(0.0); }\n";
  EXPECT_TRUE(failsAt(compile(source, Stage::Vertex, compiler::Mode::Auto, limits), 2, 31,
                      "gl_MaxVaryingVectors exceeded: the shader uses 9 varying vectors, the maximum is 8"));
  source = "varying vec4 a[7];\nvarying float f0, f1, f2, f3;\n"
           "void main() { a[0] = vec4(0.0); f0 = f1 = f2 = f3 = 0.0; gl_Position = vec4(0.0); }\n";
  EXPECT_TRUE(compiles(compile(source, Stage::Vertex, compiler::Mode::Auto, limits)));
}

TEST(Limits, SamplerUnits) {
  compiler::Limits limits;
  limits.maxVertexTextureImageUnits = 2;
  const std::string fits = "uniform sampler2D s[2];\n"
                           "void main() { gl_Position = texture2DLod(s[0], vec2(0.0), 0.0); }\n";
  EXPECT_TRUE(compiles(compile(fits, Stage::Vertex, compiler::Mode::Auto, limits)));
  const std::string over = "uniform sampler2D s[2];\nuniform samplerCube c;\n"
                           "void main() { gl_Position = texture2DLod(s[0], vec2(0.0), 0.0) + "
                           "textureCubeLod(c, vec3(0.0), 0.0); }\n";
  EXPECT_TRUE(failsAt(compile(over, Stage::Vertex, compiler::Mode::Auto, limits), 2, 21,
                      "gl_MaxVertexTextureImageUnits exceeded: the shader uses 3 sampler units, the maximum is 2"));
}

TEST(Limits, FragmentUniformVectorsAndTextureUnits) {
  compiler::Limits limits;
  limits.maxFragmentUniformVectors = 16;
  limits.maxTextureImageUnits = 8;
  const std::string head = "precision mediump float;\n";
  EXPECT_TRUE(compiles(compile(head + "uniform vec4 u[16];\nvoid main() { gl_FragColor = u[0]; }\n",
                               Stage::Fragment, compiler::Mode::Auto, limits)));
  EXPECT_TRUE(failsAt(compile(head + "uniform vec4 u[16];\nuniform float f;\nvoid main() { gl_FragColor = u[0] * f; }\n",
                              Stage::Fragment, compiler::Mode::Auto, limits),
                      3, 15, "gl_MaxFragmentUniformVectors exceeded: the shader uses 17 uniform vectors, the maximum is 16"));
  EXPECT_TRUE(compiles(compile(head + "uniform sampler2D s[8];\nvoid main() { gl_FragColor = texture2D(s[7], vec2(0.0)); }\n",
                               Stage::Fragment, compiler::Mode::Auto, limits)));
  EXPECT_TRUE(failsAt(compile(head + "uniform sampler2D s[9];\nvoid main() { gl_FragColor = texture2D(s[8], vec2(0.0)); }\n",
                              Stage::Fragment, compiler::Mode::Auto, limits),
                      2, 19, "gl_MaxTextureImageUnits exceeded: the shader uses 9 sampler units, the maximum is 8"));
}

TEST(Limits, TheSeedShadersFitTheEs2Minimums) {
  compiler::Limits minimum;
  minimum.maxVertexAttribs = 8;
  minimum.maxVertexUniformVectors = 128;
  minimum.maxVaryingVectors = 8;
  for (const char* name : {"transform.vert", "directional_light.vert", "spot_light.vert", "cube_map_texgen.vert",
                           "skinning.vert", "texture_enable.vert", "texture_enable_const.vert",
                           "fixed_function.vert"}) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(compiles(compile(readSample(name), Stage::Vertex, compiler::Mode::Auto, minimum)));
  }
}

}  // namespace
}  // namespace lanevm::test
