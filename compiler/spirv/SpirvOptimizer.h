// Pass: SPIRV-Tools optimisation into the shape lowering wants: calls
// inlined, locals in SSA form, composites scalarised, constants folded,
// constant-trip loops unrolled, dead code gone.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "compiler/Limits.h"

namespace lanevm::compiler {

// The module's size once every call is inlined, by arithmetic on the call
// graph (a function counted once however often it is called), against
// limits.maxInlinedWords and limits.maxInlinedCalls: a chain of functions
// that each call the next twice would otherwise inline to 2^n copies. False with `error` and the
// source `line` of the call that makes the most of it.
bool checkInlinedSize(const std::vector<uint32_t>& spirv, const Limits& limits, std::string& error, int& line);

// Returns false and sets `error` if an optimisation pass fails. Loops are
// unrolled within limits.maxUnrolledWords a nest and limits.maxInlinedWords
// for the module.
bool optimizeSpirv(std::vector<uint32_t>& spirv, const Limits& limits, std::string& error);

// Only what the lowering cannot do without: every call inlined into main.
// The lowering runs on unoptimised SPIR-V after this (--no-optimize).
bool inlineCalls(std::vector<uint32_t>& spirv, std::string& error);

}  // namespace lanevm::compiler
