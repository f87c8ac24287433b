// lanevm-run-lvm PROGRAM.lvm DATA.json [BACKEND]: runs a program compiled
// ahead of time through the core library's public API (liblanevm_core: no
// compiler, glslang or SPIRV-Tools), as a device that ships .lvm files
// would. PROGRAM.lvm holds one stage, or a linked program (whose vertex
// stage runs). DATA.json is `lanevm run`'s format (count, attributes or
// inputs, uniforms), read by the same code (tools/JsonData.h), and the
// outputs print as `lanevm run` prints them. BACKEND (default:
// LANEVM_BACKEND, else the best this CPU has) is any of lvm_backend_name's.
//
// lanevm-run-lvm --list LIST [BACKEND] runs every "PROGRAM DATA" line of
// LIST in one process (under emulation, a process is what costs), each
// result after a "# PROGRAM DATA" line, a failure as "error: WHY"; data for
// names the program does not declare is ignored there, as `lanevm conform
// --dump-bytecode` writes every uniform for both stages.
//
// Samplers stay unbound (they sample as (0, 0, 0, 1)) and uniform blocks
// unset (zeros).
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>

#include "lanevm/lanevm.hpp"
#include "tools/JsonData.h"

namespace {

constexpr size_t kMaxCount = size_t(1) << 20;

bool readFile(const std::string& path, std::string& bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  bytes.assign(std::istreambuf_iterator<char>(in), {});
  return true;
}

bool run(const std::string& programPath, const std::string& dataPath, const std::string& backend, bool listed,
         std::string& out, std::string& error) {
  std::string bytes, data;
  if (!readFile(programPath, bytes)) {
    error = "cannot read " + programPath;
    return false;
  }
  if (!readFile(dataPath, data)) {
    error = "cannot read " + dataPath;
    return false;
  }
  try {
    uint32_t stages = 0;
    if (lvm_lvm_stages(bytes.data(), bytes.size(), &stages) != LVM_OK) {
      error = programPath + ": " + lvm_last_error();
      return false;
    }
    const bool vertex = stages & (1u << LVM_STAGE_VERTEX);
    lanevm::Context context(1, backend.empty() ? nullptr : backend.c_str());
    const lanevm::Shader file = lanevm::Shader::lvm(bytes.data(), bytes.size(), programPath);
    const lanevm::Program program(context, vertex ? file : lanevm::Shader(), vertex ? lanevm::Shader() : file);
    lanevm::State state(program);
    const lvm_stage stage = vertex ? LVM_STAGE_VERTEX : LVM_STAGE_FRAGMENT;
    lanevm::tools::RunData input;
    if (!input.read(data, context, program, state, stage, kMaxCount, error, listed)) return false;
    return lanevm::tools::runAndWrite(program, state, stage, input.count(), out, error);
  } catch (const lanevm::Error& e) {
    error = e.what();
    return false;
  }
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
