/* lanevm: OpenGL ES shaders on the CPU, without a JIT.
 *
 * The embedding API, for C and C++ (lanevm.hpp wraps it for C++). Its shape
 * follows OpenGL ES where OpenGL ES has a word for the thing: programs
 * linked from a vertex and a fragment shader, uniform locations and
 * glUniform-style setters, glVertexAttribPointer-style vertex formats,
 * texture units, glDepthRangef. docs/embedding.md is the guide.
 *
 *   lvm_context  the thread pool, the resource limits, the compile cache
 *   lvm_program  a compiled and linked program: immutable, safe to share
 *                between threads
 *   lvm_state    one user's values for a program: uniforms, vertex inputs,
 *                textures, where the outputs go. Not thread-safe: one per
 *                thread that draws (lvm_state_clone); a draw itself runs
 *                on the pool, or on the calling thread
 *   lvm_texture  a 2D, 3D, cube or 2D array texture with its mipmaps
 *
 * Every enum has a *_MAX_ENUM member, so that it is 32 bits wide and any
 * int32 a C caller passes is a value of it, which the call refuses if it
 * names nothing.
 *
 * Every function returns a status; LVM_OK is 0. On any other status the
 * call changed nothing, and lvm_last_error() tells why on this thread: a
 * function that makes an object writes its out-pointer on success only. The
 * one exception is a draw that fails with LVM_ERROR_EXECUTION (a runaway
 * loop): it writes what lvm_draw says. Every function accepts NULL handles
 * and pointers and reports them, so that no misuse is undefined behaviour.
 */
#ifndef LANEVM_LANEVM_H
#define LANEVM_LANEVM_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- status */

typedef enum lvm_status {
  LVM_OK = 0,
  LVM_ERROR_INVALID_ARGUMENT = 1,  /* a NULL handle or pointer, an unknown enum or name of a limit */
  LVM_ERROR_INVALID_OPERATION = 2, /* a setter of the wrong type, a count the uniform does not take, a stage the program lacks */
  LVM_ERROR_NOT_FOUND = 3,         /* an input, output or block index the program does not have */
  LVM_ERROR_OUT_OF_RANGE = 4,      /* a buffer too short for the draw, a value outside what is allowed, a count that overflows */
  LVM_ERROR_COMPILE = 5,           /* a shader did not compile; lvm_last_error() holds the diagnostics */
  LVM_ERROR_LINK = 6,              /* the shaders do not link; lvm_last_error() says why */
  LVM_ERROR_INVALID_PROGRAM = 7,   /* SPIR-V or a .lvm file that is malformed or that the verifier rejects */
  LVM_ERROR_EXECUTION = 8,         /* an invocation ran past the loop budget (maxLoopIterations) */
  LVM_ERROR_UNSUPPORTED = 9,       /* a backend this CPU lacks */
  LVM_ERROR_OUT_OF_MEMORY = 10,
  LVM_STATUS_MAX_ENUM = 0x7fffffff
} lvm_status;

/* "LVM_OK", "LVM_ERROR_COMPILE", ... */
const char* lvm_status_name(lvm_status status);

/* Why the last call on this thread that failed, failed. Valid until the
 * next failing call on this thread. */
const char* lvm_last_error(void);

/* --------------------------------------------------------------- context */

typedef struct lvm_context lvm_context;

typedef struct lvm_context_desc {
  /* Threads a draw is split across, the calling thread included; 1 means
   * the calling thread only; 0 means one per core. */
  uint32_t threads;
  /* A backend's name (lvm_backend_name), or NULL: LANEVM_BACKEND if set,
   * else the widest this CPU has. */
  const char* backend;
} lvm_context_desc;

/* The backends lanevm knows, by index from 0, NULL past the last: "scalar"
 * (the reference), "sse4", "avx2", "avx512" (x86-64), "neon" (AArch64) and
 * "generic" (compiler vector extensions, on every CPU). A context asked for
 * one this CPU or build cannot run fails with LVM_ERROR_UNSUPPORTED. */
const char* lvm_backend_name(uint32_t index);

/* `desc` may be NULL for the defaults. */
lvm_status lvm_context_create(const lvm_context_desc* desc, lvm_context** context);
void lvm_context_destroy(lvm_context* context);

/* The backend draws run on ("avx2"), and the threads they are split across. */
const char* lvm_context_backend(const lvm_context* context);
uint32_t lvm_context_threads(const lvm_context* context);

/* Resource limits, by the names `lanevm --limit NAME=VALUE` takes:
 * the GLSL built-in constants (gl_MaxVertexUniformVectors, ...) and lanevm's
 * own (maxTemporaryRegisters, maxLoopIterations, ...); docs/embedding.md
 * lists them. They apply to programs created afterwards and to draws. */
lvm_status lvm_context_set_limit(lvm_context* context, const char* name, int64_t value);
lvm_status lvm_context_get_limit(const lvm_context* context, const char* name, int64_t* value);
/* Every GLSL limit at the OpenGL ES 2.0 minimum, for portability checks. */
lvm_status lvm_context_use_es2_minimum_limits(lvm_context* context);

/* --------------------------------------------------------------- program */

typedef enum lvm_stage { LVM_STAGE_VERTEX = 0, LVM_STAGE_FRAGMENT = 1, LVM_STAGE_MAX_ENUM = 0x7fffffff } lvm_stage;

/* LVM_MODE_AUTO is strict (GLSL ES 1.00 Appendix A) for #version 100 shaders
 * and relaxed for every other version. */
typedef enum lvm_mode {
  LVM_MODE_AUTO = 0, LVM_MODE_STRICT = 1, LVM_MODE_RELAXED = 2, LVM_MODE_MAX_ENUM = 0x7fffffff
} lvm_mode;

typedef enum lvm_source_kind {
  LVM_SOURCE_NONE = 0,  /* no shader for this stage */
  LVM_SOURCE_GLSL = 1,  /* GLSL text; size 0 means NUL-terminated */
  LVM_SOURCE_SPIRV = 2, /* a SPIR-V binary (OpenGL dialect, as glslang emits it); size in bytes */
  LVM_SOURCE_LVM = 3,   /* a .lvm file's bytes, verified before use */
  LVM_SOURCE_MAX_ENUM = 0x7fffffff
} lvm_source_kind;

