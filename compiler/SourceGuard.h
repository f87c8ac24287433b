// Rejects source text that glslang should never see: too large, binary, or
// nested so deeply that a recursive parser or tree walk could exhaust the
// stack. Also reads the #version line, which decides strict or relaxed mode
// before glslang parses anything.
#pragma once

#include <string_view>

#include "compiler/Diagnostics.h"
#include "compiler/Limits.h"

namespace lanevm::compiler {

struct GlslVersion {
  int number = 100;  // no #version means GLSL ES 1.00
  bool es = true;
};

// Adds an error to `diagnostics` and returns false when the source is unfit.
bool checkSource(std::string_view source, const Limits& limits, const std::string& fileName,
                 Diagnostics& diagnostics);

GlslVersion sniffVersion(std::string_view source);

}  // namespace lanevm::compiler
