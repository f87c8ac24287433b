// Pass: rejects source text that glslang should never see: too large,
// binary, or nested so deeply that a recursive parser or tree walk could
// exhaust the stack. It runs on the source and again on the preprocessor's
// output, where macros may have built the deep nesting.
#pragma once

#include <string_view>

#include "compiler/Diagnostics.h"
#include "compiler/Limits.h"

namespace lanevm::compiler {

// Adds an error to `diagnostics` and returns false when the source is unfit.
bool checkSource(std::string_view source, const Limits& limits, const std::string& fileName,
                 Diagnostics& diagnostics);

// The same but for the size: for the preprocessor's output, whose size the
// expansion budget bounds.
bool checkText(std::string_view text, const Limits& limits, const std::string& fileName, Diagnostics& diagnostics);

// Struct declarations whose nested members number more than
// Limits::maxStructMembers, counted by arithmetic: glslang walks every
// member of every nested struct, without remembering a struct it has seen,
// when it checks a type (so `struct S1 { S0 a; S0 b; }` forty levels deep
// would take it 2^40 steps).
bool checkStructs(std::string_view text, const Limits& limits, const std::string& fileName,
                  Diagnostics& diagnostics);

}  // namespace lanevm::compiler
