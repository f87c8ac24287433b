// Runs dEQP shader-library cases on the VM, building each case's programs
// the way dEQP's ShaderLibrary does:
//   - a `both` case becomes a vertex variant (the case's source as the
//     vertex shader, inputs as attributes, outputs through varyings) and a
//     fragment variant (a generated pass-through vertex shader, the case's
//     source as the fragment shader comparing its outputs with `ref_`
//     uniforms);
//   - a case with `vertex` and `fragment` sources is one program: inputs
//     enter the vertex shader, outputs are compared in the fragment shader.
// Comparisons are dEQP's: floats within 0.05 * |expected| + 0.05, matrix
// components within 0.05, ints and bools exact (rounded from the float
// varyings a vertex variant carries them in). Compiling, linking and
// running all go through the public API (lanevm.hpp), as an embedder's would.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "conform/DeqpParser.h"
#include "lanevm/lanevm.hpp"

namespace lanevm::conform {

struct CaseResult {
  enum class Outcome { Pass, Fail, Skip };
  std::string name;  // "group.case.vertex", "group.case.fragment", or "group.case" for a program case
  Outcome outcome = Outcome::Pass;
  std::string reason;
};

// Called with each program a case builds, by its variant's name.
using ProgramObserver = std::function<void(const std::string& variant, const Program& program)>;
// Called with what each draw of a variant's program was given, sample by
// sample and stage by stage, as `lanevm run`'s DATA.json: a count of 1, the
// attributes (vertex) or inputs (fragment: the vertex stage's outputs), and
// the uniforms that stage's program has. The same draw can then run
// elsewhere: on the VM alone, on another CPU (make test-arm64).
using DrawObserver =
    std::function<void(const std::string& variant, lvm_stage stage, size_t sample, const std::string& data)>;

struct CaseObservers {
  ProgramObserver program;
  DrawObserver draw;
};

// The results of one case: one per variant, run through the public API on
// the context's backend, its programs made with `programFlags`
// (LVM_PROGRAM_EMULATE_PRECISION for `lanevm conform --precision emulate`).
std::vector<CaseResult> runCase(const DeqpCase& c, Context& context, const CaseObservers& observe = {},
                                uint32_t programFlags = 0);

}  // namespace lanevm::conform
