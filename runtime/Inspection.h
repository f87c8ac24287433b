// What a state attaches for the tools of lanevm's shader authors: a profile
// that counts a program stage's draws (vm/inspect/Profiler.h), or a trace of
// one invocation (vm/inspect/Tracer.h). A draw with either runs on the
// calling thread, in one call of the executor, so that its batches are the
// ones one thread makes: the same for every run of the same draw.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "lanevm/lanevm.h"
#include "runtime/LinkedProgram.h"
#include "vm/inspect/Profiler.h"
#include "vm/inspect/Tracer.h"

namespace lanevm::runtime {

class ProfileObject {
 public:
  ProfileObject(std::shared_ptr<const LinkedProgram> program, Stage stage);
  const LinkedProgram& program() const { return *program_; }
  Stage stage() const { return stage_; }
  const vm::StageCode& code() const;

  // A draw counts into the profile while holding its lock.
  std::unique_lock<std::mutex> lock() { return std::unique_lock<std::mutex>(mutex_); }
  vm::ProfileCounts& counts() { return counts_; }
  void reset();
  // Everything counted, as JSON (docs/tools.md's "lanevm profile" describes it).
  const std::string& json();

 private:
  std::shared_ptr<const LinkedProgram> program_;
  Stage stage_;
  std::mutex mutex_;
  vm::ProfileCounts counts_;
  std::string json_;
};

// One invocation to trace, and where its lines go.
struct TraceRequest {
  size_t invocation = 0;  // as lvm_draw numbers it (a vertex index for lvm_draw_indexed)
  lvm_trace_fn fn = nullptr;
  void* user = nullptr;
};

// The C form of a traced line, valid for the callback's duration.
void deliverTraceLine(const vm::TraceLine& line, const TraceRequest& request);

}  // namespace lanevm::runtime
