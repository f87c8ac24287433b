// Pass: places every module-scope variable in a register region (uniforms,
// inputs, outputs, locals for private variables) or a sampler slot, and
// names each leaf the way GL names it ("light.position", "u_lights[2].color",
// "gl_Position"). Its output is the program's interface tables.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>

#include "compiler/ir/Ir.h"
#include "compiler/spirv/SpirvTypes.h"

namespace lanevm::compiler {

struct VariablePlace {
  Space space = Space::Local;
  uint32_t base = 0;         // first register within the space
  int32_t samplerSlot = -1;  // samplers: the first slot
};

using VariablePlaces = std::unordered_map<uint32_t, VariablePlace>;

bool layoutInterface(const SpvModule& module, const SpirvTypes& types, IrCode& program,
                     VariablePlaces& places, std::string& error);

// Lists a local (or private) variable's leaves in program.locals, named as
// the interface's are, at local register `base`: the names a trace shows.
// A type the bindings cannot describe (a sampler, say) is left out.
void nameLocal(const SpvModule& module, const SpirvTypes& types, IrCode& program, const std::string& name,
               uint32_t type, uint32_t base);

}  // namespace lanevm::compiler
