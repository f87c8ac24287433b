// Pass 5: SPIRV-Tools optimisation into the shape lowering wants: calls
// inlined, locals in SSA form, composites scalarised, constants folded,
// constant-trip loops unrolled, dead code gone.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lanevm::compiler {

// Returns false and sets `error` if an optimisation pass fails.
bool optimizeSpirv(std::vector<uint32_t>& spirv, std::string& error);

// Only what the lowering cannot do without: every call inlined into main.
// The lowering runs on unoptimised SPIR-V after this (--no-optimize).
bool inlineCalls(std::vector<uint32_t>& spirv, std::string& error);

}  // namespace lanevm::compiler
