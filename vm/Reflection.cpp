#include "vm/Reflection.h"

namespace lanevm {

std::string glslName(const BasicType& t, uint32_t arraySize) {
  if (arraySize) return glslName(t) + "[" + std::to_string(arraySize) + "]";
  if (t.kind == ScalarKind::Sampler) {
    if (t.sampled != ScalarKind::Float)  // isampler2D, usamplerCube: the float sampler's name, prefixed
      return (t.sampled == ScalarKind::Int ? "i" : "u") + glslName({ScalarKind::Sampler, 1, 1, t.sampler});
    switch (t.sampler) {
      case SamplerDim::Tex2D: return "sampler2D";
      case SamplerDim::Tex3D: return "sampler3D";
      case SamplerDim::Cube: return "samplerCube";
      case SamplerDim::Tex2DShadow: return "sampler2DShadow";
      case SamplerDim::Tex2DArray: return "sampler2DArray";
      case SamplerDim::CubeShadow: return "samplerCubeShadow";
      case SamplerDim::Tex2DArrayShadow: return "sampler2DArrayShadow";
      case SamplerDim::None: break;
    }
    return "sampler";
  }
  if (t.isMatrix()) {
    std::string name = "mat" + std::to_string(t.columns);
    if (t.rows != t.columns) name += "x" + std::to_string(t.rows);
    return name;
  }
  static const char* scalar[] = {"float", "int", "uint", "bool"};
  static const char* prefix[] = {"vec", "ivec", "uvec", "bvec"};
  auto k = static_cast<int>(t.kind);
  if (t.rows == 1) return scalar[k];
  return prefix[k] + std::to_string(t.rows);
}

const char* precisionName(Precision p) {
  switch (p) {
    case Precision::Low: return "lowp";
    case Precision::Medium: return "mediump";
    case Precision::High: return "highp";
    case Precision::None: break;
  }
  return "";
}

const char* stageName(Stage s) { return s == Stage::Vertex ? "vertex" : "fragment"; }

}  // namespace lanevm
