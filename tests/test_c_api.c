/* The public header compiles as C and its functions work from C: a good
 * shader gives SPIR-V, a bad one gives a FILE:LINE:COL log and no SPIR-V. */
#include <lanevm/lanevm.h>

#include <stdio.h>
#include <string.h>

static int failures = 0, passes = 0;

#define CHECK(cond)                                              \
  do {                                                           \
    if (!(cond)) {                                               \
      fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond); \
      ++failures;                                                \
    } else {                                                     \
      ++passes;                                                  \
    }                                                            \
  } while (0)

int main(void) {
  const char* good = "attribute vec4 p;\nvoid main() { gl_Position = p; }\n";
  lvm_shader* shader = lvm_shader_compile(good, strlen(good), LVM_STAGE_VERTEX, LVM_MODE_AUTO, "good.vert");
  size_t words = 0;
  CHECK(shader != NULL);
  CHECK(lvm_shader_ok(shader) == 1);
  CHECK(strcmp(lvm_shader_log(shader), "") == 0);
  const uint32_t* spirv = lvm_shader_spirv(shader, &words);
  CHECK(spirv != NULL && words > 5 && spirv[0] == 0x07230203u);
  lvm_shader_destroy(shader);

  const char* bad = "void main() {\n  int i = 0;\n  while (i < 2) i++;\n  gl_Position = vec4(0.0);\n}\n";
  shader = lvm_shader_compile(bad, strlen(bad), LVM_STAGE_VERTEX, LVM_MODE_AUTO, "bad.vert");
  CHECK(lvm_shader_ok(shader) == 0);
  CHECK(strstr(lvm_shader_log(shader), "bad.vert:3:3: error:") != NULL);
  CHECK(lvm_shader_spirv(shader, &words) == NULL && words == 0);
  lvm_shader_destroy(shader);

  shader = lvm_shader_compile(bad, strlen(bad), LVM_STAGE_VERTEX, LVM_MODE_RELAXED, NULL);
  CHECK(lvm_shader_ok(shader) == 1);
  lvm_shader_destroy(shader);

  /* NULL handles and NULL source are safe. */
  CHECK(lvm_shader_ok(NULL) == 0);
  CHECK(strcmp(lvm_shader_log(NULL), "") == 0);
  CHECK(lvm_shader_spirv(NULL, &words) == NULL && words == 0);
  lvm_shader_destroy(NULL);
  shader = lvm_shader_compile(NULL, 10, LVM_STAGE_VERTEX, LVM_MODE_AUTO, NULL);
  CHECK(lvm_shader_ok(shader) == 0 && strstr(lvm_shader_log(shader), "NULL") != NULL);
  lvm_shader_destroy(shader);

  printf("%d passed, %d failed\n", passes, failures);
  return failures == 0 ? 0 : 1;
}
