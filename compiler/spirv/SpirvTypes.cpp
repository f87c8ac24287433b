#include "compiler/spirv/SpirvTypes.h"

#include <spirv/unified1/spirv.hpp>

#include "vm/CheckedMath.h"

namespace lanevm::compiler {

uint32_t SpirvTypes::opcode(uint32_t type) const {
  const SpvType* t = m_.type(type);
  return t ? t->opcode : 0;
}

std::optional<int64_t> SpirvTypes::constantInt(uint32_t id) const {
  auto it = m_.constants.find(id);
  if (it == m_.constants.end() || it->second.opcode != spv::OpConstant || it->second.operands.empty())
    return std::nullopt;
  const SpvType* t = m_.type(it->second.type);
  if (!t || t->opcode != spv::OpTypeInt) return std::nullopt;
  const uint32_t bits = it->second.operands[0];
  return t->count ? int64_t(int32_t(bits)) : int64_t(bits);
}

uint32_t SpirvTypes::arrayLength(uint32_t type) const {
  const SpvType* t = m_.type(type);
  if (!t) return 0;
  if (t->opcode == spv::OpTypeArray) {
    // The true length, however large: a size is checked against the limits
    // where it is used, never cut short here.
    auto n = constantInt(t->count);
    return n && *n > 0 ? uint32_t(std::min<int64_t>(*n, UINT32_MAX)) : 0;
  }
  if (t->opcode == spv::OpTypeVector || t->opcode == spv::OpTypeMatrix) return t->count;
  return 0;
}

uint32_t SpirvTypes::element(uint32_t type) const {
  const SpvType* t = m_.type(type);
  return t ? t->element : 0;
}

uint32_t SpirvTypes::memberType(uint32_t type, uint32_t member) const {
  const SpvType* t = m_.type(type);
  return t && member < t->members.size() ? t->members[member] : 0;
}

uint32_t SpirvTypes::components(uint32_t type) const {
  const SpvType* t = m_.type(type);
  if (!t) return 0;
  // Remembered: a struct of two structs of two structs... is a DAG whose
  // paths double with every level.
  if (auto it = components_.find(type); it != components_.end()) return it->second;
  uint32_t n = 0;
  switch (t->opcode) {
    case spv::OpTypeBool: case spv::OpTypeInt: case spv::OpTypeFloat: n = 1; break;
    case spv::OpTypeVector: case spv::OpTypeMatrix: case spv::OpTypeArray:
      n = saturatingMul(arrayLength(type), components(t->element));
      break;
    case spv::OpTypeStruct:
      for (uint32_t member : t->members) n = saturatingAdd(n, components(member));
      break;
    default: break;
  }
  return components_[type] = n;
}

uint32_t SpirvTypes::memberOffset(uint32_t type, uint32_t member) const {
  const SpvType* t = m_.type(type);
  uint32_t offset = 0;
  for (uint32_t i = 0; t && i < member && i < t->members.size(); ++i)
    offset = saturatingAdd(offset, components(t->members[i]));
  return offset;
}

uint32_t SpirvTypes::pointee(uint32_t pointerType) const { return element(pointerType); }

uint32_t SpirvTypes::storage(uint32_t pointerType) const {
  const SpvType* t = m_.type(pointerType);
  return t ? t->storage : 0;
}

bool SpirvTypes::isSampler(uint32_t type) const {
  const uint32_t op = opcode(type);
  if (op == spv::OpTypeArray) return isSampler(element(type));
  return op == spv::OpTypeSampledImage;
}

SamplerDim SpirvTypes::samplerDim(uint32_t type) const {
  if (opcode(type) == spv::OpTypeArray) return samplerDim(element(type));
  const SpvType* image = m_.type(element(type));
  if (!image) return SamplerDim::None;
  const bool shadow = !image->members.empty() && image->members[0] == 1;  // a depth image
  if (image->members.size() > 1 && image->members[1]) return shadow ? SamplerDim::Tex2DArrayShadow : SamplerDim::Tex2DArray;
  if (shadow) return image->count == spv::DimCube ? SamplerDim::CubeShadow : SamplerDim::Tex2DShadow;
  switch (image->count) {
    case spv::Dim2D: return SamplerDim::Tex2D;
    case spv::DimCube: return SamplerDim::Cube;
    case spv::Dim3D: return SamplerDim::Tex3D;
    default: return SamplerDim::None;
  }
}

ScalarKind SpirvTypes::samplerResults(uint32_t type) const {
  if (opcode(type) == spv::OpTypeArray) return samplerResults(element(type));
  const SpvType* image = m_.type(element(type));
  return image ? scalarKind(image->element) : ScalarKind::Float;
}

ScalarKind SpirvTypes::scalarKind(uint32_t type) const {
  const SpvType* t = m_.type(type);
  while (t && (t->opcode == spv::OpTypeVector || t->opcode == spv::OpTypeMatrix || t->opcode == spv::OpTypeArray))
    t = m_.type(t->element);
  if (!t) return ScalarKind::Float;
  if (t->opcode == spv::OpTypeBool) return ScalarKind::Bool;
  if (t->opcode == spv::OpTypeInt) return t->count ? ScalarKind::Int : ScalarKind::UInt;
  return ScalarKind::Float;
}

std::optional<BasicType> SpirvTypes::basicType(uint32_t type) const {
  const SpvType* t = m_.type(type);
  if (!t) return std::nullopt;
  BasicType b;
  b.kind = scalarKind(type);
  switch (t->opcode) {
    case spv::OpTypeBool: case spv::OpTypeInt: case spv::OpTypeFloat: return b;
    case spv::OpTypeVector: b.rows = uint8_t(t->count); return b;
    case spv::OpTypeMatrix:
      b.columns = uint8_t(t->count);
      b.rows = uint8_t(arrayLength(t->element));
      return b;
    default: return std::nullopt;
  }
}

}  // namespace lanevm::compiler
