#include "lanevm/lanevm.h"

#include <new>
#include <string>

#include "compiler/Compiler.h"

struct lvm_shader {
  lanevm::compiler::CompiledShader compiled;
  std::string log;
};

extern "C" {

lvm_shader* lvm_shader_compile(const char* source, size_t length, lvm_stage stage, lvm_mode mode,
                               const char* file_name) {
  auto* shader = new (std::nothrow) lvm_shader;
  if (shader == nullptr) return nullptr;
  try {
    lanevm::compiler::CompileOptions options;
    options.stage = stage == LVM_STAGE_FRAGMENT ? lanevm::Stage::Fragment : lanevm::Stage::Vertex;
    options.mode = mode == LVM_MODE_STRICT    ? lanevm::compiler::Mode::Strict
                   : mode == LVM_MODE_RELAXED ? lanevm::compiler::Mode::Relaxed
                                              : lanevm::compiler::Mode::Auto;
    if (file_name != nullptr) options.fileName = file_name;
    if (source == nullptr && length != 0) {
      shader->log = options.fileName + ": error: source is NULL\n";
      return shader;
    }
    shader->compiled = lanevm::compiler::compileGlsl(std::string_view(source ? source : "", length), options);
    shader->log = lanevm::compiler::format(shader->compiled.diagnostics);
  } catch (const std::bad_alloc&) {
    shader->compiled = {};
    shader->log = "error: out of memory\n";
  }
  return shader;
}

int lvm_shader_ok(const lvm_shader* shader) { return shader != nullptr && shader->compiled.ok(); }

const char* lvm_shader_log(const lvm_shader* shader) { return shader ? shader->log.c_str() : ""; }

const uint32_t* lvm_shader_spirv(const lvm_shader* shader, size_t* word_count) {
  const bool ok = lvm_shader_ok(shader);
  if (word_count != nullptr) *word_count = ok ? shader->compiled.spirv.size() : 0;
  return ok ? shader->compiled.spirv.data() : nullptr;
}

void lvm_shader_destroy(lvm_shader* shader) { delete shader; }

}  // extern "C"
