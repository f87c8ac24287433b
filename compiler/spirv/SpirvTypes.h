// How SPIR-V types flatten into registers: one register per scalar
// component, vectors and matrix columns in order, array elements and struct
// members one after another. Shared by the interface layout and the lowering.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>

#include "compiler/spirv/SpirvModule.h"
#include "vm/Reflection.h"

namespace lanevm::compiler {

class SpirvTypes {
 public:
  explicit SpirvTypes(const SpvModule& m) : m_(m) {}

  uint32_t opcode(uint32_t type) const;
  // Registers a value of the type takes; UINT32_MAX when that does not fit.
  uint32_t components(uint32_t type) const;
  uint32_t arrayLength(uint32_t type) const; // arrays: element count; vectors: size; matrices: columns
  uint32_t element(uint32_t type) const;     // the element type an index selects
  uint32_t memberType(uint32_t type, uint32_t member) const;
  uint32_t memberOffset(uint32_t type, uint32_t member) const;  // in registers
  uint32_t pointee(uint32_t pointerType) const;
  uint32_t storage(uint32_t pointerType) const;
  bool isSampler(uint32_t type) const;  // a sampled image or an array of them
  SamplerDim samplerDim(uint32_t type) const;
  // What a sampler's lookups give: Float, or Int and UInt for isampler*
  // and usampler* (a sampled image of ints or uints).
  ScalarKind samplerResults(uint32_t type) const;
  // The scalar kind of every component of a basic type (float, int, uint, bool).
  ScalarKind scalarKind(uint32_t type) const;
  // Scalars, vectors and matrices; nothing for arrays and structs.
  std::optional<BasicType> basicType(uint32_t type) const;
  // The value of an integer OpConstant, if `id` is one.
  std::optional<int64_t> constantInt(uint32_t id) const;

 private:
  const SpvModule& m_;
  mutable std::unordered_map<uint32_t, uint32_t> components_;
};

}  // namespace lanevm::compiler
