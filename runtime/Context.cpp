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
                                                      const std::string& name, lvm_mode mode, uint32_t flags) {
  const ShaderCompiler* compiler = shaderCompiler();
  if (!compiler)
    fail(LVM_ERROR_UNSUPPORTED, name + ": this is lanevm's core library, which has no compiler: give the program as "
                                       ".lvm files (lanevm compile), or link liblanevm for GLSL and SPIR-V");
  const compiler::Limits limits = this->limits().compile;
  // The key: everything the result depends on.
  std::string key;
  key += char('0' + int(stage));
  key += spirv ? 'S' : 'G';
  key += char('0' + int(mode));
  key += std::to_string(flags) + ",";
  for (const compiler::LimitField& f : compiler::limitFields()) {
    int64_t value = 0;
    compiler::getLimit(limits, f.name, value);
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
  std::shared_ptr<const CompiledStage> compiled = compiler->compile({stage, spirv, bytes, name, mode, flags, limits});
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
