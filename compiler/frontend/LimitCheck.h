// Pass: the resource limits glslang does not check. Attribute slots (a mat4
// takes four), uniform and varying vectors as packed by Appendix A.7, and
// sampler units. Each error names the limit, the count and the maximum.
#pragma once

#include <string_view>

#include "compiler/Diagnostics.h"
#include "compiler/Limits.h"
#include "vm/Reflection.h"

namespace lanevm::compiler {

void checkLimits(const Reflection& reflection, const Limits& limits, std::string_view source,
                 const std::string& fileName, Diagnostics& diagnostics);

}  // namespace lanevm::compiler
