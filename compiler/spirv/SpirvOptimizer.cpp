#include "compiler/spirv/SpirvOptimizer.h"

#include <functional>
#include <unordered_map>

#include <spirv/unified1/spirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include "compiler/spirv/SpirvWords.h"
#include "vm/CheckedMath.h"

namespace lanevm::compiler {

namespace {

// Full unrolling is worth it for short loops: a loop is unrolled when its
// trip count is known and at most kMaxUnrollTrips, and its copies add up to
// at most Limits::maxUnrolledWords. Longer loops are better run than copied,
// and SPIRV-Tools would take minutes to copy a 20,000-trip loop.
constexpr int64_t kMaxUnrollTrips = 64;

bool run(spvtools::Optimizer& optimizer, std::vector<uint32_t>& spirv) {
  spvtools::OptimizerOptions options;
  options.set_run_validator(false);  // the loose-uniform dialect; validated by the caller
  std::vector<uint32_t> out;
  if (!optimizer.Run(spirv.data(), spirv.size(), &out, options)) return false;
  spirv = std::move(out);
  return true;
}

// A module indexed for the trip-count analysis.
class Module {
 public:
  explicit Module(const std::vector<uint32_t>& words) : words_(words) {
    forEachInstruction(words, [&](size_t i, uint32_t, uint32_t) {
      offsets_.push_back(i);
      if (const uint32_t id = resultId(i)) definitions_[id] = i;
    });
  }

  const std::vector<size_t>& instructions() const { return offsets_; }
  uint32_t op(size_t at) const { return words_[at] & 0xffffu; }
  uint32_t count(size_t at) const { return words_[at] >> 16; }
  uint32_t word(size_t at, uint32_t k) const { return k < count(at) ? words_[at + k] : 0; }
  const size_t* definition(uint32_t id) const {
    auto it = definitions_.find(id);
    return it == definitions_.end() ? nullptr : &it->second;
  }
  // The 32-bit value of an OpConstant.
  bool constant(uint32_t id, uint32_t& bits) const {
    const size_t* at = definition(id);
    if (at == nullptr || op(*at) != spv::OpConstant || count(*at) != 4) return false;
    bits = word(*at, 3);
    return true;
  }

 private:
  uint32_t resultId(size_t at) const {
    switch (op(at)) {
      case spv::OpLabel: return word(at, 1);
      case spv::OpConstant: case spv::OpPhi: case spv::OpIAdd: case spv::OpISub:
      case spv::OpSLessThan: case spv::OpSLessThanEqual: case spv::OpSGreaterThan:
      case spv::OpSGreaterThanEqual:
        return word(at, 2);
      default: return 0;
    }
  }

