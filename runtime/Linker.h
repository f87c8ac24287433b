// GLSL ES linking: whether a vertex and a fragment shader make a program.
// GLSL ES 1.00 §4.3.5 and 3.00 §4.3.4 and §10: one language version for
// both; a varying the fragment shader uses is declared by the vertex shader
// with the same type (and size); a uniform declared in both has the same
// type, size and precision, struct members included.
#pragma once

#include <string>

#include "vm/Reflection.h"

namespace lanevm::runtime {

// "" when they link, else why not.
std::string linkError(const Reflection& vertex, const Reflection& fragment);

}  // namespace lanevm::runtime
