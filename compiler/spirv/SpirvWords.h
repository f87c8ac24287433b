// Walking a SPIR-V module word by word, for the small rewrites and analyses
// the SPIR-V passes do without SPIRV-Tools' internal IR (Debian ships only
// its public API).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lanevm::compiler {

constexpr size_t kSpirvHeaderWords = 5;

// Calls visit(offset, opcode, wordCount) for each instruction of a module;
// stops at a malformed word count.
template <typename Visit>
void forEachInstruction(const std::vector<uint32_t>& words, Visit visit) {
  for (size_t i = kSpirvHeaderWords; i < words.size();) {
    const uint32_t count = words[i] >> 16;
    if (count == 0 || i + count > words.size()) return;
    visit(i, words[i] & 0xffffu, count);
    i += count;
  }
}

}  // namespace lanevm::compiler
