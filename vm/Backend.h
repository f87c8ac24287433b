// Choosing and running a backend. The best one the CPU has is chosen at run
// time (CPUID on x86-64); LANEVM_BACKEND=scalar|sse4|avx2|avx512|neon|generic
// or an explicit request forces one, and a CPU or build without it is a
// clear error, never an illegal instruction. The x86 backends are built on
// x86-64 only, NEON on AArch64 only; scalar and generic everywhere.
//
// A draw is split in two. A DrawPlan holds what is the same for every
// invocation of one program with one set of uniform values: the uniform
// registers after the preshader and the code with its uniform branches
// decided. It is immutable, made once per change of uniforms, and shared by
// all threads. An Executor is one thread's machine for one backend: its
// register file and mask stacks are reused from call to call, and the
// plan's registers are broadcast into them only when the plan changes, so
// that a call costs no set-up per batch or per call.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "vm/Interpreter.h"
#include "vm/simd/SimdJob.h"

namespace lanevm::vm {

enum class Backend : uint8_t { Scalar, Sse4, Avx2, Avx512, Neon, Generic };

constexpr Backend kAllBackends[] = {Backend::Scalar, Backend::Sse4, Backend::Avx2,
                                    Backend::Avx512, Backend::Neon,  Backend::Generic};

const char* backendName(Backend backend);
bool parseBackend(std::string_view name, Backend& backend);
bool cpuSupports(Backend backend);  // built for this architecture, and the CPU has it
Backend bestBackend();  // the widest this CPU supports

// `requested` ("" for none) overrides LANEVM_BACKEND, which overrides the
// best. False with a reason for an unknown name or one this CPU lacks.
bool chooseBackend(std::string_view requested, Backend& chosen, std::string& error);

class DrawPlan {
 public:
  Backend backend() const { return backend_; }
  const VerifiedCode& program() const { return program_; }
  // The uniform region after the preshader.
  const std::vector<uint32_t>& uniforms() const { return uniforms_; }
  // The code a SIMD backend runs, terminated: the program's, or its copy
  // with the uniform branches decided.
  const uint16_t* simdCode() const { return decidedCode_.empty() ? program_.terminatedCode() : decidedCode_.data(); }

 private:
  friend std::shared_ptr<const DrawPlan> makeDrawPlan(Backend, const VerifiedCode&, const uint32_t*, bool);
  friend class Executor;
  Backend backend_ = Backend::Scalar;
  VerifiedCode program_;
  std::vector<uint32_t> uniforms_;
  std::vector<uint16_t> decidedCode_;  // empty: the program's own code
  uint64_t id_ = 0;
  bool threaded_ = true;
};

// `uniforms` holds the words the runtime set (layout.uniforms of them; the
// derived ones are ignored). `threaded` false dispatches with a plain switch
// instead of computed goto; it exists for the benchmark. The backend must
// be one the CPU supports.
std::shared_ptr<const DrawPlan> makeDrawPlan(Backend backend, const VerifiedCode& program,
                                             const uint32_t* uniforms, bool threaded = true);

class Executor {
 public:
  explicit Executor(Backend backend);
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;
  Backend backend() const { return backend_; }

  // Runs the invocations of a plan for this executor's backend, with the
  // results of ScalarMachine::run, bit for bit. An observer (SIMD backends
  // only: the scalar machine has no batches) sees every batch and step, at
  // offsets of the plan's simdCode().
  ExecResult run(const DrawPlan& plan, const DrawResources& resources, const Invocations& invocations,
                 const simd::SimdObserver* observer = nullptr);

 private:
  Backend backend_;
  ScalarMachine scalar_;
  void* simd_ = nullptr;  // the SIMD backend's machine
  uint64_t loaded_ = 0;   // the plan the scalar machine holds
};

// A whole draw on a fresh plan and executor, as runScalar does: for tests
// and one-off runs.
ExecResult run(Backend backend, const VerifiedCode& program, const DrawState& draw, const uint32_t* inputs,
               uint32_t* outputs, uint8_t* killed, size_t count, bool threaded = true);

}  // namespace lanevm::vm
