#include "runtime/Inspection.h"

#include <algorithm>
#include <map>

#include <nlohmann/json.hpp>

#include "runtime/ApiError.h"
#include "runtime/Context.h"
#include "vm/Disassembler.h"

namespace lanevm::runtime {

ProfileObject::ProfileObject(std::shared_ptr<const LinkedProgram> program, Stage stage)
    : program_(std::move(program)), stage_(stage) {
  if (!program_->stage(stage))
    fail(LVM_ERROR_INVALID_ARGUMENT, std::string("the program has no ") + (stage == Stage::Vertex ? "vertex" : "fragment") +
                                         " stage to profile");
}

const vm::StageCode& ProfileObject::code() const { return program_->stage(stage_)->program(); }

void ProfileObject::reset() {
  const auto held = lock();
  counts_ = {};
}

namespace {

double ratio(uint64_t part, uint64_t whole) { return whole ? double(part) / double(whole) : 0.0; }

}  // namespace

const std::string& ProfileObject::json() {
  const auto held = lock();
  using Json = nlohmann::ordered_json;
  const vm::StageCode& p = code();
  const std::vector<std::string> source = vm::sourceLines(p.source);
  const uint64_t lanes = counts_.lanes;
  Json out;
  out["stage"] = stage_ == Stage::Vertex ? "vertex" : "fragment";
  out["backend"] = vm::backendName(program_->context()->backend());
  out["lanes"] = lanes;
  out["draws"] = counts_.draws;
  out["batches"] = counts_.batches;
  out["invocations"] = counts_.invocations;

  // Per instruction in code order; per opcode and per line summed, hottest (most batches) first.
  struct Sum {
    uint64_t executed = 0, activeLanes = 0;
  };
  std::map<std::string, Sum> opcodes;
  std::map<uint32_t, Sum> lines;
  Sum total;
  Json instructions = Json::array();
  for (uint32_t pc = 0; pc < p.code.size() && pc < counts_.instructions.size();
       pc += vm::instructionUnits(static_cast<vm::Op>(p.code[pc]))) {
    const vm::ProfileCounts::Instruction& c = counts_.instructions[pc];
    if (!c.executed) continue;
    const char* mnemonic = vm::info(static_cast<vm::Op>(p.code[pc])).mnemonic;
    const uint32_t line = vm::StageCode::lineAt(p.lines, pc);
    for (Sum* s : {&opcodes[mnemonic], &lines[line], &total}) {
      s->executed += c.executed;
      s->activeLanes += c.activeLanes;
    }
    instructions.push_back({{"offset", pc}, {"opcode", mnemonic}, {"line", line}, {"executed", c.executed},
                            {"active_lanes", c.activeLanes}, {"utilisation", ratio(c.activeLanes, c.executed * lanes)}});
  }
  out["executed"] = total.executed;
  out["active_lanes"] = total.activeLanes;
  out["utilisation"] = ratio(total.activeLanes, total.executed * lanes);
  auto hottest = [](auto& map) {
    std::vector<std::pair<typename std::decay_t<decltype(map)>::key_type, Sum>> v(map.begin(), map.end());
    std::stable_sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.second.executed > b.second.executed; });
    return v;
  };
  Json byOpcode = Json::array(), byLine = Json::array();
  for (const auto& [name, s] : hottest(opcodes))
    byOpcode.push_back({{"opcode", name}, {"executed", s.executed}, {"active_lanes", s.activeLanes}});
  for (const auto& [line, s] : hottest(lines))
    byLine.push_back({{"line", line}, {"source", line && line <= source.size() ? source[line - 1] : ""},
                      {"executed", s.executed}, {"active_lanes", s.activeLanes},
                      {"utilisation", ratio(s.activeLanes, s.executed * lanes)}});
  out["opcodes"] = std::move(byOpcode);
  out["lines"] = std::move(byLine);
  out["instructions"] = std::move(instructions);

  Json branches = Json::array();
  for (const auto& [pc, b] : counts_.branches)
    branches.push_back({{"offset", pc}, {"opcode", vm::info(static_cast<vm::Op>(p.code[pc])).mnemonic},
                        {"line", vm::StageCode::lineAt(p.lines, pc)}, {"uniform_taken", b.uniformTaken},
                        {"uniform_not_taken", b.uniformNotTaken}, {"coherent_taken", b.coherentTaken},
                        {"coherent_not_taken", b.coherentNotTaken}, {"divergent", b.divergent}});
  out["branches"] = std::move(branches);
  Json loops = Json::array();
  for (const auto& [pc, l] : counts_.loops) {
    Json trips = nullptr;
    if (l.invocations)
      trips = {{"min", l.tripMin}, {"mean", ratio(l.tripSum, l.invocations)}, {"max", l.tripMax}};
    loops.push_back({{"offset", pc}, {"line", vm::StageCode::lineAt(p.lines, pc)}, {"batch_entries", l.batchEntries},
                     {"invocations", l.invocations}, {"trips", trips}, {"budget_hit", l.overBudget}});
  }
  out["loops"] = std::move(loops);
  json_ = out.dump(2);
  return json_;
}

void deliverTraceLine(const vm::TraceLine& line, const TraceRequest& request) {
  std::vector<lvm_trace_value> values;
  for (const vm::TraceValue& v : line.values)
    values.push_back({v.binding->name.c_str(), glType(v.binding->type), v.binding->arraySize, uint32_t(v.words.size()),
                      v.words.data()});
  const lvm_trace_line out{line.line, line.active ? 1 : 0, line.iteration, line.branch, uint32_t(values.size()),
                           values.data()};
  request.fn(request.user, &out);
}

}  // namespace lanevm::runtime
