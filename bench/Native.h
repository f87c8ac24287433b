// The seed shaders written by hand, for the VM to be measured against. Each
// reads the same AoS vertex rows the VM reads (its input registers, vertex
// after vertex) and writes the same output rows, so the two do the same job.
// Every shader has two versions: scalar C++ with glm, and AVX2 (with FMA)
// eight vertices at a time over SoA, which only a CPU with AVX2 may call.
#pragma once

#include <cstddef>

namespace lanevm::bench {

// The VM's rows: `in` holds inStride floats per vertex and `out` outStride;
// `inputs[k]` and `outputs[k]` are where each variable starts in a row, in
// the order the shader's Uniforms struct lists them.
struct Rows {
  const float* in;
  size_t inStride;
  const size_t* inputs;
  float* out;
  size_t outStride;
  const size_t* outputs;
  size_t count;
};

// transform.vert. Inputs a_position, a_color; outputs gl_Position, v_color.
struct TransformUniforms {
  float mvp[16];  // column-major, as GL's
};
void transformScalar(const TransformUniforms& u, const Rows& rows);
void transformAvx2(const TransformUniforms& u, const Rows& rows);

// directional_light.vert. Inputs a_position, a_normal; outputs gl_Position, v_color.
struct DirectionalLightUniforms {
  float mvp[16], normalMatrix[9];
  float direction[3], halfplane[3];
  float ambient[4], diffuse[4], specular[4];  // light colour times material colour
  float specularExponent;
};
void directionalLightScalar(const DirectionalLightUniforms& u, const Rows& rows);
void directionalLightAvx2(const DirectionalLightUniforms& u, const Rows& rows);

// skinning.vert. Inputs a_position, a_normal, a_matrix_indices,
// a_matrix_weights; outputs gl_Position, v_normal. An index is clamped to
// the palette as the VM clamps a dynamic uniform index.
struct SkinningUniforms {
  static constexpr int kBones = 32;
  float mvp[16];
  float palette[kBones * 12];  // three rows of four per bone
};
void skinningScalar(const SkinningUniforms& u, const Rows& rows);
void skinningAvx2(const SkinningUniforms& u, const Rows& rows);

}  // namespace lanevm::bench
