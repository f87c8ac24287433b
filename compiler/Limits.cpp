#include "compiler/Limits.h"

#include <glslang/Public/ResourceLimits.h>

namespace lanevm::compiler {

std::string Limits::validate() const {
  struct Minimum { const char* name; int value; int minimum; };
  const Minimum minimums[] = {
      {"gl_MaxVertexAttribs", maxVertexAttribs, 8},
      {"gl_MaxVertexUniformVectors", maxVertexUniformVectors, 128},
      {"gl_MaxVaryingVectors", maxVaryingVectors, 8},
      {"gl_MaxVertexTextureImageUnits", maxVertexTextureImageUnits, 0},
      {"gl_MaxCombinedTextureImageUnits", maxCombinedTextureImageUnits, 8},
      {"gl_MaxTextureImageUnits", maxTextureImageUnits, 8},
      {"gl_MaxFragmentUniformVectors", maxFragmentUniformVectors, 16},
      {"gl_MaxDrawBuffers", maxDrawBuffers, 1},
  };
  for (const auto& m : minimums)
    if (m.value < m.minimum)
      return std::string(m.name) + " is " + std::to_string(m.value) +
             ", below the OpenGL ES 2.0 minimum of " + std::to_string(m.minimum);
  return {};
}

TBuiltInResource toGlslangResources(const Limits& limits, bool strict) {
  TBuiltInResource r = *GetDefaultResources();
  r.maxVertexAttribs = limits.maxVertexAttribs;
  r.maxVertexUniformVectors = limits.maxVertexUniformVectors;
  r.maxVaryingVectors = limits.maxVaryingVectors;
  r.maxVertexTextureImageUnits = limits.maxVertexTextureImageUnits;
  r.maxCombinedTextureImageUnits = limits.maxCombinedTextureImageUnits;
  r.maxTextureImageUnits = limits.maxTextureImageUnits;
  r.maxFragmentUniformVectors = limits.maxFragmentUniformVectors;
  r.maxDrawBuffers = limits.maxDrawBuffers;
  // Desktop and ES 3.00 spellings of the same limits.
  r.maxVertexUniformComponents = limits.maxVertexUniformVectors * 4;
  r.maxFragmentUniformComponents = limits.maxFragmentUniformVectors * 4;
  r.maxVaryingFloats = limits.maxVaryingVectors * 4;
  r.maxVaryingComponents = limits.maxVaryingVectors * 4;
  r.maxVertexOutputVectors = limits.maxVaryingVectors + 1;
  r.maxFragmentInputVectors = limits.maxVaryingVectors;
  r.maxTextureUnits = limits.maxTextureImageUnits;
  r.maxTextureCoords = limits.maxVaryingVectors;

  // Appendix A. Uniforms may always be indexed dynamically in a vertex
  // shader (glslang applies generalUniformIndexing to other stages only).
  // Beyond the Appendix A minimum, lanevm also indexes temporaries, varyings
  // and constant vectors and matrices dynamically, so those stay allowed.
  r.limits.nonInductiveForLoops = !strict;
  r.limits.whileLoops = !strict;
  r.limits.doWhileLoops = !strict;
  r.limits.generalUniformIndexing = !strict;
  r.limits.generalAttributeMatrixVectorIndexing = !strict;
  r.limits.generalSamplerIndexing = !strict;
  r.limits.generalVaryingIndexing = true;
  r.limits.generalVariableIndexing = true;
  r.limits.generalConstantMatrixVectorIndexing = true;
  return r;
}

}  // namespace lanevm::compiler
