// What the IR passes ask of an instruction: does it write or mention a
// register, is it a control-flow marker; and how often each virtual
// register is defined and used.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "compiler/Ir.h"

namespace lanevm::compiler {

bool writes(const IrInst& inst, const IrReg& r);
bool mentions(const IrInst& inst, const IrReg& r);

struct DefsAndUses {
  std::vector<uint32_t> defs, uses;  // per virtual register
  std::vector<size_t> firstDef, lastDef;  // the instructions that first and last define it
};
DefsAndUses countDefsAndUses(const IrProgram& program);

}  // namespace lanevm::compiler
