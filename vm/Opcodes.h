// The instruction set: the single source of truth. The enum, the operand
// signatures the verifier and the disassembler walk, the interpreters'
// dispatch and the opcode list in vm/README.md are all generated from the
// lists below. Adding an opcode means one row here and, for an ALU row, one
// function of the same name in vm/LaneOps.h; other rows also need a handler
// in each interpreter.
//
// Every register holds one 32-bit component for every lane of a batch. ALU
// rows work on one component: a vec4 add is four FADDs, so vec3 math wastes
// nothing. Value types in the ALU rows: F float, I int32, U uint32, B bool
// (0 or all ones, so a bool is also a lane mask), W a raw 32-bit word.
#pragma once

#include <cstdint>

// X(NAME, mnemonic, result, operand, description)
#define LANEVM_UNARY_OPS(X)                                                   \
  X(MOV, "mov", W, W, "copy")                                               \
  X(FNEG, "fneg", F, F, "-a")                                               \
  X(FABS, "fabs", F, F, "abs(a)")                                           \
  X(FSIGN, "fsign", F, F, "sign(a): -1, 0 or 1")                            \
  X(FLOOR, "floor", F, F, "floor(a)")                                       \
  X(CEIL, "ceil", F, F, "ceil(a)")                                          \
  X(FRACT, "fract", F, F, "a - floor(a)")                                   \
  X(TRUNC, "trunc", F, F, "round towards zero")                             \
  X(ROUNDEVEN, "roundeven", F, F, "round half to even (also round())")      \
  X(SQRT, "sqrt", F, F, "square root, correctly rounded")                   \
  X(RSQ, "rsq", F, F, "1 / sqrt(a), both correctly rounded")                \
  X(EXP, "exp", F, F, "e^a")                                                \
  X(EXP2, "exp2", F, F, "2^a")                                              \
  X(LOG, "log", F, F, "natural logarithm")                                  \
  X(LOG2, "log2", F, F, "base-2 logarithm")                                 \
  X(SIN, "sin", F, F, "sine")                                               \
  X(COS, "cos", F, F, "cosine")                                             \
  X(TAN, "tan", F, F, "tangent")                                            \
  X(ASIN, "asin", F, F, "arc sine")                                         \
  X(ACOS, "acos", F, F, "arc cosine")                                       \
  X(ATAN, "atan", F, F, "arc tangent of a")                                 \
  X(SINH, "sinh", F, F, "hyperbolic sine")                                  \
  X(COSH, "cosh", F, F, "hyperbolic cosine")                                \
  X(TANH, "tanh", F, F, "hyperbolic tangent")                               \
  X(ASINH, "asinh", F, F, "inverse hyperbolic sine")                        \
  X(ACOSH, "acosh", F, F, "inverse hyperbolic cosine")                      \
  X(ATANH, "atanh", F, F, "inverse hyperbolic tangent")                     \
  X(ISNAN, "isnan", B, F, "a is NaN")                                       \
  X(ISINF, "isinf", B, F, "a is +-infinity")                                \
  X(F2I, "f2i", I, F, "float to int, towards zero; saturating, NaN -> 0")   \
  X(F2U, "f2u", U, F, "float to uint, towards zero; saturating, NaN -> 0")  \
  X(I2F, "i2f", F, I, "int to float")                                       \
  X(U2F, "u2f", F, U, "uint to float")                                      \
  X(F2H, "f2h", U, F, "float to half bits (low 16), round to nearest even") \
  X(H2F, "h2f", F, U, "half bits (low 16) to float")                        \
  X(INEG, "ineg", I, I, "-a, wrapping")                                     \
  X(IABS, "iabs", I, I, "abs(a), wrapping")                                 \
  X(ISIGN, "isign", I, I, "sign(a)")                                        \
  X(NOT, "not", U, U, "~a (also logical not of a bool)")

