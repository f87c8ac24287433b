// Lowering, images: texture lookups (implicit, biased, explicit LOD,
// projective), texelFetch and textureSize to the VM's texture opcodes.
#include "compiler/LoweringContext.h"

#include <spirv/unified1/spirv.hpp>

namespace lanevm::compiler {

using vm::Op;

bool LoweringContext::lowerImage(const SpvInstruction& inst) {
  const auto& o = inst.operands;
  const int32_t slot = value(o[0]).samplerSlot;
  if (slot < 0 || size_t(slot) >= out_.samplers.size()) return fail("texture lookup without a known sampler");
  const bool cube = out_.samplers[size_t(slot)].dim == SamplerDim::Cube;
  const uint32_t n = cube ? 3 : 2;
  std::vector<IrReg> coord = comps(o[1]);
  const bool proj = inst.opcode == spv::OpImageSampleProjImplicitLod || inst.opcode == spv::OpImageSampleProjExplicitLod;
  if (proj) {
    const IrReg q = coord.back();
    for (uint32_t c = 0; c < n; ++c) coord[c] = op2(Op::FDIV, coord[c], q);
  }
  if (coord.size() < n) return fail("texture coordinate has too few components");
  const uint32_t mask = o.size() > 2 ? o[2] : 0;
  if (mask & ~uint32_t(spv::ImageOperandsBiasMask | spv::ImageOperandsLodMask))
    return fail("texture lookups with offsets or gradients are not supported yet");
  std::optional<IrReg> extra;
  Op opcode = cube ? Op::TEXCUBE : Op::TEX2D;
  if (mask & spv::ImageOperandsBiasMask) {
    extra = reg(o[3]);
    opcode = cube ? Op::TEXCUBEBIAS : Op::TEX2DBIAS;
  } else if (mask & spv::ImageOperandsLodMask) {
    extra = reg(o[3]);
    opcode = cube ? Op::TEXCUBELOD : Op::TEX2DLOD;
  }
  std::vector<IrReg> dst = {fresh(), fresh(), fresh(), fresh()};
  std::vector<IrReg> regs = dst;
  regs.insert(regs.end(), coord.begin(), coord.begin() + n);
  if (extra) regs.push_back(*extra);
  emit(opcode, regs, {uint16_t(slot)});
  values_[inst.result].comps = dst;
  return true;
}

// textureSize and texelFetch: integer coordinates, an explicit level.
bool LoweringContext::lowerImageQuery(const SpvInstruction& inst) {
  const auto& o = inst.operands;
  const int32_t slot = value(o[0]).samplerSlot;
  if (slot < 0 || size_t(slot) >= out_.samplers.size()) return fail("texture query without a known sampler");
  if (inst.opcode == spv::OpImageQuerySizeLod) {
    const std::vector<IrReg> size = {fresh(), fresh()};
    emit(Op::TEXSIZE, {size[0], size[1], reg(o[1])}, {uint16_t(slot)});
    values_[inst.result].comps = size;
    return true;
  }
  if (out_.samplers[size_t(slot)].dim != SamplerDim::Tex2D) return fail("texelFetch needs a 2D sampler");
  const uint32_t mask = o.size() > 2 ? o[2] : 0;
  if (mask & ~uint32_t(spv::ImageOperandsLodMask)) return fail("texelFetch with an offset is not supported yet");
  const IrReg lod = mask ? reg(o[3]) : constantI(0);
  const std::vector<IrReg> dst = {fresh(), fresh(), fresh(), fresh()};
  emit(Op::TEXFETCH, {dst[0], dst[1], dst[2], dst[3], reg(o[1], 0), reg(o[1], 1), lod}, {uint16_t(slot)});
  values_[inst.result].comps = dst;
  return true;
}

}  // namespace lanevm::compiler
