// Readable bytecode: one instruction a line with its offset, registers named
// by region (c3 = 1.5, u4, in0, out2, r7), jump targets, and the source line
// each run of instructions came from.
#pragma once

#include <string>
#include <vector>

#include "vm/StageCode.h"

namespace lanevm::vm {

std::string disassemble(const StageCode& program);

// The opcode table as Markdown, for vm/README.md (`lanevm opcodes`).
std::string opcodeTableMarkdown();

// A program's source text (StageCode::source) as lines, the first at index 0.
std::vector<std::string> sourceLines(const std::string& source);

// The register's name in disassembly: "c3", "u4", "in0", "out2", "r7".
std::string registerName(const RegisterLayout& layout, uint32_t reg);

}  // namespace lanevm::vm
