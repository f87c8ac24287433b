// The GLSL.std.450 extended instructions: most are one opcode per
// component; the geometric and matrix functions expand into arithmetic.
#include <functional>

#include <spirv/unified1/GLSL.std.450.h>
#include <spirv/unified1/spirv.hpp>

#include "compiler/lowering/LoweringContext.h"

namespace lanevm::compiler {

using vm::Op;

namespace {

std::optional<Op> componentwiseOp(uint32_t which) {
  switch (which) {
    case GLSLstd450Round: case GLSLstd450RoundEven: return Op::ROUNDEVEN;
    case GLSLstd450Trunc: return Op::TRUNC;
    case GLSLstd450FAbs: return Op::FABS;
    case GLSLstd450SAbs: return Op::IABS;
    case GLSLstd450FSign: return Op::FSIGN;
    case GLSLstd450SSign: return Op::ISIGN;
    case GLSLstd450Floor: return Op::FLOOR;
    case GLSLstd450Ceil: return Op::CEIL;
    case GLSLstd450Fract: return Op::FRACT;
    case GLSLstd450Sin: return Op::SIN;
    case GLSLstd450Cos: return Op::COS;
    case GLSLstd450Tan: return Op::TAN;
    case GLSLstd450Asin: return Op::ASIN;
    case GLSLstd450Acos: return Op::ACOS;
    case GLSLstd450Atan: return Op::ATAN;
    case GLSLstd450Sinh: return Op::SINH;
    case GLSLstd450Cosh: return Op::COSH;
    case GLSLstd450Tanh: return Op::TANH;
    case GLSLstd450Asinh: return Op::ASINH;
    case GLSLstd450Acosh: return Op::ACOSH;
    case GLSLstd450Atanh: return Op::ATANH;
    case GLSLstd450Atan2: return Op::ATAN2;
    case GLSLstd450Pow: return Op::POW;
    case GLSLstd450Exp: return Op::EXP;
    case GLSLstd450Log: return Op::LOG;
    case GLSLstd450Exp2: return Op::EXP2;
    case GLSLstd450Log2: return Op::LOG2;
    case GLSLstd450Sqrt: return Op::SQRT;
    case GLSLstd450InverseSqrt: return Op::RSQ;
    case GLSLstd450FMin: case GLSLstd450NMin: return Op::FMIN;
    case GLSLstd450UMin: return Op::UMIN;
    case GLSLstd450SMin: return Op::IMIN;
    case GLSLstd450FMax: case GLSLstd450NMax: return Op::FMAX;
    case GLSLstd450UMax: return Op::UMAX;
    case GLSLstd450SMax: return Op::IMAX;
    case GLSLstd450FClamp: case GLSLstd450NClamp: return Op::CLAMP;
    case GLSLstd450FMix: return Op::MIX;
    case GLSLstd450Step: return Op::STEP;
    case GLSLstd450SmoothStep: return Op::SMOOTHSTEP;
    case GLSLstd450Fma: return Op::MAD;
    default: return std::nullopt;
  }
}

}  // namespace

bool LoweringContext::lowerExtInst(const SpvInstruction& inst) {
  const auto& o = inst.operands;
  if (o.size() < 3) return fail("malformed extended instruction");
  const uint32_t which = o[1];
  const std::vector<uint32_t> args(o.begin() + 2, o.end());
  auto set = [&](std::vector<IrReg> regs) {
    values_[inst.result].comps = std::move(regs);
    return true;
  };
  if (auto op = componentwiseOp(which)) return set(componentwise(*op, args));

  auto scaleAll = [&](const std::vector<IrReg>& v, IrReg s) {
    std::vector<IrReg> r;
    for (IrReg c : v) r.push_back(op2(Op::FMUL, c, s));
    return r;
  };
  auto sub = [&](const std::vector<IrReg>& a, const std::vector<IrReg>& b) {
    std::vector<IrReg> r;
    for (size_t c = 0; c < a.size(); ++c) r.push_back(op2(Op::FSUB, a[c], b[c]));
    return r;
  };
  auto length = [&](const std::vector<IrReg>& v) {
    return v.size() == 1 ? op1(Op::FABS, v[0]) : op1(Op::SQRT, dot(v, v));
  };
  switch (which) {
    case GLSLstd450Radians: return set(scaleAll(comps(args[0]), constantF(0.017453292519943295f)));
    case GLSLstd450Degrees: return set(scaleAll(comps(args[0]), constantF(57.295779513082321f)));
    case GLSLstd450SClamp: case GLSLstd450UClamp: {
      const bool s = which == GLSLstd450SClamp;
      auto lower = componentwise(s ? Op::IMAX : Op::UMAX, {args[0], args[1]});
      std::vector<IrReg> r;
      const auto& hi = comps(args[2]);
      for (size_t c = 0; c < lower.size(); ++c) r.push_back(op2(s ? Op::IMIN : Op::UMIN, lower[c], hi[hi.size() == 1 ? 0 : c]));
      return set(r);
    }
    case GLSLstd450Length: return set({length(comps(args[0]))});
    case GLSLstd450Distance: return set({length(sub(comps(args[0]), comps(args[1])))});
    case GLSLstd450Normalize: {
      const auto& v = comps(args[0]);
      if (v.size() == 3) {  // the usual case, one superinstruction
        const std::vector<IrReg> d = {fresh(), fresh(), fresh()};
        emit(Op::NRM3, {d[0], d[1], d[2], v[0], v[1], v[2]});
        return set(d);
      }
      const IrReg lengthSquared = v.size() == 1 ? op2(Op::FMUL, v[0], v[0]) : dot(v, v);
      return set(scaleAll(v, op1(Op::RSQ, lengthSquared)));
    }
    case GLSLstd450Cross: {
      const auto &a = comps(args[0]), &b = comps(args[1]);
      auto term = [&](int i, int j) { return op2(Op::FSUB, op2(Op::FMUL, a[i], b[j]), op2(Op::FMUL, a[j], b[i])); };
      return set({term(1, 2), term(2, 0), term(0, 1)});
    }
    case GLSLstd450FaceForward: {  // dot(Nref, I) < 0 ? N : -N
      const auto& n = comps(args[0]);
      const IrReg front = op2(Op::FLT, dot(comps(args[2]), comps(args[1])), constantF(0.0f));
      std::vector<IrReg> r;
      for (IrReg c : n) r.push_back(op3(Op::SELECT, front, c, op1(Op::FNEG, c)));
      return set(r);
    }
    case GLSLstd450Reflect: {  // I - 2 dot(N, I) N
      const auto &i = comps(args[0]), &n = comps(args[1]);
      const IrReg twice = op2(Op::FMUL, constantF(2.0f), dot(n, i));
      return set(sub(i, scaleAll(n, twice)));
    }
    case GLSLstd450Refract: {
      const auto &i = comps(args[0]), &n = comps(args[1]);
      const IrReg eta = reg(args[2]), d = dot(n, i);
      const IrReg one = constantF(1.0f);
      const IrReg k = op2(Op::FSUB, one,
                          op2(Op::FMUL, op2(Op::FMUL, eta, eta), op2(Op::FSUB, one, op2(Op::FMUL, d, d))));
      const IrReg tir = op2(Op::FLT, k, constantF(0.0f));
      const IrReg factor = op3(Op::MAD, eta, d, op1(Op::SQRT, k));
      std::vector<IrReg> r;
      for (size_t c = 0; c < i.size(); ++c) {
        IrReg v = op2(Op::FSUB, op2(Op::FMUL, eta, i[c]), op2(Op::FMUL, factor, n[c]));
        r.push_back(op3(Op::SELECT, tir, constantF(0.0f), v));
      }
      return set(r);
    }
    case GLSLstd450Modf: case GLSLstd450ModfStruct: {
      std::vector<IrReg> whole, fraction;
      for (IrReg c : comps(args[0])) {
        whole.push_back(op1(Op::TRUNC, c));
        fraction.push_back(op2(Op::FSUB, c, whole.back()));
      }
      if (which == GLSLstd450Modf) {
        const Value& out = value(args[1]);
        if (!out.pointer) return fail("modf's second argument is not a variable");
        store(*out.pointer, whole);
        return set(fraction);
      }
      fraction.insert(fraction.end(), whole.begin(), whole.end());
      return set(fraction);
    }
    case GLSLstd450Determinant: case GLSLstd450MatrixInverse: {
      const auto& m = comps(args[0]);
      const int n = m.size() == 4 ? 2 : m.size() == 9 ? 3 : 4;
      auto at = [&](int row, int col) { return m[size_t(col * n + row)]; };
      // Laplace expansion along the first of the rows left.
      std::function<IrReg(std::vector<int>, std::vector<int>)> det = [&](std::vector<int> rows, std::vector<int> cols) {
        if (rows.size() == 1) return at(rows[0], cols[0]);
        std::optional<IrReg> sum;
        for (size_t k = 0; k < cols.size(); ++k) {
          std::vector<int> subRows(rows.begin() + 1, rows.end()), subCols = cols;
          subCols.erase(subCols.begin() + ptrdiff_t(k));
          IrReg term = op2(Op::FMUL, at(rows[0], cols[k]), det(subRows, subCols));
          sum = !sum ? term : op2(k % 2 ? Op::FSUB : Op::FADD, *sum, term);
        }
        return *sum;
      };
      std::vector<int> all;
      for (int k = 0; k < n; ++k) all.push_back(k);
      const IrReg d = det(all, all);
      if (which == GLSLstd450Determinant) return set({d});
      // inverse = adjugate / det: element (row i, column j) is cofactor (j, i) / det.
      const IrReg invDet = op2(Op::FDIV, constantF(1.0f), d);
      std::vector<IrReg> r(m.size());
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          std::vector<int> rows = all, cols = all;
          rows.erase(rows.begin() + j);
          cols.erase(cols.begin() + i);
          IrReg minor = det(rows, cols);
          if ((i + j) % 2) minor = op1(Op::FNEG, minor);
          r[size_t(j * n + i)] = op2(Op::FMUL, minor, invDet);
        }
      return set(r);
    }
    case GLSLstd450PackSnorm2x16: case GLSLstd450PackUnorm2x16: case GLSLstd450PackHalf2x16: {
      std::vector<IrReg> halves;
      for (IrReg c : comps(args[0])) {
        IrReg h;
        if (which == GLSLstd450PackHalf2x16) {
          h = op1(Op::F2H, c);
        } else if (which == GLSLstd450PackSnorm2x16) {
          IrReg s = op1(Op::ROUNDEVEN, op2(Op::FMUL, op3(Op::CLAMP, c, constantF(-1.0f), constantF(1.0f)), constantF(32767.0f)));
          h = op2(Op::AND, op1(Op::F2I, s), constantI(0xffff));
        } else {
          h = op1(Op::F2U, op1(Op::ROUNDEVEN, op2(Op::FMUL, op3(Op::CLAMP, c, constantF(0.0f), constantF(1.0f)), constantF(65535.0f))));
        }
        halves.push_back(h);
      }
      return set({op2(Op::OR, halves[0], op2(Op::SHL, halves[1], constantI(16)))});
    }
    case GLSLstd450UnpackSnorm2x16: case GLSLstd450UnpackUnorm2x16: case GLSLstd450UnpackHalf2x16: {
      const IrReg u = reg(args[0]);
      std::vector<IrReg> r;
      for (int half = 0; half < 2; ++half) {
        if (which == GLSLstd450UnpackSnorm2x16) {
          IrReg bits = half ? u : op2(Op::SHL, u, constantI(16));
          IrReg v = op2(Op::FMUL, op1(Op::I2F, op2(Op::SHR, bits, constantI(16))), constantF(1.0f / 32767.0f));
          r.push_back(op3(Op::CLAMP, v, constantF(-1.0f), constantF(1.0f)));
        } else {
          IrReg bits = half ? op2(Op::USHR, u, constantI(16)) : op2(Op::AND, u, constantI(0xffff));
          r.push_back(which == GLSLstd450UnpackHalf2x16 ? op1(Op::H2F, bits)
                                                        : op2(Op::FDIV, op1(Op::U2F, bits), constantF(65535.0f)));
        }
      }
      return set(r);
    }
    default: return fail("GLSL.std.450 instruction " + std::to_string(which) + " is not supported");
  }
}

}  // namespace lanevm::compiler
