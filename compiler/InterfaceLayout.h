// Pass: places every module-scope variable in a register region (uniforms,
// inputs, outputs, locals for private variables) or a sampler slot, and
// names each leaf the way GL names it ("light.position", "u_lights[2].color",
// "gl_Position"). Its output is the program's interface tables.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>

#include "compiler/Ir.h"
#include "compiler/SpirvTypes.h"

namespace lanevm::compiler {

struct VariablePlace {
  Space space = Space::Local;
  uint32_t base = 0;         // first register within the space
  int32_t samplerSlot = -1;  // samplers: the first slot
};

using VariablePlaces = std::unordered_map<uint32_t, VariablePlace>;

bool layoutInterface(const SpvModule& module, const SpirvTypes& types, IrProgram& program,
                     VariablePlaces& places, std::string& error);

}  // namespace lanevm::compiler
