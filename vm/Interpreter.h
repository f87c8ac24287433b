// Running a verified program: what every backend takes and returns.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "vm/Texture.h"
#include "vm/Verifier.h"

namespace lanevm::vm {

struct ExecutionLimits {
  // Loop iterations one invocation may run, all loops together; a shader
  // that runs past it (while (true) in relaxed mode) stops with an error.
  uint64_t maxLoopIterations = uint64_t(1) << 20;
};

// What stays the same across one draw.
struct DrawState {
  // The uniform region's words; the last derivedUniforms of them are ignored
  // (the preshader computes them).
  const uint32_t* uniforms = nullptr;
  const Texture* const* textures = nullptr;  // one per sampler slot; null samples as incomplete
  size_t textureCount = 0;
  ExecutionLimits limits;
};

struct ExecResult {
  bool ok = true;
  size_t invocation = 0;  // the first invocation that failed
  std::string error;
};

// Runs `count` invocations one after another, one lane at a time: the golden
// model for the SIMD backends. `inputs` holds layout.inputs words per
// invocation and `outputs` receives layout.outputs words per invocation;
// outputs the shader does not write are 0. `killed` (fragment shaders; may
// be null) receives 1 for a discarded invocation and 0 otherwise.
// The whole uniform region after the preshader has run on draw.uniforms.
std::vector<uint32_t> uniformsAfterPreshader(const VerifiedProgram& program, const DrawState& draw);

ExecResult runScalar(const VerifiedProgram& program, const DrawState& draw, const uint32_t* inputs,
                     uint32_t* outputs, uint8_t* killed, size_t count);

}  // namespace lanevm::vm
