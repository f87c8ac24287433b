// The packing algorithm of GLSL ES 1.00 Appendix A.7, which defines how many
// uniform or varying vectors a shader needs: variables are placed, without
// splitting, into a grid of 4-column rows in a fixed order by type.
#pragma once

#include <cstdint>
#include <vector>

#include "vm/Reflection.h"

namespace lanevm::compiler {

// Whether `variables` pack into `maxRows` rows.
bool packsInto(const std::vector<Variable>& variables, uint32_t maxRows);

// The fewest rows the variables pack into: the count a limit is checked
// against and reported with.
uint32_t packedRows(const std::vector<Variable>& variables);

}  // namespace lanevm::compiler
