// The compiler's entry point: GLSL source in, validated SPIR-V and the
// shader's reflection out, or diagnostics that say what is wrong and where.
// compiler/README.md describes the pipeline, one pass per file, with the
// data each hands to the next; Compiler.cpp runs it.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/CompileOptions.h"
#include "compiler/Diagnostics.h"
#include "vm/Verifier.h"
#include "vm/Reflection.h"

namespace lanevm::compiler {

// The passes whose output a compile can keep (CompileOptions::trace,
// `lanevm compile --print-after`), in the order they run: those of the
// pass table (Compiler.cpp) that print.
extern const std::span<const char* const> kTracedPasses;

struct PassOutput {
  std::string pass;  // one of kTracedPasses
  std::string text;
};

// How long one pass of a compile took, on the compiler's thread.
struct PassTime {
  const char* pass;  // its name in the pass table
  double seconds;
};

struct CompiledShader {
  Diagnostics diagnostics;   // errors make the result unusable; warnings do not
  Reflection reflection;
  std::vector<uint32_t> spirv;  // validated; optimised unless asked not to
  std::optional<vm::VerifiedCode> program;  // the bytecode, verified once, by the emitter
  std::vector<PassOutput> trace;  // with CompileOptions::trace: the passes that ran, in order
  std::vector<PassTime> timings;  // every pass that ran, in order (the profile of a compile)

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
