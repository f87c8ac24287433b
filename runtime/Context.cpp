#include "runtime/Context.h"

#include <climits>
#include <cstring>

#include "runtime/ApiError.h"

namespace lanevm::runtime {

namespace {

// Compiles kept per context: enough for a game's or a test suite's shaders.
constexpr size_t kCacheEntries = 512;
constexpr const char* kLoopLimit = "maxLoopIterations";

}  // namespace

Context::Context(uint32_t threads, vm::Backend backend) : backend_(backend), pool_(threads) {}

RuntimeLimits Context::limits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return limits_;
}

void Context::setLimit(const std::string& name, int64_t value) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (name == kLoopLimit) {
    // Each lane counts its iterations in 32 bits.
    if (value < 1 || value > INT32_MAX)
      fail(LVM_ERROR_OUT_OF_RANGE, "limit maxLoopIterations takes 1 to " + std::to_string(INT32_MAX) + ", not " +
                                       std::to_string(value));
    limits_.execution.maxLoopIterations = uint64_t(value);
    return;
  }
  std::string error;
  compiler::Limits changed = limits_.compile;
  if (!compiler::setLimit(changed, name, value, error))
    fail(error.rfind("no limit", 0) == 0 ? LVM_ERROR_INVALID_ARGUMENT : LVM_ERROR_OUT_OF_RANGE, error);
  if (std::string low = changed.validate(); !low.empty()) fail(LVM_ERROR_OUT_OF_RANGE, low);
  limits_.compile = changed;
}

int64_t Context::limit(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (name == kLoopLimit) return int64_t(limits_.execution.maxLoopIterations);
  int64_t value = 0;
  if (!compiler::getLimit(limits_.compile, name, value)) fail(LVM_ERROR_INVALID_ARGUMENT, "no limit named '" + name + "'");
  return value;
}

void Context::useEs2MinimumLimits() {
  std::lock_guard<std::mutex> lock(mutex_);
  const compiler::Limits minimum = compiler::Limits::es2Minimum();
  for (const compiler::LimitField& f : compiler::limitFields())
    if (f.glsl) limits_.compile.*f.glsl = minimum.*f.glsl;
}

std::shared_ptr<const CompiledStage> Context::compile(Stage stage, bool spirv, const std::string& bytes,
                                                      const std::string& name, compiler::Mode mode, uint32_t flags) {
  compiler::CompileOptions options;
  options.stage = stage;
  options.fileName = name;
  options.mode = mode;
  options.optimize = !(flags & LVM_PROGRAM_NO_OPTIMIZE);
  options.preshader = !(flags & LVM_PROGRAM_NO_PRESHADER);
  options.trace = flags & LVM_PROGRAM_TRACE;
  options.profile = flags & LVM_PROGRAM_WEBGL1 ? compiler::Profile::WebGl1 : compiler::Profile::Gles;
  options.emulatePrecision = flags & LVM_PROGRAM_EMULATE_PRECISION;
  options.nameLocals = flags & LVM_PROGRAM_NAME_LOCALS;
  options.limits = limits().compile;
  // The key: everything the result depends on.
  std::string key;
  key += char('0' + int(stage)), key += spirv ? 'S' : 'G', key += char('0' + int(mode));
  key += std::to_string(flags) + ",";
  for (const compiler::LimitField& f : compiler::limitFields()) {
    int64_t value = 0;
    compiler::getLimit(options.limits, f.name, value);
    key += std::to_string(value) + ",";
  }
  key += std::to_string(name.size()) + ":" + name + bytes;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = cacheIndex_.find(key); it != cacheIndex_.end()) {
      cache_.splice(cache_.end(), cache_, it->second);
      return it->second->second;
    }
  }
  compiler::CompiledShader shader;
  if (spirv) {
    std::vector<uint32_t> words(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), words.size() * 4);
    if (bytes.size() % 4 != 0) {
      shader.diagnostics.push_back({compiler::Diagnostic::Severity::Error, name, 0, 0,
                                    "a SPIR-V module is a whole number of 32-bit words; this is " +
                                        std::to_string(bytes.size()) + " bytes"});
    } else {
      shader = compiler::compileSpirv(words, options);
    }
  } else {
    shader = compiler::compileGlsl(bytes, options);
  }
  auto compiled = std::make_shared<CompiledStage>();
  compiled->log = compiler::format(shader.diagnostics);
  compiled->reflection = shader.reflection;
  compiled->spirv = std::move(shader.spirv);
  compiled->trace = std::move(shader.trace);
  if (shader.ok()) compiled->program = std::move(shader.program);
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto it = cacheIndex_.find(key); it != cacheIndex_.end()) return it->second->second;  // another thread's
  cache_.emplace_back(key, compiled);
  cacheIndex_[key] = std::prev(cache_.end());
  if (cache_.size() > kCacheEntries) {
    cacheIndex_.erase(cache_.front().first);
    cache_.pop_front();
  }
  return compiled;
}

}  // namespace lanevm::runtime
