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

// X(NAME, number, mnemonic, result, operand, description)
#define LANEVM_UNARY_OPS(X)                                                     \
  X(MOV, 0, "mov", W, W, "copy")                                                \
  X(FNEG, 1, "fneg", F, F, "-a")                                                \
  X(FABS, 2, "fabs", F, F, "abs(a)")                                            \
  X(FSIGN, 3, "fsign", F, F, "sign(a): -1, 0 or 1")                             \
  X(FLOOR, 4, "floor", F, F, "floor(a)")                                        \
  X(CEIL, 5, "ceil", F, F, "ceil(a)")                                           \
  X(FRACT, 6, "fract", F, F, "a - floor(a)")                                    \
  X(TRUNC, 7, "trunc", F, F, "round towards zero")                              \
  X(ROUNDEVEN, 8, "roundeven", F, F, "round half to even (also round())")       \
  X(SQRT, 9, "sqrt", F, F, "square root, correctly rounded")                    \
  X(RSQ, 10, "rsq", F, F, "1 / sqrt(a), both correctly rounded")                \
  X(EXP, 11, "exp", F, F, "e^a")                                                \
  X(EXP2, 12, "exp2", F, F, "2^a")                                              \
  X(LOG, 13, "log", F, F, "natural logarithm")                                  \
  X(LOG2, 14, "log2", F, F, "base-2 logarithm")                                 \
  X(SIN, 15, "sin", F, F, "sine")                                               \
  X(COS, 16, "cos", F, F, "cosine")                                             \
  X(TAN, 17, "tan", F, F, "tangent")                                            \
  X(ASIN, 18, "asin", F, F, "arc sine")                                         \
  X(ACOS, 19, "acos", F, F, "arc cosine")                                       \
  X(ATAN, 20, "atan", F, F, "arc tangent of a")                                 \
  X(SINH, 21, "sinh", F, F, "hyperbolic sine")                                  \
  X(COSH, 22, "cosh", F, F, "hyperbolic cosine")                                \
  X(TANH, 23, "tanh", F, F, "hyperbolic tangent")                               \
  X(ASINH, 24, "asinh", F, F, "inverse hyperbolic sine")                        \
  X(ACOSH, 25, "acosh", F, F, "inverse hyperbolic cosine")                      \
  X(ATANH, 26, "atanh", F, F, "inverse hyperbolic tangent")                     \
  X(ISNAN, 27, "isnan", B, F, "a is NaN")                                       \
  X(ISINF, 28, "isinf", B, F, "a is +-infinity")                                \
  X(F2I, 29, "f2i", I, F, "float to int, towards zero; saturating, NaN -> 0")   \
  X(F2U, 30, "f2u", U, F, "float to uint, towards zero; saturating, NaN -> 0")  \
  X(I2F, 31, "i2f", F, I, "int to float")                                       \
  X(U2F, 32, "u2f", F, U, "uint to float")                                      \
  X(F2H, 33, "f2h", U, F, "float to half bits (low 16), round to nearest even") \
  X(H2F, 34, "h2f", F, U, "half bits (low 16) to float")                        \
  X(INEG, 35, "ineg", I, I, "-a, wrapping")                                     \
  X(IABS, 36, "iabs", I, I, "abs(a), wrapping")                                 \
  X(ISIGN, 37, "isign", I, I, "sign(a)")                                        \
  X(NOT, 38, "not", U, U, "~a (also logical not of a bool)")

