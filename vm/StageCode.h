// A compiled shader as the VM runs it: bytecode, constant pool, register
// layout and the interface tables that say where each attribute, uniform,
// varying and sampler lives. See vm/README.md for the encoding.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vm/Opcodes.h"
#include "vm/Reflection.h"
#include "vm/Streams.h"

namespace lanevm::vm {

// The register file, in this order: constants, uniforms, inputs, outputs,
// temporaries. Each region is a range of register numbers; the first three
// are read-only to the code.
enum class Region : uint8_t { Constant, Uniform, Input, Output, Temporary };

// Register numbers are 16 bits: no program has more registers than this.
constexpr uint32_t kRegisterFileSize = 65536;

struct RegisterLayout {
  uint16_t constants = 0;
  uint16_t uniforms = 0;
  uint16_t inputs = 0;
  uint16_t outputs = 0;
  uint16_t temporaries = 0;

  uint32_t uniformBase() const { return constants; }
  uint32_t inputBase() const { return uniformBase() + uniforms; }
  uint32_t outputBase() const { return inputBase() + inputs; }
  uint32_t temporaryBase() const { return outputBase() + outputs; }
  uint32_t total() const { return temporaryBase() + temporaries; }
  Region regionOf(uint32_t reg) const;
  bool operator==(const RegisterLayout&) const = default;
};

// Where one interface variable lives: `registers` from `first`, element e
// component c at first + e * stride + c. A matrix's components are column
// after column. Uniform and input bindings index their own region (0 is the
// region's first register); output bindings too.
struct Binding {
  std::string name;       // GL name: "light.position", "u_palette", "gl_Position"
  BasicType type;
  uint32_t arraySize = 0; // 0: not an array
  uint16_t first = 0;     // register within the region
  uint16_t stride = 0;    // registers per element (= type.components())
  bool operator==(const Binding&) const = default;
  uint32_t registers() const { return (arraySize ? arraySize : 1) * stride; }
};

struct SamplerBinding {
  std::string name;  // "s_texture", "u_tex[1]": one slot per element
  SamplerDim dim = SamplerDim::Tex2D;
  ScalarKind sampled = ScalarKind::Float;  // Int, UInt: an isampler's or usampler's words, unconverted
  bool operator==(const SamplerBinding&) const = default;
};

// A uniform block (GLSL ES 3.00), which the caller gives as one buffer of
// at least `size` bytes in its std140 layout.
struct UniformBlock {
  std::string name;  // the block's name, as GL names it ("Transform")
  uint32_t size = 0; // bytes
  bool operator==(const UniformBlock&) const = default;
};

// Where one uniform binding of a block lies in the block's buffer: element
// e, column c, row r (column-major) at offset + e * arrayStride +
// c * matrixStride + r * 4, the row and column swapped when rowMajor.
struct BlockMember {
  uint32_t block = 0;    // into uniformBlocks
  uint32_t uniform = 0;  // into uniforms
  uint32_t offset = 0, arrayStride = 0, matrixStride = 0;
  bool rowMajor = false;
  bool operator==(const BlockMember&) const = default;
  // Byte offset of a component in the block's buffer (a vector is one column).
  uint64_t byteOffset(uint32_t element, uint32_t column, uint32_t row) const {
    const uint32_t major = rowMajor ? row : column, minor = rowMajor ? column : row;
    return uint64_t(offset) + uint64_t(element) * arrayStride + uint64_t(major) * matrixStride + uint64_t(minor) * 4;
  }
};

// One past the last byte a block member's binding reads of the buffer.
uint64_t blockMemberEnd(const BlockMember& member, const Binding& binding);

// Code offset -> source line, sorted by offset; a line holds until the next entry.
struct LineEntry {
  uint32_t offset = 0;
  uint32_t line = 0;
  bool operator==(const LineEntry&) const = default;
};

struct StageCode {
  Stage stage = Stage::Vertex;
  RegisterLayout layout;
  std::vector<uint32_t> constants;  // bit patterns, one per constant register
  std::vector<uint16_t> code;       // instructions, see Opcodes.h
  // Run once per draw before the code: computes the values that depend only
  // on uniforms and constants into the last `derivedUniforms` registers of
  // the uniform region. Straight-line code of pure rows only (kPure in Opcodes.h).
  std::vector<uint16_t> preshader;
  uint16_t derivedUniforms = 0;
  std::vector<Binding> uniforms;    // into the uniform region
  std::vector<Binding> inputs;      // attributes (vertex) or varyings and built-ins (fragment)
  std::vector<Binding> outputs;     // varyings and gl_Position (vertex), gl_FragColor (fragment)
  // The source's local variables, for traces (compiled with names only,
  // and not kept in .lvm files): first is within the temporary region.
  std::vector<Binding> locals;
  std::vector<SamplerBinding> samplers;
  std::vector<UniformBlock> uniformBlocks;
  std::vector<BlockMember> blockMembers;
  std::vector<LineEntry> lines;
  std::vector<LineEntry> preshaderLines;
  Reflection reflection;
  std::string sourceName;  // file the program was compiled from
  std::string source;      // its text, for disassembly with source lines; may be empty

  bool operator==(const StageCode&) const = default;

  // Bytes of bytecode: the code and the constant pool, what a VM must hold to run it.
  size_t bytecodeBytes() const { return (code.size() + preshader.size()) * 2 + constants.size() * 4; }
  // The first register the preshader writes; the runtime sets those below it.
  uint32_t derivedUniformBase() const { return layout.uniformBase() + layout.uniforms - derivedUniforms; }
  static uint32_t lineAt(const std::vector<LineEntry>& lines, uint32_t offset);
  const Binding* findOutput(const std::string& name) const;
};

// Bools are all ones when true, so that a bool is a lane mask.
constexpr uint32_t kTrue = 0xffffffffu;

// How the plane path (vm/Streams.h) fills a fragment program's inputs: a
// run for each input binding, in binding order. The built-ins are derived;
// every other input takes consecutive planes of its primitive, one a
// component, flat where it is declared flat or holds integers. `planes`
// receives how many a primitive needs, and `plane[i]` (if given) binding
// i's first plane, or -1 for a built-in.
std::vector<PlaneInput> planeInputs(const StageCode& program, uint32_t& planes, std::vector<int32_t>* plane = nullptr);

}  // namespace lanevm::vm
