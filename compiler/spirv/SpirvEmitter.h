// Pass: SPIR-V from glslang's linked AST, checked by the SPIRV-Tools
// validator.
//
// lanevm's SPIR-V is the OpenGL dialect with one liberty: GLSL ES 1.00's
// loose uniforms (`uniform bool enable;`) stay UniformConstant variables of
// any type, which core SPIR-V reserves for opaque types. validateSpirv()
// checks a copy in which those variables are Private, so that every other
// rule of the validator still applies. Nor are uniform blocks explicitly laid
// out: lanevm lays them out in its own uniform space, so the copy drops their
// Block decoration.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glslang {
class TIntermediate;
}

namespace lanevm::compiler {

std::vector<uint32_t> emitSpirv(glslang::TIntermediate& ast, std::string& error);

// Empty when valid; otherwise the validator's message.
std::string validateSpirv(const std::vector<uint32_t>& spirv);

}  // namespace lanevm::compiler
