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

}  // namespace lanevm::compiler
