#include "vm/Program.h"

#include <algorithm>

namespace lanevm::vm {

Region RegisterLayout::regionOf(uint32_t reg) const {
  if (reg < uniformBase()) return Region::Constant;
  if (reg < inputBase()) return Region::Uniform;
  if (reg < outputBase()) return Region::Input;
  if (reg < temporaryBase()) return Region::Output;
  return Region::Temporary;
}

uint32_t Program::lineAt(const std::vector<LineEntry>& lines, uint32_t offset) {
  auto after = std::upper_bound(lines.begin(), lines.end(), offset,
                                [](uint32_t o, const LineEntry& e) { return o < e.offset; });
  return after == lines.begin() ? 0 : std::prev(after)->line;
}

uint64_t blockMemberEnd(const BlockMember& m, const Binding& b) {
  const uint32_t elements = b.arraySize ? b.arraySize : 1;
  return m.byteOffset(elements - 1, b.type.columns - 1, b.type.rows - 1) + 4;
}

const Binding* Program::findOutput(const std::string& name) const {
  for (const auto& b : outputs)
    if (b.name == name) return &b;
  return nullptr;
}

}  // namespace lanevm::vm
