// The vertex stage: the vertex shader over every vertex the draw uses, each
// once, its outputs written as rows (one interleaved buffer).
#include <algorithm>

#include "Stages.h"

namespace raster {

uint32_t typeComponents(lvm_type type) {
  switch (type) {
    case LVM_FLOAT: case LVM_INT: case LVM_UNSIGNED_INT: case LVM_BOOL: return 1;
    case LVM_FLOAT_VEC2: case LVM_INT_VEC2: case LVM_UNSIGNED_INT_VEC2: case LVM_BOOL_VEC2: return 2;
    case LVM_FLOAT_VEC3: case LVM_INT_VEC3: case LVM_UNSIGNED_INT_VEC3: case LVM_BOOL_VEC3: return 3;
    case LVM_FLOAT_MAT2: return 4;
    case LVM_FLOAT_MAT3: return 9;
    case LVM_FLOAT_MAT4: return 16;
    case LVM_FLOAT_MAT2x3: case LVM_FLOAT_MAT3x2: return 6;
    case LVM_FLOAT_MAT2x4: case LVM_FLOAT_MAT4x2: return 8;
    case LVM_FLOAT_MAT3x4: case LVM_FLOAT_MAT4x3: return 12;
    default: return 4;
  }
}

int32_t columnSize(lvm_type type) {
  switch (type) {
    case LVM_FLOAT_MAT2: case LVM_FLOAT_MAT3x2: case LVM_FLOAT_MAT4x2: return 2;
    case LVM_FLOAT_MAT3: case LVM_FLOAT_MAT2x3: case LVM_FLOAT_MAT4x3: return 3;
    case LVM_FLOAT_MAT4: case LVM_FLOAT_MAT2x4: case LVM_FLOAT_MAT3x4: return 4;
    default: return int32_t(typeComponents(type));
  }
}

const VertexRows::Slot* VertexRows::find(const std::string& name) const {
  for (const Slot& s : slots)
    if (s.name == name) return &s;
  return nullptr;
}

VertexRows shadeVertices(lanevm::State& state, const lanevm::Program& program, const DrawCall& call) {
  VertexRows rows;
  const auto outputs = program.outputs(LVM_STAGE_VERTEX);
  for (const lvm_variable_info& o : outputs) {
    const uint32_t n = typeComponents(o.type) * std::max<uint32_t>(o.array_size, 1);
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
  rows.rows.assign(count * rows.stride, 0.0f);
  for (uint32_t i = 0; i < outputs.size(); ++i)
    lanevm::check(lvm_output_buffer(state.get(), LVM_STAGE_VERTEX, i, rows.rows.data() + rows.slots[i].offset,
                                    rows.stride * 4, rows.rows.size() * 4 - rows.slots[i].offset * 4));
  if (call.indices) state.drawIndexed(call.indices, LVM_INDEX_UINT16, call.count);
  else state.draw(LVM_STAGE_VERTEX, call.first, call.count);
  return rows;
}

}  // namespace raster
