// The vertex stage: the vertex shader over every vertex the draw uses, each
// once, its outputs written as rows (one interleaved buffer).
#include <algorithm>

#include "Stages.h"

namespace raster {

const VertexRows::Slot* VertexRows::find(const std::string& name) const {
  for (const Slot& s : slots)
    if (s.name == name) return &s;
  return nullptr;
}

void shadeVertices(lanevm::State& state, const lanevm::Program& program, const DrawCall& call, VertexRows& rows) {
  rows.stride = 0;
  rows.slots.clear();
  rows.pointSize = -1;
  const auto outputs = program.outputs(LVM_STAGE_VERTEX);
  for (const lvm_variable_info& o : outputs) {
    const uint32_t n = lvm_type_components(o.type) * std::max<uint32_t>(o.array_size, 1);
    rows.slots.push_back({o.name, rows.stride, n});
    rows.stride += n;
  }
  const VertexRows::Slot* position = rows.find("gl_Position");
  if (!position) throw lanevm::Error(LVM_ERROR_INVALID_OPERATION, "the vertex shader does not write gl_Position");
  rows.position = position->offset;
  if (const VertexRows::Slot* size = rows.find("gl_PointSize")) rows.pointSize = int32_t(size->offset);

  // Indexed: vertex i's outputs at row i, for every i up to the largest index.
  size_t count = call.first + call.count;
  if (call.indices) count = call.count ? size_t(*std::max_element(call.indices, call.indices + call.count)) + 1 : 0;
  rows.rows.assign(count * rows.stride, 0.0f);  // capacity kept from draw to draw
  for (uint32_t i = 0; i < outputs.size(); ++i)
    lanevm::check(lvm_output_buffer(state.get(), LVM_STAGE_VERTEX, i, rows.rows.data() + rows.slots[i].offset,
                                    rows.stride * 4, rows.rows.size() * 4 - rows.slots[i].offset * 4));
  if (call.indices) state.drawIndexed(call.indices, LVM_INDEX_UINT16, call.count);
  else state.draw(LVM_STAGE_VERTEX, call.first, call.count);
}

}  // namespace raster
