// The full library's shaderCompiler(): compiler/ (glslang, SPIRV-Tools and
// lanevm's passes) behind the core's interface. Only this file of the
// runtime includes the compiler's headers.
#include <cstring>

#include "compiler/Compiler.h"
#include "runtime/ShaderCompiler.h"

namespace lanevm::runtime {

namespace {

compiler::Mode toMode(lvm_mode m) {
  switch (m) {
    case LVM_MODE_STRICT: return compiler::Mode::Strict;
    case LVM_MODE_RELAXED: return compiler::Mode::Relaxed;
    default: return compiler::Mode::Auto;
  }
}

class CompilerPlugin final : public ShaderCompiler {
 public:
  std::shared_ptr<CompiledStage> compile(const CompileRequest& r) const override {
    compiler::CompileOptions options;
    options.stage = r.stage;
    options.fileName = r.name;
    options.mode = toMode(r.mode);
    options.optimize = !(r.flags & LVM_PROGRAM_NO_OPTIMIZE);
    options.preshader = !(r.flags & LVM_PROGRAM_NO_PRESHADER);
    options.trace = r.flags & LVM_PROGRAM_TRACE;
    options.profile = r.flags & LVM_PROGRAM_WEBGL1 ? compiler::Profile::WebGl1 : compiler::Profile::Gles;
    options.emulatePrecision = r.flags & LVM_PROGRAM_EMULATE_PRECISION;
    options.nameLocals = r.flags & LVM_PROGRAM_NAME_LOCALS;
    options.limits = r.limits;
    compiler::CompiledShader shader;
    if (r.spirv) {
      std::vector<uint32_t> words(r.bytes.size() / 4);
      std::memcpy(words.data(), r.bytes.data(), words.size() * 4);
      if (r.bytes.size() % 4 != 0) {
        shader.diagnostics.push_back({compiler::Diagnostic::Severity::Error, r.name, 0, 0,
                                      "a SPIR-V module is a whole number of 32-bit words; this is " +
                                          std::to_string(r.bytes.size()) + " bytes"});
      } else {
        shader = compiler::compileSpirv(words, options);
      }
    } else {
      shader = compiler::compileGlsl(r.bytes, options);
    }
    auto compiled = std::make_shared<CompiledStage>();
    compiled->log = compiler::format(shader.diagnostics);
    compiled->reflection = shader.reflection;
    compiled->spirv = std::move(shader.spirv);
    for (compiler::PassOutput& p : shader.trace) compiled->trace.push_back({std::move(p.pass), std::move(p.text)});
    if (shader.ok()) compiled->program = std::move(shader.program);
    return compiled;
  }
  std::string disassembleSpirv(const std::vector<uint32_t>& words) const override {
    return compiler::disassembleSpirv(words);
  }
  const char* tracedPass(size_t index) const override {
    return index < std::size(compiler::kTracedPasses) ? compiler::kTracedPasses[index] : nullptr;
  }
};

}  // namespace

const ShaderCompiler* shaderCompiler() {
  static const CompilerPlugin plugin;
  return &plugin;
}

}  // namespace lanevm::runtime
