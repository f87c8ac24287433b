// Pass: what each declared variable takes, counted by arithmetic on its type
// (overflow-checked, each struct counted once however often it is nested),
// before anything walks or flattens it: registers for a shader's own
// variables against Limits::maxTemporaryRegisters, and GL reflection
// entries for its interface variables against Limits::maxReflectionEntries.
// A walk would take 2^40 steps for a struct of two structs of two structs,
// forty levels down.
#pragma once

#include <cstdint>
#include <string_view>

#include "compiler/Diagnostics.h"
#include "compiler/Limits.h"

namespace glslang {
class TIntermediate;
class TType;
}

namespace lanevm::compiler {

// Elements of all an array's dimensions together, overflow-checked (1 for a
// non-array, and for an unsized dimension, which the linker sizes from use).
uint64_t arrayElements(const glslang::TType& type);

// False, with an error for each variable over a limit.
bool checkVariableSizes(const glslang::TIntermediate& ast, const Limits& limits, std::string_view source,
                        const std::string& fileName, Diagnostics& diagnostics);

}  // namespace lanevm::compiler
