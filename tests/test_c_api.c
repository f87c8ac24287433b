/* The public header compiles as C and works from C: a program compiled,
 * a matrix set, a vertex buffer drawn, gl_Position read back; and misuse
 * (NULL handles, the wrong setter, short buffers) answered with a status
 * and a message, never a crash. */
#include <lanevm/lanevm.h>

#include <stdio.h>
#include <string.h>

static int failures = 0, passes = 0;

#define CHECK(cond)                                                             \
  do {                                                                          \
    if (!(cond)) {                                                              \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                               \
    } else {                                                                    \
      ++passes;                                                                 \
    }                                                                           \
  } while (0)

/* A trace callback: gl_Position.x of the traced vertex. */
static void take_position_x(void* user, const lvm_trace_line* line) {
  for (uint32_t i = 0; i < line->value_count; ++i)
    if (strcmp(line->values[i].name, "gl_Position") == 0) memcpy(user, line->values[i].words, 4);
}

/* A lent-pool task: marks its task and checks its thread's number. */
struct tasks {
  int ran[8];
  uint32_t threads;
  int bad_thread;
};
static void mark(void* user, size_t task, uint32_t thread) {
  struct tasks* t = (struct tasks*)user;
  t->ran[task] += 1;
  if (thread >= t->threads) t->bad_thread = 1;
}