// X(NAME, number, mnemonic, result, operand a, operand b, description)
#define LANEVM_BINARY_OPS(X)                                                            \
  X(FADD, 39, "fadd", F, F, F, "a + b")                                                 \
  X(FSUB, 40, "fsub", F, F, F, "a - b")                                                 \
  X(FMUL, 41, "fmul", F, F, F, "a * b")                                                 \
  X(FDIV, 42, "fdiv", F, F, F, "a / b, IEEE")                                           \
  X(FMOD, 43, "fmod", F, F, F, "a - b * floor(a / b)")                                  \
  X(FMIN, 44, "fmin", F, F, F, "a < b ? a : b")                                         \
  X(FMAX, 45, "fmax", F, F, F, "a > b ? a : b")                                         \
  X(POW, 46, "pow", F, F, F, "exp2(b * log2(a))")                                       \
  X(ATAN2, 47, "atan2", F, F, F, "atan(a, b): angle of (b, a)")                         \
  X(STEP, 48, "step", F, F, F, "b < a ? 0 : 1")                                         \
  X(FEQ, 49, "feq", B, F, F, "a == b, ordered")                                         \
  X(FNE, 50, "fne", B, F, F, "a != b, unordered (true if either is NaN)")               \
  X(FLT, 51, "flt", B, F, F, "a < b, ordered")                                          \
  X(FLE, 52, "fle", B, F, F, "a <= b, ordered")                                         \
  X(IADD, 53, "iadd", I, I, I, "a + b, wrapping")                                       \
  X(ISUB, 54, "isub", I, I, I, "a - b, wrapping")                                       \
  X(IMUL, 55, "imul", I, I, I, "a * b, wrapping")                                       \
  X(IDIV, 56, "idiv", I, I, I, "a / b towards zero; a / 0 = 0, INT_MIN / -1 = INT_MIN") \
  X(IREM, 57, "irem", I, I, I, "a - b * idiv(a, b): sign of a; a % 0 = a")              \
  X(IMOD, 58, "imod", I, I, I, "floored modulo: sign of b; a mod 0 = a")                \
  X(UDIV, 59, "udiv", U, U, U, "a / b; a / 0 = 0")                                      \
  X(UMOD, 60, "umod", U, U, U, "a % b; a % 0 = a")                                      \
  X(IMIN, 61, "imin", I, I, I, "min(a, b)")                                             \
  X(IMAX, 62, "imax", I, I, I, "max(a, b)")                                             \
  X(UMIN, 63, "umin", U, U, U, "min(a, b)")                                             \
  X(UMAX, 64, "umax", U, U, U, "max(a, b)")                                             \
  X(IEQ, 65, "ieq", B, U, U, "a == b (ints, uints and bools)")                          \
  X(INE, 66, "ine", B, U, U, "a != b (ints, uints and bools)")                          \
  X(ILT, 67, "ilt", B, I, I, "a < b, signed")                                           \
  X(ILE, 68, "ile", B, I, I, "a <= b, signed")                                          \
  X(ULT, 69, "ult", B, U, U, "a < b, unsigned")                                         \
  X(ULE, 70, "ule", B, U, U, "a <= b, unsigned")                                        \
  X(AND, 71, "and", U, U, U, "a & b (also logical and)")                                \
  X(OR, 72, "or", U, U, U, "a | b (also logical or)")                                   \
  X(XOR, 73, "xor", U, U, U, "a ^ b")                                                   \
  X(SHL, 74, "shl", U, U, U, "a << (b & 31)")                                           \
  X(SHR, 75, "shr", I, I, U, "a >> (b & 31), arithmetic")                               \
  X(USHR, 76, "ushr", U, U, U, "a >> (b & 31), logical")

// X(NAME, number, mnemonic, result, operand a, operand b, operand c, description)
#define LANEVM_TERNARY_OPS(X)                                                                          \
  X(MAD, 77, "mad", F, F, F, F, "a * b + c, two roundings (superinstruction)")                         \
  X(MIX, 78, "mix", F, F, F, F, "a * (1 - c) + b * c")                                                 \
  X(CLAMP, 79, "clamp", F, F, F, F, "fmin(fmax(a, b), c)")                                             \
  X(SMOOTHSTEP, 80, "smoothstep", F, F, F, F, "t * t * (3 - 2 t), t = clamp((c - a) / (b - a), 0, 1)") \
  X(SELECT, 81, "select", W, B, W, W, "a ? b : c")