typedef struct lvm_shader_desc {
  lvm_source_kind kind;
  const void* data;
  size_t size;
  const char* name;  /* the file name in diagnostics; may be NULL */
} lvm_shader_desc;

enum {
  LVM_PROGRAM_NO_OPTIMIZE = 1u << 0,  /* glslang's SPIR-V with calls inlined, nothing else */
  LVM_PROGRAM_NO_PRESHADER = 1u << 1, /* uniform expressions computed per invocation */
  LVM_PROGRAM_TRACE = 1u << 2,        /* keep each compiler pass's output, for lvm_program_trace */
  /* GLSL ES 1.00 as WebGL 1.0 restricts it: ES 1.00 only, strict, webgl_
   * names reserved, 256-character identifiers, structs 4 deep, WebGL's
   * extensions, line continuation (docs/embedding.md lists the rules) */
  LVM_PROGRAM_WEBGL1 = 1u << 3,
  /* mediump and lowp float values rounded to IEEE half precision where they
   * are made (range, precision, subnormals), as a mobile GPU computes them;
   * without it every value is highp */
  LVM_PROGRAM_EMULATE_PRECISION = 1u << 4,
  /* local variables kept in registers of their own and named (glslang's
   * SPIR-V, unoptimised), so that lvm_state_set_trace shows them by name; a
   * program's .lvm file does not keep the names */
  LVM_PROGRAM_NAME_LOCALS = 1u << 5
};

typedef struct lvm_program_desc {
  lvm_shader_desc vertex;
  lvm_shader_desc fragment;  /* kind LVM_SOURCE_NONE for a vertex-only program */
  lvm_mode mode;
  uint32_t flags;            /* LVM_PROGRAM_* */
} lvm_program_desc;

typedef struct lvm_program lvm_program;

/* Compiles and links. On LVM_ERROR_COMPILE or LVM_ERROR_LINK,
 * lvm_last_error() holds the whole log. Compiling the same source
 * with the same options and limits again is served from the context's
 * cache. Warnings of a successful compile are in lvm_program_log. */
lvm_status lvm_program_create(lvm_context* context, const lvm_program_desc* desc, lvm_program** program);
void lvm_program_destroy(lvm_program* program);

int lvm_program_has_stage(const lvm_program* program, lvm_stage stage);
/* The diagnostics of the compile (warnings), one a line; "" when none. */
const char* lvm_program_log(const lvm_program* program);

/* GL's types, with GL's numbers: LVM_FLOAT_VEC4 is GL_FLOAT_VEC4. */
typedef enum lvm_type {
  LVM_FLOAT = 0x1406, LVM_FLOAT_VEC2 = 0x8B50, LVM_FLOAT_VEC3 = 0x8B51, LVM_FLOAT_VEC4 = 0x8B52,
  LVM_INT = 0x1404, LVM_INT_VEC2 = 0x8B53, LVM_INT_VEC3 = 0x8B54, LVM_INT_VEC4 = 0x8B55,
  LVM_UNSIGNED_INT = 0x1405, LVM_UNSIGNED_INT_VEC2 = 0x8DC6, LVM_UNSIGNED_INT_VEC3 = 0x8DC7,
  LVM_UNSIGNED_INT_VEC4 = 0x8DC8,
  LVM_BOOL = 0x8B56, LVM_BOOL_VEC2 = 0x8B57, LVM_BOOL_VEC3 = 0x8B58, LVM_BOOL_VEC4 = 0x8B59,
  LVM_FLOAT_MAT2 = 0x8B5A, LVM_FLOAT_MAT3 = 0x8B5B, LVM_FLOAT_MAT4 = 0x8B5C,
  LVM_FLOAT_MAT2x3 = 0x8B65, LVM_FLOAT_MAT2x4 = 0x8B66, LVM_FLOAT_MAT3x2 = 0x8B67,
  LVM_FLOAT_MAT3x4 = 0x8B68, LVM_FLOAT_MAT4x2 = 0x8B69, LVM_FLOAT_MAT4x3 = 0x8B6A,
  LVM_SAMPLER_2D = 0x8B5E, LVM_SAMPLER_CUBE = 0x8B60, LVM_SAMPLER_3D = 0x8B5F, LVM_SAMPLER_2D_ARRAY = 0x8DC1,
  LVM_SAMPLER_2D_SHADOW = 0x8B62, LVM_SAMPLER_CUBE_SHADOW = 0x8DC5, LVM_SAMPLER_2D_ARRAY_SHADOW = 0x8DC4,
  LVM_INT_SAMPLER_2D = 0x8DCA, LVM_INT_SAMPLER_3D = 0x8DCB, LVM_INT_SAMPLER_CUBE = 0x8DCC,
  LVM_INT_SAMPLER_2D_ARRAY = 0x8DCF, LVM_UNSIGNED_INT_SAMPLER_2D = 0x8DD2, LVM_UNSIGNED_INT_SAMPLER_3D = 0x8DD3,
  LVM_UNSIGNED_INT_SAMPLER_CUBE = 0x8DD4, LVM_UNSIGNED_INT_SAMPLER_2D_ARRAY = 0x8DD7,
  LVM_TYPE_MAX_ENUM = 0x7fffffff
} lvm_type;

/* The GLSL spelling of a type: "vec4", "mat2x3", "samplerCube"; "" for a number that is no type. */
const char* lvm_type_name(lvm_type type);
/* The 32-bit words one value of a type takes (a mat3: 9; a sampler: 1), and
 * those of one column (a mat2x3: 3; a vector or scalar: all of it), which
 * is lvm_input_pointer's `size` for a matrix input; 0 for no type. */
uint32_t lvm_type_components(lvm_type type);
uint32_t lvm_type_column_size(lvm_type type);

typedef enum lvm_precision {
  LVM_PRECISION_NONE = 0, LVM_PRECISION_LOW = 1, LVM_PRECISION_MEDIUM = 2, LVM_PRECISION_HIGH = 3,
  LVM_PRECISION_MAX_ENUM = 0x7fffffff
} lvm_precision;

/* A fragment input's interpolation qualifier (GLSL ES 3.00 §4.3.9); integer
 * inputs are flat. */
