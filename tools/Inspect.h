// `lanevm profile` and `lanevm trace`: the divergence profiler and the
// per-invocation tracer of the API (lvm_profile_*, lvm_state_set_trace)
// on a draw from DATA.json, printed beside the source.
#pragma once

#include <cstddef>

#include "tools/CommandSupport.h"

namespace lanevm::tools {

// The profile beside the source lines, hottest first; or its JSON.
int runProfile(const DrawOptions& o, bool json);
// Invocation K's lines, values and skipped stretches.
int runTrace(const DrawOptions& o, size_t invocation);

}  // namespace lanevm::tools
