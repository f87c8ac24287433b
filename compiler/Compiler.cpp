#include "compiler/Compiler.h"
#include "compiler/frontend/Es100Rules.h"
#include "compiler/frontend/WebGl1Profile.h"

#include <pthread.h>

#include <array>
#include <chrono>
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
#include "compiler/ir/IntegerPowers.h"
#include "compiler/ir/MadFusion.h"
#include "compiler/ir/PrecisionEmulation.h"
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
Reflection reflectionOfBindings(const IrCode& ir, const SpvModule& module) {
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
    t.kind = ScalarKind::Sampler;
    t.sampler = s.dim;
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

// What the passes hand one another: each reads what earlier ones left
// here and adds its own.
struct Work {
  Work(std::string_view source, const CompileOptions& options, CompiledShader& result,
       const std::vector<uint32_t>* spirvInput)
      : source(source), options(options), result(result), spirvInput(spirvInput) {}
  std::string_view source;  // the GLSL text; empty for SPIR-V
  const CompileOptions& options;
  CompiledShader& result;   // diagnostics, reflection, SPIR-V, the program, the trace
  const std::vector<uint32_t>* spirvInput;  // a SPIR-V module compiled as it is, or null
  PreprocessedSource preprocessed;
  ParsedShader parsed;
  std::set<std::string> lowpNames;
  bool optimized = false;
  SpvModule module;
  IrCode ir;
  Allocation allocation;

  const std::string& file() const { return options.fileName; }
  bool webgl() const { return options.profile == Profile::WebGl1; }
  bool error(const std::string& message) {
    fail(result, file(), message);
    return false;
  }
  bool clean() const { return !hasErrors(result.diagnostics); }
};

// One stage of the pipeline. `run` does it (false: stop; the diagnostics
// say why); `print` is its output as text for --print-after and
// LVM_PROGRAM_TRACE (null for a check, which makes nothing); `validate`
// checks its output where the compiler checks its own work
// (CompileOptions::validateIr), "" when it is sound.
struct Pass {
  const char* name;
  bool (*run)(Work&);
  std::string (*print)(const Work&) = nullptr;
  std::string (*validate)(const Work&) = nullptr;
};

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

std::string spirvText(const Work& w) { return disassembleSpirv(w.result.spirv); }
std::string irText(const Work& w) { return printIr(w.ir); }
std::string irValid(const Work& w) { return validateIr(w.ir); }

// The GLSL source checked, preprocessed, parsed and checked again, its
// reflection built: up to glslang's SPIR-V.
constexpr Pass kFrontEnd[] = {
    {"source-guard",
     [](Work& w) {
       return checkSource(w.source, w.options.limits, w.file(), w.result.diagnostics) &&
              (!w.webgl() || checkWebGl1Source(w.source, w.file(), w.result.diagnostics));
     }},
    {"preprocess",
     [](Work& w) {
       PreprocessOptions o;
       o.fileName = w.file();
       o.limits = w.options.limits;
       o.predefinedMacros = [stage = w.options.stage](const GlslVersion& v) { return predefinedMacros(v, stage); };
       o.lineContinuationAlways = w.webgl();
       return preprocess(w.source, o, w.preprocessed, w.result.diagnostics);
     },
     [](const Work& w) { return w.preprocessed.text; }},
    {"text-check",
     [](Work& w) {
       return checkText(w.preprocessed.text, w.options.limits, w.file(), w.result.diagnostics) &&
              checkStructs(w.preprocessed.text, w.options.limits, w.file(), w.result.diagnostics);
     }},
    {"text-rules",
     [](Work& w) {
       return applyEs100TextRules(w.preprocessed, w.source, w.options.stage, isStrict(w.options, w.preprocessed.version),
                                  w.file(), w.result.diagnostics) &&
              (!w.webgl() ||
               checkWebGl1Text(w.preprocessed.text, w.source, w.file(), w.result.diagnostics, w.preprocessed.preamble));
     }},
    {"parse",
     [](Work& w) {
       const bool parsed = parseGlsl(w.preprocessed, w.source, w.options, w.parsed, w.result.diagnostics);
       if (w.webgl()) explainWebGl1Warnings(w.result.diagnostics);
       return parsed;
     }},
    {"ast-rules",
     [](Work& w) {
       glslang::TIntermediate& ast = *w.parsed.intermediate();
       return checkEs100Ast(ast, w.file(), w.result.diagnostics) &&
              (!w.webgl() || checkWebGl1Ast(ast, w.file(), w.result.diagnostics));
     }},
    {"size-check",
     [](Work& w) {
       return checkVariableSizes(*w.parsed.intermediate(), w.options.limits, w.source, w.file(), w.result.diagnostics);
     }},
    {"reflection",
     [](Work& w) {
       w.result.reflection = buildReflection(*w.parsed.intermediate(), w.options.stage);
       if (w.options.emulatePrecision) w.lowpNames = lowpVariables(*w.parsed.intermediate());
       return true;
     }},
    {"limit-check",
     [](Work& w) {
       checkLimits(w.result.reflection, w.options.limits, w.source, w.file(), w.result.diagnostics);
       return w.clean();
     }},
    {"spirv",
     [](Work& w) {
       std::string error;
       w.result.spirv = emitSpirv(*w.parsed.intermediate(), error);
       if (w.result.spirv.empty()) return w.error(error);
       if (std::string invalid = validateSpirv(w.result.spirv); !invalid.empty())
         return w.error("glslang produced invalid SPIR-V: " + invalid);
       return true;
     },
     spirvText},
};

// A SPIR-V module given as it is: checked, then on as glslang's is.
constexpr Pass kSpirvInput[] = {
    {"spirv",
     [](Work& w) {
       const std::vector<uint32_t>& words = *w.spirvInput;
       if (words.size() < kSpirvHeaderWords || words[0] != spv::MagicNumber)
         return w.error("not a SPIR-V module: bad magic number");
       if (words.size() > w.options.limits.maxInlinedWords)
         return w.error("the module is " + std::to_string(words.size()) + " words, over the limit maxInlinedWords = " +
                        std::to_string(w.options.limits.maxInlinedWords));
       Stage stage;
       if (!spirvStage(words, stage)) return w.error("the module has no vertex or fragment entry point");
       if (stage != w.options.stage)
         return w.error(std::string("the module's entry point is a ") + stageName(stage) + " shader, not a " +
                        stageName(w.options.stage) + " shader");
       if (std::string invalid = validateSpirv(words); !invalid.empty()) return w.error("invalid SPIR-V: " + invalid);
       w.result.spirv = words;
       return true;
     },
     spirvText},
};

// From validated SPIR-V to verified bytecode: the optimiser, the lowering,
// the IR passes, allocation and the emitter.
constexpr Pass kBackEnd[] = {
    {"inline-budget",
     [](Work& w) {
       std::string error;
       int line = 0;
       if (checkInlinedSize(w.result.spirv, w.options.limits, error, line)) return true;
       w.result.diagnostics.push_back({Diagnostic::Severity::Error, w.file(), line, 0, error});
       return false;
     }},
    // Emulating precision and naming locals keep glslang's SPIR-V: the
    // optimiser turns the variables that carry mediump and lowp, and
    // names, into SSA values that carry neither.
    {"spirv-opt",
     [](Work& w) {
       w.optimized = w.options.optimize && !w.options.emulatePrecision && !w.options.nameLocals;
       std::string error;
       return !w.optimized || optimizeSpirv(w.result.spirv, w.options.limits, error) || w.error(error);
     },
     [](const Work& w) { return w.optimized ? disassembleSpirv(w.result.spirv) : std::string(); },
     // SPIRV-Tools keeps valid SPIR-V valid; checking that costs a fifth of a compile.
     [](const Work& w) { return w.optimized ? validateSpirv(w.result.spirv) : std::string(); }},
    {"read-module",
     [](Work& w) {
       std::vector<uint32_t> lowerable = w.result.spirv;
       std::string error;
       if (!w.optimized && !inlineCalls(lowerable, error)) return w.error(error);
       return readSpirv(lowerable, w.module, error) || w.error("internal: " + error);
     }},
    {"lower",
     [](Work& w) {
       return lowerToIr(w.module, w.options.stage, w.options.limits, w.file(), w.ir, w.result.diagnostics,
                        {w.options.emulatePrecision, w.lowpNames, w.options.nameLocals});
     },
     irText, irValid},
    {"precision-emulation",
     [](Work& w) {
       if (w.options.emulatePrecision) emulatePrecision(w.ir);
       return true;
     },
     irText, irValid},
    {"integer-powers",
     [](Work& w) {
       expandIntegerPowers(w.ir);
       return true;
     },
     irText, irValid},
    {"preshader",
     [](Work& w) {
       if (w.options.preshader) splitPreshader(w.ir);
       return true;
     },
     irText, irValid},
    {"mad-fusion",
     [](Work& w) {
       fuseMultiplyAdds(w.ir);
       return true;
     },
     irText, irValid},
    {"copy-coalescing",
     [](Work& w) {
       coalesceCopies(w.ir);
       return true;
     },
     irText, irValid},
    {"register-allocation",
     [](Work& w) {
       w.allocation = allocateRegisters(w.ir);
       dropSelfCopies(w.ir, w.allocation);
       return true;
     },
     [](const Work& w) { return printIr(w.ir, w.allocation); }, irValid},
    {"emit",
     [](Work& w) {
       if (w.spirvInput) w.result.reflection = reflectionOfBindings(w.ir, w.module);
       std::string error;
       w.result.program = emitBytecode(w.ir, w.allocation, w.options.limits,
                                       {w.result.reflection, w.file(), std::string(w.source)}, error);
       return w.result.program.has_value() || w.error(error);
     }},
};

// The passes in order, each timed, and traced and validated as its entry says.
template <size_t N>
bool runPasses(const Pass (&passes)[N], Work& w) {
  for (const Pass& p : passes) {
    const auto start = std::chrono::steady_clock::now();
    const bool ran = p.run(w);
    w.result.timings.push_back({p.name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()});
    if (!ran) return false;
    if (w.options.trace && p.print) {
      std::string text = p.print(w);
      if (!text.empty()) w.result.trace.push_back({p.name, std::move(text)});
    }
    if (w.options.validateIr && p.validate)
      if (const std::string broken = p.validate(w); !broken.empty())
        return w.error(std::string("internal compiler error: the output of ") + p.name + " is invalid: " + broken);
  }
  return true;
}

// Every pass that prints, in the order a GLSL compile runs them.
constexpr size_t kPrinting = [] {
  size_t n = 0;
  for (const Pass& p : kFrontEnd) n += p.print != nullptr;
  for (const Pass& p : kBackEnd) n += p.print != nullptr;
  return n;
}();
constexpr std::array<const char*, kPrinting> kPrintingNames = [] {
  std::array<const char*, kPrinting> names{};
  size_t n = 0;
  for (const Pass& p : kFrontEnd)
    if (p.print) names[n++] = p.name;
  for (const Pass& p : kBackEnd)
    if (p.print) names[n++] = p.name;
  return names;
}();

CompiledShader compileOnThisThread(std::string_view source, const std::vector<uint32_t>* spirv,
                                   const CompileOptions& options) {
  CompiledShader result;
  if (std::string bad = options.limits.validate(); !bad.empty()) {
    fail(result, options.fileName, "invalid limits: " + bad);
    return result;
  }
  Work w{source, options, result, spirv};
  if (spirv ? runPasses(kSpirvInput, w) : runPasses(kFrontEnd, w)) runPasses(kBackEnd, w);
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
  onCompilerStack([&] { result = compileOnThisThread(source, nullptr, options); });
  return result;
}

CompiledShader compileSpirv(const std::vector<uint32_t>& spirv, const CompileOptions& options) {
  CompiledShader result;
  onCompilerStack([&] { result = compileOnThisThread({}, &spirv, options); });
  return result;
}

const std::span<const char* const> kTracedPasses(kPrintingNames);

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
  if (endsWith(".vert") || endsWith(".vs")) {
    stage = Stage::Vertex;
    return true;
  }
  if (endsWith(".frag") || endsWith(".fs")) {
    stage = Stage::Fragment;
    return true;
  }
  return false;
}

}  // namespace lanevm::compiler