typedef enum lvm_interpolation {
  LVM_INTERPOLATION_SMOOTH = 0, LVM_INTERPOLATION_FLAT = 1, LVM_INTERPOLATION_MAX_ENUM = 0x7fffffff
} lvm_interpolation;

/* An active variable, as glGetActiveUniform and glGetActiveAttrib tell it.
 * The name is valid while the program lives. */
typedef struct lvm_variable_info {
  const char* name;       /* "light.position", "palette" (an array by its bare name), "gl_Position" */
  lvm_type type;
  uint32_t array_size;    /* 0 for a non-array */
  int32_t location;       /* uniforms: the first element's; inputs and outputs: their index */
  lvm_precision precision;
  /* Fragment inputs: how the plane path (lvm_draw_quads) fills it, and the
   * first of its planes in a primitive's `planes`, one a component; -1 for
   * gl_FragCoord, gl_FrontFacing and gl_PointCoord, which the VM derives.
   * Other variables: smooth, -1. */
  lvm_interpolation interpolation;
  int32_t plane;
  /* An input's or output's layout(location = n) as declared (ES 3.00): a
   * fragment output's draw buffer. -1 where none was declared (a lone
   * output, gl_FragColor and gl_FragData draw into buffer 0) and for
   * uniforms. */
  int32_t layout_location;
} lvm_variable_info;

/* Uniforms, as glGetUniformLocation: "light.position", "u_lights[2].color",
 * "palette[3]" (an element: the first element's location plus 3),
 * "palette" or "palette[0]". -1 for a name that is not an active uniform;
 * every setter ignores location -1, as GL does. A uniform both stages
 * declare has one location. */
int32_t lvm_uniform_location(const lvm_program* program, const char* name);
uint32_t lvm_active_uniform_count(const lvm_program* program);
lvm_status lvm_active_uniform(const lvm_program* program, uint32_t index, lvm_variable_info* info);
/* The uniform a location names (an array element's: the array), and the
 * element in *element (may be NULL); LVM_ERROR_NOT_FOUND for none. */
lvm_status lvm_uniform_at(const lvm_program* program, int32_t location, lvm_variable_info* info, uint32_t* element);

/* A stage's inputs (the vertex stage's are its attributes; the fragment
 * stage's its varyings and gl_FragCoord, gl_FrontFacing, gl_PointCoord) and
 * outputs (varyings, gl_Position, gl_PointSize; gl_FragColor, gl_FragData,
 * ES 3.00 outs), each by index. A location is -1 for a name the stage does
 * not have or does not use; the functions that take an input's or output's
 * index accept -1 (as uint32_t) and ignore it, as glUniform ignores -1. */
int32_t lvm_input_location(const lvm_program* program, lvm_stage stage, const char* name);
uint32_t lvm_input_count(const lvm_program* program, lvm_stage stage);
lvm_status lvm_input(const lvm_program* program, lvm_stage stage, uint32_t index, lvm_variable_info* info);
int32_t lvm_output_location(const lvm_program* program, lvm_stage stage, const char* name);
uint32_t lvm_output_count(const lvm_program* program, lvm_stage stage);
lvm_status lvm_output(const lvm_program* program, lvm_stage stage, uint32_t index, lvm_variable_info* info);

/* Whether the shaders declare a uniform or a stage's input or output of
 * that name, used or not: a name that has no location but is declared is
 * inactive (the optimiser removed it). GL accepts an inactive name and
 * ignores it, and so do the C++ wrapper's setters by name, while they
 * refuse a name no shader declares. Struct roots and array elements count
 * ("light", "tex[1]"). */
int lvm_declares_uniform(const lvm_program* program, const char* name);
int lvm_declares_input(const lvm_program* program, lvm_stage stage, const char* name);
int lvm_declares_output(const lvm_program* program, lvm_stage stage, const char* name);

/* GLSL ES 3.00 uniform blocks, by block name ("Transform"); -1 if none.
 * `size` is the bytes its std140 buffer must have. */
int32_t lvm_uniform_block_index(const lvm_program* program, const char* name);
lvm_status lvm_uniform_block_size(const lvm_program* program, uint32_t block, size_t* size);

/* The tools' view: the bytecode as text with source lines, the program as
 * a .lvm file, and the SPIR-V it was lowered from (words and assembly).
 * Valid while the program lives; NULL (and 0) for a stage it lacks, or
 * SPIR-V for a program made from a .lvm file. */
const char* lvm_program_disassembly(const lvm_program* program, lvm_stage stage);
const uint8_t* lvm_program_lvm(const lvm_program* program, lvm_stage stage, size_t* size);

/* The whole program as one .lvm file, to ship and load without the
 * compiler (lvm_program_create with it as the vertex shader's LVM_SOURCE_LVM
 * data, and no fragment shader): both stages linked, or the one the program
 * has. A .lvm file keeps the shader's source text, its name and the line
 * table, for disassembly, traces and profiles by source line;
 * LVM_SAVE_STRIP leaves them out (and runs the same). Valid while the
 * program lives. */
enum { LVM_SAVE_STRIP = 1u << 0 };
const uint8_t* lvm_program_save(const lvm_program* program, uint32_t flags, size_t* size);
/* Which stages a .lvm file holds, without loading it: 1 << LVM_STAGE_VERTEX
 * and 1 << LVM_STAGE_FRAGMENT ORed; LVM_ERROR_INVALID_PROGRAM for bytes
 * that are not a .lvm file. */
lvm_status lvm_lvm_stages(const void* data, size_t size, uint32_t* stages);
const uint32_t* lvm_program_spirv(const lvm_program* program, lvm_stage stage, size_t* word_count);
const char* lvm_program_spirv_assembly(const lvm_program* program, lvm_stage stage);
/* The instruction set as a Markdown table. */
const char* lvm_opcode_table(void);

/* The compiler's passes whose output a program made with LVM_PROGRAM_TRACE
 * keeps, in the order they run: "preprocess", "spirv", "spirv-opt",
 * "lower", then the IR passes; NULL past the last, and always NULL in the
 * core library, which has no compiler. */
const char* lvm_compiler_pass(uint32_t index);
/* A stage's output of that pass, as text (the preprocessed source, SPIR-V
 * assembly, or the IR: compiler/IrText.h); valid while the program lives.
 * NULL for a pass that did not run (spirv-opt with LVM_PROGRAM_NO_OPTIMIZE,
 * anything for a .lvm file) or a program made without LVM_PROGRAM_TRACE. */
