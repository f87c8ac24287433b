#include "vm/inspect/BatchObserver.h"

namespace lanevm::vm {

void BatchObserver::draw(const DrawPlan& plan) {
  const StageCode& p = plan.program().program();
  code_ = plan.simdCode();
  origins_ = {};
  resolveUniformBranches(p.code, {p.constants.data(), p.layout.constants, plan.uniforms().data(), p.layout.uniforms},
                         &origins_);
  loops_.read(code_);
  began();
}

simd::SimdObserver BatchObserver::observer() {
  simd::SimdObserver o;
  o.context = this;
  o.batchStart = [](void* self, const simd::BatchEvent& b) { static_cast<BatchObserver*>(self)->batchStart(b); };
  o.step = [](void* self, const simd::StepEvent& s) { static_cast<BatchObserver*>(self)->step(s); };
  o.batchEnd = [](void* self, const simd::BatchEvent& b) { static_cast<BatchObserver*>(self)->batchEnd(b); };
  return o;
}

}  // namespace lanevm::vm
