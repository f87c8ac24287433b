// The compiler's entry point: GLSL source in, validated SPIR-V and the
// shader's reflection out, or diagnostics that say what is wrong and where.
//
// The pipeline, one pass per file:
//   SourceGuard       -> rejects input that is too big, binary or too deep
//   GlslFrontEnd      -> glslang parse and link, Appendix A rules (strict mode)
//   ReflectionBuilder -> attributes, uniforms, samplers, varyings, built-ins
//   LimitCheck        -> attribute slots, packed uniform and varying vectors
//   SpirvEmitter      -> SPIR-V from the linked AST, validated
//   SpirvOptimizer    -> SPIRV-Tools passes (inline, SSA, fold, unroll, DCE)
//   SpirvModule       -> the SPIR-V read into tables
//   Lowering          -> IR: one virtual register per component, structured
//                        control flow, phi copies (InterfaceLayout places
//                        the variables, LowerGlslStd450 the built-ins)
//   Preshader         -> uniform values (UniformityAnalysis) computed once per draw
//   CopyCoalescing    -> results written where they are copied to
//   RegisterAllocator -> virtual registers onto the temporary region
//   BytecodeEmitter   -> vm::Program, limits checked, verified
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

struct CompileOptions {
  Stage stage = Stage::Vertex;
  std::string fileName = "<source>";  // used in diagnostics
  Mode mode = Mode::Auto;
  bool optimize = true;  // false: glslang's SPIR-V, calls inlined, nothing else
  bool preshader = true; // false: uniform values are computed per invocation (for comparison)
  Limits limits;
};

struct CompiledShader {
  Diagnostics diagnostics;   // errors make the result unusable; warnings do not
  Reflection reflection;
  std::vector<uint32_t> spirv;  // validated; optimised unless asked not to
  std::optional<vm::VerifiedProgram> program;  // the bytecode, verified once, by the emitter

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
