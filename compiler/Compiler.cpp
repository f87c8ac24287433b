#include "compiler/Compiler.h"
#include "compiler/frontend/Es100Rules.h"
#include "compiler/frontend/WebGl1Profile.h"

#include <pthread.h>

#include <cstdlib>
#include <functional>

#include <glslang/MachineIndependent/localintermediate.h>
#include <spirv-tools/libspirv.hpp>
#include <spirv/unified1/spirv.hpp>

#include "compiler/ir/BytecodeEmitter.h"
#include "compiler/ir/CopyCoalescing.h"
#include "compiler/frontend/GlslFrontEnd.h"
#include "compiler/ir/IrText.h"
#include "compiler/ir/IrValidator.h"
#include "compiler/frontend/LimitCheck.h"
#include "compiler/frontend/LowpVariables.h"
#include "compiler/ir/MadFusion.h"
#include "compiler/preprocess/Preprocessor.h"
#include "compiler/ir/Preshader.h"
#include "compiler/lowering/Lowering.h"
#include "compiler/frontend/ReflectionBuilder.h"
#include "compiler/ir/RegisterAllocator.h"
#include "compiler/frontend/SizeCheck.h"
#include "compiler/frontend/SourceGuard.h"
#include "compiler/spirv/SpirvEmitter.h"
#include "compiler/spirv/SpirvModule.h"
#include "compiler/spirv/SpirvOptimizer.h"
#include "compiler/spirv/SpirvWords.h"

