// What watches an observed draw (the profiler, the tracer): told of the
// draw's plan, then of each batch and each step the interpreter reports
// through its SimdObserver (vm/simd/SimdJob.h). The calls are virtual, and
// only observed draws make them.
#pragma once

#include "vm/Backend.h"

namespace lanevm::vm {

class BatchObserver {
 public:
  virtual ~BatchObserver() = default;
  // A draw of `plan` begins; the steps that follow are at its simdCode()'s offsets.
  virtual void draw(const DrawPlan& plan) = 0;
  virtual void batchStart(const simd::BatchEvent& batch) = 0;
  virtual void step(const simd::StepEvent& step) = 0;
  virtual void batchEnd(const simd::BatchEvent& batch) = 0;

  // The interpreter's form of this observer.
  simd::SimdObserver observer() {
    simd::SimdObserver o;
    o.context = this;
    o.batchStart = [](void* self, const simd::BatchEvent& b) { static_cast<BatchObserver*>(self)->batchStart(b); };
    o.step = [](void* self, const simd::StepEvent& s) { static_cast<BatchObserver*>(self)->step(s); };
    o.batchEnd = [](void* self, const simd::BatchEvent& b) { static_cast<BatchObserver*>(self)->batchEnd(b); };
    return o;
  }
};

}  // namespace lanevm::vm
