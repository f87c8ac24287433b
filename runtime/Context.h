// A context: the backend draws run on, the thread pool they are split
// across, the resource limits, and the compile cache. Programs and states
// hold a reference to it, so destroying the handle first is safe.
#pragma once

#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "compiler/Limits.h"
#include "runtime/ShaderCompiler.h"
#include "runtime/ThreadPool.h"
#include "vm/Backend.h"

namespace lanevm::runtime {

// The limits a compile is checked against and a draw runs under.
struct RuntimeLimits {
  compiler::Limits compile;
  vm::ExecutionLimits execution;
};

class Context {
 public:
  Context(uint32_t threads, vm::Backend backend);

  vm::Backend backend() const { return backend_; }
  ThreadPool& pool() { return pool_; }

  RuntimeLimits limits() const;
  void setLimit(const std::string& name, int64_t value);  // throws ApiError
  int64_t limit(const std::string& name) const;
  void useEs2MinimumLimits();

  // A GLSL or SPIR-V shader compiled with this mode, these LVM_PROGRAM_*
  // flags and the context's limits, from the cache when it has been
  // compiled before; LVM_ERROR_UNSUPPORTED where the library has no
  // compiler (the core alone).
  std::shared_ptr<const CompiledStage> compile(Stage stage, bool spirv, const std::string& bytes,
                                               const std::string& name, lvm_mode mode, uint32_t flags);

 private:
  vm::Backend backend_;
  ThreadPool pool_;
  mutable std::mutex mutex_;  // limits and cache
  RuntimeLimits limits_;
  // Least recently used first; the map finds an entry by its key.
  std::list<std::pair<std::string, std::shared_ptr<const CompiledStage>>> cache_;
  std::map<std::string, decltype(cache_)::iterator> cacheIndex_;
};

}  // namespace lanevm::runtime