const char* lvm_program_trace(const lvm_program* program, lvm_stage stage, const char* pass);

/* A stage's bytecode sizes, as `lanevm compile` reports them. */
typedef struct lvm_program_stats {
  size_t code_bytes, preshader_bytes, constant_bytes;
  size_t spirv_bytes;             /* 0 for a program made from a .lvm file */
  uint32_t temporary_registers;
} lvm_program_stats;
lvm_status lvm_program_stats_get(const lvm_program* program, lvm_stage stage, lvm_program_stats* stats);


/* --------------------------------------------------------------- texture */

typedef struct lvm_texture lvm_texture;

typedef enum lvm_texture_target {
  LVM_TEXTURE_2D = 0x0DE1, LVM_TEXTURE_CUBE_MAP = 0x8513, LVM_TEXTURE_3D = 0x806F, LVM_TEXTURE_2D_ARRAY = 0x8C1A,
  LVM_TEXTURE_TARGET_MAX_ENUM = 0x7fffffff
} lvm_texture_target;

/* Upload formats, GL's names (and the numbers of their internal formats).
 * Each converts once, at upload, into what the VM samples. */
typedef enum lvm_texture_format {
  LVM_RGBA8 = 0x8058,       /* 4 unsigned bytes */
  LVM_RGB8 = 0x8051,        /* 3 unsigned bytes */
  LVM_RGB565 = 0x8D62,      /* one uint16: r 5, g 6, b 5 bits from the top */
  LVM_RGBA4 = 0x8056,       /* one uint16: r g b a, 4 bits each from the top */
  LVM_RGB5_A1 = 0x8057,     /* one uint16: r g b 5 bits, a 1 bit */
  LVM_LUMINANCE = 0x1909,   /* 1 unsigned byte: (l, l, l, 1) */
  LVM_LUMINANCE_ALPHA = 0x190A,
  LVM_ALPHA = 0x1906,       /* 1 unsigned byte: (0, 0, 0, a) */
  LVM_RGBA16F = 0x881A,     /* 4 half floats */
  LVM_RGBA32F = 0x8814,     /* 4 floats */
  LVM_SRGB8 = 0x8C41,       /* 3 unsigned bytes, sRGB-encoded: decoded to linear (GL ES 3.0 3.8.15) before filtering */
  LVM_SRGB8_ALPHA8 = 0x8C43,  /* 4 unsigned bytes, RGB sRGB-encoded, alpha linear */
  /* Depth, for shadow samplers (and sampled as (d, 0, 0, 1) otherwise): */
  LVM_DEPTH_COMPONENT16 = 0x81A5,   /* one uint16, d / 65535 */
  LVM_DEPTH_COMPONENT24 = 0x81A6,   /* one uint32 as GL's UNSIGNED_INT: its top 24 bits, d / (2^24 - 1) */
  LVM_DEPTH_COMPONENT32F = 0x8CAC,  /* one float, kept as it is (a reference is not clamped) */
  /* Integer formats, for isampler and usampler: 1 to 4 components of 8,
   * 16 or 32-bit signed (I) or unsigned (UI) ints, sampled unconverted,
   * (0, 0, 0, 1) in the missing ones; NEAREST filters only, no mipmap
   * generation (GL ES 3.0's rules). */
  LVM_R8I = 0x8231, LVM_R8UI = 0x8232, LVM_R16I = 0x8233, LVM_R16UI = 0x8234, LVM_R32I = 0x8235, LVM_R32UI = 0x8236,
  LVM_RG8I = 0x8237, LVM_RG8UI = 0x8238, LVM_RG16I = 0x8239, LVM_RG16UI = 0x823A, LVM_RG32I = 0x823B,
  LVM_RG32UI = 0x823C, LVM_RGB8I = 0x8D8F, LVM_RGB8UI = 0x8D7D, LVM_RGB16I = 0x8D89, LVM_RGB16UI = 0x8D77,
  LVM_RGB32I = 0x8D83, LVM_RGB32UI = 0x8D71, LVM_RGBA8I = 0x8D8E, LVM_RGBA8UI = 0x8D7C, LVM_RGBA16I = 0x8D88,
  LVM_RGBA16UI = 0x8D76, LVM_RGBA32I = 0x8D82, LVM_RGBA32UI = 0x8D70,
  LVM_TEXTURE_FORMAT_MAX_ENUM = 0x7fffffff
} lvm_texture_format;

/* Faces of a cube map, GL's order and numbers; 2D textures take LVM_FACE_2D
 * (and 3D and 2D array textures, through lvm_texture_image_3d). */
typedef enum lvm_face {
  LVM_FACE_2D = 0,
  LVM_FACE_POSITIVE_X = 0x8515, LVM_FACE_NEGATIVE_X = 0x8516, LVM_FACE_POSITIVE_Y = 0x8517,
  LVM_FACE_NEGATIVE_Y = 0x8518, LVM_FACE_POSITIVE_Z = 0x8519, LVM_FACE_NEGATIVE_Z = 0x851A,
  LVM_FACE_MAX_ENUM = 0x7fffffff
} lvm_face;

typedef enum lvm_texture_param {
  LVM_TEXTURE_MIN_FILTER = 0x2801, LVM_TEXTURE_MAG_FILTER = 0x2800,
  LVM_TEXTURE_WRAP_S = 0x2802, LVM_TEXTURE_WRAP_T = 0x2803, LVM_TEXTURE_WRAP_R = 0x8072,
  LVM_TEXTURE_COMPARE_MODE = 0x884C, LVM_TEXTURE_COMPARE_FUNC = 0x884D,
  /* A cube map's: 1 (the default) filters LINEAR across face edges, as
   * GL ES 3.0 always does (3.8.9.1); 0 samples each face alone, clamped to
   * its edges, as GL ES 2.0 does. */
  LVM_TEXTURE_CUBE_MAP_SEAMLESS = 0x884F,
  /* GL ES 3.0's: the levels sampled are BASE_LEVEL (0) to MAX_LEVEL
   * (1000), and completeness counts from the base; the level of detail is
   * clamped to MIN_LOD (-1000) and MAX_LOD (1000), as floats in whole
   * numbers here; SWIZZLE_R to _A pick each result component (LVM_RED,
   * LVM_GREEN, LVM_BLUE, LVM_ALPHA, LVM_ZERO or LVM_ONE). */
  LVM_TEXTURE_BASE_LEVEL = 0x813C, LVM_TEXTURE_MAX_LEVEL = 0x813D, LVM_TEXTURE_MIN_LOD = 0x813A,
  LVM_TEXTURE_MAX_LOD = 0x813B, LVM_TEXTURE_SWIZZLE_R = 0x8E42, LVM_TEXTURE_SWIZZLE_G = 0x8E43,
  LVM_TEXTURE_SWIZZLE_B = 0x8E44, LVM_TEXTURE_SWIZZLE_A = 0x8E45,
  LVM_TEXTURE_PARAM_MAX_ENUM = 0x7fffffff
} lvm_texture_param;

