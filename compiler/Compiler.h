// The compiler's entry point: GLSL source in, validated SPIR-V and the
// shader's reflection out, or diagnostics that say what is wrong and where.
// compiler/README.md describes the pipeline, one pass per file, with the
// data each hands to the next; Compiler.cpp runs it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/Diagnostics.h"
#include "compiler/Limits.h"
#include "vm/Verifier.h"
#include "vm/Reflection.h"

namespace lanevm::compiler {

// Strict enforces GLSL ES 1.00 Appendix A (loop forms, no while/do-while,
// constant-index sampler and attribute access). Auto is strict for GLSL ES
// 1.00 shaders and relaxed for every other version.
enum class Mode { Auto, Strict, Relaxed };

// The dialect: OpenGL ES's GLSL (ES 1.00, ES 3.00; desktop GLSL too), or
// GLSL ES 1.00 as WebGL 1.0 restricts it (compiler/WebGl1Profile.h), which
// is strict whatever the mode.
enum class Profile { Gles, WebGl1 };

// The passes whose output can be kept (CompileOptions::trace, `lanevm
// compile --print-after`), in the order they run: the preprocessed text,
// glslang's SPIR-V and the optimiser's, then the IR after the lowering and
// after each IR pass.
inline constexpr const char* kTracedPasses[] = {"preprocess", "spirv",      "spirv-opt",       "lower",
                                                "preshader",  "mad-fusion", "copy-coalescing", "register-allocation"};

// Whether CompileOptions::validateIr starts on: in Debug builds, and where
// LANEVM_VALIDATE_IR=1 (the tests set it).
bool validateIrByDefault();

struct CompileOptions {
  Stage stage = Stage::Vertex;
  std::string fileName = "<source>";  // used in diagnostics
  Mode mode = Mode::Auto;
  Profile profile = Profile::Gles;
  bool optimize = true;  // false: glslang's SPIR-V, calls inlined, nothing else
  bool preshader = true; // false: uniform values are computed per invocation (for comparison)
  bool trace = false;    // keep each traced pass's output in CompiledShader::trace
  // Round mediump and lowp float values to IEEE half precision where they
  // are made (compiler/Lowering.h), to show on a desktop what a mobile GPU
  // computes; false is all-highp, as GLSL lets an implementation do.
  bool emulatePrecision = false;
  // Name the local variables in the program (vm::Program::locals), on
  // glslang's SPIR-V, where they are still variables: for traces.
  bool nameLocals = false;
  // Check the compiler's own work: SPIRV-Tools' output against the SPIR-V
  // rules, and the IR's invariants after every IR pass. glslang's SPIR-V is
  // validated always, since the lowering trusts what validation passed.
  bool validateIr = validateIrByDefault();
  Limits limits;
};

struct PassOutput {
  std::string pass;  // one of kTracedPasses
  std::string text;
};

struct CompiledShader {
  Diagnostics diagnostics;   // errors make the result unusable; warnings do not
  Reflection reflection;
  std::vector<uint32_t> spirv;  // validated; optimised unless asked not to
  std::optional<vm::VerifiedProgram> program;  // the bytecode, verified once, by the emitter
  std::vector<PassOutput> trace;  // with CompileOptions::trace: the passes that ran, in order

  bool ok() const { return !hasErrors(diagnostics) && program.has_value(); }
};

CompiledShader compileGlsl(std::string_view source, const CompileOptions& options);

// The same from a SPIR-V module (the OpenGL dialect glslang emits, or
// Vulkan's): validated, then optimised and lowered as GLSL's SPIR-V is. Its
// reflection is its interface, without precisions or unused variables.
// options.stage must be the entry point's.
CompiledShader compileSpirv(const std::vector<uint32_t>& spirv, const CompileOptions& options);

// Readable SPIR-V assembly, for --spirv-dis.
std::string disassembleSpirv(const std::vector<uint32_t>& spirv);

// The stage named by a file's extension: .vert, .vs, .frag, .fs.
bool stageFromFileName(std::string_view fileName, Stage& stage);

}  // namespace lanevm::compiler
