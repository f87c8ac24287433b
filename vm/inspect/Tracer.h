// The per-invocation tracer: one invocation's view of a SIMD backend's
// batch, source line by source line. For each run of instructions from one
// line (a visit) it says whether the invocation's lane was active, the
// innermost loop's iteration, which way an if on the line went for it, and
// the values the line left in the named variables and outputs it wrote, read
// from the invocation's lane. A visit with the lane inactive is one the
// batch ran for other lanes: skipped for this invocation.
//
// Names of locals come with programs compiled to keep them
// (CompileOptions::nameLocals); outputs are always named.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "vm/Backend.h"
#include "vm/inspect/BatchObserver.h"

namespace lanevm::vm {

struct TraceValue {
  const Binding* binding = nullptr;  // the program's: a local or an output
  std::vector<uint32_t> words;       // its registers in the invocation's lane
};

struct TraceLine {
  uint32_t line = 0;       // source line; 0 for code no line claims
  bool active = false;     // the invocation's lane ran some of it
  uint32_t iteration = 0;  // of the innermost loop the invocation is in, from 1; 0 outside loops
  int branch = -1;         // an if on the line: 1 its then side, 0 not, for this invocation; -1 none
  std::vector<TraceValue> values;  // what the line wrote, as it left it
};

class Tracer final : public BatchObserver {
 public:
  using Sink = std::function<void(const TraceLine&)>;
  // `invocation` counts within each executor run (the call's invocations).
  Tracer(const StageCode& program, size_t invocation, Sink sink);
  void batchStart(const simd::BatchEvent& batch) override;
  void step(const simd::StepEvent& step) override;
  void batchEnd(const simd::BatchEvent& batch) override;

 private:
  void flush();

  const StageCode& program_;
  const size_t invocation_;
  Sink sink_;
  bool inBatch_ = false;
  uint32_t lane_ = 0, lanes_ = 0;
  std::vector<uint32_t> shadow_;      // the lane's registers as of the last step
  std::vector<uint8_t> written_;      // per register: written during the visit
  std::vector<uint32_t> writtenList_;
  std::vector<std::pair<uint32_t, uint32_t>> openLoops_;  // (loop offset, iteration), innermost last
  TraceLine visit_;
  bool visiting_ = false;
};

}  // namespace lanevm::vm
