/* lanevm: OpenGL ES shaders on the CPU, without a JIT.
 *
 * The embedding API, usable from C and C++. This first part compiles a GLSL
 * shader and reports its errors; programs, uniforms, vertex formats and draws
 * follow as the VM grows. Every function is safe to call with a NULL handle.
 */
#ifndef LANEVM_LANEVM_H
#define LANEVM_LANEVM_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum lvm_stage { LVM_STAGE_VERTEX = 0, LVM_STAGE_FRAGMENT = 1 } lvm_stage;

/* LVM_MODE_AUTO is strict (GLSL ES 1.00 Appendix A) for #version 100 shaders
 * and relaxed for every other version. */
typedef enum lvm_mode { LVM_MODE_AUTO = 0, LVM_MODE_STRICT = 1, LVM_MODE_RELAXED = 2 } lvm_mode;

typedef struct lvm_shader lvm_shader;

/* Compiles `length` bytes of GLSL. Returns NULL only when out of memory;
 * otherwise a shader that either compiled (lvm_shader_ok) or holds the
 * errors. `file_name` (may be NULL) names the source in diagnostics. */
lvm_shader* lvm_shader_compile(const char* source, size_t length, lvm_stage stage, lvm_mode mode,
                               const char* file_name);

/* 1 when the shader compiled, 0 otherwise. */
int lvm_shader_ok(const lvm_shader* shader);

/* Diagnostics, one per line as FILE:LINE:COL: error: MESSAGE; "" when none.
 * Valid until the shader is destroyed. */
const char* lvm_shader_log(const lvm_shader* shader);

/* The validated SPIR-V words; NULL and 0 when the shader did not compile. */
const uint32_t* lvm_shader_spirv(const lvm_shader* shader, size_t* word_count);

void lvm_shader_destroy(lvm_shader* shader);

#ifdef __cplusplus
}
#endif

#endif /* LANEVM_LANEVM_H */
