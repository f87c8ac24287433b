// Choosing and running a backend. The best one the CPU has is chosen at run
// time (CPUID); LANEVM_BACKEND=scalar|sse4|avx2|avx512 or an explicit
// request forces one, and a CPU without it is a clear error, never an
// illegal instruction.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "vm/Interpreter.h"

namespace lanevm::vm {

enum class Backend : uint8_t { Scalar, Sse4, Avx2, Avx512 };

constexpr Backend kAllBackends[] = {Backend::Scalar, Backend::Sse4, Backend::Avx2, Backend::Avx512};

const char* backendName(Backend backend);
bool parseBackend(std::string_view name, Backend& backend);
bool cpuSupports(Backend backend);
Backend bestBackend();  // the widest this CPU supports

// `requested` ("" for none) overrides LANEVM_BACKEND, which overrides the
// best. False with a reason for an unknown name or one this CPU lacks.
bool chooseBackend(std::string_view requested, Backend& chosen, std::string& error);

// Runs `count` invocations on `backend`, as runScalar does (same inputs,
// outputs and results, bit for bit). `threaded` false dispatches with a
// plain switch instead of computed goto; it exists for the benchmark.
ExecResult run(Backend backend, const VerifiedProgram& program, const DrawState& draw, const uint32_t* inputs,
               uint32_t* outputs, uint8_t* killed, size_t count, bool threaded = true);

}  // namespace lanevm::vm
