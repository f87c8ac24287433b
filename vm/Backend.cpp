#include "vm/Backend.h"

#include <cstdlib>

#include "vm/UniformBranches.h"
#include "vm/simd/SimdJob.h"

namespace lanevm::vm {

const char* backendName(Backend b) {
  switch (b) {
    case Backend::Scalar: return "scalar";
    case Backend::Sse4: return "sse4";
    case Backend::Avx2: return "avx2";
    case Backend::Avx512: return "avx512";
  }
  return "?";
}

bool parseBackend(std::string_view name, Backend& backend) {
  for (Backend b : kAllBackends)
    if (name == backendName(b)) return backend = b, true;
  return false;
}

bool cpuSupports(Backend b) {
  __builtin_cpu_init();
  switch (b) {
    case Backend::Scalar: return true;
    case Backend::Sse4: return __builtin_cpu_supports("sse4.1");
    case Backend::Avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case Backend::Avx512: return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
  }
  return false;
}

Backend bestBackend() {
  for (Backend b : {Backend::Avx512, Backend::Avx2, Backend::Sse4})
    if (cpuSupports(b)) return b;
  return Backend::Scalar;
}

bool chooseBackend(std::string_view requested, Backend& chosen, std::string& error) {
  const char* env = std::getenv("LANEVM_BACKEND");
  const std::string_view name = !requested.empty() ? requested : env && *env ? std::string_view(env) : "";
  if (name.empty()) return chosen = bestBackend(), true;
  const std::string from = requested.empty() ? " (from LANEVM_BACKEND)" : "";
  if (!parseBackend(name, chosen)) {
    error = "unknown backend '" + std::string(name) + "'" + from + ": use scalar, sse4, avx2 or avx512";
    return false;
  }
  if (!cpuSupports(chosen)) {
    error = "this CPU cannot run the " + std::string(name) + " backend" + from + "; it can run up to " +
            backendName(bestBackend());
    return false;
  }
  return true;
}

ExecResult run(Backend backend, const VerifiedProgram& verified, const DrawState& draw, const uint32_t* inputs,
               uint32_t* outputs, uint8_t* killed, size_t count, bool threaded) {
  if (backend == Backend::Scalar) return runScalar(verified, draw, inputs, outputs, killed, count);
  if (!cpuSupports(backend))
    return {false, 0, std::string("this CPU cannot run the ") + backendName(backend) + " backend"};
  const Program& p = verified.program();
  simd::SimdJob job;
  job.code = verified.terminatedCode();
  job.constants = p.constants.data();
  job.constantRegisters = p.layout.constants, job.uniformRegisters = p.layout.uniforms;
  job.inputRegisters = p.layout.inputs, job.outputRegisters = p.layout.outputs;
  job.temporaryRegisters = p.layout.temporaries;
  job.fragment = p.stage == Stage::Fragment;
  // The preshader, when there is one, runs once for the draw on the scalar interpreter.
  std::vector<uint32_t> derived;
  if (!p.preshader.empty()) derived = uniformsAfterPreshader(verified, draw);
  job.uniforms = p.preshader.empty() ? draw.uniforms : derived.data();
  const std::vector<uint16_t> decided = resolveUniformBranches(
      p.code, {p.constants.data(), p.layout.constants, job.uniforms, p.layout.uniforms});
  if (!decided.empty()) job.code = decided.data();
  job.textures = draw.textures, job.textureCount = draw.textureCount;
  job.maxLoopIterations = draw.limits.maxLoopIterations;
  job.inputs = inputs, job.outputs = outputs, job.killed = killed, job.count = count;
  job.threaded = threaded;
  const simd::SimdRun runs[] = {nullptr, simd::runSse4, simd::runAvx2, simd::runAvx512};
  const size_t failed = runs[size_t(backend)](job);
  if (failed == SIZE_MAX) return {};
  return {false, failed,
          "the batch from invocation " + std::to_string(failed) + " ran more than " +
              std::to_string(draw.limits.maxLoopIterations) + " loop iterations (the execution budget)"};
}

}  // namespace lanevm::vm
