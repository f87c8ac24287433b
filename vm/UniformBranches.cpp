#include "vm/UniformBranches.h"

#include <iterator>
#include <string>

#include "vm/CodeStructure.h"
#include "vm/Opcodes.h"

namespace lanevm::vm {

namespace {

class Resolver {
 public:
  Resolver(const std::vector<uint16_t>& code, const UniformRegisters& r, DecidedOrigins* origins)
      : code_(code), r_(r), origins_(origins) {}

  std::vector<uint16_t> run() {
    if (!anyUniformBranch()) return {};  // most draws of most shaders: no copy at all
    for (uint32_t pc = 0; pc < code_.size(); pc += instructionUnits(opAt(pc))) visit(pc);
    // Cut verified code relinks by construction; were it ever not to, the
    // code as it is still runs correctly (a uniform if is merely coherent).
    if (!relink()) {
      if (origins_) *origins_ = {};
      return {};
    }
    const uint16_t end = uint16_t(kOpCount);
    put(uint32_t(code_.size()), &end, 1);
    return std::move(out_);
  }

 private:
  // An open if or loop: kept as it is, or an if decided for the draw.
  enum class Open { Kept, Taken, NotTaken };

  Op opAt(uint32_t pc) const { return static_cast<Op>(code_[pc]); }
  bool anyUniformBranch() const {
    for (uint32_t pc = 0; pc < code_.size(); pc += instructionUnits(opAt(pc))) {
      const Op op = opAt(pc);
      if (has(op, kConditional) && isUniform(code_[pc + 1])) return true;
    }
    return false;
  }
  bool isUniform(uint16_t reg) const { return reg < r_.constantCount + r_.uniformCount; }
  bool truth(uint16_t reg) const {
    return (reg < r_.constantCount ? r_.constants[reg] : r_.uniforms[reg - r_.constantCount]) != 0;
  }
  // Words into the copy that stand for the code's instruction at `from`.
  void put(uint32_t from, const uint16_t* words, uint32_t units) {
    if (origins_) {
      origins_->origin.resize(out_.size() + units);
      origins_->origin[out_.size()] = from;
    }
    out_.insert(out_.end(), words, words + units);
  }
  void emit(uint32_t pc) { put(pc, &code_[pc], instructionUnits(opAt(pc))); }
  void emitBreak(uint32_t pc) {
    const uint16_t words[] = {uint16_t(Op::BREAK), 0, 0};
    put(pc, words, uint32_t(std::size(words)));
  }
  void decided(uint32_t pc, bool taken) {
    if (origins_) origins_->decided.push_back({pc, taken});
  }

  void visit(uint32_t pc) {
    const Op op = opAt(pc);
    if (skipNesting_ >= 0) {  // inside the side not taken
      if (opensLevel(op)) ++skipNesting_;
      else if (closesLevel(op) && skipNesting_ > 0) --skipNesting_;
      else if (skipNesting_ == 0 && op == Op::ELSE) skipNesting_ = -1;  // the else side was the one taken
      else if (skipNesting_ == 0 && op == Op::ENDIF) {
        skipNesting_ = -1;
        open_.pop_back();
      }
      return;
    }
    switch (op) {
      case Op::IF:
        if (!isUniform(code_[pc + 1])) {
          open_.push_back(Open::Kept);
          return emit(pc);
        }
        open_.push_back(truth(code_[pc + 1]) ? Open::Taken : Open::NotTaken);
        decided(pc, open_.back() == Open::Taken);
        if (open_.back() == Open::NotTaken) skipNesting_ = 0;
        return;
      case Op::ELSE:
        if (open_.back() == Open::Kept) return emit(pc);
        skipNesting_ = 0;  // the then side was taken: cut the else side
        return;
      case Op::ENDIF: {
        const Open o = open_.back();
        open_.pop_back();
        if (o == Open::Kept) emit(pc);
        return;
      }
      case Op::LOOP: open_.push_back(Open::Kept); return emit(pc);
      case Op::ENDLOOP: open_.pop_back(); return emit(pc);
      case Op::BRKIF: case Op::BRKIFNOT: {
        if (!isUniform(code_[pc + 1])) return emit(pc);
        const bool breaks = truth(code_[pc + 1]) == (op == Op::BRKIF);
        decided(pc, breaks);
        if (breaks) emitBreak(pc);
        return;
      }
      default: return emit(pc);
    }
  }

  // Every jump of the cut code points where the nesting says.
  bool relink() {
    std::string why;
    return linkJumps(out_, why);
  }

  const std::vector<uint16_t>& code_;
  const UniformRegisters& r_;
  DecidedOrigins* origins_;  // null: nobody asked
  std::vector<uint16_t> out_;
  std::vector<Open> open_;
  int skipNesting_ = -1;  // -1: emitting; else the nesting depth within the cut side
};

}  // namespace

std::vector<uint16_t> resolveUniformBranches(const std::vector<uint16_t>& code, const UniformRegisters& registers,
                                             DecidedOrigins* origins) {
  return Resolver(code, registers, origins).run();
}

}  // namespace lanevm::vm