int main(void) {
  lvm_context* context = NULL;
  lvm_context_desc desc = {1, "scalar"};
  CHECK(lvm_context_create(&desc, &context) == LVM_OK);

  const char* source =
      "uniform mat4 u_mvp;\nattribute vec4 a_position;\nvoid main() { gl_Position = u_mvp * a_position; }\n";
  lvm_program_desc pd;
  memset(&pd, 0, sizeof pd);
  pd.vertex.kind = LVM_SOURCE_GLSL;
  pd.vertex.data = source;
  pd.vertex.name = "scale.vert";
  lvm_program* program = NULL;
  CHECK(lvm_program_create(context, &pd, &program) == LVM_OK);

  lvm_state* state = NULL;
  CHECK(lvm_state_create(program, &state) == LVM_OK);
  const float scale[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 4, 0, 1, 1, 1, 1};
  CHECK(lvm_uniform_matrix4fv(state, lvm_uniform_location(program, "u_mvp"), 1, 0, scale) == LVM_OK);
  const float positions[8] = {1, 1, 1, 1, 0, 0, 0, 1};
  const int32_t position = lvm_input_location(program, LVM_STAGE_VERTEX, "a_position");
  CHECK(position == 0);
  CHECK(lvm_input_pointer(state, LVM_STAGE_VERTEX, (uint32_t)position, 4, LVM_COMPONENT_FLOAT, 0, 0, positions,
                          sizeof positions, 0) == LVM_OK);
  float clip[8] = {0};
  const int32_t out = lvm_output_location(program, LVM_STAGE_VERTEX, "gl_Position");
  CHECK(lvm_output_buffer(state, LVM_STAGE_VERTEX, (uint32_t)out, clip, 0, sizeof clip) == LVM_OK);
  CHECK(lvm_draw(state, LVM_STAGE_VERTEX, 0, 2) == LVM_OK);
  CHECK(clip[0] == 3 && clip[1] == 4 && clip[2] == 5 && clip[3] == 1);
  CHECK(clip[4] == 1 && clip[5] == 1 && clip[6] == 1 && clip[7] == 1);

  /* Misuse: a status and a message, nothing changed. */
  CHECK(lvm_uniform4f(state, lvm_uniform_location(program, "u_mvp"), 1, 2, 3, 4) == LVM_ERROR_INVALID_OPERATION);
  CHECK(strstr(lvm_last_error(), "mat4") != NULL);
  CHECK(lvm_draw(state, LVM_STAGE_VERTEX, 0, 3) == LVM_ERROR_OUT_OF_RANGE);
  CHECK(clip[0] == 3);
  CHECK(lvm_draw(state, LVM_STAGE_FRAGMENT, 0, 1) == LVM_ERROR_INVALID_OPERATION);
  CHECK(lvm_draw(NULL, LVM_STAGE_VERTEX, 0, 1) == LVM_ERROR_INVALID_ARGUMENT);
  CHECK(lvm_uniform1f(state, -1, 1.0f) == LVM_OK); /* location -1 is ignored, as in GL */
  CHECK(lvm_uniform_location(NULL, "u_mvp") == -1);
  /* A failed create leaves its out-pointer as it was, whatever the object. */
  lvm_program* none = program;
  CHECK(lvm_program_create(context, NULL, &none) == LVM_ERROR_INVALID_ARGUMENT && none == program);
  lvm_state* keptState = state;
  CHECK(lvm_state_create(NULL, &keptState) == LVM_ERROR_INVALID_ARGUMENT && keptState == state);
  lvm_context* keptContext = context;
  const lvm_context_desc tooMany = {1000, NULL};
  CHECK(lvm_context_create(&tooMany, &keptContext) == LVM_ERROR_OUT_OF_RANGE && keptContext == context);

  /* A shader that does not compile: the log, FILE:LINE:COL. */
  const char* bad = "void main() {\n  int i = 0;\n  while (i < 2) i++;\n  gl_Position = vec4(0.0);\n}\n";
  pd.vertex.data = bad;
  pd.vertex.name = "bad.vert";
  none = program;
  CHECK(lvm_program_create(context, &pd, &none) == LVM_ERROR_COMPILE && none == program);
  CHECK(strstr(lvm_last_error(), "bad.vert:3:3: error:") != NULL);

  /* The tools from C: a profile and a trace on the generic backend, every CPU's. */
  lvm_context* simd = NULL;
  lvm_context_desc generic = {1, "generic"};
  CHECK(lvm_context_create(&generic, &simd) == LVM_OK);
  pd.vertex.data = source;
  pd.vertex.name = "scale.vert";
  pd.flags = LVM_PROGRAM_NAME_LOCALS;
  lvm_program* traced = NULL;
  CHECK(lvm_program_create(simd, &pd, &traced) == LVM_OK);
  lvm_state* tools = NULL;
  CHECK(lvm_state_create(traced, &tools) == LVM_OK);
  CHECK(lvm_uniform_matrix4fv(tools, lvm_uniform_location(traced, "u_mvp"), 1, 0, scale) == LVM_OK);
  CHECK(lvm_input_pointer(tools, LVM_STAGE_VERTEX, 0, 4, LVM_COMPONENT_FLOAT, 0, 0, positions, sizeof positions, 0) ==
        LVM_OK);
  lvm_profile* profile = NULL;
  CHECK(lvm_profile_create(traced, LVM_STAGE_VERTEX, &profile) == LVM_OK);
  CHECK(lvm_state_set_profile(tools, LVM_STAGE_VERTEX, profile) == LVM_OK);
  CHECK(lvm_draw(tools, LVM_STAGE_VERTEX, 0, 2) == LVM_OK);
  const char* json = lvm_profile_json(profile);
  CHECK(json != NULL && strstr(json, "\"invocations\": 2") != NULL);
  CHECK(lvm_state_set_profile(tools, LVM_STAGE_VERTEX, NULL) == LVM_OK);
  float traced_x = 0;
  CHECK(lvm_state_set_trace(tools, LVM_STAGE_VERTEX, 0, take_position_x, &traced_x) == LVM_OK);
  CHECK(lvm_draw(tools, LVM_STAGE_VERTEX, 0, 2) == LVM_OK);
  CHECK(traced_x == 3); /* vertex 0: 2 * 1 + 1 */
  lvm_profile_destroy(profile);
  lvm_state_destroy(tools);
  lvm_program_destroy(traced);
  lvm_context_destroy(simd);

  /* The plane path from C: a flat colour and gl_FragCoord.x, two quads, one
   * lane discarding, RGBA8 out, a clone drawing on the lent pool. */
  const char* vs = "attribute vec4 a;\nvarying vec4 v;\nvoid main() { v = a; gl_Position = a; }\n";
  const char* fs = "precision mediump float;\nvarying vec4 v;\n"
                   "void main() { if (gl_FragCoord.x > 3.0) discard; gl_FragColor = vec4(v.x, gl_FragCoord.x / 4.0, 0.0, 1.0); }\n";
  lvm_program_desc pair = {0};
  pair.vertex.kind = LVM_SOURCE_GLSL;
  pair.vertex.data = vs;
  pair.fragment.kind = LVM_SOURCE_GLSL;
  pair.fragment.data = fs;
  lvm_program* shaded = NULL;
  CHECK(lvm_program_create(context, &pair, &shaded) == LVM_OK);
  CHECK(lvm_fragment_plane_count(shaded) == 4);
  lvm_variable_info varying;
  int32_t v_index = lvm_input_location(shaded, LVM_STAGE_FRAGMENT, "v");
  CHECK(v_index >= 0 && lvm_input(shaded, LVM_STAGE_FRAGMENT, (uint32_t)v_index, &varying) == LVM_OK);
  CHECK(varying.plane == 0 && varying.interpolation == LVM_INTERPOLATION_SMOOTH);
  lvm_plane planes[4] = {{0.5f, 0, 0}, {0, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  lvm_primitive prim = {0};
  prim.inv_w.a0 = 1;
  prim.planes = planes;
  const lvm_quad quads[2] = {{0, 0, 0, 0xf}, {2, 0, 0, 0x3}};
  lvm_state* fragments = NULL;
  CHECK(lvm_state_create(shaded, &fragments) == LVM_OK);
  uint32_t colors[8] = {0};
  uint8_t coverage[2] = {0};
  const int32_t color = lvm_output_location(shaded, LVM_STAGE_FRAGMENT, "gl_FragColor");
  CHECK(lvm_output_rgba8(fragments, LVM_STAGE_FRAGMENT, (uint32_t)color, colors, 0, 0, sizeof colors) == LVM_OK);
  lvm_state* worker = NULL;
  CHECK(lvm_state_clone(fragments, &worker) == LVM_OK && worker != NULL);
  CHECK(lvm_state_set_threading(worker, LVM_THREADING_CALLER) == LVM_OK);
  CHECK(lvm_draw_quads(worker, &prim, 1, quads, 2, coverage) == LVM_OK);
  CHECK(coverage[0] == 0xf && coverage[1] == 0x1); /* x = 3.5 discards */
  CHECK(colors[0] == (128u | 32u << 8 | 255u << 24)); /* (0.5, 0.125, 0, 1): 127.5 + 0.5, 31.875 + 0.5 */
  CHECK(colors[4] == (128u | 159u << 8 | 255u << 24) && colors[5] == 0); /* (2.5 / 4) * 255 + 0.5 */
  CHECK(lvm_draw_quads(worker, &prim, 1, quads, 2, NULL) == LVM_OK);
  CHECK(lvm_draw_quads(worker, &prim, 0, quads, 2, NULL) == LVM_ERROR_OUT_OF_RANGE);
  lvm_state_destroy(worker);
  lvm_state_destroy(fragments);
  lvm_program_destroy(shaded);
  struct tasks tasks = {{0}, lvm_context_threads(context), 0};
  CHECK(lvm_context_parallel_for(context, 8, mark, &tasks) == LVM_OK);
  for (int k = 0; k < 8; ++k) CHECK(tasks.ran[k] == 1);
  CHECK(!tasks.bad_thread);

  lvm_state_destroy(state);
  lvm_program_destroy(program);
  lvm_context_destroy(context);
  lvm_state_destroy(NULL);
  lvm_program_destroy(NULL);
  lvm_context_destroy(NULL);

  printf("%d passed, %d failed\n", passes, failures);
  return failures == 0 ? 0 : 1;
}