// Rows whose operands are not one component in and one out. The signature
// spells the operands in order:
//   d  destination register        s  source register
//   r  first register of an array an LDX or LDX4 reads (any region)
//   w  first register of an array an STX writes (a writable region)
//   n  element count (16 bits)     k  element stride in registers (16 bits)
//   p  sampler slot (16 bits)      t  jump target: code offset (32 bits)
// The properties are OpFlags (below); every ALU row is kPure.
// X(NAME, number, mnemonic, signature, properties, description)
#define LANEVM_SPECIAL_OPS(X)                                                                                                                                      \
  X(DP3, 82, "dp3", "dssssss", kPure, "d = a0*b0 + a1*b1 + a2*b2 (superinstruction: dot, matrix rows)")                                                            \
  X(DP4, 83, "dp4", "dssssssss", kPure, "d = a0*b0 + ... + a3*b3 (superinstruction: mat4 * vec4)")                                                                 \
  X(LDX, 84, "ldx", "drsnk", kPure, "d = array[clamp(index, 0, n - 1)]: register r + index * k")                                                                   \
  X(STX, 85, "stx", "wssnk", 0, "array[clamp(index, 0, n - 1)] = value: register w + index * k")                                                                   \
  X(TEX2D, 86, "tex2d", "ddddpss", kTexture, "rgba = texture2D(slot, s, t), level 0")                                             \
  X(TEX2DBIAS, 87, "tex2d.bias", "ddddpsss", kTexture | kBias, "rgba = texture2D(slot, s, t, bias)")                                                                       \
  X(TEX2DLOD, 88, "tex2d.lod", "ddddpsss", kTexture | kLod, "rgba = texture2DLod(slot, s, t, lod)")                                                                       \
  X(TEXCUBE, 89, "texcube", "ddddpsss", kTexture | kCube, "rgba = textureCube(slot, s, t, r)")                                                                     \
  X(TEXCUBEBIAS, 90, "texcube.bias", "ddddpssss", kTexture | kCube | kBias, "rgba = textureCube(slot, s, t, r, bias)")                                                     \
  X(TEXCUBELOD, 91, "texcube.lod", "ddddpssss", kTexture | kCube | kLod, "rgba = textureCubeLod(slot, s, t, r, lod)")                                                     \
  X(TEXSIZE, 92, "texsize", "ddps", kTexture | kAnySampler, "width, height = textureSize(slot, lod) (ints)")                                                       \
  X(TEXFETCH, 93, "texfetch", "ddddpsss", kTexture, "rgba = texelFetch(slot, x, y, lod) (ints); 0 outside the level")                                              \
  X(IF, 94, "if", "st", kConditional | kOpens, "if (a): else jump to the target (after the matching else, or the endif)")                                          \
  X(ELSE, 95, "else", "t", kCloses | kOpens, "end of the then side: jump to the target (after the endif)")                                                         \
  X(ENDIF, 96, "endif", "", kCloses, "end of an if")                                                                                                               \
  X(LOOP, 97, "loop", "", kLoop | kOpens, "start of a loop")                                                                                                       \
  X(BREAK, 98, "break", "t", kLoop, "leave the innermost loop: jump to the target (after its endloop)")                                                            \
  X(BRKIF, 99, "break.if", "st", kLoop | kConditional, "break if a")                                                                                               \
  X(BRKIFNOT, 100, "break.ifnot", "st", kLoop | kConditional, "break unless a")                                                                                    \
  X(CONTINUE, 101, "continue", "t", kLoop, "jump to the target: the innermost loop's loopcont")                                                                    \
  X(LOOPCONT, 102, "loopcont", "", kLoop | kCloses | kOpens, "start of the loop's continue part; continued lanes resume here")                                     \
  X(ENDLOOP, 103, "endloop", "t", kLoop | kCloses, "jump back to the target (after the matching loop)")                                                            \
  X(RET, 104, "ret", "", kExit, "return from main")                                                                                                                \
  X(KILL, 105, "kill", "", kExit | kFragmentOnly, "discard the fragment (fragment shaders only)")                                                                  \
  X(LDX4, 106, "ldx4", "ddddrsnk", kPure, "d0..d3 = the four registers from r + index * k, index clamped to 0..n-1 (superinstruction: a vec4 of a uniform array)") \
  X(NRM3, 107, "nrm3", "dddsss", kPure, "d0..d2 = normalize(a0, a1, a2): exactly dp3, rsq and three fmul (superinstruction)")                                      \
  X(DFDX, 108, "dfdx", "ds", kQuad | kFragmentOnly, "dFdx(a): a at the right pixel of this lane's quad row minus a at the left (a lane's own a stands in for an inactive one)") \
  X(DFDY, 109, "dfdy", "ds", kQuad | kFragmentOnly, "dFdy(a): a at the quad's upper pixel of this lane's column minus a at the lower (likewise)")                          \
  X(TEX2DGRAD, 110, "tex2d.grad", "ddddpsssssss", kTexture, "rgba = textureGrad(slot, (s, t), (ds/dx, dt/dx), (ds/dy, dt/dy)), level of detail from the gradients plus the last operand, a bias") \
  X(TEXCUBEGRAD, 111, "texcube.grad", "ddddpssssssssss", kTexture | kCube, "rgba = textureGrad(slot, (s, t, r), d/dx of the three, d/dy of the three), plus a bias") \
  X(TEX2DLODOFFSET, 112, "tex2d.lod.offset", "ddddpsssss", kTexture | kLod, "rgba = textureLodOffset(slot, (s, t), lod, (du, dv)), operands s, t, du, dv (ints), lod: du and dv whole texels added in each level's texel space") \
  X(TEX2DGRADOFFSET, 113, "tex2d.grad.offset", "ddddpsssssssss", kTexture, "rgba = textureGradOffset(slot, (s, t), gradients, (du, dv)): tex2d.grad's operands, then du and dv (ints), then the bias") \
  X(TEX3DLOD, 114, "tex3d.lod", "ddddpsssssss", kTexture | k3D | kLod, "rgba = textureLodOffset(slot, (s, t, r), lod, (du, dv, dw)), operands s, t, r, du, dv, dw (ints), lod") \
  X(TEX3DGRAD, 115, "tex3d.grad", "ddddpsssssssssssss", kTexture | k3D, "rgba = textureGradOffset(slot, (s, t, r), d/dx of the three, d/dy of the three, (du, dv, dw)), plus the last operand, a bias") \
  X(TEX2DARRAYLOD, 116, "tex2darray.lod", "ddddpssssss", kTexture | kArray, "rgba = textureLodOffset(slot, (s, t, layer), lod, (du, dv)), operands s, t, layer, du, dv (ints), lod") \
  X(TEX2DARRAYGRAD, 117, "tex2darray.grad", "ddddpssssssssss", kTexture | kArray, "rgba = textureGradOffset(slot, (s, t, layer), (ds/dx, dt/dx), (ds/dy, dt/dy), (du, dv)), plus the last operand, a bias") \
  X(TEXFETCH3, 118, "texfetch3", "ddddpssss", kTexture | kAnySampler, "rgba = texelFetch(slot, (x, y, z), lod) (ints) of a 3D texture (z a slice), a 2D array (z a layer) or a 2D texture (z 0); 0 outside, or for a cube map") \
  X(TEXSIZE3, 119, "texsize3", "dddps", kTexture | kAnySampler, "width, height, depth = textureSize(slot, lod) (ints): a 3D level's depth, a 2D array's layers") \
  X(TEX2DSHADOWLOD, 120, "tex2dshadow.lod", "dpssssss", kTexture | kShadow | kLod, "d = textureLodOffset(shadow slot, (s, t, ref), lod, (du, dv)), operands s, t, ref, du, dv (ints), lod: each texel compared with ref, then filtered") \
  X(TEX2DSHADOWGRAD, 121, "tex2dshadow.grad", "dpssssssssss", kTexture | kShadow, "d = textureGradOffset(shadow slot, (s, t, ref), (ds/dx, dt/dx), (ds/dy, dt/dy), (du, dv)), plus the last operand, a bias") \
  X(TEXCUBESHADOWLOD, 122, "texcubeshadow.lod", "dpsssss", kTexture | kShadow | kCube | kLod, "d = textureLod(shadow slot, (s, t, r, ref), lod)") \
  X(TEXCUBESHADOWGRAD, 123, "texcubeshadow.grad", "dpsssssssssss", kTexture | kShadow | kCube, "d = textureGrad(shadow slot, (s, t, r, ref), d/dx of the three, d/dy of the three), plus the last operand, a bias") \
  X(TEX2DARRAYSHADOWLOD, 124, "tex2darrayshadow.lod", "dpsssssss", kTexture | kShadow | kArray | kLod, "d = textureLodOffset(shadow slot, (s, t, layer, ref), lod, (du, dv)), operands s, t, layer, ref, du, dv (ints), lod") \
  X(TEX2DARRAYSHADOWGRAD, 125, "tex2darrayshadow.grad", "dpsssssssssss", kTexture | kShadow | kArray, "d = textureGradOffset(shadow slot, (s, t, layer, ref), (ds/dx, dt/dx), (ds/dy, dt/dy), (du, dv)), plus the last operand, a bias")

