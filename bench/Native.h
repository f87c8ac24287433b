// The seed shaders written by hand, for the VM to be measured against:
// each reads the same AoS vertex buffers the VM reads (the program's input
// registers, vertex after vertex) and writes the same outputs.
#pragma once

#include <cstddef>

namespace lanevm::bench {

// transform.vert: inputs a_color, a_position (8 floats a vertex); outputs
// v_color, gl_Position (8 floats). `mvp` is column-major.
void transformScalar(const float* mvp, const float* in, float* out, size_t count);
void transformAvx2(const float* mvp, const float* in, float* out, size_t count);  // needs AVX2 and FMA

}  // namespace lanevm::bench