// X(NAME, mnemonic, result, operand a, operand b, description)
#define LANEVM_BINARY_OPS(X)                                                       \
  X(FADD, "fadd", F, F, F, "a + b")                                              \
  X(FSUB, "fsub", F, F, F, "a - b")                                              \
  X(FMUL, "fmul", F, F, F, "a * b")                                              \
  X(FDIV, "fdiv", F, F, F, "a / b, IEEE")                                        \
  X(FMOD, "fmod", F, F, F, "a - b * floor(a / b)")                               \
  X(FMIN, "fmin", F, F, F, "a < b ? a : b")                                      \
  X(FMAX, "fmax", F, F, F, "a > b ? a : b")                                      \
  X(POW, "pow", F, F, F, "exp2(b * log2(a))")                                    \
  X(ATAN2, "atan2", F, F, F, "atan(a, b): angle of (b, a)")                      \
  X(STEP, "step", F, F, F, "b < a ? 0 : 1")                                      \
  X(FEQ, "feq", B, F, F, "a == b, ordered")                                      \
  X(FNE, "fne", B, F, F, "a != b, unordered (true if either is NaN)")            \
  X(FLT, "flt", B, F, F, "a < b, ordered")                                       \
  X(FLE, "fle", B, F, F, "a <= b, ordered")                                      \
  X(IADD, "iadd", I, I, I, "a + b, wrapping")                                    \
  X(ISUB, "isub", I, I, I, "a - b, wrapping")                                    \
  X(IMUL, "imul", I, I, I, "a * b, wrapping")                                    \
  X(IDIV, "idiv", I, I, I, "a / b towards zero; a / 0 = 0, INT_MIN / -1 = INT_MIN") \
  X(IREM, "irem", I, I, I, "a - b * idiv(a, b): sign of a; a % 0 = a")           \
  X(IMOD, "imod", I, I, I, "floored modulo: sign of b; a mod 0 = a")             \
  X(UDIV, "udiv", U, U, U, "a / b; a / 0 = 0")                                   \
  X(UMOD, "umod", U, U, U, "a % b; a % 0 = a")                                   \
  X(IMIN, "imin", I, I, I, "min(a, b)")                                          \
  X(IMAX, "imax", I, I, I, "max(a, b)")                                          \
  X(UMIN, "umin", U, U, U, "min(a, b)")                                          \
  X(UMAX, "umax", U, U, U, "max(a, b)")                                          \
  X(IEQ, "ieq", B, U, U, "a == b (ints, uints and bools)")                       \
  X(INE, "ine", B, U, U, "a != b (ints, uints and bools)")                       \
  X(ILT, "ilt", B, I, I, "a < b, signed")                                        \
  X(ILE, "ile", B, I, I, "a <= b, signed")                                       \
  X(ULT, "ult", B, U, U, "a < b, unsigned")                                      \
  X(ULE, "ule", B, U, U, "a <= b, unsigned")                                     \
  X(AND, "and", U, U, U, "a & b (also logical and)")                             \
  X(OR, "or", U, U, U, "a | b (also logical or)")                                \
  X(XOR, "xor", U, U, U, "a ^ b")                                                \
  X(SHL, "shl", U, U, U, "a << (b & 31)")                                        \
  X(SHR, "shr", I, I, U, "a >> (b & 31), arithmetic")                            \
  X(USHR, "ushr", U, U, U, "a >> (b & 31), logical")

// X(NAME, mnemonic, result, operand a, operand b, operand c, description)
#define LANEVM_TERNARY_OPS(X)                                                    \
  X(MAD, "mad", F, F, F, F, "a * b + c, two roundings (superinstruction)")     \
  X(MIX, "mix", F, F, F, F, "a * (1 - c) + b * c")                             \
  X(CLAMP, "clamp", F, F, F, F, "fmin(fmax(a, b), c)")                         \
  X(SMOOTHSTEP, "smoothstep", F, F, F, F, "t * t * (3 - 2 t), t = clamp((c - a) / (b - a), 0, 1)") \
  X(SELECT, "select", W, B, W, W, "a ? b : c")

// Rows whose operands are not one component in and one out. The signature
// spells the operands in order:
//   d  destination register        s  source register
//   r  first register of an array an LDX or LDX4 reads (any region)
//   w  first register of an array an STX writes (a writable region)
//   n  element count (16 bits)     k  element stride in registers (16 bits)
//   p  sampler slot (16 bits)      t  jump target: code offset (32 bits)
// X(NAME, mnemonic, signature, description)
#define LANEVM_SPECIAL_OPS(X)                                                                   \
  X(DP3, "dp3", "dssssss", "d = a0*b0 + a1*b1 + a2*b2 (superinstruction: dot, matrix rows)")   \
  X(DP4, "dp4", "dssssssss", "d = a0*b0 + ... + a3*b3 (superinstruction: mat4 * vec4)")        \
  X(LDX, "ldx", "drsnk", "d = array[clamp(index, 0, n - 1)]: register r + index * k")          \
  X(STX, "stx", "wssnk", "array[clamp(index, 0, n - 1)] = value: register w + index * k")      \
  X(TEX2D, "tex2d", "ddddpss", "rgba = texture2D(slot, s, t), level 0 (plus bias in a fragment shader)") \
  X(TEX2DBIAS, "tex2d.bias", "ddddpsss", "rgba = texture2D(slot, s, t, bias)")                 \
  X(TEX2DLOD, "tex2d.lod", "ddddpsss", "rgba = texture2DLod(slot, s, t, lod)")                 \
  X(TEXCUBE, "texcube", "ddddpsss", "rgba = textureCube(slot, s, t, r)")                       \
  X(TEXCUBEBIAS, "texcube.bias", "ddddpssss", "rgba = textureCube(slot, s, t, r, bias)")       \
  X(TEXCUBELOD, "texcube.lod", "ddddpssss", "rgba = textureCubeLod(slot, s, t, r, lod)")       \
  X(TEXSIZE, "texsize", "ddps", "width, height = textureSize(slot, lod) (ints)")                 \
  X(TEXFETCH, "texfetch", "ddddpsss", "rgba = texelFetch(slot, x, y, lod) (ints); 0 outside the level") \
  X(IF, "if", "st", "if (a): else jump to the target (after the matching else, or the endif)") \
  X(ELSE, "else", "t", "end of the then side: jump to the target (after the endif)")           \
  X(ENDIF, "endif", "", "end of an if")                                                        \
  X(LOOP, "loop", "", "start of a loop")                                                       \
  X(BREAK, "break", "t", "leave the innermost loop: jump to the target (after its endloop)")   \
  X(BRKIF, "break.if", "st", "break if a")                                                     \
  X(BRKIFNOT, "break.ifnot", "st", "break unless a")                                           \
  X(CONTINUE, "continue", "t", "jump to the target: the innermost loop's loopcont")            \
  X(LOOPCONT, "loopcont", "", "start of the loop's continue part; continued lanes resume here") \
  X(ENDLOOP, "endloop", "t", "jump back to the target (after the matching loop)")             \
  X(RET, "ret", "", "return from main")                                                        \
  X(KILL, "kill", "", "discard the fragment (fragment shaders only)")                          \
  X(LDX4, "ldx4", "ddddrsnk", "d0..d3 = the four registers from r + index * k, index clamped to 0..n-1 (superinstruction: a vec4 of a uniform array)") \
  X(NRM3, "nrm3", "dddsss", "d0..d2 = normalize(a0, a1, a2): exactly dp3, rsq and three fmul (superinstruction)")