  const std::vector<uint32_t>& words_;
  std::vector<size_t> offsets_;
  std::unordered_map<uint32_t, size_t> definitions_;
};

// Whether `a <op> b` holds, for the comparisons SPIRV-Tools' unroller
// understands (integer, ordered).
bool compare(uint32_t op, int64_t a, int64_t b) {
  switch (op) {
    case spv::OpSLessThan: return a < b;
    case spv::OpSLessThanEqual: return a <= b;
    case spv::OpSGreaterThan: return a > b;
    default: return a >= b;
  }
}

// Trip count of the loop whose OpLoopMerge is at `merge` and whose header
// ends in `branch`, for the shape SSA gives an Appendix A loop: a phi with a
// constant start, compared with a constant, stepped by a constant. -1 when
// unknown, over kMaxUnrollTrips, or a shape SPIRV-Tools does not unroll
// (float indices, == and != conditions): those loops stay loops.
int64_t tripCount(const Module& m, size_t merge, size_t branch) {
  if (m.op(branch) != spv::OpBranchConditional) return -1;
  const uint32_t mergeLabel = m.word(merge, 1);
  const bool exitWhenTrue = m.word(branch, 2) == mergeLabel;
  const size_t* cond = m.definition(m.word(branch, 1));
  if (cond == nullptr || m.count(*cond) != 5) return -1;
  const uint32_t cmp = m.op(*cond);
  uint32_t limit = 0;
  bool phiOnLeft = true;
  const size_t* phi = m.definition(m.word(*cond, 3));
  if (!m.constant(m.word(*cond, 4), limit)) {
    phiOnLeft = false;
    phi = m.definition(m.word(*cond, 4));
    if (!m.constant(m.word(*cond, 3), limit)) return -1;
  }
  if (phi == nullptr || m.op(*phi) != spv::OpPhi || m.count(*phi) != 7) return -1;
  // One incoming value is the constant start, the other the stepped phi.
  uint32_t start = 0, step = 0;
  const uint32_t phiId = m.word(*phi, 2);
  const size_t* next = nullptr;
  for (uint32_t k : {3u, 5u}) {
    if (m.constant(m.word(*phi, k), start)) next = m.definition(m.word(*phi, k == 3 ? 5 : 3));
  }
  if (next == nullptr || m.count(*next) != 5 || m.word(*next, 3) != phiId || !m.constant(m.word(*next, 4), step))
    return -1;
  const uint32_t stepOp = m.op(*next);
  if (stepOp != spv::OpIAdd && stepOp != spv::OpISub) return -1;
  if (cmp != spv::OpSLessThan && cmp != spv::OpSLessThanEqual && cmp != spv::OpSGreaterThan &&
      cmp != spv::OpSGreaterThanEqual)
    return -1;

  int64_t i = int32_t(start);
  const int64_t l = int32_t(limit);
  const int64_t d = stepOp == spv::OpIAdd ? int32_t(step) : -int64_t(int32_t(step));
  for (int64_t trips = 0; trips <= kMaxUnrollTrips; ++trips) {
    const bool holds = phiOnLeft ? compare(cmp, i, l) : compare(cmp, l, i);
    if (holds == exitWhenTrue) return trips;
    i = int32_t(uint32_t(i) + uint32_t(d));  // wraps as the shader's int does
  }
  return -1;
}

// SPIRV-Tools unrolls only loops that ask for it: short constant-trip loops
// get the Unroll hint. A loop's copies hold its inner loops as they will be,
// unrolled or not, so a nest is judged by the product of its trip counts,
// innermost first; and the whole module may grow only to maxInlinedWords.
bool requestUnrolling(std::vector<uint32_t>& words, const Limits& limits) {
  const Module m(words);
  struct Loop {
    size_t mergeInstruction = 0, header = 0, end = 0;  // word offsets: the OpLoopMerge, the header, the merge block
    int64_t trips = -1;
    uint64_t grown = 0;     // its words once the loops inside are unrolled as decided
    bool unroll = false;
    int parent = -1;
  };
  std::vector<Loop> loops;
  const auto& at = m.instructions();
  size_t header = 0;
  for (size_t k = 0; k + 1 < at.size(); ++k) {
    if (m.op(at[k]) == spv::OpLabel) header = at[k];
    if (m.op(at[k]) != spv::OpLoopMerge) continue;
    const size_t* merge = m.definition(m.word(at[k], 1));
    if (merge == nullptr || *merge < header) continue;
    Loop loop{at[k], header, *merge};
    if (!(m.word(at[k], 3) & spv::LoopControlDontUnrollMask)) loop.trips = tripCount(m, at[k], at[k + 1]);
    // Loops come in module order, so every enclosing loop is already listed.
    for (int p = int(loops.size()) - 1; p >= 0; p = loops[size_t(p)].parent)
      if (loops[size_t(p)].end >= loop.end) {
        loop.parent = p;
        break;
      }
    loops.push_back(loop);
  }
  // Innermost first: each loop's grown size counts its children as decided.
  for (Loop& l : loops) l.grown = l.end - l.header;
  for (size_t i = loops.size(); i-- > 0;) {
    Loop& l = loops[i];
    const uint64_t unrolled = saturatingMul(l.grown, uint64_t(std::max<int64_t>(l.trips, 0)));
    l.unroll = l.trips >= 0 && unrolled <= limits.maxUnrolledWords;
    const uint64_t after = l.unroll ? unrolled : l.grown;
    if (l.parent >= 0) {
      Loop& p = loops[size_t(l.parent)];
      p.grown = saturatingAdd(p.grown - (l.end - l.header), after);
    } else {
      l.grown = after;  // top level: what the nest becomes
    }
  }
  // Whole nests, in order, while the module stays within its budget.
  uint64_t size = words.size();
  bool any = false;
  for (size_t i = 0; i < loops.size(); ++i) {
    if (loops[i].parent >= 0) continue;
    const uint64_t grown = saturatingAdd(size - (loops[i].end - loops[i].header), loops[i].grown);
    const bool fits = grown <= limits.maxInlinedWords;
    if (fits) size = grown;
    for (size_t j = i; j < loops.size() && (j == i || loops[j].header < loops[i].end); ++j) {
      if (!fits || !loops[j].unroll) continue;
      words[loops[j].mergeInstruction + 3] |= spv::LoopControlUnrollMask;
      any = true;
    }
  }
  return any;
}

spvtools::MessageConsumer reportTo(std::string& error) {
  return [&error](spv_message_level_t level, const char*, const spv_position_t&, const char* text) {
    if (level <= SPV_MSG_ERROR && error.empty()) error = text;
  };
}

}  // namespace

bool checkInlinedSize(const std::vector<uint32_t>& spirv, const Limits& limits, std::string& error, int& line) {
  struct Function {
    uint64_t words = 0;
    std::vector<std::pair<uint32_t, uint32_t>> calls;  // callee, source line
  };
  std::unordered_map<uint32_t, Function> functions;
  std::unordered_map<uint32_t, std::string> names;
  uint32_t entry = 0, current = 0, sourceLine = 0;
  uint64_t outside = 0;  // words outside any function
  forEachInstruction(spirv, [&](size_t i, uint32_t op, uint32_t count) {
    if (op == spv::OpFunction) current = spirv[i + 2];
    if (op == spv::OpLine && count >= 3) sourceLine = spirv[i + 2];
    if (op == spv::OpEntryPoint && count >= 3) entry = spirv[i + 2];
    if (op == spv::OpName && count >= 3) names[spirv[i + 1]] = reinterpret_cast<const char*>(&spirv[i + 2]);
    if (current == 0) outside += count;
    else functions[current].words += count;
    if (op == spv::OpFunctionCall && count >= 4) functions[current].calls.push_back({spirv[i + 3], sourceLine});
    if (op == spv::OpFunctionEnd) current = 0;
  });
  // Each function's words and calls once inlined, callees first. GLSL has
  // no recursion and the validator has checked the call graph; `visiting`
  // keeps a cycle finite all the same.
  struct Inlined {
    uint64_t words = 0, calls = 0;
  };
  std::unordered_map<uint32_t, Inlined> inlined;
  std::unordered_map<uint32_t, bool> visiting;
  std::function<Inlined(uint32_t)> measure = [&](uint32_t f) -> Inlined {
    if (auto it = inlined.find(f); it != inlined.end()) return it->second;
    if (visiting[f]) return {};
    visiting[f] = true;
    Inlined total{functions[f].words, 0};
    for (const auto& call : functions[f].calls) {
      const Inlined callee = measure(call.first);
      total.words = saturatingAdd(total.words, callee.words);
      total.calls = saturatingAdd(total.calls, saturatingAdd(callee.calls, uint64_t(1)));
    }
    return inlined[f] = total;
  };
  const Inlined main = measure(entry);
  const uint64_t words = saturatingAdd(outside, main.words);
  const char* limit = words > limits.maxInlinedWords ? "maxInlinedWords"
                      : main.calls > limits.maxInlinedCalls ? "maxInlinedCalls"
                                                            : nullptr;
  if (limit == nullptr) return true;
  // Name the call of main's that weighs most.
  std::pair<uint32_t, uint32_t> heaviest{0, 0};
  for (const auto& call : functions[entry].calls)
    if (heaviest.first == 0 || measure(call.first).words > measure(heaviest.first).words) heaviest = call;
  std::string callee = names[heaviest.first];
  callee = callee.substr(0, callee.find('('));
  line = int(heaviest.second);
  const bool byWords = limit == std::string("maxInlinedWords");
  error = "inlining every function call gives " +
          (byWords ? std::to_string(words) + " SPIR-V words" : std::to_string(main.calls) + " calls") +
          ", over the limit " + limit + " = " +
          std::to_string(byWords ? limits.maxInlinedWords : limits.maxInlinedCalls) +
          (callee.empty() ? std::string() : " (most of it through the call of '" + callee + "')");
  return false;
}

bool inlineCalls(std::vector<uint32_t>& spirv, std::string& error) {
  spvtools::Optimizer inliner(SPV_ENV_UNIVERSAL_1_0);
  inliner.SetMessageConsumer(reportTo(error));
  // The inliner leaves a function with an early return (or a discard) as
  // a call: merge-return gives it one return first, as in the full recipe.
  inliner.RegisterPass(spvtools::CreateWrapOpKillPass());
  inliner.RegisterPass(spvtools::CreateMergeReturnPass());
  inliner.RegisterPass(spvtools::CreateInlineExhaustivePass());
  inliner.RegisterPass(spvtools::CreateEliminateDeadFunctionsPass());
  if (run(inliner, spirv)) return true;
  if (error.empty()) error = "SPIR-V inlining failed";
  return false;
}

// What the lowering wants from SPIRV-Tools: calls inlined, locals in SSA
// form, constants folded, dead code and branches gone, small if/else turned
// into selects. SPIRV-Tools' own performance recipe does the same with
// twice the passes (eight rounds of dead-code elimination): the seed
// shaders compiled 1.2 to 1.7 times slower with it, to the same bytecode.
// Vector DCE, and a second simplification and redundancy elimination after
// block merging, left every one of the 1,251 seed and dEQP programs as it
// was and cost 5% of a compile (callgrind): they went too.
void registerFunctionPasses(spvtools::Optimizer& o) {
  o.RegisterPass(spvtools::CreateWrapOpKillPass())
      .RegisterPass(spvtools::CreateDeadBranchElimPass())
      .RegisterPass(spvtools::CreateMergeReturnPass())
      .RegisterPass(spvtools::CreateInlineExhaustivePass())
      .RegisterPass(spvtools::CreateEliminateDeadFunctionsPass())
      .RegisterPass(spvtools::CreatePrivateToLocalPass());
}
// The part of the recipe that works within main once calls are gone: it
// runs again after unrolling, which leaves no call or private to undo.
void registerSimplification(spvtools::Optimizer& o) {
  o.RegisterPass(spvtools::CreateScalarReplacementPass())
      .RegisterPass(spvtools::CreateLocalAccessChainConvertPass())
      .RegisterPass(spvtools::CreateLocalSingleBlockLoadStoreElimPass())
      .RegisterPass(spvtools::CreateLocalSingleStoreElimPass())
      .RegisterPass(spvtools::CreateSSARewritePass())
      .RegisterPass(spvtools::CreateCCPPass())
      .RegisterPass(spvtools::CreateSimplificationPass())
      .RegisterPass(spvtools::CreateDeadBranchElimPass())
      .RegisterPass(spvtools::CreateRedundancyEliminationPass())
      .RegisterPass(spvtools::CreateDeadInsertElimPass())
      .RegisterPass(spvtools::CreateIfConversionPass())
      .RegisterPass(spvtools::CreateCopyPropagateArraysPass())
      .RegisterPass(spvtools::CreateAggressiveDCEPass())
      .RegisterPass(spvtools::CreateBlockMergePass())
      .RegisterPass(spvtools::CreateAggressiveDCEPass());
}

bool optimizeSpirv(std::vector<uint32_t>& spirv, const Limits& limits, std::string& error) {
  const auto report = reportTo(error);
  spvtools::Optimizer simplify(SPV_ENV_UNIVERSAL_1_0);
  simplify.SetMessageConsumer(report);
  registerFunctionPasses(simplify);
  registerSimplification(simplify);
  if (!run(simplify, spirv)) {
    if (error.empty()) error = "SPIR-V optimisation failed";
    return false;
  }

  // Then full unrolling of constant-trip loops, and the simplification again
  // to fold what unrolling exposed (loop indices become constants); a
  // shader with no such loop skips the second round.
  std::vector<uint32_t> unrolled = spirv;
  if (!requestUnrolling(unrolled, limits)) return true;
  spvtools::Optimizer unroll(SPV_ENV_UNIVERSAL_1_0);
  unroll.SetMessageConsumer(report);
  unroll.RegisterPass(spvtools::CreateLoopUnrollPass(true));
  registerSimplification(unroll);
  if (!run(unroll, unrolled)) {
    if (error.empty()) error = "SPIR-V loop unrolling failed";
    return false;
  }
  spirv = std::move(unrolled);
  return true;
}

}  // namespace lanevm::compiler