/* Parameter values, GL's numbers. */
enum {
  LVM_NEAREST = 0x2600, LVM_LINEAR = 0x2601,
  LVM_NEAREST_MIPMAP_NEAREST = 0x2700, LVM_LINEAR_MIPMAP_NEAREST = 0x2701,
  LVM_NEAREST_MIPMAP_LINEAR = 0x2702, LVM_LINEAR_MIPMAP_LINEAR = 0x2703,
  LVM_REPEAT = 0x2901, LVM_CLAMP_TO_EDGE = 0x812F, LVM_MIRRORED_REPEAT = 0x8370,
  /* TEXTURE_COMPARE_MODE (NONE, the default, or COMPARE_REF_TO_TEXTURE) and
   * TEXTURE_COMPARE_FUNC (LEQUAL the default): a shadow sampler's lookup
   * compares its reference with each texel's depth, 1 passing and 0
   * failing, and filters the results (GL ES 3.0 3.8.16). With the mode
   * NONE, a shadow lookup gives the depth. */
  LVM_NONE = 0, LVM_COMPARE_REF_TO_TEXTURE = 0x884E,
  LVM_NEVER = 0x0200, LVM_LESS = 0x0201, LVM_EQUAL = 0x0202, LVM_LEQUAL = 0x0203, LVM_GREATER = 0x0204,
  LVM_NOTEQUAL = 0x0205, LVM_GEQUAL = 0x0206, LVM_ALWAYS = 0x0207,
  LVM_RED = 0x1903, LVM_GREEN = 0x1904, LVM_BLUE = 0x1905, LVM_ZERO = 0, LVM_ONE = 1  /* and LVM_ALPHA, GL's 0x1906 */
};

/* A texture starts with no image (incomplete: it samples (0, 0, 0, 1), as
 * GLES says), filters NEAREST_MIPMAP_LINEAR and LINEAR, wrap REPEAT. */
lvm_status lvm_texture_create(lvm_context* context, lvm_texture_target target, lvm_texture** texture);
void lvm_texture_destroy(lvm_texture* texture);

/* glTexImage2D: `data` holds height rows of width texels, rows from t = 0,
 * tightly packed (bytes: width * height * the format's texel size; checked
 * against `size`). A cube map's faces must be square. A width or height of
 * 0 is an empty level, as in GL (data may be NULL): a texture whose level 0
 * is empty is incomplete. */
lvm_status lvm_texture_image(lvm_texture* texture, lvm_face face, uint32_t level, lvm_texture_format format,
                             uint32_t width, uint32_t height, const void* data, size_t size);
/* glTexImage3D, for a 3D texture or a 2D array: `depth` slices (or
 * layers) of height rows of width texels, slice 0 first, each as
 * lvm_texture_image's. A 3D texture's levels shrink in depth too; a 2D
 * array's layers keep their count at every level. Other targets refuse it. */
lvm_status lvm_texture_image_3d(lvm_texture* texture, uint32_t level, lvm_texture_format format, uint32_t width,
                                uint32_t height, uint32_t depth, const void* data, size_t size);
/* glGenerateMipmap: every level below the base from level 0, by 2x2 box
 * filtering (2x2x2 for a 3D texture; each layer alone for a 2D array). */
lvm_status lvm_texture_generate_mipmap(lvm_texture* texture);
lvm_status lvm_texture_parameter(lvm_texture* texture, lvm_texture_param parameter, int32_t value);
/* 1 when complete by GLES 3.0's rules (the mip chain the filter needs,
 * square cube faces of one size), else 0. */
int lvm_texture_complete(const lvm_texture* texture);

/* ----------------------------------------------------------------- state */

typedef struct lvm_state lvm_state;

/* Uniforms start at 0 (gl_DepthRange at near 0, far 1), inputs at GL's
 * current value (0, 0, 0, 1) and disabled, no outputs are written and no
 * textures are bound. The state holds a reference to the program. */
lvm_status lvm_state_create(const lvm_program* program, lvm_state** state);
void lvm_state_destroy(lvm_state* state);
/* The state's program: a handle that lives as long as the state. */
const lvm_program* lvm_state_program(const lvm_state* state);

/* glUniform*: the setter must match the uniform's type (the f forms set
 * floats and bools, the i forms ints, bools and sampler units, the ui forms
 * uints and bools), count > 1 only for arrays (elements past the end are
 * ignored, as GL does), and a sampler unit must be below
 * gl_MaxCombinedTextureImageUnits. */
