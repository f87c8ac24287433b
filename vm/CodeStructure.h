// The nesting rules of the bytecode's structured control flow, and the jump
// targets they imply. The verifier walks a program with them to check every
// stored target; the bytecode emitter and the draw-time branch resolver
// (vm/UniformBranches.h) write the targets with linkJumps. One set of rules
// for all three.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "vm/Opcodes.h"

namespace lanevm::vm {

class CodeStructure {
 public:
  // Called for each jump, at the instruction's offset, with the target the
  // nesting gives it (the instruction's last operand must hold it).
  // Returns false to stop the walk, with `why` set.
  using TargetFn = std::function<bool(uint32_t pc, uint32_t target, std::string& why)>;

  explicit CodeStructure(TargetFn onTarget) : onTarget_(std::move(onTarget)) {}

  // The instruction `op` at `pc`, `units` long, in code order. False, with
  // the reason in `why`, when it breaks the nesting.
  bool step(uint32_t pc, Op op, uint32_t units, std::string& why);
  // After the last instruction: false with the reason if an if or loop is open.
  bool finish(std::string& why) const;

 private:
  struct Frame {
    Frame(Op k, uint32_t s) : kind(k), start(s) {}
    Op kind;         // IF or LOOP
    uint32_t start;  // offset of the IF or LOOP
    bool sawElse = false;
    bool sawLoopCont = false;
    // Jumps waiting for this frame to close: (their offset, what they must reach).
    enum class Wants { ElseOrEndif, Endif, AfterEndloop, LoopCont };
    std::vector<std::pair<uint32_t, Wants>> pending;
  };
  Frame* innermostLoop();
  bool resolve(Frame& f, Frame::Wants wants, uint32_t at, std::string& why);

  TargetFn onTarget_;
  std::vector<Frame> frames_;
};

// Writes every jump's target into `code` (instructions in order, ending
// where the vector ends) as the nesting gives it; the targets it held are
// ignored. False, with the reason, when the nesting is broken.
bool linkJumps(std::vector<uint16_t>& code, std::string& why);

}  // namespace lanevm::vm
