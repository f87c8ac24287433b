// What the benchmark files share: reading the seed shaders, compiling to a
// verified program, and reporting vertices per second.
#pragma once

#include <benchmark/benchmark.h>

#include <string>

#include "compiler/Compiler.h"
#include "vm/Backend.h"

namespace lanevm::bench {

std::string readSample(const std::string& name);

// Compiles and verifies; a shader that does not compile stops the benchmark run.
vm::VerifiedProgram compileProgram(const std::string& source, const compiler::CompileOptions& options = {});

// Runs `count` invocations per iteration on `backend` and reports vertices/s.
void runDraws(benchmark::State& state, vm::Backend backend, const vm::VerifiedProgram& program,
              const std::vector<uint32_t>& uniforms, const std::vector<uint32_t>& inputs, size_t count,
              bool threaded = true);

}  // namespace lanevm::bench
