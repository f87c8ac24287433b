// Running a verified program: what every backend takes and returns, and the
// scalar reference machine.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "vm/Streams.h"
#include "vm/TextureView.h"
#include "vm/Verifier.h"

namespace lanevm::vm {

struct ExecutionLimits {
  // Loop iterations one invocation may run, all loops together; a shader
  // that runs past it (while (true) in relaxed mode) stops with an error.
  uint64_t maxLoopIterations = uint64_t(1) << 20;
};

// What a draw reads besides its uniforms and inputs: the textures, one per
// sampler slot (null samples as incomplete), and the loop budget.
struct DrawResources {
  const TextureView* const* textures = nullptr;
  size_t textureCount = 0;
  ExecutionLimits limits;
};

// A whole draw for the one-call entry points (vm::run, runScalar): the
// uniform region's words as the runtime set them (the last derivedUniforms
// are ignored: the preshader computes them) and the resources.
struct DrawState : DrawResources {
  const uint32_t* uniforms = nullptr;
};

// Invocations whose inputs and outputs are rows of words, invocation after
// invocation (layout.inputs and layout.outputs words each): the form tests
// and one-off runs use. The streams live in `storage`.
struct RowStreams {
  InputStream input;
  OutputStream output;
};
Invocations rows(const StageCode& program, const uint32_t* inputs, uint32_t* outputs, uint8_t* killed, size_t count,
                 RowStreams& storage);

struct ExecResult {
  bool ok = true;
  size_t invocation = 0;  // the first invocation that failed
  std::string error;
};

// The whole uniform region after the preshader has run on `uniforms` (the
// words the runtime set), on the scalar interpreter.
std::vector<uint32_t> uniformsAfterPreshader(const VerifiedCode& program, const uint32_t* uniforms);

// The scalar reference: one invocation at a time, the golden model for the
// SIMD backends. A machine is one thread's: its registers are reused from
// call to call, loaded once per program and uniform values.
//
// Fragment shaders with derivatives (kQuad rows) run a quad at a time:
// invocations 4k .. 4k + 3 of the call, each with its own register file.
// Each lane runs alone until it reaches a kQuad row; the lanes waiting at
// the lowest code offset then run that row together (the order in which a
// SIMD backend's masks reach them, for structured code), and go on.
class ScalarMachine {
 public:
  // The program's constants and its uniform region, after the preshader.
  void load(const StageCode& program, const uint32_t* uniforms);

  // Runs the invocations of the loaded program (outputs the shader does not
  // write are 0).
  ExecResult run(const DrawResources& resources, const Invocations& invocations);

 private:
  friend std::vector<uint32_t> uniformsAfterPreshader(const VerifiedCode&, const uint32_t*);
  enum class Stop : uint8_t { Done, Killed, OverBudget, AtQuadRow };
  // One lane of a quad (or the one invocation): its registers and where it stopped.
  struct LaneRun {
    uint32_t pc = 0;
    Stop stop = Stop::Done;
    uint64_t iterations = 0;
  };
  // Runs the current register file from `lane.pc` to the end, an exit, the
  // loop budget or a kQuad row (which it leaves for runQuadRow).
  void execute(const std::vector<uint16_t>& code, const DrawResources& resources, LaneRun& lane);
  // The kQuad row at `pc` for the lanes in `active` (bit l: lane l).
  void runQuadRow(uint32_t pc, uint32_t active);
  template <class T> T get(uint16_t r) const { return std::bit_cast<T>(regs_[r]); }
  template <class T> void put(uint16_t r, T v) { regs_[r] = std::bit_cast<uint32_t>(v); }
  void putTexel(const uint16_t* d, const float* rgba);  // after all four are computed
  uint32_t arrayIndex(uint16_t indexReg, uint16_t count) const;

  const StageCode* program_ = nullptr;
  bool quads_ = false;                 // the code has kQuad rows
  std::vector<uint32_t> files_[4];     // a register file per lane of a quad (one when !quads_)
  uint32_t* regs_ = nullptr;           // the file of the lane running
};

// A whole draw on a fresh machine: the preshader, then every invocation.
ExecResult runScalar(const VerifiedCode& program, const DrawState& draw, const uint32_t* inputs,
                     uint32_t* outputs, uint8_t* killed, size_t count);

}  // namespace lanevm::vm
