// The IR as text, and back: what `lanevm compile --print-after` shows and
// what the pass tests are written in. One instruction a line, in the
// bytecode's syntax (vm/AsmSyntax.h), nested blocks indented, registers by
// space: c constant, u uniform, in input, out output, l local, % virtual;
// a mediump or lowp mark (Precision) before the mnemonic.
//
//   ; registers: 1 constant, 0 uniform, 4 input, 4 output, 0 local, 2 virtual; 0 derived
//   ; c0 = 2
//   ; code
//   ; line 3
//   fmul %0, in0, c0
//   if %1
//     mediump mov out0, %0
//   endif
//
// The parser reads the same; the registers line may be left out (each
// space's size is then the largest index used plus one), and so may the
// constants' values (0).
#pragma once

#include <string>
#include <string_view>

#include "compiler/ir/Ir.h"

namespace lanevm::compiler {

std::string printIr(const IrCode& program);
std::string printIrRegister(const IrReg& reg);  // "in3", "%7"
// After register allocation: the virtual registers by the temporary each
// got (r3), locals before them, as the bytecode will name them.
std::string printIr(const IrCode& program, const Allocation& allocation);

// False, with the line and the reason, for text it cannot read.
bool parseIr(std::string_view text, IrCode& program, std::string& error);

}  // namespace lanevm::compiler
