#include "vm/StageCode.h"

#include <algorithm>

namespace lanevm::vm {

Region RegisterLayout::regionOf(uint32_t reg) const {
  if (reg < uniformBase()) return Region::Constant;
  if (reg < inputBase()) return Region::Uniform;
  if (reg < outputBase()) return Region::Input;
  if (reg < temporaryBase()) return Region::Output;
  return Region::Temporary;
}

uint32_t StageCode::lineAt(const std::vector<LineEntry>& lines, uint32_t offset) {
  auto after = std::upper_bound(lines.begin(), lines.end(), offset,
                                [](uint32_t o, const LineEntry& e) { return o < e.offset; });
  return after == lines.begin() ? 0 : std::prev(after)->line;
}

uint64_t blockMemberEnd(const BlockMember& m, const Binding& b) {
  const uint32_t elements = b.arraySize ? b.arraySize : 1;
  return m.byteOffset(elements - 1, b.type.columns - 1, b.type.rows - 1) + 4;
}

const Binding* StageCode::findOutput(const std::string& name) const {
  for (const auto& b : outputs)
    if (b.name == name) return &b;
  return nullptr;
}

std::vector<PlaneInput> planeInputs(const StageCode& program, uint32_t& planes, std::vector<int32_t>* plane) {
  std::vector<PlaneInput> runs;
  planes = 0;
  if (plane) plane->clear();
  for (const Binding& b : program.inputs) {
    PlaneInput in{PlaneInput::Kind::Smooth, b.first, b.registers(), 0};
    if (b.name == "gl_FragCoord") in.kind = PlaneInput::Kind::FragCoord;
    else if (b.name == "gl_FrontFacing") in.kind = PlaneInput::Kind::FrontFacing;
    else if (b.name == "gl_PointCoord") in.kind = PlaneInput::Kind::PointCoord;
    else {
      const bool flat = std::any_of(program.reflection.varyingsIn.begin(), program.reflection.varyingsIn.end(),
                                    [&](const Variable& v) { return v.name == b.name && v.interpolation == Interpolation::Flat; });
      if (flat || b.type.kind != ScalarKind::Float) in.kind = PlaneInput::Kind::Flat;
      in.plane = planes;
      planes += in.components;
    }
    if (plane) plane->push_back(in.kind == PlaneInput::Kind::Smooth || in.kind == PlaneInput::Kind::Flat ? int32_t(in.plane) : -1);
    runs.push_back(in);
  }
  return runs;
}

}  // namespace lanevm::vm