lvm_status lvm_uniform1f(lvm_state* state, int32_t location, float x);
lvm_status lvm_uniform2f(lvm_state* state, int32_t location, float x, float y);
lvm_status lvm_uniform3f(lvm_state* state, int32_t location, float x, float y, float z);
lvm_status lvm_uniform4f(lvm_state* state, int32_t location, float x, float y, float z, float w);
lvm_status lvm_uniform1i(lvm_state* state, int32_t location, int32_t x);
lvm_status lvm_uniform2i(lvm_state* state, int32_t location, int32_t x, int32_t y);
lvm_status lvm_uniform3i(lvm_state* state, int32_t location, int32_t x, int32_t y, int32_t z);
lvm_status lvm_uniform4i(lvm_state* state, int32_t location, int32_t x, int32_t y, int32_t z, int32_t w);
lvm_status lvm_uniform1ui(lvm_state* state, int32_t location, uint32_t x);
lvm_status lvm_uniform2ui(lvm_state* state, int32_t location, uint32_t x, uint32_t y);
lvm_status lvm_uniform3ui(lvm_state* state, int32_t location, uint32_t x, uint32_t y, uint32_t z);
lvm_status lvm_uniform4ui(lvm_state* state, int32_t location, uint32_t x, uint32_t y, uint32_t z, uint32_t w);
lvm_status lvm_uniform1fv(lvm_state* state, int32_t location, uint32_t count, const float* values);
lvm_status lvm_uniform2fv(lvm_state* state, int32_t location, uint32_t count, const float* values);
lvm_status lvm_uniform3fv(lvm_state* state, int32_t location, uint32_t count, const float* values);
lvm_status lvm_uniform4fv(lvm_state* state, int32_t location, uint32_t count, const float* values);
lvm_status lvm_uniform1iv(lvm_state* state, int32_t location, uint32_t count, const int32_t* values);
lvm_status lvm_uniform2iv(lvm_state* state, int32_t location, uint32_t count, const int32_t* values);
lvm_status lvm_uniform3iv(lvm_state* state, int32_t location, uint32_t count, const int32_t* values);
lvm_status lvm_uniform4iv(lvm_state* state, int32_t location, uint32_t count, const int32_t* values);
lvm_status lvm_uniform1uiv(lvm_state* state, int32_t location, uint32_t count, const uint32_t* values);
lvm_status lvm_uniform2uiv(lvm_state* state, int32_t location, uint32_t count, const uint32_t* values);
lvm_status lvm_uniform3uiv(lvm_state* state, int32_t location, uint32_t count, const uint32_t* values);
lvm_status lvm_uniform4uiv(lvm_state* state, int32_t location, uint32_t count, const uint32_t* values);
/* glUniformMatrix*fv: column-major unless `transpose` is non-zero. */
lvm_status lvm_uniform_matrix2fv(lvm_state* state, int32_t location, uint32_t count, int transpose, const float* values);
lvm_status lvm_uniform_matrix3fv(lvm_state* state, int32_t location, uint32_t count, int transpose, const float* values);
lvm_status lvm_uniform_matrix4fv(lvm_state* state, int32_t location, uint32_t count, int transpose, const float* values);
lvm_status lvm_uniform_matrix2x3fv(lvm_state* state, int32_t location, uint32_t count, int transpose, const float* values);
lvm_status lvm_uniform_matrix3x2fv(lvm_state* state, int32_t location, uint32_t count, int transpose, const float* values);
lvm_status lvm_uniform_matrix2x4fv(lvm_state* state, int32_t location, uint32_t count, int transpose, const float* values);
lvm_status lvm_uniform_matrix4x2fv(lvm_state* state, int32_t location, uint32_t count, int transpose, const float* values);
lvm_status lvm_uniform_matrix3x4fv(lvm_state* state, int32_t location, uint32_t count, int transpose, const float* values);
lvm_status lvm_uniform_matrix4x3fv(lvm_state* state, int32_t location, uint32_t count, int transpose, const float* values);
/* Any uniform from numbers, converted to its type as a JSON reader or a
 * scripting language needs: floats rounded to float32, ints and uints
 * whole and in range, bools true when non-zero. `count` numbers make
 * count / components elements. */
lvm_status lvm_uniform_numbers(lvm_state* state, int32_t location, size_t count, const double* values);
/* A uniform block's whole buffer, read in its std140 layout; `size` at
 * least the block's size. */
lvm_status lvm_uniform_block(lvm_state* state, uint32_t block, const void* data, size_t size);
/* glDepthRangef: what gl_DepthRange reads (near, far, far - near), each clamped to [0, 1]. */
lvm_status lvm_depth_range(lvm_state* state, float near_value, float far_value);

/* Texture units; sampler uniforms name units with lvm_uniform1i. NULL
 * unbinds. A unit whose texture is incomplete or of the other target
 * samples (0, 0, 0, 1). The state holds a reference to the texture. */
lvm_status lvm_bind_texture(lvm_state* state, uint32_t unit, const lvm_texture* texture);

/* Component types of vertex inputs, GL's numbers. */
typedef enum lvm_component_type {
  LVM_COMPONENT_BYTE = 0x1400, LVM_COMPONENT_UNSIGNED_BYTE = 0x1401, LVM_COMPONENT_SHORT = 0x1402,
  LVM_COMPONENT_UNSIGNED_SHORT = 0x1403, LVM_COMPONENT_INT = 0x1404, LVM_COMPONENT_UNSIGNED_INT = 0x1405,
  LVM_COMPONENT_FLOAT = 0x1406, LVM_COMPONENT_HALF_FLOAT = 0x140B,
  LVM_COMPONENT_FIXED = 0x140C, /* 16.16 fixed point */
  LVM_COMPONENT_MAX_ENUM = 0x7fffffff
} lvm_component_type;

/* glVertexAttribPointer for a stage's input `index` (lvm_input_location):
 * `size` components (1 to 4 whatever the input's type, as in GL: those
 * past the input's are dropped, the missing come from (0, 0, 0, 1)) of `type`,
 * normalised or not, `stride` bytes apart (0: tightly packed), vertex 0 at
 * `offset` bytes into a buffer of `buffer_size` bytes. It enables the
 * input. A float input takes any type; an int or uint input only integer
 * types, unnormalised (glVertexAttribIPointer). A draw that would read
 * past the buffer fails before it starts. A matrix input takes its columns
 * one after another in each vertex. */
lvm_status lvm_input_pointer(lvm_state* state, lvm_stage stage, uint32_t index, int32_t size,
                             lvm_component_type type, int normalized, size_t stride, const void* buffer,
                             size_t buffer_size, size_t offset);
/* The input reads its constant value instead (glDisableVertexAttribArray). */
lvm_status lvm_disable_input(lvm_state* state, lvm_stage stage, uint32_t index);
/* A disabled input's constant value (glVertexAttrib4f, glVertexAttribI4i, glVertexAttribI4ui). */
lvm_status lvm_input_value4f(lvm_state* state, lvm_stage stage, uint32_t index, float x, float y, float z, float w);
lvm_status lvm_input_value4i(lvm_state* state, lvm_stage stage, uint32_t index, int32_t x, int32_t y, int32_t z,
                             int32_t w);
