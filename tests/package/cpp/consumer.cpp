// A consumer of the installed package, in C++ through lanevm.hpp: 1,000
// vertices drawn through a matrix on two threads, gl_Position checked
// against the same arithmetic done here, and a misuse caught as an error.
#include <lanevm/lanevm.hpp>

#include <cstdio>
#include <vector>

int main() {
  lanevm::Context context(2);
  lanevm::Program program(context, lanevm::Shader::glsl("#version 300 es\n"
                                                        "uniform mat4 u_mvp;\n"
                                                        "in vec4 a_position;\n"
                                                        "void main() { gl_Position = u_mvp * a_position; }\n"));
  lanevm::State state(program);
  const float mvp[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 1, 1, 1};
  state.uniformMatrix4("u_mvp", mvp);
  constexpr size_t vertices = 1000;
  std::vector<float> positions(vertices * 4);
  for (size_t i = 0; i < vertices; ++i) {
    positions[i * 4] = float(i);
    positions[i * 4 + 1] = float(i) * 0.5f;
    positions[i * 4 + 2] = -1;
    positions[i * 4 + 3] = 1;
  }
  state.input(LVM_STAGE_VERTEX, "a_position", positions.data(), positions.size() * sizeof(float));
  std::vector<float> clip(vertices * 4);
  state.output(LVM_STAGE_VERTEX, "gl_Position", clip.data(), 0, clip.size() * sizeof(float));
  state.draw(LVM_STAGE_VERTEX, 0, vertices);

  int wrong = 0;
  for (size_t i = 0; i < vertices; ++i) {
    const float want[4] = {2.0f * float(i) + 1.0f, 3.0f * (float(i) * 0.5f) + 1.0f, -3.0f, 1.0f};
    for (size_t c = 0; c < 4; ++c) wrong += clip[i * 4 + c] != want[c];
  }
  try {
    state.draw(LVM_STAGE_VERTEX, 0, vertices + 1);  // past the buffers: refused
    ++wrong;
  } catch (const lanevm::Error& e) {
    wrong += e.status() != LVM_ERROR_OUT_OF_RANGE;
  }
  std::printf("C++ consumer: %zu vertices on %s, %u threads, vertex 999 at (%g, %g, %g, %g), %d wrong\n", vertices,
              context.backend().c_str(), context.threads(), clip[3996], clip[3997], clip[3998], clip[3999], wrong);
  return wrong == 0 ? 0 : 1;
}
