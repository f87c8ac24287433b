#include "compiler/Compiler.h"

#include <pthread.h>

#include <glslang/MachineIndependent/localintermediate.h>
#include <spirv-tools/libspirv.hpp>

#include "compiler/BytecodeEmitter.h"
#include "compiler/CopyCoalescing.h"
#include "compiler/GlslFrontEnd.h"
#include "compiler/LimitCheck.h"
#include "compiler/MadFusion.h"
#include "compiler/Preprocessor.h"
#include "compiler/Preshader.h"
#include "compiler/Lowering.h"
#include "compiler/ReflectionBuilder.h"
#include "compiler/RegisterAllocator.h"
#include "compiler/SizeCheck.h"
#include "compiler/SourceGuard.h"
#include "compiler/SpirvEmitter.h"
#include "compiler/SpirvModule.h"
#include "compiler/SpirvOptimizer.h"

namespace lanevm::compiler {

namespace {

void fail(CompiledShader& result, const std::string& file, std::string message) {
  result.diagnostics.push_back({Diagnostic::Severity::Error, file, 0, 0, std::move(message)});
  result.program.reset();
}

CompiledShader compileOnThisThread(std::string_view source, const CompileOptions& options) {
  CompiledShader result;
  const std::string& file = options.fileName;
  if (std::string bad = options.limits.validate(); !bad.empty()) {
    fail(result, file, "invalid limits: " + bad);
    return result;
  }
  if (!checkSource(source, options.limits, file, result.diagnostics)) return result;

  PreprocessOptions preprocessing;
  preprocessing.fileName = file;
  preprocessing.limits = options.limits;
  preprocessing.predefinedMacros = [&](const GlslVersion& v) { return predefinedMacros(v, options.stage); };
  PreprocessedSource preprocessed;
  if (!preprocess(source, preprocessing, preprocessed, result.diagnostics)) return result;
  if (!checkText(preprocessed.text, options.limits, file, result.diagnostics) ||
      !checkStructs(preprocessed.text, options.limits, file, result.diagnostics))
    return result;

  ParsedShader parsed;
  if (!parseGlsl(preprocessed, source, options, parsed, result.diagnostics)) return result;
  glslang::TIntermediate& ast = *parsed.intermediate();
  if (!checkVariableSizes(ast, options.limits, source, file, result.diagnostics)) return result;

  result.reflection = buildReflection(ast, options.stage);
  checkLimits(result.reflection, options.limits, source, file, result.diagnostics);
  if (hasErrors(result.diagnostics)) return result;

  std::string error;
  result.spirv = emitSpirv(ast, error);
  if (result.spirv.empty()) return fail(result, file, error), result;
  if (std::string invalid = validateSpirv(result.spirv); !invalid.empty())
    return fail(result, file, "glslang produced invalid SPIR-V: " + invalid), result;
  if (int line = 0; !checkInlinedSize(result.spirv, options.limits, error, line)) {
    result.diagnostics.push_back({Diagnostic::Severity::Error, file, line, 0, error});
    return result;
  }
  if (options.optimize) {
    if (!optimizeSpirv(result.spirv, options.limits, error)) return fail(result, file, error), result;
    if (std::string invalid = validateSpirv(result.spirv); !invalid.empty())
      return fail(result, file, "optimised SPIR-V is invalid: " + invalid), result;
  }

  std::vector<uint32_t> lowerable = result.spirv;
  if (!options.optimize && !inlineCalls(lowerable, error)) return fail(result, file, error), result;
  SpvModule module;
  if (!readSpirv(lowerable, module, error)) return fail(result, file, "internal: " + error), result;
  IrProgram ir;
  if (!lowerToIr(module, options.stage, options.limits, file, ir, result.diagnostics)) return result;
  if (options.preshader) splitPreshader(ir);
  fuseMultiplyAdds(ir);
  coalesceCopies(ir);
  const Allocation allocation = allocateRegisters(ir);
  dropSelfCopies(ir, allocation);
  result.program = emitBytecode(ir, allocation, options.limits, error);
  if (!result.program) return fail(result, file, error), result;
  result.program->reflection = result.reflection;
  result.program->sourceName = file;
  result.program->source = std::string(source);
  return result;
}

}  // namespace

// glslang walks expression trees recursively. The caller's thread may have a
// small stack, so the compiler runs on a thread whose stack fits the deepest
// tree the source guard lets through (maxStatementOperators levels, about
// 0.5 KiB a level, several times that under AddressSanitizer). The stack is
// reserved address space; only the pages a compile touches are used.
constexpr size_t kCompilerStackBytes = size_t(256) << 20;

CompiledShader compileGlsl(std::string_view source, const CompileOptions& options) {
  struct Job {
    std::string_view source;
    const CompileOptions* options;
    CompiledShader result;
  } job{source, &options, {}};
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, kCompilerStackBytes);
  pthread_t thread;
  auto run = [](void* p) -> void* {
    auto* j = static_cast<Job*>(p);
    j->result = compileOnThisThread(j->source, *j->options);
    return nullptr;
  };
  const bool started = pthread_create(&thread, &attr, run, &job) == 0;
  pthread_attr_destroy(&attr);
  if (!started) return compileOnThisThread(source, options);
  pthread_join(thread, nullptr);
  return std::move(job.result);
}

std::string disassembleSpirv(const std::vector<uint32_t>& spirv) {
  spvtools::SpirvTools tools(SPV_ENV_UNIVERSAL_1_0);
  std::string text;
  if (!tools.Disassemble(spirv, &text,
                         SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT))
    return "; SPIR-V could not be disassembled\n";
  return text;
}

bool stageFromFileName(std::string_view name, Stage& stage) {
  auto endsWith = [&](std::string_view suffix) {
    return name.size() >= suffix.size() && name.substr(name.size() - suffix.size()) == suffix;
  };
  if (endsWith(".vert") || endsWith(".vs")) return stage = Stage::Vertex, true;
  if (endsWith(".frag") || endsWith(".fs")) return stage = Stage::Fragment, true;
  return false;
}

}  // namespace lanevm::compiler