lvm_status lvm_input_value4ui(lvm_state* state, lvm_stage stage, uint32_t index, uint32_t x, uint32_t y, uint32_t z,
                              uint32_t w);

/* Where output `index` (lvm_output_location) of a stage is written: one
 * 32-bit word per component (float, int or uint by its type), an
 * invocation's components together, invocations `stride` bytes apart (0:
 * tightly packed). An interleaved vertex is one buffer, each output at its
 * offset, with one stride; a buffer per output is tightly packed. NULL
 * stops writing the output. The draw checks `buffer_size`. */
lvm_status lvm_output_buffer(lvm_state* state, lvm_stage stage, uint32_t index, void* buffer, size_t stride,
                             size_t buffer_size);
/* Or planar (SoA), as SIMD code reads it: component c of invocation i at
 * buffer + c * plane_stride + 4 * i bytes, so that each component is an
 * array of words (x x x ..., y y y ...). A draw fails if its invocations do
 * not fit in a plane. The fastest form to write. */
lvm_status lvm_output_planes(lvm_state* state, lvm_stage stage, uint32_t index, void* buffer, size_t plane_stride,
                             size_t buffer_size);
/* Fragment shaders: one byte per invocation, 1 where it was discarded. */
lvm_status lvm_discard_buffer(lvm_state* state, uint8_t* flags, size_t size);

/* --------------------------------------------------------------- drawing */

/* Runs invocations first .. first + count - 1 of a stage: vertex i reads its
 * inputs at vertex i (gl_VertexID = i) and writes its outputs at position i
 * of each output buffer; fragment i likewise. Split across the context's
 * threads; the results are the same bits on any number of threads.
 *
 * Fragments run in 2x2 quads: fragments first + 4k .. first + 4k + 3 are
 * the pixels (x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1) of one quad,
 * and dFdx, dFdy, fwidth and the level of detail of texture lookups are
 * differences within it (dFdx: the right pixel's value minus the left's in
 * each row; dFdy: the upper row's minus the lower's, y growing upwards as
 * gl_FragCoord's does). A quad pixel outside the primitive (a helper) is
 * run like the others, with its inputs extrapolated; the caller ignores its
 * outputs. A fragment that has discarded or returned no longer counts: its
 * neighbours take their own value in its place, so that their derivative
 * across it is 0. `count` need not be a multiple of 4: the pixels a last,
 * partial quad lacks count as such fragments.
 *
 * An invocation whose loops take more than maxLoopIterations iterations in
 * all stops there and writes nothing; every other invocation runs to its
 * end and writes its outputs as if the draw had succeeded, on every backend
 * and thread count alike. The draw then fails with LVM_ERROR_EXECUTION,
 * naming the first such invocation. (Staging every output to write nothing
 * would double what every draw writes, to serve the failing ones.) */
lvm_status lvm_draw(lvm_state* state, lvm_stage stage, size_t first, size_t count);

typedef enum lvm_index_type {
  LVM_INDEX_UINT8 = 0x1401, LVM_INDEX_UINT16 = 0x1403, LVM_INDEX_UINT32 = 0x1405,
  LVM_INDEX_MAX_ENUM = 0x7fffffff
} lvm_index_type;

/* The vertex stage for the vertices `count` indices name, each shaded once
 * however often it is named, its outputs at its index. */
lvm_status lvm_draw_indexed(lvm_state* state, const void* indices, lvm_index_type type, size_t count);

/* --------------------------------------------- the plane path (fragments) */

/* A rasterizer's way to shade: it describes each primitive once, as planes
 * over the window, and hands over 2x2 quads with their coverage; the VM
 * evaluates every input at every pixel in SIMD, straight into its
 * registers, so that no fragment row is written, copied or transposed.
 * docs/embedding.md's "Writing a rasterizer" walks through it. */

/* A value over the window: at a pixel centre (x, y) = (i + 0.5, j + 0.5) it
 * is (a0 + dadx * (x - origin_x)) + dady * (y - origin_y), in float, in that
 * order, the primitive's origin being near the primitive so that a0 is
 * precise. */
typedef struct lvm_plane {
  float a0, dadx, dady;
} lvm_plane;

/* One primitive. A smooth input is its plane of value / w times w, w being
 * 1 over the plane of 1 / w: perspective-correct (an inv_w of (1, 0, 0)
 * interpolates affinely);
 * a flat input's plane has its value's 32 bits in a0 (an int or uint
 * reinterpreted), from the provoking vertex. `planes` holds
 * lvm_fragment_plane_count of them: input i's components from its info's
 * `plane`. The VM derives gl_FragCoord (x, y, the z plane, the 1 / w
 * plane), gl_FrontFacing and gl_PointCoord ((0.5 + (x - point_x) /
 * point_size, 0.5 - (y - point_y) / point_size); (0, 0) where point_size
 * is 0, for a primitive that is not a point). */
typedef struct lvm_primitive {
  float origin_x, origin_y;
  lvm_plane inv_w;
  lvm_plane z;
  const lvm_plane* planes;
  int front_facing;
  float point_x, point_y, point_size;
} lvm_primitive;

/* A 2x2 quad: lanes 0 to 3 are the pixels (x, y), (x + 1, y), (x, y + 1),
 * (x + 1, y + 1); coverage bit l is set for a lane the primitive covers. */
typedef struct lvm_quad {
  int32_t x, y;
  uint32_t primitive;  /* into the draw's primitives */
  uint32_t coverage;   /* 0 to 15 */
} lvm_quad;

/* The planes a primitive holds for the program's fragment inputs. */
uint32_t lvm_fragment_plane_count(const lvm_program* program);

/* What a stage's shader does that a rasterizer schedules around: it may
 * discard (so a depth test cannot come first), it writes gl_FragDepth, it
 * takes derivatives (dFdx, dFdy, fwidth, or a fragment shader's implicit
 * texture level of detail), so that a quad's helpers matter. */
enum {
  LVM_STAGE_DISCARDS = 1u << 0,
  LVM_STAGE_WRITES_DEPTH = 1u << 1,
  LVM_STAGE_TAKES_DERIVATIVES = 1u << 2
};
uint32_t lvm_program_stage_flags(const lvm_program* program, lvm_stage stage);

