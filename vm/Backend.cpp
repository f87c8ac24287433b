#include "vm/Backend.h"

#include <atomic>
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
    case Backend::Neon: return "neon";
    case Backend::Generic: return "generic";
  }
  return "?";
}

bool parseBackend(std::string_view name, Backend& backend) {
  for (Backend b : kAllBackends) {
    if (name == backendName(b)) {
      backend = b;
      return true;
    }
  }
  return false;
}

bool cpuSupports(Backend b) {
#if LANEVM_X86_BACKENDS
  __builtin_cpu_init();
#endif
  switch (b) {
    case Backend::Scalar: case Backend::Generic: return true;
#if LANEVM_X86_BACKENDS
    case Backend::Sse4: return __builtin_cpu_supports("sse4.1");
    case Backend::Avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    case Backend::Avx512: return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
#endif
#if LANEVM_NEON_BACKEND
    case Backend::Neon: return true;  // Advanced SIMD is part of AArch64
#endif
    default: return false;
  }
}

Backend bestBackend() {
  for (Backend b : {Backend::Avx512, Backend::Avx2, Backend::Sse4, Backend::Neon, Backend::Generic})
    if (cpuSupports(b)) return b;
  return Backend::Scalar;
}

bool chooseBackend(std::string_view requested, Backend& chosen, std::string& error) {
  const char* env = std::getenv("LANEVM_BACKEND");
  const std::string_view name = !requested.empty() ? requested : env && *env ? std::string_view(env) : "";
  if (name.empty()) {
    chosen = bestBackend();
    return true;
  }
  const std::string from = requested.empty() ? " (from LANEVM_BACKEND)" : "";
  if (!parseBackend(name, chosen)) {
    error = "unknown backend '" + std::string(name) + "'" + from + ": use one of";
    for (Backend b : kAllBackends) error += std::string(" ") + backendName(b);
    return false;
  }
  if (!cpuSupports(chosen)) {
    error = "this CPU cannot run the " + std::string(name) + " backend" + from + "; it can run up to " +
            backendName(bestBackend());
    return false;
  }
  return true;
}

namespace {

const simd::SimdBackend* simdBackend(Backend b) {
  switch (b) {
#if LANEVM_X86_BACKENDS
    case Backend::Sse4: return &simd::kSse4;
    case Backend::Avx2: return &simd::kAvx2;
    case Backend::Avx512: return &simd::kAvx512;
#endif
#if LANEVM_NEON_BACKEND
    case Backend::Neon: return &simd::kNeon;
#endif
    case Backend::Generic: return &simd::kGeneric;
    default: return nullptr;
  }
}

std::atomic<uint64_t> nextPlanId{1};

}  // namespace

std::shared_ptr<const DrawPlan> makeDrawPlan(Backend backend, const VerifiedCode& program,
                                             const uint32_t* uniforms, bool threaded) {
  auto plan = std::make_shared<DrawPlan>();
  plan->backend_ = backend;
  plan->program_ = program;
  plan->id_ = nextPlanId++;
  plan->threaded_ = threaded;
  const StageCode& p = program.program();
  // The preshader, when there is one, runs once for the plan on the scalar interpreter.
  if (p.preshader.empty()) plan->uniforms_.assign(uniforms, uniforms + p.layout.uniforms);
  else plan->uniforms_ = uniformsAfterPreshader(program, uniforms);
  // The scalar reference runs the code as compiled; the SIMD backends with
  // its uniform branches decided.
  if (backend != Backend::Scalar)
    plan->decidedCode_ = resolveUniformBranches(
        p.code, {p.constants.data(), p.layout.constants, plan->uniforms_.data(), p.layout.uniforms});
  return plan;
}

Executor::Executor(Backend backend) : backend_(backend) {
  if (const simd::SimdBackend* b = simdBackend(backend)) simd_ = b->create();
}

Executor::~Executor() {
  if (simd_ != nullptr) simdBackend(backend_)->destroy(simd_);
}

ExecResult Executor::run(const DrawPlan& plan, const DrawResources& resources, const Invocations& calls,
                         const simd::SimdObserver* observer) {
  if (plan.backend_ != backend_)
    return {false, 0, std::string("a plan for the ") + backendName(plan.backend_) + " backend given to the " +
                          backendName(backend_) + " executor"};
  const StageCode& p = plan.program_.program();
  if (backend_ == Backend::Scalar) {
    if (observer) return {false, 0, "the scalar backend runs no batches to observe: profile and trace on a SIMD backend"};
    if (loaded_ != plan.id_) {
      scalar_.load(p, plan.uniforms_.data());
      loaded_ = plan.id_;
    }
    return scalar_.run(resources, calls);
  }
  if (simd_ == nullptr) return {false, 0, std::string("this build has no ") + backendName(backend_) + " backend"};
  simd::SimdPlan sp;
  sp.id = plan.id_;
  sp.code = plan.simdCode();
  sp.constants = p.constants.data();
  sp.uniforms = plan.uniforms_.data();
  sp.constantRegisters = p.layout.constants;
  sp.uniformRegisters = p.layout.uniforms;
  sp.inputRegisters = p.layout.inputs;
  sp.outputRegisters = p.layout.outputs;
  sp.temporaryRegisters = p.layout.temporaries;
  sp.fragment = p.stage == Stage::Fragment;
  sp.threaded = plan.threaded_;
  simd::SimdBatch batch;
  batch.textures = resources.textures;
  batch.textureCount = resources.textureCount;
  batch.maxLoopIterations = resources.limits.maxLoopIterations;
  batch.calls = calls;
  const simd::SimdBackend& b = *simdBackend(backend_);
  const size_t failed = observer ? b.runObserved(simd_, sp, batch, *observer) : b.run(simd_, sp, batch);
  if (failed == SIZE_MAX) return {};
  return {false, failed,
          "invocation " + std::to_string(failed) + " ran more than " +
              std::to_string(resources.limits.maxLoopIterations) + " loop iterations (the execution budget)"};
}

ExecResult run(Backend backend, const VerifiedCode& program, const DrawState& draw, const uint32_t* inputs,
               uint32_t* outputs, uint8_t* killed, size_t count, bool threaded) {
  if (!cpuSupports(backend))
    return {false, 0, std::string("this CPU cannot run the ") + backendName(backend) + " backend"};
  Executor executor(backend);
  RowStreams streams;
  return executor.run(*makeDrawPlan(backend, program, draw.uniforms, threaded), draw,
                      rows(program.program(), inputs, outputs, killed, count, streams));
}

}  // namespace lanevm::vm
