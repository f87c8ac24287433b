// The compiler as the core sees it. The core (programs from .lvm files,
// linking, states, draws, textures, threads, the tools) links no compiler;
// the full library adds one, compiler/ behind this interface, and a
// context takes it from shaderCompiler(). Which of the two files that
// define shaderCompiler() a library links decides it: runtime/NoCompiler.cpp
// (null: GLSL and SPIR-V sources are LVM_ERROR_UNSUPPORTED) or
// runtime/CompilerPlugin.cpp (glslang, SPIRV-Tools and lanevm's passes).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/Limits.h"
#include "lanevm/lanevm.h"
#include "vm/Reflection.h"
#include "vm/Verifier.h"

namespace lanevm::runtime {

// One pass's output, for a program made with LVM_PROGRAM_TRACE.
struct TracedPass {
  std::string pass, text;
};

// One stage's shader as compiled: shared by every program that uses it.
struct CompiledStage {
  std::optional<vm::VerifiedCode> program;  // none when it failed
  std::vector<uint32_t> spirv;                 // empty for a .lvm file
  Reflection reflection;
  std::string log;                  // the diagnostics, FILE:LINE:COL: ... a line
  std::vector<TracedPass> trace;    // with LVM_PROGRAM_TRACE: each pass's output
};

struct CompileRequest {
  Stage stage;
  bool spirv;          // else GLSL
  std::string bytes;
  std::string name;    // for messages
  lvm_mode mode;
  uint32_t flags;      // LVM_PROGRAM_*
  compiler::Limits limits;
};

class ShaderCompiler {
 public:
  virtual ~ShaderCompiler() = default;
  virtual std::shared_ptr<CompiledStage> compile(const CompileRequest& request) const = 0;
  virtual std::string disassembleSpirv(const std::vector<uint32_t>& words) const = 0;
  // The passes LVM_PROGRAM_TRACE records, by index; null past the last.
  virtual const char* tracedPass(size_t index) const = 0;
};

// The library's compiler, or null for the core alone.
const ShaderCompiler* shaderCompiler();

}  // namespace lanevm::runtime