namespace lanevm::vm {

// What code asks about an opcode, as columns of the table.
enum OpFlag : uint16_t {
  kPure = 1u << 0,         // destinations from sources alone: hoistable, and allowed in the preshader
  kConditional = 1u << 1,  // a branch its first operand decides (if, break.if, break.ifnot)
  kOpens = 1u << 2,        // opens a nesting level (if, loop; else and loopcont open the next part)
  kCloses = 1u << 3,       // closes one (endif, endloop; else and loopcont close the part before)
  kLoop = 1u << 4,         // a loop's structure or a jump within it: the loop's extent matters
  kExit = 1u << 5,         // ends the invocation (ret, kill)
  kTexture = 1u << 6,      // reads the texture of its sampler slot
  kCube = 1u << 7,         // its slot must be a cube map; other texture rows take a 2D sampler (but k3D, kArray)...
  kAnySampler = 1u << 8,   // ...except these, which take either
  kFragmentOnly = 1u << 9, // not allowed in a vertex shader
  kLod = 1u << 10,         // its last operand is the level of detail (texture2DLod)...
  kBias = 1u << 11,        // ...or a bias to it, which counts in fragment shaders only
  kQuad = 1u << 12,        // reads the other lanes of its 2x2 quad (derivatives): an interpreter runs a quad's lanes to it together
  k3D = 1u << 13,          // its slot must be a 3D texture...
  kArray = 1u << 14,       // ...or a 2D array
  kShadow = 1u << 15,      // ...the shadow sampler of its target (2D but with kCube or kArray)
};

// Opcode numbers are pinned by their rows: .lvm files store them, so a row
// keeps its number forever and a new row takes the next one.
enum class Op : uint8_t {
#define LANEVM_ENUM1(name, number, ...) name = number,
  LANEVM_UNARY_OPS(LANEVM_ENUM1) LANEVM_BINARY_OPS(LANEVM_ENUM1) LANEVM_TERNARY_OPS(LANEVM_ENUM1)
      LANEVM_SPECIAL_OPS(LANEVM_ENUM1)
#undef LANEVM_ENUM1
};

// Deepest if/loop nesting a program may have (the verifier checks it); the
// SIMD backends size their mask stacks by it.
constexpr uint32_t kMaxNesting = 64;

enum class OpClass : uint8_t { Unary, Binary, Ternary, Special };

struct OpInfo {
  uint8_t number;
  const char* mnemonic;
  const char* signature;  // one letter per operand, as above
  OpClass opClass;
  uint16_t flags;         // OpFlag
  const char* description;
};

constexpr OpInfo kOpInfo[] = {
#define LANEVM_INFO1(name, n, mn, r, a, doc) {n, mn, "ds", OpClass::Unary, kPure, doc},
#define LANEVM_INFO2(name, n, mn, r, a, b, doc) {n, mn, "dss", OpClass::Binary, kPure, doc},
#define LANEVM_INFO3(name, n, mn, r, a, b, c, doc) {n, mn, "dsss", OpClass::Ternary, kPure, doc},
#define LANEVM_INFOS(name, n, mn, sig, flags, doc) {n, mn, sig, OpClass::Special, flags, doc},
    LANEVM_UNARY_OPS(LANEVM_INFO1) LANEVM_BINARY_OPS(LANEVM_INFO2) LANEVM_TERNARY_OPS(LANEVM_INFO3)
        LANEVM_SPECIAL_OPS(LANEVM_INFOS)
#undef LANEVM_INFO1
#undef LANEVM_INFO2
#undef LANEVM_INFO3
#undef LANEVM_INFOS
};

constexpr uint32_t kOpCount = sizeof(kOpInfo) / sizeof(kOpInfo[0]);

// The rows are in number order with no gaps, so kOpInfo is indexed by number.
constexpr bool numbersAreIndices() {
  for (uint32_t i = 0; i < kOpCount; ++i)
    if (kOpInfo[i].number != i) return false;
  return true;
}
static_assert(numbersAreIndices(), "an opcode row's number must be its place in the table");

constexpr const OpInfo& info(Op op) { return kOpInfo[static_cast<uint8_t>(op)]; }
constexpr bool has(Op op, uint16_t flag) { return (info(op).flags & flag) != 0; }

constexpr bool isPure(Op op) { return has(op, kPure); }
// Opens a level without closing one, or closes one without opening: what
// changes the depth of the nesting (if/endif, loop/endloop).
constexpr bool opensLevel(Op op) { return has(op, kOpens) && !has(op, kCloses); }
constexpr bool closesLevel(Op op) { return has(op, kCloses) && !has(op, kOpens); }

// Loops open and close with these (loop, endloop).
constexpr bool opensLoop(Op op) { return has(op, kLoop) && opensLevel(op); }
constexpr bool closesLoop(Op op) { return has(op, kLoop) && closesLevel(op); }
// Steers which lanes run what comes next, and computes nothing: the
// nesting, loops and their jumps, exits.
constexpr bool isControl(Op op) { return has(op, kOpens | kCloses | kLoop | kExit | kConditional); }

// Whether a texture row samples at the level of detail its last operand
// gives: a kLod row always; a kBias row in a fragment shader only (GLSL ES
// has no bias in vertex shaders), as a bias to level 0. The compiler gives
// a fragment shader's implicit lookups the .grad rows, whose level comes
// from the quad's derivatives; tex2d and tex2d.bias there are what older
// .lvm files hold. The other rows sample level 0.
constexpr bool samplesAtOperand(Op op, bool fragment) { return has(op, kLod) || (has(op, kBias) && fragment); }

// An operand letter of a signature, and whether the row has one.
constexpr bool hasOperand(Op op, char letter) {
  for (const char* s = info(op).signature; *s; ++s)
    if (*s == letter) return true;
  return false;
}
// Jumps: the row's last operand is its target.
constexpr bool isJump(Op op) { return hasOperand(op, 't'); }
// Whether an invocation can go on to the next instruction: not after an
// exit or an unconditional jump (else, break, continue, endloop).
constexpr bool fallsThrough(Op op) { return !has(op, kExit) && (!isJump(op) || has(op, kConditional)); }
// Reads or writes an array at a register index (ldx, ldx4, stx).
constexpr bool isIndexed(Op op) { return hasOperand(op, 'r') || hasOperand(op, 'w'); }

// How many consecutive registers of each element an indexed load reads:
// one per destination of its signature.
constexpr uint32_t indexedWidth(Op op) {
  uint32_t width = 0;
  for (const char* s = info(op).signature; *s == 'd'; ++s) ++width;
  return width ? width : 1;
}

// Code units (16-bit words) an operand letter takes.
constexpr uint32_t operandUnits(char letter) { return letter == 't' ? 2 : 1; }
// Whether an operand letter names a register (d, s, r, w), not an
// immediate (n, k, p) or a jump target (t).
constexpr bool isRegisterOperand(char letter) { return letter == 'd' || letter == 's' || letter == 'r' || letter == 'w'; }

// Code units of a whole instruction: the opcode word and its operands.
constexpr uint32_t instructionUnits(Op op) {
  uint32_t units = 1;
  for (const char* s = info(op).signature; *s; ++s) units += operandUnits(*s);
  return units;
}

}  // namespace lanevm::vm
