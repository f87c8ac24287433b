// What watches an observed draw (the profiler, the tracer): told of the
// draw's plan, then of each batch and each step the interpreter reports
// through its SimdObserver (vm/simd/SimdJob.h). The calls are virtual, and
// only observed draws make them.
#pragma once

#include "vm/Backend.h"
#include "vm/UniformBranches.h"
#include "vm/inspect/PlanLoops.h"

namespace lanevm::vm {

class BatchObserver {
 public:
  virtual ~BatchObserver() = default;
  // A draw of `plan` begins; the steps that follow are at its simdCode()'s
  // offsets. What the observers need of the plan is worked out here, not
  // by every plan: where each instruction came from (the uniform branches
  // decided again, from the same code and uniforms as makeDrawPlan), and
  // the loops.
  void draw(const DrawPlan& plan);
  virtual void batchStart(const simd::BatchEvent& batch) = 0;
  virtual void step(const simd::StepEvent& step) = 0;
  virtual void batchEnd(const simd::BatchEvent& batch) = 0;

  // The interpreter's form of this observer.
  simd::SimdObserver observer();

 protected:
  // Called at the end of draw(), for what an observer does once a draw.
  virtual void began() {}
  // The offset in the program's code of the plan's instruction at `pc`.
  uint32_t originOf(uint32_t pc) const { return origins_.origin.empty() ? pc : origins_.origin[pc]; }
  const std::vector<DecidedOrigins::Branch>& decidedBranches() const { return origins_.decided; }

  const uint16_t* code_ = nullptr;  // the plan's simdCode()
  PlanLoops loops_;

 private:
  DecidedOrigins origins_;
};

}  // namespace lanevm::vm
