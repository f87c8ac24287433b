// What the benchmark files share: reading the seed shaders, compiling to a
// verified program, and reporting vertices per second.
#pragma once

#include <benchmark/benchmark.h>

#include <optional>
#include <string>
#include <vector>

#include "bench/Scenes.h"
#include "compiler/Compiler.h"
#include "vm/Backend.h"

namespace lanevm::bench {

std::string readSample(const std::string& name);

// Compiles and verifies; a shader that does not compile stops the benchmark run.
vm::VerifiedProgram compileProgram(const std::string& source, const compiler::CompileOptions& options = {});

// A scene made ready for the VM through the runtime's setters, as a user
// would: uniforms by name, each attribute from a float32 vertex buffer.
struct VmDraw {
  std::optional<vm::VerifiedProgram> program;
  std::vector<uint32_t> uniforms, inputs;
  size_t count = 0;
};
// A scene the program does not accept (a misspelt name) stops the run.
VmDraw prepareDraw(const Scene& scene, const compiler::CompileOptions& options = {});

// A uniform's values as the scene sets them; a missing one stops the run.
const std::vector<double>& sceneUniform(const Scene& scene, const std::string& name);

// Puts the CPU's model and the backends it can run into the benchmark
// output's context, for the report's title.
void describeMachine();

// Runs `count` invocations per iteration on `backend` and reports vertices/s.
void runDraws(benchmark::State& state, vm::Backend backend, const vm::VerifiedProgram& program,
              const std::vector<uint32_t>& uniforms, const std::vector<uint32_t>& inputs, size_t count,
              bool threaded = true);

}  // namespace lanevm::bench
