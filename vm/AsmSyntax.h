// The text form of one instruction, shared by the disassembler and the
// assembler (vm/Assembler.h) and by the compiler's IR printer and parser:
// "mnemonic operand, operand, ...", registers by a region prefix and a
// number ("in12", "out0", "%7"), immediates as n=COUNT, stride=K, slot S
// and @TARGET. What a register prefix means is the caller's.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vm/Opcodes.h"
#include "vm/Reflection.h"

namespace lanevm::vm::asmtext {

// An immediate operand of signature letter n, k, p or t, as text.
std::string immediate(char letter, uint32_t value);
// Its value; false if `text` is not an immediate of that letter. A jump
// target may be written "@" alone, for the assembler to link.
bool readImmediate(char letter, std::string_view text, uint32_t& value);

// "fadd out0, in0, c1" as the mnemonic and the operand texts; white space
// around each is dropped, and a "(uniform)" mark after the mnemonic too.
void splitInstruction(std::string_view line, std::string_view& mnemonic, std::vector<std::string_view>& operands);
std::optional<Op> opcodeNamed(std::string_view mnemonic);

// "in12" as the prefix "in" and the number 12; false without a number.
bool splitRegister(std::string_view text, std::string_view& prefix, uint32_t& number);

// A constant's bits as text: the float, and the bits where the float does
// not say them exactly ("1.5", "nan | 0x7fc00001", "-nan | true", "1.4e-45 | 1").
std::string constantText(uint32_t bits);
bool readConstant(std::string_view text, uint32_t& bits);

// The inverse of glslName for the basic types: "vec4", "mat2x3", "bool".
bool readBasicType(std::string_view name, BasicType& type);

std::string_view trim(std::string_view s);

// Calls readLine(line, why) for each line of `text` in turn; at the first
// that returns false, sets `error` to "line N: " and its reason.
bool readLines(std::string_view text, const std::function<bool(std::string_view, std::string&)>& readLine,
               std::string& error);

}  // namespace lanevm::vm::asmtext
