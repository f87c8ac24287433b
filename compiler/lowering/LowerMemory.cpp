// Lowering, memory: access chains to a place and at most one dynamic index,
// loads and stores of registers, and ldx/stx where the index is dynamic
// (clamped, as GLSL ES 1.00 Appendix A lets an implementation do).
#include "compiler/lowering/LoweringContext.h"

#include <algorithm>

#include <spirv/unified1/spirv.hpp>

namespace lanevm::compiler {

using vm::Op;

bool LoweringContext::lowerAccessChain(const SpvInstruction& inst) {
  // ldx and stx take the count and stride as 16-bit immediates.
  auto tooLarge = [&](uint64_t count, uint64_t stride) {
    return fail("an array of " + std::to_string(count) + " elements of " + std::to_string(stride) +
                " registers is indexed dynamically; the bytecode indexes at most 65535 of at most 65535");
  };
  const Value& baseValue = value(inst.operands[0]);
  if (!baseValue.pointer) return fail("access chain on something that is not a variable");
  Pointer p = *baseValue.pointer;
  for (size_t k = 1; k < inst.operands.size(); ++k) {
    const uint32_t indexId = inst.operands[k];
    const uint32_t op = types_.opcode(p.type);
    const std::optional<int64_t> constIndex = types_.constantInt(indexId);
    if (op == spv::OpTypeStruct) {
      if (!constIndex) return fail("struct member selected by a non-constant");
      p.base += types_.memberOffset(p.type, uint32_t(*constIndex));
      p.type = types_.memberType(p.type, uint32_t(*constIndex));
      continue;
    }
    const uint32_t element = types_.element(p.type), n = std::max(types_.arrayLength(p.type), 1u);
    const uint32_t stride = std::max(types_.components(element), 1u);
    if (p.samplerSlot >= 0) {
      if (constIndex) {
        p.samplerSlot += int32_t(std::clamp<int64_t>(*constIndex, 0, n - 1));
      } else {
        // A loop index that did not unroll (Appendix A allows it; the front
        // end has checked that it is a constant-index expression in strict
        // mode): every slot is sampled and the index selects.
        if (p.samplerIndex) return fail("an array of sampler arrays indexed at run time");
        p.samplerIndex = op2(Op::IMIN, op2(Op::IMAX, reg(indexId), constantI(0)), constantI(int32_t(n) - 1));
        p.samplerCount = n;
      }
      p.type = element;
      continue;
    }
    if (constIndex) {
      const uint32_t i = uint32_t(std::clamp<int64_t>(*constIndex, 0, n - 1));
      p.base += i * stride;
      p.type = element;
      continue;
    }
    IrReg index = reg(indexId);
    if (p.index) {
      // A further dynamic index: fold both into one register offset, each
      // clamped to its own level's range (the documented clamp). The folded
      // offset then spans every register the two levels can reach, from the
      // first element of both to the last of both, so the ldx's own clamp
      // never moves an offset that is already in range.
      auto clampTo = [&](IrReg i, uint32_t count) {
        return op2(Op::IMIN, op2(Op::IMAX, i, constantI(0)), constantI(int32_t(count) - 1));
      };
      IrReg first = op2(Op::IMUL, clampTo(*p.index, p.count), constantI(int32_t(p.stride)));
      IrReg second = op2(Op::IMUL, clampTo(index, n), constantI(int32_t(stride)));
      p.index = op2(Op::IADD, first, second);
      const uint64_t span = uint64_t(p.count - 1) * p.stride + uint64_t(n - 1) * stride + 1;
      if (span > UINT16_MAX) return tooLarge(span, 1);
      p.count = uint32_t(span);
      p.stride = 1;
    } else {
      if (n > UINT16_MAX || stride > UINT16_MAX) return tooLarge(n, stride);
      p.index = index;
      p.count = n;
      p.stride = stride;
    }
    p.type = element;
  }
  values_[inst.result].pointer = p;
  return true;
}

std::vector<IrReg> LoweringContext::loadFrom(const Pointer& p) {
  std::vector<IrReg> v;
  const uint32_t n = types_.components(p.type);
  const bool readOnly = p.space == Space::Uniform || p.space == Space::Input;
  for (uint32_t c = 0; c < n; ++c) {
    IrReg at{p.space, p.base + c};
    if (p.index && c + 4 <= n) {  // four consecutive components in one instruction (a vec4, a palette row)
      const IrReg d[4] = {fresh(), fresh(), fresh(), fresh()};
      emit(Op::LDX4, {d[0], d[1], d[2], d[3], at, *p.index}, {uint16_t(p.count), uint16_t(p.stride)});
      v.insert(v.end(), d, d + 4);
      c += 3;
    } else if (p.index) {
      IrReg d = fresh();
      emit(Op::LDX, {d, at, *p.index}, {uint16_t(p.count), uint16_t(p.stride)});
      v.push_back(d);
    } else {
      // Uniforms and inputs cannot change during an invocation: read them in place.
      v.push_back(readOnly ? at : op1(Op::MOV, at));
    }
  }
  return v;
}

void LoweringContext::load(const SpvInstruction& inst) {
  const Value& src = value(inst.operands[0]);
  if (!src.pointer) {
    fail("load through something that is not a variable");
    return;
  }
  Value v;
  if (src.pointer->samplerSlot >= 0) {
    v.samplerSlot = src.pointer->samplerSlot;
    v.samplerIndex = src.pointer->samplerIndex;
    v.samplerCount = src.pointer->samplerCount;
  } else {
    v.comps = loadFrom(*src.pointer);
  }
  values_[inst.result] = v;
}

void LoweringContext::store(const Pointer& p, const std::vector<IrReg>& v) {
  if (p.space == Space::Uniform || p.space == Space::Input) {
    fail("store into a read-only variable");
    return;
  }
  for (uint32_t c = 0; c < v.size(); ++c) {
    IrReg at{p.space, p.base + c};
    if (p.index) emit(Op::STX, {at, *p.index, v[c]}, {uint16_t(p.count), uint16_t(p.stride)});
    else emit(Op::MOV, {at, v[c]});
  }
}

}  // namespace lanevm::compiler
