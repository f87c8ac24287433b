/* A consumer of the core library alone (liblanevm_core, through the
 * lanevm-core pkg-config file): no compiler. It loads a linked program that
 * `lanevm compile aot.vert aot.frag -o aot.lvm --strip` made at build time,
 * draws 1,000 vertices and 4 fragments, and checks them against the same
 * arithmetic done here; a GLSL source is refused as unsupported. */
#include <lanevm/lanevm.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define VERTICES 1000

static void check(lvm_status status, const char* what) {
  if (status != LVM_OK) {
    fprintf(stderr, "%s: %s: %s\n", what, lvm_status_name(status), lvm_last_error());
    exit(1);
  }
}

static unsigned char* readFile(const char* path, size_t* size) {
  FILE* f = fopen(path, "rb");
  if (!f) return NULL;
  fseek(f, 0, SEEK_END);
  *size = (size_t)ftell(f);
  fseek(f, 0, SEEK_SET);
  unsigned char* bytes = malloc(*size);
  if (bytes && fread(bytes, 1, *size, f) != *size) free(bytes), bytes = NULL;
  fclose(f);
  return bytes;
}

int main(int argc, char** argv) {
  if (argc != 2) return fprintf(stderr, "usage: core_consumer PROGRAM.lvm\n"), 2;
  size_t size = 0;
  unsigned char* file = readFile(argv[1], &size);
  if (!file) return fprintf(stderr, "cannot read %s\n", argv[1]), 1;
  uint32_t stages = 0;
  check(lvm_lvm_stages(file, size, &stages), "lvm_lvm_stages");
  if (stages != 3u) return fprintf(stderr, "%s holds stages %u, not both\n", argv[1], stages), 1;

  lvm_context* context;
  check(lvm_context_create(NULL, &context), "context");
  lvm_program_desc desc = {0};
  desc.vertex.kind = LVM_SOURCE_GLSL, desc.vertex.data = "void main() { gl_Position = vec4(0.0); }";
  lvm_program* program = NULL;
  if (lvm_program_create(context, &desc, &program) != LVM_ERROR_UNSUPPORTED || program != NULL)
    return fprintf(stderr, "the core compiled GLSL\n"), 1;
  const int named = strstr(lvm_last_error(), "no compiler") != NULL;
  desc.vertex.kind = LVM_SOURCE_LVM, desc.vertex.data = file, desc.vertex.size = size, desc.vertex.name = argv[1];
  check(lvm_program_create(context, &desc, &program), "program");
  lvm_state* state;
  check(lvm_state_create(program, &state), "state");

  /* Column-major: scale x by 2, y by 3, z by 4, translate by (1, 1, 1). */
  static const float mvp[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 1, 1, 1};
  check(lvm_uniform_matrix4fv(state, lvm_uniform_location(program, "u_mvp"), 1, 0, mvp), "u_mvp");
  static float positions[VERTICES][3];
  for (int i = 0; i < VERTICES; ++i) positions[i][0] = (float)i, positions[i][1] = -0.5f * i, positions[i][2] = 0.25f * (i % 4);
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
  check(lvm_draw(state, LVM_STAGE_VERTEX, 0, VERTICES), "vertex draw");
  int wrong = 0;
  for (int i = 0; i < VERTICES; ++i) {
    const float z = 4.0f * (0.25f * (i % 4)) + 1.0f;
    const float want[4] = {2.0f * i + 1.0f, 3.0f * (-0.5f * i) + 1.0f, z, 1.0f};
    for (int c = 0; c < 4; ++c) wrong += clip[i][c] != want[c];
    wrong += depth[i] != z * 0.5f;
  }

  /* The fragment stage on the first four vertices' varyings, as RGBA8. */
  check(lvm_input_pointer(state, LVM_STAGE_FRAGMENT, (uint32_t)lvm_input_location(program, LVM_STAGE_FRAGMENT, "v_depth"),
                          1, LVM_COMPONENT_FLOAT, 0, 0, depth, sizeof depth, 0),
        "v_depth in");
  uint32_t colors[4];
  check(lvm_output_rgba8(state, LVM_STAGE_FRAGMENT, 0, colors, 0, 0, sizeof colors), "colours");
  check(lvm_draw(state, LVM_STAGE_FRAGMENT, 0, 4), "fragment draw");
  for (int i = 0; i < 4; ++i) {
    const unsigned char* rgba = (const unsigned char*)&colors[i];
    const float d = depth[i] > 1.0f ? 1.0f : depth[i];
    wrong += rgba[0] != (unsigned char)(d * 255.0f + 0.5f) || rgba[2] != 128 || rgba[3] != 255;
  }
  printf("core consumer: %d vertices and 4 fragments from %s on %s, %d wrong%s\n", VERTICES, argv[1],
         lvm_context_backend(context), wrong, named ? "" : "; the GLSL refusal did not say why");
  lvm_state_destroy(state);
  lvm_program_destroy(program);
  lvm_context_destroy(context);
  free(file);
  return wrong || !named ? 1 : 0;
}
