// The divergence profiler: counts what a SIMD backend's batches really ran,
// at the offsets of the program's own code. Per instruction: how often a
// batch ran it and how many of its lanes were active. Per branch (if,
// break.if, break.ifnot): uniform (decided once per draw, vm/UniformBranches.h),
// coherent (every active lane the same way) or divergent. Per loop: the
// trip count of each invocation that entered it, and whether a batch ran
// out of its loop budget there.
//
// It is an observer (vm/simd/SimdJob.h): an unprofiled draw runs the
// interpreter's own loop, which the profiler does not touch.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "vm/Backend.h"
#include "vm/inspect/BatchObserver.h"

namespace lanevm::vm {

struct ProfileCounts {
  struct Instruction {
    uint64_t executed = 0;     // batches that ran it
    uint64_t activeLanes = 0;  // lanes active as they did, summed
  };
  struct Branch {
    uint64_t uniformTaken = 0, uniformNotTaken = 0;  // draws that decided it
    uint64_t coherentTaken = 0, coherentNotTaken = 0, divergent = 0;  // batches with active lanes
  };
  struct Loop {
    uint64_t batchEntries = 0;  // batches that reached it (once per enclosing iteration)
    uint64_t invocations = 0;   // lanes that entered it, over all entries
    uint64_t tripSum = 0, tripMin = UINT64_MAX, tripMax = 0;  // iterations an invocation began
    uint64_t overBudget = 0;    // batches in which the loop budget stopped lanes here
  };
  uint32_t lanes = 0;  // the backend's batch width
  uint64_t draws = 0, batches = 0, invocations = 0;
  std::vector<Instruction> instructions;  // by offset in StageCode::code (at instruction starts)
  std::map<uint32_t, Branch> branches;    // by the branch's offset
  std::map<uint32_t, Loop> loops;         // by the loop row's offset
};

// Counts one program's draws into `counts`; a draw's uniform branches
// count once, when it begins.
class Profiler final : public BatchObserver {
 public:
  Profiler(const StageCode& program, ProfileCounts& counts);
  void batchStart(const simd::BatchEvent& batch) override;
  void step(const simd::StepEvent& step) override;
  void batchEnd(const simd::BatchEvent& batch) override;

 private:
  struct OpenLoop {
    uint32_t pc = 0;        // the loop's offset in the plan's code
    uint32_t entered = 0;   // lane bits
    uint32_t trips[32] = {};
  };
  void began() override;
  void closeLoop();

  ProfileCounts& counts_;
  std::vector<OpenLoop> open_;      // the loops the batch is in, innermost last
};

}  // namespace lanevm::vm
