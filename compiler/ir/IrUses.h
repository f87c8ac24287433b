// What the IR passes ask of an instruction: does it write or mention a
// register, is it a control-flow marker; and how often each virtual
// register is defined and used.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "compiler/ir/Ir.h"

namespace lanevm::compiler {

// Calls f(register, letter) for each register operand, in signature order,
// with its signature letter: d written whole, w an array written in part,
// s and r read.
template <class F> void forEachRegister(const IrInst& inst, F f) {
  size_t k = 0;
  for (const char* s = vm::info(inst.op).signature; *s; ++s) {
    if (!vm::isRegisterOperand(*s)) continue;
    f(inst.regs[k++], *s);
  }
}
inline bool isWrite(char letter) { return letter == 'd' || letter == 'w'; }

bool writes(const IrInst& inst, const IrReg& r);
bool mentions(const IrInst& inst, const IrReg& r);

struct DefsAndUses {
  std::vector<uint32_t> defs, uses;  // per virtual register
  std::vector<size_t> firstDef, lastDef;  // the instructions that first and last define it
};
DefsAndUses countDefsAndUses(const IrCode& program);

}  // namespace lanevm::compiler