namespace lanevm::compiler {

namespace {

void fail(CompiledShader& result, const std::string& file, std::string message) {
  result.diagnostics.push_back({Diagnostic::Severity::Error, file, 0, 0, std::move(message)});
  result.program.reset();
}

// From validated SPIR-V to verified bytecode: optimisation, lowering, the
// IR passes, allocation and emission.
// A program from SPIR-V has no AST to reflect: its reflection is its interface.
Reflection reflectionOfBindings(const IrProgram& ir, const SpvModule& module) {
  Reflection r;
  r.stage = ir.stage;
  r.glslVersion = module.sourceVersion;
  r.es = module.sourceEs;
  auto list = [](const std::vector<vm::Binding>& bindings, std::vector<Variable>& out) {
    for (const vm::Binding& b : bindings)
      if (b.name.rfind("gl_", 0) != 0) out.push_back({b.name, b.type, Precision::None, b.arraySize, true});
  };
  list(ir.uniforms, r.uniforms);
  list(ir.inputs, ir.stage == Stage::Vertex ? r.attributes : r.varyingsIn);
  list(ir.outputs, r.varyingsOut);
  for (const vm::SamplerBinding& s : ir.samplers) {
    BasicType t;
    t.kind = ScalarKind::Sampler, t.sampler = s.dim;
    r.samplers.push_back({s.name, t, Precision::None, 0, true});
  }
  for (const vm::Binding& b : ir.outputs) {
    if (b.name == "gl_Position") r.builtins |= kWritesPosition;
    if (b.name == "gl_PointSize") r.builtins |= kWritesPointSize;
    if (b.name == "gl_FragColor") r.builtins |= kWritesFragColor;
    if (b.name == "gl_FragDepth") r.builtins |= kWritesFragDepth;
  }
  return r;
}

void trace(CompiledShader& result, const CompileOptions& options, const char* pass, const std::string& text) {
  if (options.trace) result.trace.push_back({pass, text});
}

void lowerSpirv(CompiledShader& result, std::string_view source, const CompileOptions& options, bool fromSpirv,
                const std::set<std::string>& lowpNames = {}) {
  const std::string& file = options.fileName;
  std::string error;
  // After each IR pass: its output kept if asked, and the IR's invariants checked.
  auto after = [&](const char* pass, const IrProgram& ir, const Allocation* allocation = nullptr) {
    if (options.trace) trace(result, options, pass, allocation ? printIr(ir, *allocation) : printIr(ir));
    if (!options.validateIr) return true;
    const std::string broken = validateIr(ir);
    if (!broken.empty()) fail(result, file, std::string("internal compiler error: the IR after ") + pass + " is invalid: " + broken);
    return broken.empty();
  };
  if (int line = 0; !checkInlinedSize(result.spirv, options.limits, error, line)) {
    result.diagnostics.push_back({Diagnostic::Severity::Error, file, line, 0, error});
    return;
  }
  // Emulating precision and naming locals keep glslang's SPIR-V: the
  // optimiser turns the variables that carry mediump and lowp, and names,
  // into SSA values that carry neither.
  const bool optimize = options.optimize && !options.emulatePrecision && !options.nameLocals;
  if (optimize) {
    if (!optimizeSpirv(result.spirv, options.limits, error)) return fail(result, file, error);
    // SPIRV-Tools keeps valid SPIR-V valid; checking that costs a fifth of a
    // compile, so only builds that check the compiler's own work do.
    if (std::string invalid = options.validateIr ? validateSpirv(result.spirv) : std::string(); !invalid.empty())
      return fail(result, file, "internal compiler error: optimised SPIR-V is invalid: " + invalid);
    if (options.trace) trace(result, options, "spirv-opt", disassembleSpirv(result.spirv));
  }
  std::vector<uint32_t> lowerable = result.spirv;
  if (!optimize && !inlineCalls(lowerable, error)) return fail(result, file, error);
  SpvModule module;
  if (!readSpirv(lowerable, module, error)) return fail(result, file, "internal: " + error);
  IrProgram ir;
  if (!lowerToIr(module, options.stage, options.limits, file, ir, result.diagnostics,
                 {options.emulatePrecision, lowpNames, options.nameLocals}) ||
      !after("lower", ir))
    return;
  // The IR passes, in order, by the names kTracedPasses gives them.
  const std::pair<const char*, void (*)(IrProgram&)> passes[] = {
      {"preshader", options.preshader ? splitPreshader : nullptr},
      {"mad-fusion", fuseMultiplyAdds},
      {"copy-coalescing", coalesceCopies}};
  for (const auto& [name, run] : passes) {
    if (run) run(ir);
    if (!after(name, ir)) return;
  }
  const Allocation allocation = allocateRegisters(ir);
  dropSelfCopies(ir, allocation);
  if (!after("register-allocation", ir, &allocation)) return;
  if (fromSpirv) result.reflection = reflectionOfBindings(ir, module);
  result.program = emitBytecode(ir, allocation, options.limits, {result.reflection, file, std::string(source)}, error);
  if (!result.program) fail(result, file, error);
}

CompiledShader compileOnThisThread(std::string_view source, const CompileOptions& options) {
  CompiledShader result;
  const std::string& file = options.fileName;
  if (std::string bad = options.limits.validate(); !bad.empty()) {
    fail(result, file, "invalid limits: " + bad);
    return result;
  }
  if (!checkSource(source, options.limits, file, result.diagnostics)) return result;
  const bool webgl = options.profile == Profile::WebGl1;
  if (webgl && !checkWebGl1Source(source, file, result.diagnostics)) return result;

  PreprocessOptions preprocessing;
  preprocessing.fileName = file;
  preprocessing.limits = options.limits;
  preprocessing.predefinedMacros = [&](const GlslVersion& v) { return predefinedMacros(v, options.stage); };
  preprocessing.lineContinuationAlways = webgl;
  PreprocessedSource preprocessed;
  if (!preprocess(source, preprocessing, preprocessed, result.diagnostics)) return result;
  trace(result, options, "preprocess", preprocessed.text);
  if (!checkText(preprocessed.text, options.limits, file, result.diagnostics) ||
      !checkStructs(preprocessed.text, options.limits, file, result.diagnostics))
    return result;

  if (!applyEs100TextRules(preprocessed, source, options.stage, isStrict(options, preprocessed.version), file,
                           result.diagnostics))
    return result;
  if (webgl && !checkWebGl1Text(preprocessed.text, source, file, result.diagnostics, preprocessed.preamble))
    return result;

  ParsedShader parsed;
  const bool parsedOk = parseGlsl(preprocessed, source, options, parsed, result.diagnostics);
  if (webgl) explainWebGl1Warnings(result.diagnostics);
  if (!parsedOk) return result;
  glslang::TIntermediate& ast = *parsed.intermediate();
  if (!checkEs100Ast(ast, file, result.diagnostics) || (webgl && !checkWebGl1Ast(ast, file, result.diagnostics)))
    return result;
  if (!checkVariableSizes(ast, options.limits, source, file, result.diagnostics)) return result;

  result.reflection = buildReflection(ast, options.stage);
  checkLimits(result.reflection, options.limits, source, file, result.diagnostics);
  if (hasErrors(result.diagnostics)) return result;

  std::string error;
  result.spirv = emitSpirv(ast, error);
  if (result.spirv.empty()) return fail(result, file, error), result;
  if (std::string invalid = validateSpirv(result.spirv); !invalid.empty())
    return fail(result, file, "glslang produced invalid SPIR-V: " + invalid), result;
  if (options.trace) trace(result, options, "spirv", disassembleSpirv(result.spirv));
  lowerSpirv(result, source, options, false, options.emulatePrecision ? lowpVariables(ast) : std::set<std::string>{});
  return result;
}

// The entry point's stage, from its execution model.
bool spirvStage(const std::vector<uint32_t>& words, Stage& stage) {
  bool found = false;
  forEachInstruction(words, [&](size_t i, uint32_t op, uint32_t count) {
    if (op != spv::OpEntryPoint || count < 2 || found) return;
    found = words[i + 1] == spv::ExecutionModelVertex || words[i + 1] == spv::ExecutionModelFragment;
    stage = words[i + 1] == spv::ExecutionModelVertex ? Stage::Vertex : Stage::Fragment;
  });
  return found;
}

CompiledShader compileSpirvOnThisThread(const std::vector<uint32_t>& words, const CompileOptions& options) {
  CompiledShader result;
  const std::string& file = options.fileName;
  if (std::string bad = options.limits.validate(); !bad.empty()) return fail(result, file, "invalid limits: " + bad), result;
  if (words.size() < kSpirvHeaderWords || words[0] != spv::MagicNumber)
    return fail(result, file, "not a SPIR-V module: bad magic number"), result;
  if (words.size() > options.limits.maxInlinedWords)
    return fail(result, file, "the module is " + std::to_string(words.size()) +
                                  " words, over the limit maxInlinedWords = " + std::to_string(options.limits.maxInlinedWords)),
           result;
  Stage stage;
  if (!spirvStage(words, stage)) return fail(result, file, "the module has no vertex or fragment entry point"), result;
  if (stage != options.stage)
    return fail(result, file, std::string("the module's entry point is a ") + stageName(stage) + " shader, not a " +
                                  stageName(options.stage) + " shader"),
           result;
  if (std::string invalid = validateSpirv(words); !invalid.empty())
    return fail(result, file, "invalid SPIR-V: " + invalid), result;
  result.spirv = words;
  if (options.trace) trace(result, options, "spirv", disassembleSpirv(result.spirv));
  lowerSpirv(result, "", options, true);
  return result;
}

}  // namespace

// glslang walks expression trees recursively. The caller's thread may have a
// small stack, so the compiler runs on a thread whose stack fits the deepest
// tree the source guard lets through (maxStatementOperators levels, about
// 0.5 KiB a level, several times that under AddressSanitizer). The stack is
// reserved address space; only the pages a compile touches are used.
constexpr size_t kCompilerStackBytes = size_t(256) << 20;

namespace {

// Runs `work` on a thread with kCompilerStackBytes of stack (on this thread
// if no thread can be made).
void onCompilerStack(const std::function<void()>& work) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, kCompilerStackBytes);
  pthread_t thread;
  auto run = [](void* p) -> void* {
    (*static_cast<const std::function<void()>*>(p))();
    return nullptr;
  };
  const bool started = pthread_create(&thread, &attr, run, const_cast<std::function<void()>*>(&work)) == 0;
  pthread_attr_destroy(&attr);
  if (!started) return work();
  pthread_join(thread, nullptr);
}

}  // namespace

CompiledShader compileGlsl(std::string_view source, const CompileOptions& options) {
  CompiledShader result;
  onCompilerStack([&] { result = compileOnThisThread(source, options); });
  return result;
}

CompiledShader compileSpirv(const std::vector<uint32_t>& spirv, const CompileOptions& options) {
  CompiledShader result;
  onCompilerStack([&] { result = compileSpirvOnThisThread(spirv, options); });
  return result;
}

bool validateIrByDefault() {
#ifndef NDEBUG
  return true;
#else
  const char* flag = std::getenv("LANEVM_VALIDATE_IR");
  return flag != nullptr && *flag != '\0' && *flag != '0';
#endif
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
