// Reflection: GL names for struct members and array elements, samplers,
// varyings, precision, static use, and the built-ins a shader writes or reads.
#include "TestUtil.h"

namespace lanevm::test {
namespace {

const Variable* find(const std::vector<Variable>& vars, const std::string& name) {
  for (const auto& v : vars)
    if (v.name == name) return &v;
  return nullptr;
}

TEST(Reflection, TransformShader) {
  const auto shader = compile(readSample("transform.vert"));
  ASSERT_TRUE(compiles(shader));
  const Reflection& r = shader.reflection;
  ASSERT_EQ(r.attributes.size(), 2u);
  EXPECT_EQ(r.attributes[0].name, "a_position");
  EXPECT_EQ(glslName(r.attributes[0].type), "vec4");
  ASSERT_EQ(r.uniforms.size(), 1u);
  EXPECT_EQ(r.uniforms[0].name, "u_mvp_matrix");
  EXPECT_EQ(glslName(r.uniforms[0].type), "mat4");
  ASSERT_EQ(r.varyingsOut.size(), 1u);
  EXPECT_EQ(r.varyingsOut[0].name, "v_color");
  EXPECT_EQ(r.builtins, uint32_t(kWritesPosition));
}

TEST(Reflection, StructMembersHaveGlNames) {
  const auto shader = compile(readSample("spot_light.vert"));
  ASSERT_TRUE(compiles(shader));
  const auto& u = shader.reflection.uniforms;
  const Variable* direction = find(u, "light.spot_direction");
  ASSERT_NE(direction, nullptr);
  EXPECT_EQ(glslName(direction->type), "vec3");
  const Variable* flag = find(u, "light.compute_distance_attenuation");
  ASSERT_NE(flag, nullptr);
  EXPECT_EQ(flag->type.kind, ScalarKind::Bool);
  EXPECT_NE(find(u, "material.specular_exponent"), nullptr);
}

TEST(Reflection, ArraysOfStructsAndArraysOfBasicTypes) {
  const auto shader = compile(readSample("fixed_function.vert"));
  ASSERT_TRUE(compiles(shader));
  const auto& u = shader.reflection.uniforms;
  for (int i = 0; i < 8; ++i)
    EXPECT_NE(find(u, "u_lights[" + std::to_string(i) + "].position"), nullptr) << i;
  const Variable* texMatrix = find(u, "u_tex_matrix");
  ASSERT_NE(texMatrix, nullptr);
  EXPECT_EQ(texMatrix->arraySize, 2u);
  const Variable* texcoord = find(shader.reflection.varyingsOut, "v_texcoord");
  ASSERT_NE(texcoord, nullptr);
  EXPECT_EQ(texcoord->arraySize, 2u);
  EXPECT_EQ(shader.reflection.builtins, uint32_t(kWritesPosition | kWritesPointSize));
}

TEST(Reflection, SamplersAreSeparateFromUniforms) {
  const auto shader = compile(readSample("color.frag"), Stage::Fragment);
  ASSERT_TRUE(compiles(shader));
  const Reflection& r = shader.reflection;
  ASSERT_EQ(r.samplers.size(), 1u);
  EXPECT_EQ(r.samplers[0].name, "s_texture");
  EXPECT_EQ(glslName(r.samplers[0].type), "sampler2D");
  EXPECT_EQ(find(r.uniforms, "s_texture"), nullptr);
  EXPECT_EQ(r.samplers[0].precision, Precision::Low);  // the fragment default for samplers
  const Variable* color = find(r.varyingsIn, "v_color");
  ASSERT_NE(color, nullptr);
  EXPECT_EQ(color->precision, Precision::Medium);  // from `precision mediump float`
  EXPECT_EQ(r.builtins, uint32_t(kWritesFragColor));
}

TEST(Reflection, DepthRangeDiscardAndFragmentBuiltins) {
  const auto vertex = compile("void main() { gl_Position = vec4(gl_DepthRange.near, gl_DepthRange.far, "
                              "gl_DepthRange.diff, 1.0); }\n");
  ASSERT_TRUE(compiles(vertex));
  EXPECT_EQ(vertex.reflection.builtins, uint32_t(kWritesPosition | kReadsDepthRange));

  const auto fragment = compile("precision mediump float;\nvoid main() {\n"
                                "  if (gl_FrontFacing) discard;\n"
                                "  gl_FragColor = gl_FragCoord + vec4(gl_PointCoord, 0.0, 0.0);\n}\n",
                                Stage::Fragment);
  ASSERT_TRUE(compiles(fragment));
  EXPECT_EQ(fragment.reflection.builtins,
            uint32_t(kWritesFragColor | kUsesDiscard | kReadsFrontFacing | kReadsFragCoord | kReadsPointCoord));
}

TEST(Reflection, StaticUse) {
  const auto shader = compile("uniform vec4 used;\nuniform vec4 unused;\nvoid main() { gl_Position = used; }\n");
  ASSERT_TRUE(compiles(shader));
  ASSERT_EQ(shader.reflection.uniforms.size(), 2u);
  EXPECT_TRUE(find(shader.reflection.uniforms, "used")->staticallyUsed);
  EXPECT_FALSE(find(shader.reflection.uniforms, "unused")->staticallyUsed);
}

TEST(Reflection, Es300InterfaceAndUniformBlocks) {
  const auto shader = compile("#version 300 es\nin vec4 a_position;\nout mediump vec2 v_uv;\n"
                              "uniform Transform { mat4 mvp; vec4 tint; } xform;\n"
                              "void main() { v_uv = a_position.xy; gl_Position = xform.mvp * a_position + xform.tint; }\n");
  ASSERT_TRUE(compiles(shader));
  EXPECT_NE(find(shader.reflection.attributes, "a_position"), nullptr);
  EXPECT_NE(find(shader.reflection.varyingsOut, "v_uv"), nullptr);
  EXPECT_NE(find(shader.reflection.uniforms, "Transform.mvp"), nullptr);
  EXPECT_NE(find(shader.reflection.uniforms, "Transform.tint"), nullptr);
}

}  // namespace
}  // namespace lanevm::test