namespace lanevm::vm {

enum class Op : uint8_t {
#define LANEVM_ENUM1(name, ...) name,
  LANEVM_UNARY_OPS(LANEVM_ENUM1) LANEVM_BINARY_OPS(LANEVM_ENUM1) LANEVM_TERNARY_OPS(LANEVM_ENUM1)
      LANEVM_SPECIAL_OPS(LANEVM_ENUM1)
#undef LANEVM_ENUM1
};

// Deepest if/loop nesting a program may have (the verifier checks it); the
// SIMD backends size their mask stacks by it.
constexpr uint32_t kMaxNesting = 64;

enum class OpClass : uint8_t { Unary, Binary, Ternary, Special };

struct OpInfo {
  const char* mnemonic;
  const char* signature;  // one letter per operand, as above
  OpClass opClass;
  const char* description;
};

constexpr OpInfo kOpInfo[] = {
#define LANEVM_INFO1(name, mn, r, a, doc) {mn, "ds", OpClass::Unary, doc},
#define LANEVM_INFO2(name, mn, r, a, b, doc) {mn, "dss", OpClass::Binary, doc},
#define LANEVM_INFO3(name, mn, r, a, b, c, doc) {mn, "dsss", OpClass::Ternary, doc},
#define LANEVM_INFOS(name, mn, sig, doc) {mn, sig, OpClass::Special, doc},
    LANEVM_UNARY_OPS(LANEVM_INFO1) LANEVM_BINARY_OPS(LANEVM_INFO2) LANEVM_TERNARY_OPS(LANEVM_INFO3)
        LANEVM_SPECIAL_OPS(LANEVM_INFOS)
#undef LANEVM_INFO1
#undef LANEVM_INFO2
#undef LANEVM_INFO3
#undef LANEVM_INFOS
};

constexpr uint32_t kOpCount = sizeof(kOpInfo) / sizeof(kOpInfo[0]);

inline const OpInfo& info(Op op) { return kOpInfo[static_cast<uint8_t>(op)]; }

// Computes its destinations from its sources and nothing else (no texture,
// no control flow, no store): what uniformity analysis may hoist and the
// preshader may run.
constexpr bool isPure(Op op) {
  return kOpInfo[static_cast<uint8_t>(op)].opClass != OpClass::Special || op == Op::DP3 || op == Op::DP4 ||
         op == Op::LDX || op == Op::LDX4 || op == Op::NRM3;
}

// How many consecutive registers of each element an indexed load reads:
// one per destination of its signature.
constexpr uint32_t indexedWidth(Op op) {
  uint32_t width = 0;
  for (const char* s = kOpInfo[static_cast<uint8_t>(op)].signature; *s == 'd'; ++s) ++width;
  return width ? width : 1;
}

// Code units (16-bit words) an operand letter takes.
constexpr uint32_t operandUnits(char letter) { return letter == 't' ? 2 : 1; }

// Code units of a whole instruction: the opcode word and its operands.
constexpr uint32_t instructionUnits(Op op) {
  uint32_t units = 1;
  for (const char* s = kOpInfo[static_cast<uint8_t>(op)].signature; *s; ++s) units += operandUnits(*s);
  return units;
}

}  // namespace lanevm::vm
