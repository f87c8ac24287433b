/* A consumer of the installed package, in C, built through pkg-config:
 * 1,000 vertices drawn through a matrix, gl_Position and a varying read
 * back and checked against the same arithmetic done here. */
#include <lanevm/lanevm.h>

#include <stdio.h>
#include <stdlib.h>

#define VERTICES 1000

static void check(lvm_status status, const char* what) {
  if (status != LVM_OK) {
    fprintf(stderr, "%s: %s: %s\n", what, lvm_status_name(status), lvm_last_error());
    exit(1);
  }
}

int main(void) {
  static const char source[] =
      "uniform mat4 u_mvp;\n"
      "attribute vec4 a_position;\n"
      "varying float v_depth;\n"
      "void main() { gl_Position = u_mvp * a_position; v_depth = gl_Position.z * 0.5; }\n";
  lvm_context* context;
  check(lvm_context_create(NULL, &context), "context");
  lvm_program_desc desc = {0};
  desc.vertex.kind = LVM_SOURCE_GLSL, desc.vertex.data = source, desc.vertex.name = "consumer.vert";
  lvm_program* program;
  check(lvm_program_create(context, &desc, &program), "program");
  lvm_state* state;
  check(lvm_state_create(program, &state), "state");

  /* Column-major: scale x by 2, y by 3, z by 4, translate by (1, 1, 1). */
  static const float mvp[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 1, 1, 1};
  check(lvm_uniform_matrix4fv(state, lvm_uniform_location(program, "u_mvp"), 1, 0, mvp), "u_mvp");
  static float positions[VERTICES][3];
  for (int i = 0; i < VERTICES; ++i) positions[i][0] = (float)i, positions[i][1] = -0.5f * i, positions[i][2] = 0.25f;
  /* A vec3 buffer for a vec4 attribute: w reads 1, as in GL. */
  check(lvm_input_pointer(state, LVM_STAGE_VERTEX, (uint32_t)lvm_input_location(program, LVM_STAGE_VERTEX, "a_position"),
                          3, LVM_COMPONENT_FLOAT, 0, 0, positions, sizeof positions, 0),
        "a_position");
  static float clip[VERTICES][4], depth[VERTICES];
  check(lvm_output_buffer(state, LVM_STAGE_VERTEX,
                          (uint32_t)lvm_output_location(program, LVM_STAGE_VERTEX, "gl_Position"), clip, 0, sizeof clip),
        "gl_Position");
  check(lvm_output_buffer(state, LVM_STAGE_VERTEX, (uint32_t)lvm_output_location(program, LVM_STAGE_VERTEX, "v_depth"),
                          depth, 0, sizeof depth),
        "v_depth");
  check(lvm_draw(state, LVM_STAGE_VERTEX, 0, VERTICES), "draw");

  int wrong = 0;
  for (int i = 0; i < VERTICES; ++i) {
    const float want[4] = {2.0f * i + 1.0f, 3.0f * (-0.5f * i) + 1.0f, 2.0f, 1.0f};
    for (int c = 0; c < 4; ++c) wrong += clip[i][c] != want[c];
    wrong += depth[i] != 1.0f;
  }
  printf("C consumer: %d vertices on %s, vertex 999 at (%g, %g, %g, %g), %d wrong\n", VERTICES,
         lvm_context_backend(context), clip[999][0], clip[999][1], clip[999][2], clip[999][3], wrong);
  lvm_state_destroy(state);
  lvm_program_destroy(program);
  lvm_context_destroy(context);
  return wrong == 0 ? 0 : 1;
}
