// What a compiled shader exposes to the program that runs it: its attributes,
// uniforms, samplers and varyings, named as GL names them. The compiler fills
// it in; the runtime binds data by it; .lvm files carry it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace lanevm {

enum class Stage : uint8_t { Vertex, Fragment };

enum class ScalarKind : uint8_t { Float, Int, UInt, Bool, Sampler };

// A sampler's texture target, and for a shadow sampler, that it compares.
enum class SamplerDim : uint8_t { None, Tex2D, Tex3D, Cube, Tex2DShadow, Tex2DArray, CubeShadow, Tex2DArrayShadow };

// The target a shadow sampler reads (Tex2D for Tex2DShadow, ...); any other, itself.
constexpr SamplerDim targetOf(SamplerDim d) {
  return d == SamplerDim::Tex2DShadow ? SamplerDim::Tex2D : d == SamplerDim::CubeShadow ? SamplerDim::Cube
         : d == SamplerDim::Tex2DArrayShadow                                        ? SamplerDim::Tex2DArray
                                                                                    : d;
}

enum class Precision : uint8_t { None, Low, Medium, High };

// A varying's interpolation qualifier (ES 3.00 §4.3.9); centroid is a storage
// qualifier beside it and does not change it.
enum class Interpolation : uint8_t { Smooth, Flat };

// A uniform block's layout qualifier (ES 3.00 §4.3.8.3); lanevm reads every
// block's buffer as std140, but linking compares what the shaders declare.
enum class BlockPacking : uint8_t { Shared, Packed, Std140 };

// The type of one basic (non-struct) GLSL value: a scalar, vector or matrix,
// or a sampler. Matrices are `columns` column vectors of `rows` components.
struct BasicType {
  ScalarKind kind = ScalarKind::Float;
  uint8_t rows = 1;     // vector size, or rows of a matrix
  uint8_t columns = 1;  // 1 unless a matrix
  SamplerDim sampler = SamplerDim::None;
  // A sampler's results: Float, or Int and UInt for isampler and usampler.
  ScalarKind sampled = ScalarKind::Float;

  bool isMatrix() const { return columns > 1; }
  uint32_t components() const { return uint32_t(rows) * columns; }
  bool operator==(const BasicType&) const = default;
};

// GLSL spelling of a type: "vec4", "mat3", "bvec2", "sampler2D"; with an
// array size above 0, "vec4[3]".
std::string glslName(const BasicType& type, uint32_t arraySize = 0);
const char* precisionName(Precision precision);
const char* stageName(Stage stage);

// One interface variable, flattened the way GL reflection flattens it: a
// struct member is its own entry ("light.direction"), an element of an array
// of structs too ("lights[2].position"); an array of a basic type stays one
// entry with arraySize > 0 ("tex_matrix", size 2, element names "tex_matrix[1]").
struct Variable {
  std::string name;
  BasicType type;
  Precision precision = Precision::None;
  uint32_t arraySize = 0;      // 0: not an array
  bool staticallyUsed = false; // referenced by code reachable from main
  Interpolation interpolation = Interpolation::Smooth;  // varyings
  bool rowMajor = false;       // a uniform block's matrix declared row_major
  int32_t location = -1;       // an input's or output's layout(location = n); -1: none declared

  uint32_t elements() const { return arraySize == 0 ? 1 : arraySize; }
  bool operator==(const Variable&) const = default;
};

enum BuiltinBits : uint32_t {
  kWritesPosition = 1u << 0,
  kWritesPointSize = 1u << 1,
  kWritesFragColor = 1u << 2,
  kWritesFragData = 1u << 3,
  kWritesFragDepth = 1u << 4,
  kUsesDiscard = 1u << 5,
  kReadsDepthRange = 1u << 6,  // gl_DepthRange: a built-in uniform the runtime feeds
  kReadsFragCoord = 1u << 7,
  kReadsFrontFacing = 1u << 8,
  kReadsPointCoord = 1u << 9,
};

// A uniform block as declared: its GL name and layout qualifiers.
struct BlockLayout {
  std::string name;
  BlockPacking packing = BlockPacking::Shared;
  bool rowMajor = false;
  bool operator==(const BlockLayout&) const = default;
};

struct Reflection {
  Stage stage = Stage::Vertex;
  int glslVersion = 100;
  bool es = true;
  std::vector<Variable> attributes;  // vertex inputs
  std::vector<Variable> uniforms;    // non-opaque uniforms
  std::vector<Variable> samplers;    // opaque uniforms; each element takes a unit
  std::vector<Variable> varyingsIn;  // fragment inputs
  std::vector<Variable> varyingsOut; // vertex outputs
  std::vector<BlockLayout> blocks;   // uniform blocks (their members are in uniforms)
  uint32_t builtins = 0;             // BuiltinBits

  bool operator==(const Reflection&) const = default;
};

}  // namespace lanevm
