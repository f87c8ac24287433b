// Lowering, instruction selection: SPIR-V's arithmetic, conversions,
// comparisons, composites and matrix operations to VM opcodes, one
// component at a time.
#include "compiler/lowering/LoweringContext.h"

#include <spirv/unified1/spirv.hpp>

namespace lanevm::compiler {

using vm::Op;

namespace {

// Per-component SPIR-V operations that are one opcode, operands in order.
std::optional<Op> directOp(uint32_t opcode) {
  switch (opcode) {
    case spv::OpFAdd: return Op::FADD;
    case spv::OpFSub: return Op::FSUB;
    case spv::OpFMul: return Op::FMUL;
    case spv::OpFDiv: return Op::FDIV;
    case spv::OpFMod: return Op::FMOD;
    case spv::OpFNegate: return Op::FNEG;
    case spv::OpIAdd: return Op::IADD;
    case spv::OpISub: return Op::ISUB;
    case spv::OpIMul: return Op::IMUL;
    case spv::OpSDiv: return Op::IDIV;
    case spv::OpUDiv: return Op::UDIV;
    case spv::OpSRem: return Op::IREM;
    case spv::OpSMod: return Op::IMOD;
    case spv::OpUMod: return Op::UMOD;
    case spv::OpSNegate: return Op::INEG;
    case spv::OpConvertFToS: return Op::F2I;
    case spv::OpConvertFToU: return Op::F2U;
    case spv::OpConvertSToF: return Op::I2F;
    case spv::OpConvertUToF: return Op::U2F;
    case spv::OpFOrdEqual: return Op::FEQ;
    case spv::OpFUnordNotEqual: return Op::FNE;
    case spv::OpFOrdLessThan: return Op::FLT;
    case spv::OpFOrdLessThanEqual: return Op::FLE;
    case spv::OpIEqual: case spv::OpLogicalEqual: return Op::IEQ;
    case spv::OpINotEqual: case spv::OpLogicalNotEqual: return Op::INE;
    case spv::OpSLessThan: return Op::ILT;
    case spv::OpSLessThanEqual: return Op::ILE;
    case spv::OpULessThan: return Op::ULT;
    case spv::OpULessThanEqual: return Op::ULE;
    case spv::OpLogicalAnd: case spv::OpBitwiseAnd: return Op::AND;
    case spv::OpLogicalOr: case spv::OpBitwiseOr: return Op::OR;
    case spv::OpBitwiseXor: return Op::XOR;
    case spv::OpLogicalNot: case spv::OpNot: return Op::NOT;
    case spv::OpShiftLeftLogical: return Op::SHL;
    case spv::OpShiftRightArithmetic: return Op::SHR;
    case spv::OpShiftRightLogical: return Op::USHR;
    case spv::OpIsNan: return Op::ISNAN;
    case spv::OpIsInf: return Op::ISINF;
    default: return std::nullopt;
  }
}

// Comparisons that are a direct one with the operands swapped, possibly negated.
struct Derived {
  Op op;
  bool swap, negate;
};

std::optional<Derived> derivedComparison(uint32_t opcode) {
  switch (opcode) {
    case spv::OpFOrdGreaterThan: return Derived{Op::FLT, true, false};
    case spv::OpFOrdGreaterThanEqual: return Derived{Op::FLE, true, false};
    case spv::OpFUnordLessThan: return Derived{Op::FLE, true, true};
    case spv::OpFUnordLessThanEqual: return Derived{Op::FLT, true, true};
    case spv::OpFUnordGreaterThan: return Derived{Op::FLE, false, true};
    case spv::OpFUnordGreaterThanEqual: return Derived{Op::FLT, false, true};
    case spv::OpSGreaterThan: return Derived{Op::ILT, true, false};
    case spv::OpSGreaterThanEqual: return Derived{Op::ILE, true, false};
    case spv::OpUGreaterThan: return Derived{Op::ULT, true, false};
    case spv::OpUGreaterThanEqual: return Derived{Op::ULE, true, false};
    default: return std::nullopt;
  }
}

}  // namespace

std::vector<IrReg> LoweringContext::derivatives(Op op, uint32_t id) {
  std::vector<IrReg> r;
  for (const IrReg& c : comps(id)) r.push_back(op1(op, c));
  return r;
}

bool LoweringContext::lowerInstruction(const SpvInstruction& inst) {
  if (inst.line) line_ = inst.line;
  if (inst.type) valueTypes_[inst.result] = inst.type;
  const auto& o = inst.operands;
  auto set = [&](std::vector<IrReg> regs) { values_[inst.result].comps = std::move(regs); };
  const uint32_t op = inst.opcode;

  if (auto direct = directOp(op)) {
    set(componentwise(*direct, o));
    return true;
  }
  if (auto d = derivedComparison(op)) {
    std::vector<IrReg> result;
    const auto &a = comps(o[0]), &b = comps(o[1]);
    for (size_t c = 0; c < a.size(); ++c) {
      IrReg r = d->swap ? op2(d->op, b[c], a[c]) : op2(d->op, a[c], b[c]);
      result.push_back(d->negate ? op1(Op::NOT, r) : r);
    }
    set(result);
    return true;
  }
  switch (op) {
    case spv::OpPhi: return true;  // registers made when the function starts; copies on the edges
    case spv::OpNop: case spv::OpLine: case spv::OpNoLine: case spv::OpSelectionMerge: case spv::OpLoopMerge:
      return true;
    case spv::OpVariable: return fail("variable declared inside a block");
    case spv::OpLoad: load(inst); return !failed_;
    case spv::OpStore: {
      const Value& dst = value(o[0]);
      if (!dst.pointer) return fail("store through something that is not a variable");
      store(*dst.pointer, storedAtPrecision(*dst.pointer, comps(o[1])));
      return !failed_;
    }
    case spv::OpCopyMemory: {
      const Value &dst = value(o[0]), &src = value(o[1]);
      if (!dst.pointer || !src.pointer) return fail("copy between things that are not variables");
      store(*dst.pointer, loadFrom(*src.pointer));
      return !failed_;
    }
    case spv::OpAccessChain: case spv::OpInBoundsAccessChain: return lowerAccessChain(inst);
    case spv::OpCopyObject: case spv::OpBitcast: case spv::OpUConvert: case spv::OpSConvert:
    case spv::OpFConvert: {
      const Value v = value(o[0]);
      values_[inst.result] = v;
      return true;
    }
    case spv::OpQuantizeToF16: {
      std::vector<IrReg> r;
      for (IrReg c : comps(o[0])) r.push_back(op1(Op::H2F, op1(Op::F2H, c)));
      set(r);
      return true;
    }
    case spv::OpFOrdNotEqual: case spv::OpFUnordEqual: {  // a < b or b < a, and its negation
      std::vector<IrReg> r;
      const auto &a = comps(o[0]), &b = comps(o[1]);
      for (size_t c = 0; c < a.size(); ++c) {
        IrReg unequal = op2(Op::OR, op2(Op::FLT, a[c], b[c]), op2(Op::FLT, b[c], a[c]));
        r.push_back(op == spv::OpFUnordEqual ? op1(Op::NOT, unequal) : unequal);
      }
      set(r);
      return true;
    }
    case spv::OpFRem: {  // sign of the dividend: a - b * trunc(a / b)
      std::vector<IrReg> r;
      const auto &a = comps(o[0]), &b = comps(o[1]);
      for (size_t c = 0; c < a.size(); ++c)
        r.push_back(op2(Op::FSUB, a[c], op2(Op::FMUL, b[c], op1(Op::TRUNC, op2(Op::FDIV, a[c], b[c])))));
      set(r);
      return true;
    }
    case spv::OpSelect: {
      const auto &cond = comps(o[0]), &a = comps(o[1]), &b = comps(o[2]);
      std::vector<IrReg> r;
      for (size_t c = 0; c < a.size(); ++c) r.push_back(op3(Op::SELECT, cond[cond.size() == 1 ? 0 : c], a[c], b[c]));
      set(r);
      return true;
    }
    case spv::OpAny: case spv::OpAll: {
      const auto& v = comps(o[0]);
      IrReg acc = v[0];
      for (size_t c = 1; c < v.size(); ++c) acc = op2(op == spv::OpAny ? Op::OR : Op::AND, acc, v[c]);
      set({acc});
      return true;
    }
    case spv::OpVectorTimesScalar: case spv::OpMatrixTimesScalar: {
      std::vector<IrReg> r;
      const IrReg s = reg(o[1]);
      for (IrReg c : comps(o[0])) r.push_back(op2(Op::FMUL, c, s));
      set(r);
      return true;
    }
    case spv::OpDot: set({dot(comps(o[0]), comps(o[1]))}); return true;
    case spv::OpMatrixTimesVector:
      set(matrixTimesVector(comps(o[0]), types_.components(inst.type), comps(o[1])));
      return true;
    case spv::OpVectorTimesMatrix: {
      const auto &v = comps(o[0]), &m = comps(o[1]);
      const size_t rows = v.size(), columns = m.size() / rows;
      std::vector<IrReg> r;
      for (size_t c = 0; c < columns; ++c)
        r.push_back(dot(v, std::vector<IrReg>(m.begin() + ptrdiff_t(c * rows), m.begin() + ptrdiff_t((c + 1) * rows))));
      set(r);
      return true;
    }
    case spv::OpMatrixTimesMatrix: {
      const auto &a = comps(o[0]), &b = comps(o[1]);
      const uint32_t rows = types_.arrayLength(types_.element(inst.type));
      const size_t inner = a.size() / rows, columns = b.size() / inner;
      std::vector<IrReg> r;
      for (size_t c = 0; c < columns; ++c) {
        auto col = matrixTimesVector(a, rows, std::vector<IrReg>(b.begin() + ptrdiff_t(c * inner),
                                                                 b.begin() + ptrdiff_t((c + 1) * inner)));
        r.insert(r.end(), col.begin(), col.end());
      }
      set(r);
      return true;
    }
    case spv::OpOuterProduct: {
      const auto &a = comps(o[0]), &b = comps(o[1]);
      std::vector<IrReg> r;
      for (IrReg bc : b)
        for (IrReg ac : a) r.push_back(op2(Op::FMUL, ac, bc));
      set(r);
      return true;
    }
    case spv::OpTranspose: {
      const auto& m = comps(o[0]);
      const uint32_t rows = types_.arrayLength(types_.element(typeOf(o[0])));
      const size_t columns = m.size() / rows;
      std::vector<IrReg> r;
      for (uint32_t i = 0; i < rows; ++i)
        for (size_t j = 0; j < columns; ++j) r.push_back(m[j * rows + i]);
      set(r);
      return true;
    }
    case spv::OpCompositeConstruct: {
      std::vector<IrReg> r;
      for (uint32_t part : o) {
        const auto& p = comps(part);
        r.insert(r.end(), p.begin(), p.end());
      }
      set(r);
      return true;
    }
    case spv::OpCompositeExtract: case spv::OpCompositeInsert: {
      const bool insert = op == spv::OpCompositeInsert;
      const uint32_t composite = insert ? o[1] : o[0];
      uint32_t type = typeOf(composite), offset = 0;
      for (size_t k = insert ? 2 : 1; k < o.size(); ++k) {
        if (types_.opcode(type) == spv::OpTypeStruct) {
          offset += types_.memberOffset(type, o[k]);
          type = types_.memberType(type, o[k]);
        } else {
          type = types_.element(type);
          offset += o[k] * types_.components(type);
        }
      }
      const uint32_t size = types_.components(type);
      std::vector<IrReg> all = comps(composite);
      if (offset + size > all.size()) return fail("composite index out of range");
      if (insert) {
        const auto& object = comps(o[0]);
        std::copy(object.begin(), object.begin() + size, all.begin() + offset);
        set(all);
      } else {
        set(std::vector<IrReg>(all.begin() + offset, all.begin() + offset + size));
      }
      return true;
    }
    case spv::OpVectorShuffle: {
      std::vector<IrReg> both = comps(o[0]);
      const auto& second = comps(o[1]);
      both.insert(both.end(), second.begin(), second.end());
      std::vector<IrReg> r;
      for (size_t k = 2; k < o.size(); ++k) r.push_back(o[k] < both.size() ? both[o[k]] : constant(0));
      set(r);
      return true;
    }
    case spv::OpVectorExtractDynamic: case spv::OpVectorInsertDynamic: {
      // Index clamped to the vector, as array indices are.
      const bool insert = op == spv::OpVectorInsertDynamic;
      const auto& v = comps(o[0]);
      const IrReg index = reg(insert ? o[2] : o[1]);
      const IrReg clamped = op2(Op::IMIN, op2(Op::IMAX, index, constantI(0)), constantI(int32_t(v.size()) - 1));
      if (!insert) {
        IrReg r = v[0];
        for (size_t c = 1; c < v.size(); ++c) r = op3(Op::SELECT, op2(Op::IEQ, clamped, constantI(int32_t(c))), v[c], r);
        set({r});
      } else {
        std::vector<IrReg> r;
        for (size_t c = 0; c < v.size(); ++c)
          r.push_back(op3(Op::SELECT, op2(Op::IEQ, clamped, constantI(int32_t(c))), reg(o[1]), v[c]));
        set(r);
      }
      return true;
    }
    case spv::OpExtInst:
      if (o.empty() || o[0] != m_.glslStd450) return fail("extended instruction set other than GLSL.std.450");
      return lowerExtInst(inst);
    case spv::OpSampledImage: case spv::OpImage:
      values_[inst.result].samplerSlot = value(o[0]).samplerSlot;
      values_[inst.result].samplerIndex = value(o[0]).samplerIndex;
      values_[inst.result].samplerCount = value(o[0]).samplerCount;
      return true;
    case spv::OpImageQuerySizeLod: case spv::OpImageFetch: return lowerImageQuery(inst);
    case spv::OpImageSampleImplicitLod: case spv::OpImageSampleExplicitLod: case spv::OpImageSampleProjImplicitLod:
    case spv::OpImageSampleProjExplicitLod:
      return lowerImage(inst);
    case spv::OpImageSampleDrefImplicitLod: case spv::OpImageSampleDrefExplicitLod:
    case spv::OpImageSampleProjDrefImplicitLod: case spv::OpImageSampleProjDrefExplicitLod:
      return lowerShadowLookup(inst);
    case spv::OpFunctionCall: return fail("internal: a function call survived inlining");
    // Derivatives are differences within the 2x2 quad; coarse and fine are
    // the same here (each lane takes its own row and column).
    case spv::OpDPdx: case spv::OpDPdxFine: case spv::OpDPdxCoarse: set(derivatives(Op::DFDX, o[0])); return true;
    case spv::OpDPdy: case spv::OpDPdyFine: case spv::OpDPdyCoarse: set(derivatives(Op::DFDY, o[0])); return true;
    case spv::OpFwidth: case spv::OpFwidthFine: case spv::OpFwidthCoarse: {
      const std::vector<IrReg> dx = derivatives(Op::DFDX, o[0]), dy = derivatives(Op::DFDY, o[0]);
      std::vector<IrReg> r;
      for (size_t c = 0; c < dx.size(); ++c) r.push_back(op2(Op::FADD, op1(Op::FABS, dx[c]), op1(Op::FABS, dy[c])));
      set(r);
      return true;
    }
    default: return fail("SPIR-V instruction " + std::to_string(op) + " is not supported");
  }
}

}  // namespace lanevm::compiler
