// lanevm-run-lvm PROGRAM.lvm DATA.json [BACKEND]: runs a program compiled
// ahead of time on the VM library alone, with no compiler, glslang or
// runtime linked, as a device that ships .lvm files would. DATA.json is
// `lanevm run`'s format (count, attributes or inputs, uniforms), and the
// outputs print as `lanevm run` prints them. BACKEND (default:
// LANEVM_BACKEND, else the best this CPU has) is any of vm/Backend.h's.
//
// lanevm-run-lvm --list LIST [BACKEND] runs every "PROGRAM DATA" line of
// LIST in one process (under emulation, a process is what costs), each
// result after a "# PROGRAM DATA" line, a failure as "error: WHY"; data
// for variables the program does not have is ignored without a word, as
// `lanevm conform --dump-bytecode` writes every uniform for both stages.
//
// What it leaves out, as a runner for tests and devices: samplers stay
// unbound (they sample as (0, 0, 0, 1)), and programs with uniform blocks
// are refused.
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tools/JsonValues.h"
#include "vm/Backend.h"
#include "vm/Reflection.h"
#include "vm/Serialization.h"
#include "vm/Verifier.h"

namespace {

using namespace lanevm;
using nlohmann::json;

constexpr size_t kMaxCount = size_t(1) << 20;

char kindOf(ScalarKind k) {
  switch (k) {
    case ScalarKind::Int: return 'i';
    case ScalarKind::UInt: return 'u';
    case ScalarKind::Bool: return 'b';
    default: return 'f';
  }
}

const vm::Binding* find(const std::vector<vm::Binding>& list, const std::string& name) {
  for (const vm::Binding& b : list)
    if (b.name == name) return &b;
  return nullptr;
}

std::string namesOf(const std::vector<vm::Binding>& list) {
  std::string names;
  for (const vm::Binding& b : list) names += (names.empty() ? "" : ", ") + b.name;
  return names.empty() ? "none" : names;
}

// The words of `binding` from `j`: every component of every element, or,
// per invocation, a vector given short and completed from (0, 0, 0, 1).
bool words(const json& j, const vm::Binding& binding, bool completeVector, uint32_t* out, const std::string& where,
           std::string& error) {
  std::vector<double> values;
  if (!tools::readNumbers(j, values, where, error)) return false;
  const uint32_t size = binding.registers();
  const bool partial = completeVector && !binding.type.isMatrix() && !binding.arraySize && !values.empty();
  if (values.size() != size && !(partial && values.size() < size))
    return error = where + ": " + std::to_string(values.size()) + " numbers, expected " + std::to_string(size), false;
  for (uint32_t c = 0; c < size; ++c) {
    std::string why;
    const double value = c < values.size() ? values[c] : c == 3 ? 1.0 : 0.0;
    if (!tools::componentWord(value, kindOf(binding.type.kind), out[binding.first + c], why))
      return error = where + ": " + why, false;
  }
  return true;
}

bool run(const std::string& programPath, const std::string& dataPath, const std::string& backendName, bool quiet,
         std::string& out, std::string& error) {
  std::ifstream programFile(programPath, std::ios::binary), dataFile(dataPath);
  if (!programFile) return error = "cannot read " + programPath, false;
  if (!dataFile) return error = "cannot read " + dataPath, false;
  const std::vector<uint8_t> bytes{std::istreambuf_iterator<char>(programFile), {}};
  vm::Program program;
  if (!vm::readProgram(bytes, program, error)) return error = programPath + ": " + error, false;
  if (!program.uniformBlocks.empty()) return error = programPath + ": this runner does not set uniform blocks", false;
  const std::optional<vm::VerifiedProgram> verified = vm::verify(program, error);
  if (!verified) return error = programPath + ": " + error, false;
  vm::Backend backend;
  if (!vm::chooseBackend(backendName, backend, error)) return false;

  std::stringstream text;
  text << dataFile.rdbuf();
  const json data = json::parse(text.str(), nullptr, false);
  if (data.is_discarded() || !data.is_object()) return error = dataPath + " is not a JSON object", false;
  if (!data.contains("count") || !data["count"].is_number_unsigned() || data["count"].get<uint64_t>() > kMaxCount)
    return error = "'count' must be a whole number of invocations, 0 to " + std::to_string(kMaxCount), false;
  const size_t count = data["count"].get<size_t>();
  const vm::RegisterLayout& layout = program.layout;
  std::vector<uint32_t> uniforms(layout.uniforms), inputs(count * layout.inputs), outputs(count * layout.outputs);
  for (auto it = data.begin(); it != data.end(); ++it) {
    const std::string& key = it.key();
    if (key == "count") continue;
    if (key != "uniforms" && key != "attributes" && key != "inputs")
      return error = "unknown key '" + key + "' (expected count, attributes, uniforms)", false;
    if (!it->is_object()) return error = "'" + key + "' must be an object", false;
    const bool perInvocation = key != "uniforms";
    const std::vector<vm::Binding>& list = perInvocation ? program.inputs : program.uniforms;
    for (auto v = it->begin(); v != it->end(); ++v) {
      const vm::Binding* binding = find(list, v.key());
      const std::string where = key + "." + v.key();
      if (!binding) {
        if (!quiet)
          std::fprintf(stderr, "lanevm-run-lvm: %s: not active in the program (%s: %s); ignored\n", where.c_str(),
                       key.c_str(), namesOf(list).c_str());
        continue;
      }
      if (!perInvocation) {
        if (!words(*v, *binding, false, uniforms.data(), where, error)) return false;
        continue;
      }
      if (!v->is_array() || v->size() != count)
        return error = where + ": expected one list per invocation, " + std::to_string(count) + " of them", false;
      for (size_t i = 0; i < count; ++i)
        if (!words((*v)[i], *binding, true, inputs.data() + i * layout.inputs, where + "[" + std::to_string(i) + "]",
                   error))
          return false;
    }
  }

  vm::DrawState draw;
  draw.uniforms = uniforms.data();
  std::vector<uint8_t> killed(count);
  const vm::ExecResult result =
      vm::run(backend, *verified, draw, inputs.data(), outputs.data(), killed.data(), count);
  if (!result.ok) return error = result.error, false;

  std::vector<tools::OutputColumn> columns;
  for (const vm::Binding& o : program.outputs)
    for (uint32_t e = 0; e < (o.arraySize ? o.arraySize : 1); ++e)
      columns.push_back({o.arraySize ? o.name + "[" + std::to_string(e) + "]" : o.name, kindOf(o.type.kind),
                         o.type.components(), outputs.data(), size_t(o.first) + e * o.stride, layout.outputs});
  out = tools::outputsText(count, columns, program.stage == Stage::Fragment ? killed.data() : nullptr);
  return true;
}

int runList(const std::string& listPath, const std::string& backend) {
  std::ifstream list(listPath);
  if (!list) {
    std::fprintf(stderr, "lanevm-run-lvm: cannot read %s\n", listPath.c_str());
    return 1;
  }
  std::string programPath, dataPath;
  while (list >> programPath >> dataPath) {
    std::string out, error;
    std::printf("# %s %s\n", programPath.c_str(), dataPath.c_str());
    if (run(programPath, dataPath, backend, true, out, error)) std::fputs(out.c_str(), stdout);
    else std::printf("error: %s\n", error.c_str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const bool listed = argc >= 2 && std::string(argv[1]) == "--list";
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: lanevm-run-lvm PROGRAM.lvm DATA.json [BACKEND]\n"
                         "       lanevm-run-lvm --list LIST [BACKEND]\n");
    return 2;
  }
  const std::string backend = argc == 4 ? argv[3] : "";
  if (listed) return runList(argv[2], backend);
  std::string out, error;
  if (!run(argv[1], argv[2], backend, false, out, error)) {
    std::fprintf(stderr, "lanevm-run-lvm: %s\n", error.c_str());
    return 1;
  }
  std::fputs(out.c_str(), stdout);
  return 0;
}
