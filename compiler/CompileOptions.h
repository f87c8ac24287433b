// What a compile is asked to do: the stage, the dialect and checks, the
// optimisations, the tools' extras and the limits. Every pass may read it;
// it depends on no pass, so passes need not include the driver
// (Compiler.h) to see their options.
#pragma once

#include <string>

#include "compiler/Limits.h"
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
  // Name the local variables in the program (vm::StageCode::locals), on
  // glslang's SPIR-V, where they are still variables: for traces.
  bool nameLocals = false;
  // Check the compiler's own work: SPIRV-Tools' output against the SPIR-V
  // rules, and the IR's invariants after every IR pass. glslang's SPIR-V is
  // validated always, since the lowering trusts what validation passed.
  bool validateIr = validateIrByDefault();
  Limits limits;
};

}  // namespace lanevm::compiler
