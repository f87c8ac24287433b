// A SPIR-V module read into the tables the lowering needs: types, constants,
// variables, names, decorations, and the entry point's blocks in order. This
// is the typed input of the lowering; it does no analysis of its own.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace lanevm::compiler {

struct SpvInstruction {
  uint32_t opcode = 0;
  uint32_t type = 0;    // result type id, 0 if none
  uint32_t result = 0;  // result id, 0 if none
  std::vector<uint32_t> operands;  // the words after the result id
  uint32_t line = 0;    // source line of the last OpLine before it, 0 if none
};

struct SpvType {
  uint32_t opcode = 0;   // OpTypeFloat, OpTypeVector, ...
  uint32_t element = 0;  // vector/matrix/array element, pointer pointee, image of a sampled image
  uint32_t count = 0;    // vector size, matrix columns, array length; int: signedness; image: dim
  uint32_t storage = 0;  // pointer storage class
  std::vector<uint32_t> members;  // struct member types; image: Depth, Arrayed, MS, Sampled, Format
};

struct SpvBlock {
  uint32_t label = 0;
  std::vector<SpvInstruction> body;  // OpPhi first, then the rest, without merge and terminator
  std::optional<SpvInstruction> merge;  // OpSelectionMerge or OpLoopMerge
  SpvInstruction terminator;
};

struct SpvFunction {
  uint32_t id = 0;
  std::vector<SpvInstruction> variables;  // OpVariable Function at its start
  std::vector<SpvBlock> blocks;           // in module order; the first is the entry
};

struct SpvModule {
  uint32_t glslStd450 = 0;  // OpExtInstImport id of GLSL.std.450
  uint32_t entryPoint = 0;
  int sourceVersion = 100;  // OpSource: the GLSL version it was compiled from, and whether ES
  bool sourceEs = true;
  std::unordered_map<uint32_t, SpvType> types;
  std::unordered_map<uint32_t, SpvInstruction> constants;  // OpConstant*, OpUndef, OpSpecConstant*
  std::vector<SpvInstruction> globals;                     // module-scope OpVariable, in order
  std::unordered_map<uint32_t, std::string> names;
  std::map<std::pair<uint32_t, uint32_t>, std::string> memberNames;
  std::unordered_map<uint32_t, uint32_t> builtins;  // id -> BuiltIn
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> memberBuiltins;
  // The explicit layout of uniform blocks (std140): a struct member's byte
  // Offset, a matrix member's MatrixStride and RowMajor, an array type's ArrayStride.
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> memberOffsets, memberMatrixStrides;
  std::map<std::pair<uint32_t, uint32_t>, bool> memberRowMajor;
  std::unordered_map<uint32_t, uint32_t> arrayStrides;
  std::unordered_set<uint32_t> relaxedPrecision;  // ids decorated RelaxedPrecision: mediump and lowp values
  std::unordered_map<uint32_t, SpvFunction> functions;

  const SpvType* type(uint32_t id) const;
  std::string name(uint32_t id) const;
};

// Reads a module; on a malformed module returns false and says why.
bool readSpirv(const std::vector<uint32_t>& words, SpvModule& module, std::string& error);

}  // namespace lanevm::compiler
