// Lowering, images: texture lookups (implicit, biased, explicit LOD,
// gradients, projective), texelFetch and textureSize to the VM's texture opcodes.
#include "compiler/lowering/LoweringContext.h"

#include <spirv/unified1/spirv.hpp>

namespace lanevm::compiler {

using vm::Op;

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
  const bool cube = out_.samplers[size_t(slot)].dim == SamplerDim::Cube;
  const uint32_t n = cube ? 3 : 2;
  std::vector<IrReg> coord = comps(o[1]);
  const bool proj = inst.opcode == spv::OpImageSampleProjImplicitLod || inst.opcode == spv::OpImageSampleProjExplicitLod;
  if (proj) {
    const IrReg q = coord.back();
    for (uint32_t c = 0; c < n; ++c) coord[c] = op2(Op::FDIV, coord[c], q);
  }
  if (coord.size() < n) return fail("texture coordinate has too few components");
  coord.resize(n);
  const uint32_t mask = o.size() > 2 ? o[2] : 0;
  if (mask & ~uint32_t(spv::ImageOperandsBiasMask | spv::ImageOperandsLodMask | spv::ImageOperandsGradMask))
    return fail("texture lookups with offsets are not supported yet");
  const bool implicit = inst.opcode == spv::OpImageSampleImplicitLod || inst.opcode == spv::OpImageSampleProjImplicitLod;
  std::vector<IrReg> regs = coord;  // the sources
  Op opcode = cube ? Op::TEXCUBE : Op::TEX2D;
  if (mask & spv::ImageOperandsGradMask) {
    // textureGrad: the gradients given (they follow any Bias or Lod operand,
    // which GLSL never combines with them).
    const size_t at = 3 + ((mask & spv::ImageOperandsBiasMask) ? 1 : 0) + ((mask & spv::ImageOperandsLodMask) ? 1 : 0);
    if (o.size() < at + 2) return fail("textureGrad without its gradients");
    for (uint32_t axis = 0; axis < 2; ++axis)
      for (uint32_t c = 0; c < n; ++c) regs.push_back(reg(o[at + axis], c));
    regs.push_back(constant(0));
    opcode = cube ? Op::TEXCUBEGRAD : Op::TEX2DGRAD;
  } else if (implicit && stage_ == Stage::Fragment) {
    // The level of detail from the quad's derivatives of the coordinate
    // (after the projective divide), plus the bias.
    for (Op d : {Op::DFDX, Op::DFDY})
      for (uint32_t c = 0; c < n; ++c) regs.push_back(op1(d, coord[c]));
    regs.push_back((mask & spv::ImageOperandsBiasMask) ? reg(o[3]) : constant(0));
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

// textureSize and texelFetch: integer coordinates, an explicit level.
bool LoweringContext::lowerImageQuery(const SpvInstruction& inst) {
  const auto& o = inst.operands;
  const int32_t slot = value(o[0]).samplerSlot;
  if (slot < 0 || size_t(slot) >= out_.samplers.size()) return fail("texture query without a known sampler");
  if (inst.opcode == spv::OpImageQuerySizeLod) {
    values_[inst.result].comps = emitOnSampler(value(o[0]), Op::TEXSIZE, {reg(o[1])}, 2);
    return true;
  }
  if (out_.samplers[size_t(slot)].dim != SamplerDim::Tex2D) return fail("texelFetch needs a 2D sampler");
  const uint32_t mask = o.size() > 2 ? o[2] : 0;
  if (mask & ~uint32_t(spv::ImageOperandsLodMask)) return fail("texelFetch with an offset is not supported yet");
  const IrReg lod = mask ? reg(o[3]) : constantI(0);
  values_[inst.result].comps = emitOnSampler(value(o[0]), Op::TEXFETCH, {reg(o[1], 0), reg(o[1], 1), lod}, 4);
  return true;
}

}  // namespace lanevm::compiler
