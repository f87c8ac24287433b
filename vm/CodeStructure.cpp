#include "vm/CodeStructure.h"

namespace lanevm::vm {

CodeStructure::Frame* CodeStructure::innermostLoop() {
  for (auto it = frames_.rbegin(); it != frames_.rend(); ++it)
    if (it->kind == Op::LOOP) return &*it;
  return nullptr;
}

bool CodeStructure::resolve(Frame& f, Frame::Wants wants, uint32_t at, std::string& why) {
  for (const auto& [pc, w] : f.pending)
    if (w == wants && !onTarget_(pc, at, why)) return false;
  return true;
}

bool CodeStructure::step(uint32_t pc, Op op, uint32_t units, std::string& why) {
  auto fail = [&](const std::string& reason) {
    why = reason;
    return false;
  };
  switch (op) {
    case Op::IF:
      frames_.emplace_back(Op::IF, pc);
      frames_.back().pending.push_back({pc, Frame::Wants::ElseOrEndif});
      break;
    case Op::ELSE: {
      if (frames_.empty() || frames_.back().kind != Op::IF || frames_.back().sawElse)
        return fail("else without a matching if");
      Frame& f = frames_.back();
      f.sawElse = true;
      if (!resolve(f, Frame::Wants::ElseOrEndif, pc + units, why)) return false;
      f.pending.push_back({pc, Frame::Wants::Endif});
      break;
    }
    case Op::ENDIF: {
      if (frames_.empty() || frames_.back().kind != Op::IF) return fail("endif without a matching if");
      Frame& f = frames_.back();
      if (!resolve(f, f.sawElse ? Frame::Wants::Endif : Frame::Wants::ElseOrEndif, pc, why)) return false;
      frames_.pop_back();
      break;
    }
    case Op::LOOP: frames_.emplace_back(Op::LOOP, pc); break;
    case Op::LOOPCONT: {
      if (frames_.empty() || frames_.back().kind != Op::LOOP || frames_.back().sawLoopCont)
        return fail("loopcont outside its loop, or a second one");
      Frame& f = frames_.back();
      f.sawLoopCont = true;
      if (!resolve(f, Frame::Wants::LoopCont, pc, why)) return false;
      break;
    }
    case Op::ENDLOOP: {
      if (frames_.empty() || frames_.back().kind != Op::LOOP) return fail("endloop without a matching loop");
      Frame& f = frames_.back();
      if (!f.sawLoopCont) return fail("loop without a loopcont");
      if (!onTarget_(pc, f.start + instructionUnits(Op::LOOP), why)) return false;
      if (!resolve(f, Frame::Wants::AfterEndloop, pc + units, why)) return false;
      frames_.pop_back();
      break;
    }
    case Op::BREAK: case Op::BRKIF: case Op::BRKIFNOT: {
      Frame* loop = innermostLoop();
      if (!loop) return fail(std::string(info(op).mnemonic) + " outside a loop");
      loop->pending.push_back({pc, Frame::Wants::AfterEndloop});
      break;
    }
    case Op::CONTINUE: {
      Frame* loop = innermostLoop();
      if (!loop || loop->sawLoopCont) return fail("continue outside the body of a loop");
      loop->pending.push_back({pc, Frame::Wants::LoopCont});
      break;
    }
    default: break;
  }
  if (frames_.size() > kMaxNesting) return fail("nesting deeper than " + std::to_string(kMaxNesting) + " levels");
  return true;
}

bool linkJumps(std::vector<uint16_t>& code, std::string& why) {
  CodeStructure structure([&code](uint32_t pc, uint32_t target, std::string&) {
    const uint32_t end = pc + instructionUnits(static_cast<Op>(code[pc]));
    code[end - 2] = uint16_t(target);
    code[end - 1] = uint16_t(target >> 16);
    return true;
  });
  for (uint32_t pc = 0; pc < code.size();) {
    const Op op = static_cast<Op>(code[pc]);
    if (!structure.step(pc, op, instructionUnits(op), why)) return false;
    pc += instructionUnits(op);
  }
  return structure.finish(why);
}

bool CodeStructure::finish(std::string& why) const {
  if (frames_.empty()) return true;
  why = std::string(info(frames_.back().kind).mnemonic) + " at offset " + std::to_string(frames_.back().start) +
        " is never closed";
  return false;
}

}  // namespace lanevm::vm