/* The fragment stage over quads: invocation 4q + l is lane l of quads[q],
 * its outputs written where lvm_draw writes invocation 4q + l, each
 * output's and the discard buffer's sizes checked for all of them first.
 * An uncovered lane (a helper) runs, for derivatives, and writes no output;
 * nor does a lane that discards. `coverage` (NULL, or quad_count bytes)
 * receives each quad's coverage less its discarded lanes. Fails before
 * anything runs for a quad whose primitive is not below primitive_count, a
 * coverage above 15, or a pixel 2^24 or more from (0, 0). The fragment
 * stage's input pointers are not read: the planes are its inputs. */
lvm_status lvm_draw_quads(lvm_state* state, const lvm_primitive* primitives, size_t primitive_count,
                          const lvm_quad* quads, size_t quad_count, uint8_t* coverage);

/* Output `index` as an RGBA8 colour: one word an invocation, at `stride`
 * bytes apart (0: 4), of four bytes r, g, b, a, each floor(clamp(v, 0, 1) *
 * 255 + 0.5) (NaN as 0), an output of fewer components taking the rest
 * from (0, 0, 0, 1): what an RGBA8 colour buffer holds. An array output
 * (ES 3.00 `out vec4 colors[n]`, one colour a draw buffer) writes element
 * e of invocation i at buffer + e * element_stride + i * stride
 * (element_stride 0: 4, the elements side by side); the elements of all
 * the invocations a draw writes must not overlap. */
lvm_status lvm_output_rgba8(lvm_state* state, lvm_stage stage, uint32_t index, void* buffer, size_t stride,
                            size_t element_stride, size_t buffer_size);

/* ------------------------------------------------------------- threads */

typedef enum lvm_threading {
  LVM_THREADING_POOL = 0,   /* a draw splits across the context's threads (the default) */
  LVM_THREADING_CALLER = 1, /* a draw runs on the calling thread alone */
  LVM_THREADING_MAX_ENUM = 0x7fffffff
} lvm_threading;

/* Where the state's draws run: for an embedder's own workers, each drawing
 * with its own state, LVM_THREADING_CALLER. */
lvm_status lvm_state_set_threading(lvm_state* state, lvm_threading threading);

/* A new state with this one's uniforms, textures, inputs, outputs, discard
 * buffer and threading (not its profile or trace): cheap, for another
 * thread to draw with. The clone shares nothing it can change with the
 * original; give it buffers of its own before both draw at once. */
lvm_status lvm_state_clone(const lvm_state* state, lvm_state** clone);
/* (A clone shares the state's prepared draw: clone after setting the
 * uniforms, and no clone pays for preparing it again.) */

/* Calls fn(user, task, thread) for every task below `count`, spread over the
 * context's threads, the caller's included, and returns when all have
 * returned: the context's pool, lent, so that a process has one. `thread`
 * is below lvm_context_threads, and no two calls at once share one (a
 * per-thread state or buffer may be indexed by it). A task may draw, but
 * only with a state whose threading is LVM_THREADING_CALLER. */
typedef void (*lvm_task_fn)(void* user, size_t task, uint32_t thread);
lvm_status lvm_context_parallel_for(lvm_context* context, size_t count, lvm_task_fn fn, void* user);

/* ------------------------------------------------ tools for shader authors */

/* A profile counts a program stage's draws as the context's backend runs
 * them, in its batches: per bytecode instruction, how many batches ran it
 * and how many lanes were active; per branch, how often it was uniform
 * (decided once per draw), coherent (every active lane the same way) or
 * divergent; per loop, the trip counts of the invocations that entered it
 * and the batches the loop budget stopped there. A profiled draw runs on
 * the calling thread. The scalar backend runs no batches: a profiled draw
 * on it fails with LVM_ERROR_UNSUPPORTED. Draws that are not profiled run
 * exactly as before: the counting is a separate loop of the interpreter. */
typedef struct lvm_profile lvm_profile;
lvm_status lvm_profile_create(const lvm_program* program, lvm_stage stage, lvm_profile** profile);
void lvm_profile_destroy(lvm_profile* profile);
/* The state's draws of `stage` count into `profile` (of the state's
 * program and that stage); NULL stops them. The state holds a reference. */
lvm_status lvm_state_set_profile(lvm_state* state, lvm_stage stage, lvm_profile* profile);
lvm_status lvm_profile_reset(lvm_profile* profile);
/* Everything counted so far as JSON, with offsets, source lines and
 * opcode names (docs/tools.md's "lanevm profile" shows it). The text is the
 * profile's until its next call or its destruction; NULL on failure. */
const char* lvm_profile_json(lvm_profile* profile);

/* A trace follows one invocation through its batch, source line by source
 * line: for each run of instructions of one line (a visit), whether the
 * invocation's lane was active (a visit while it was masked off is one the
 * batch ran for other lanes), the innermost loop's iteration, which way an
 * if went for it, and the values of the named variables and outputs the
 * line wrote, as the line left them. Local variables are named in programs
 * made with LVM_PROGRAM_NAME_LOCALS; outputs always. */
typedef struct lvm_trace_value {
  const char* name;       /* "gl_Position", "n", "light.color" */
  lvm_type type;
  uint32_t array_size;    /* 0: not an array */
  uint32_t word_count;    /* components, times the array size */
  const uint32_t* words;  /* float, int, uint or bool (0 or ~0) bits, by the type */
} lvm_trace_value;
typedef struct lvm_trace_line {
  uint32_t line;       /* source line; 0 for code no line claims */
  int active;          /* the invocation's lane ran the visit */
  uint32_t iteration;  /* the innermost loop's, from 1; 0 outside loops */
  int branch;          /* an if on the line: 1 its then side, 0 not; -1 none */
  uint32_t value_count;
  const lvm_trace_value* values;
} lvm_trace_line;
/* Called for each visit in order; `line` lasts for the call only. */
typedef void (*lvm_trace_fn)(void* user, const lvm_trace_line* line);
/* The state's draws of `stage` that run `invocation` (numbered as lvm_draw
 * and lvm_draw_indexed name them) report its visits to `fn`; NULL stops
 * them. A traced draw runs on the calling thread, on a SIMD backend. */
lvm_status lvm_state_set_trace(lvm_state* state, lvm_stage stage, size_t invocation, lvm_trace_fn fn, void* user);

#ifdef __cplusplus
}
#endif

#endif /* LANEVM_LANEVM_H */
