// Lowering, images: texture lookups (implicit, biased, explicit LOD,
// gradients, projective), texelFetch and textureSize to the VM's texture opcodes.
#include "compiler/lowering/LoweringContext.h"

#include <spirv/unified1/spirv.hpp>

namespace lanevm::compiler {

using vm::Op;

namespace {
// A texel offset, constant (GLSL ES's rule) or not.
constexpr uint32_t kOffsetMasks = uint32_t(spv::ImageOperandsConstOffsetMask) | uint32_t(spv::ImageOperandsOffsetMask);

// The image operand after Bias, Lod and Grad's two, in SPIR-V's order of
// the mask's bits: where a ConstOffset or Offset operand is. `first` is
// the first image operand's place: after the mask (3), or after a depth
// reference and the mask (4).
size_t offsetOperand(uint32_t mask, size_t first = 3) {
  return first + ((mask & spv::ImageOperandsBiasMask) ? 1 : 0) + ((mask & spv::ImageOperandsLodMask) ? 1 : 0) +
         ((mask & spv::ImageOperandsGradMask) ? 2 : 0);
}
}  // namespace

std::vector<IrReg> LoweringContext::emitOnSampler(const Value& sampler, Op op, const std::vector<IrReg>& sources,
                                                  uint32_t results) {
  std::vector<IrReg> chosen;
  for (uint32_t k = 0; k < (sampler.samplerIndex ? sampler.samplerCount : 1); ++k) {
    std::vector<IrReg> regs;
    for (uint32_t r = 0; r < results; ++r) regs.push_back(fresh());
    const std::vector<IrReg> got = regs;
    regs.insert(regs.end(), sources.begin(), sources.end());
    emit(op, regs, {uint16_t(sampler.samplerSlot + int32_t(k))});
    if (k == 0) {
      chosen = got;
      continue;
    }
    const IrReg isK = op2(Op::IEQ, *sampler.samplerIndex, constantI(int32_t(k)));
    for (uint32_t r = 0; r < results; ++r) chosen[r] = op3(Op::SELECT, isK, got[r], chosen[r]);
  }
  return chosen;
}

bool LoweringContext::lowerImage(const SpvInstruction& inst) {
  const auto& o = inst.operands;
  const int32_t slot = value(o[0]).samplerSlot;
  if (slot < 0 || size_t(slot) >= out_.samplers.size()) return fail("texture lookup without a known sampler");
  const SamplerDim dim = out_.samplers[size_t(slot)].dim;
  const bool cube = dim == SamplerDim::Cube;
  const uint32_t n = dim == SamplerDim::Tex2D ? 2 : 3;
  std::vector<IrReg> coord = comps(o[1]);
  const bool proj = inst.opcode == spv::OpImageSampleProjImplicitLod || inst.opcode == spv::OpImageSampleProjExplicitLod;
  if (proj) {
    const IrReg q = coord.back();
    for (uint32_t c = 0; c < n; ++c) coord[c] = op2(Op::FDIV, coord[c], q);
  }
  if (coord.size() < n) return fail("texture coordinate has too few components");
  coord.resize(n);
  const uint32_t mask = o.size() > 2 ? o[2] : 0;
  if (mask & ~uint32_t(spv::ImageOperandsBiasMask | spv::ImageOperandsLodMask | spv::ImageOperandsGradMask |
                       kOffsetMasks))
    return fail("texture lookup with image operands " + std::to_string(mask) + " lanevm does not know");
  const bool implicit = inst.opcode == spv::OpImageSampleImplicitLod || inst.opcode == spv::OpImageSampleProjImplicitLod;
  if (cube && (mask & kOffsetMasks)) return fail("a texel offset on a cube map");
  if (dim == SamplerDim::Tex3D || dim == SamplerDim::Tex2DArray || (mask & kOffsetMasks))
    return lowerLookupWithOffsets(inst, coord, mask, implicit);
  std::vector<IrReg> regs = coord;  // the sources
  Op opcode = cube ? Op::TEXCUBE : Op::TEX2D;
  const bool fragmentImplicit = implicit && stage_ == Stage::Fragment;
  if ((mask & spv::ImageOperandsGradMask) || fragmentImplicit) {
    // textureGrad's gradients, or the quad's derivatives of the coordinate
    // (after the projective divide) and the bias.
    if (!appendGradients(inst, mask, 3, coord, n, regs)) return false;
    regs.push_back((mask & spv::ImageOperandsBiasMask) && fragmentImplicit ? reg(o[3]) : constant(0));
    opcode = cube ? Op::TEXCUBEGRAD : Op::TEX2DGRAD;
  } else if (mask & spv::ImageOperandsBiasMask) {
    regs.push_back(reg(o[3]));
    opcode = cube ? Op::TEXCUBEBIAS : Op::TEX2DBIAS;
  } else if (mask & spv::ImageOperandsLodMask) {
    regs.push_back(reg(o[3]));
    opcode = cube ? Op::TEXCUBELOD : Op::TEX2DLOD;
  }
  values_[inst.result].comps = emitOnSampler(value(o[0]), opcode, regs, 4);
  return true;
}

// A .grad row's gradients: the lookup's own (textureGrad: `axes` of d/dx,
// then of d/dy, after Bias and Lod; `first` is the first image operand's
// place), or else a fragment shader's derivatives of the coordinate.
bool LoweringContext::appendGradients(const SpvInstruction& inst, uint32_t mask, size_t first,
                                      const std::vector<IrReg>& coord, uint32_t axes, std::vector<IrReg>& regs) {
  const auto& o = inst.operands;
  if (mask & spv::ImageOperandsGradMask) {
    const size_t grad = offsetOperand(mask & ~uint32_t(spv::ImageOperandsGradMask), first);
    if (o.size() < grad + 2) return fail("textureGrad without its gradients");
    for (uint32_t axis = 0; axis < 2; ++axis)
      for (uint32_t c = 0; c < axes; ++c) regs.push_back(reg(o[grad + axis], c));
    return true;
  }
  for (Op d : {Op::DFDX, Op::DFDY})
    for (uint32_t c = 0; c < axes; ++c) regs.push_back(op1(d, coord[c]));
  return true;
}

// The rows that carry texel offsets: a 3D or 2D array lookup (offsets 0
// when it has none), or a 2D one with an offset (textureOffset and its
// kin). Every form becomes .lod (an explicit level, or level 0 in a vertex
// shader, as texture2D has) or .grad (gradients given, or a fragment
// shader's derivatives plus the bias). A 2D array's level of detail comes
// from s and t; its layer is the third coordinate.
bool LoweringContext::lowerLookupWithOffsets(const SpvInstruction& inst, const std::vector<IrReg>& coord, uint32_t mask,
                                             bool implicit) {
  const auto& o = inst.operands;
  const SamplerDim dim = out_.samplers[size_t(value(o[0]).samplerSlot)].dim;
  const bool volume = dim == SamplerDim::Tex3D, array = dim == SamplerDim::Tex2DArray;
  const uint32_t axes = volume ? 3 : 2;  // coordinates with a gradient and an offset
  std::vector<IrReg> offsets;
  if (mask & kOffsetMasks) {
    const size_t at = offsetOperand(mask);
    if (o.size() <= at) return fail("texture lookup without its offset");
    for (uint32_t c = 0; c < axes; ++c) offsets.push_back(reg(o[at], c));
  } else {
    offsets.assign(axes, constantI(0));
  }
  std::vector<IrReg> regs = coord;
  const bool fragmentImplicit = implicit && stage_ == Stage::Fragment;
  if ((mask & spv::ImageOperandsGradMask) || fragmentImplicit) {
    if (!appendGradients(inst, mask, 3, coord, axes, regs)) return false;
    regs.insert(regs.end(), offsets.begin(), offsets.end());
    regs.push_back((mask & spv::ImageOperandsBiasMask) && fragmentImplicit ? reg(o[3]) : constant(0));
    const Op grad = volume ? Op::TEX3DGRAD : array ? Op::TEX2DARRAYGRAD : Op::TEX2DGRADOFFSET;
    values_[inst.result].comps = emitOnSampler(value(o[0]), grad, regs, 4);
    return true;
  }
  regs.insert(regs.end(), offsets.begin(), offsets.end());
  regs.push_back((mask & spv::ImageOperandsLodMask) ? reg(o[3]) : constant(0));
  const Op lod = volume ? Op::TEX3DLOD : array ? Op::TEX2DARRAYLOD : Op::TEX2DLODOFFSET;
  values_[inst.result].comps = emitOnSampler(value(o[0]), lod, regs, 4);
  return true;
}

// A shadow lookup (OpImageSample*Dref*): the coordinate, the depth
// reference (divided by q too for textureProj, as GLSL's third component
// is), then the image operands. One result, the compared value.
bool LoweringContext::lowerShadowLookup(const SpvInstruction& inst) {
  const auto& o = inst.operands;
  const int32_t slot = value(o[0]).samplerSlot;
  if (slot < 0 || size_t(slot) >= out_.samplers.size() || o.size() < 3) return fail("shadow lookup without a known sampler");
  const SamplerDim dim = out_.samplers[size_t(slot)].dim;
  const bool cube = dim == SamplerDim::CubeShadow, array = dim == SamplerDim::Tex2DArrayShadow;
  if (!cube && !array && dim != SamplerDim::Tex2DShadow) return fail("a depth comparison on a sampler that is not a shadow sampler");
  const uint32_t n = cube || array ? 3 : 2, axes = cube ? 3 : 2;  // coordinates; those with gradients
  std::vector<IrReg> coord = comps(o[1]);
  IrReg ref = reg(o[2]);
  const bool proj = inst.opcode == spv::OpImageSampleProjDrefImplicitLod || inst.opcode == spv::OpImageSampleProjDrefExplicitLod;
  if (proj) {
    const IrReg q = coord.back();
    for (uint32_t c = 0; c < n; ++c) coord[c] = op2(Op::FDIV, coord[c], q);
    ref = op2(Op::FDIV, ref, q);
  }
  if (coord.size() < n) return fail("texture coordinate has too few components");
  coord.resize(n);
  const uint32_t mask = o.size() > 3 ? o[3] : 0;
  if (mask & ~uint32_t(spv::ImageOperandsBiasMask | spv::ImageOperandsLodMask | spv::ImageOperandsGradMask | kOffsetMasks))
    return fail("shadow lookup with image operands " + std::to_string(mask) + " lanevm does not know");
  std::vector<IrReg> offsets;
  if (!cube) {
    if (mask & kOffsetMasks) {
      const size_t at = offsetOperand(mask, 4);
      if (o.size() <= at) return fail("shadow lookup without its offset");
      offsets = {reg(o[at], 0), reg(o[at], 1)};
    } else {
      offsets = {constantI(0), constantI(0)};
    }
  }
  std::vector<IrReg> regs = coord;
  regs.push_back(ref);
  const bool implicit = inst.opcode == spv::OpImageSampleDrefImplicitLod || inst.opcode == spv::OpImageSampleProjDrefImplicitLod;
  const bool fragmentImplicit = implicit && stage_ == Stage::Fragment;
  Op opcode;
  if ((mask & spv::ImageOperandsGradMask) || fragmentImplicit) {
    if (!appendGradients(inst, mask, 4, coord, axes, regs)) return false;
    regs.insert(regs.end(), offsets.begin(), offsets.end());
    regs.push_back((mask & spv::ImageOperandsBiasMask) && fragmentImplicit ? reg(o[4]) : constant(0));
    opcode = cube ? Op::TEXCUBESHADOWGRAD : array ? Op::TEX2DARRAYSHADOWGRAD : Op::TEX2DSHADOWGRAD;
  } else {
    regs.insert(regs.end(), offsets.begin(), offsets.end());
    regs.push_back((mask & spv::ImageOperandsLodMask) ? reg(o[4]) : constant(0));
    opcode = cube ? Op::TEXCUBESHADOWLOD : array ? Op::TEX2DARRAYSHADOWLOD : Op::TEX2DSHADOWLOD;
  }
  values_[inst.result].comps = emitOnSampler(value(o[0]), opcode, regs, 1);
  return true;
}

// textureSize and texelFetch: integer coordinates, an explicit level.
bool LoweringContext::lowerImageQuery(const SpvInstruction& inst) {
  const auto& o = inst.operands;
  const int32_t slot = value(o[0]).samplerSlot;
  if (slot < 0 || size_t(slot) >= out_.samplers.size()) return fail("texture query without a known sampler");
  const SamplerDim dim = out_.samplers[size_t(slot)].dim;
  const bool volume = dim == SamplerDim::Tex3D || dim == SamplerDim::Tex2DArray || dim == SamplerDim::Tex2DArrayShadow;
  if (inst.opcode == spv::OpImageQuerySizeLod) {
    values_[inst.result].comps = emitOnSampler(value(o[0]), volume ? Op::TEXSIZE3 : Op::TEXSIZE, {reg(o[1])}, volume ? 3 : 2);
    return true;
  }
  if (dim != SamplerDim::Tex2D && dim != SamplerDim::Tex3D && dim != SamplerDim::Tex2DArray)
    return fail("texelFetch needs a 2D, 3D or 2D array sampler");
  const uint32_t mask = o.size() > 2 ? o[2] : 0;
  if (mask & ~uint32_t(spv::ImageOperandsLodMask | kOffsetMasks))
    return fail("texelFetch with image operands " + std::to_string(mask) + " lanevm does not know");
  const IrReg lod = (mask & spv::ImageOperandsLodMask) ? reg(o[3]) : constantI(0);
  std::vector<IrReg> texel;
  for (uint32_t c = 0; c < (volume ? 3u : 2u); ++c) texel.push_back(reg(o[1], c));
  if (mask & kOffsetMasks) {  // texelFetchOffset: the offset added to the texel's coordinates (not a layer)
    const size_t at = offsetOperand(mask);
    if (o.size() <= at) return fail("texelFetchOffset without its offset");
    for (uint32_t c = 0; c < (dim == SamplerDim::Tex3D ? 3u : 2u); ++c) texel[c] = op2(Op::IADD, texel[c], reg(o[at], c));
  }
  texel.push_back(lod);
  values_[inst.result].comps = emitOnSampler(value(o[0]), volume ? Op::TEXFETCH3 : Op::TEXFETCH, texel, 4);
  return true;
}

}  // namespace lanevm::compiler
