// What the lanevm command line's commands share: files, the options of
// every command that reads a shader, loading a program of one stage, and
// the set-up of a draw from DATA.json (run, profile, trace). Everything
// goes through the public API.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lanevm/lanevm.hpp"
#include "tools/JsonData.h"

namespace CLI {
class App;
}

namespace lanevm::tools {

bool readFile(const std::string& path, std::string& text);
// Writes the file, or says why not on stderr.
bool writeFile(const std::string& path, const void* data, size_t size);
bool endsWith(const std::string& s, const std::string& suffix);

// What every command that reads a shader takes.
struct SourceOptions {
  std::string stage;
  bool strict = false, relaxed = false, noOptimize = false, noPreshader = false;
  std::string profile = "gles", precision = "default";
  std::vector<std::string> limits;  // NAME=VALUE
  std::string printAfter;           // a compiler pass, or "all" (compile only)
  uint32_t extraFlags = 0;          // LVM_PROGRAM_* a command adds (trace: LVM_PROGRAM_NAME_LOCALS)
};
void addSourceOptions(CLI::App* command, SourceOptions& o);

// Applies --limit NAME=VALUE; false (usage) with a message for a bad one.
bool applyLimits(Context& context, const std::vector<std::string>& limits);

// The LVM_MODE_* and LVM_PROGRAM_* flags the options ask for.
lvm_mode programMode(const SourceOptions& o);
uint32_t programFlags(const SourceOptions& o);

// A program from a GLSL or .lvm file (one stage, or a linked program's
// file: `stage` is then the vertex stage), its diagnostics on stderr. The
// exit code through `code` on failure.
struct Loaded {
  Program program;
  lvm_stage stage;
  std::string source;  // the GLSL text; empty for a .lvm file
};
std::optional<Loaded> load(Context& context, const std::string& file, const SourceOptions& o, int& code);

// A draw as `lanevm run` makes it: a context on the backend, the program,
// and a state with DATA.json's uniforms and inputs.
struct DrawOptions {
  std::string file, dataFile, backend;
  SourceOptions source;
  uint64_t maxIterations = 0;
  uint32_t threads = 1;
};
struct PreparedDraw {
  std::optional<Context> context;
  std::optional<Loaded> loaded;
  std::unique_ptr<State> state;
  RunData data;
};
// False with the exit code (1 bad input, 2 bad usage) and the reason on stderr.
bool prepareDraw(const DrawOptions& o, PreparedDraw& draw, int& code);

}  // namespace lanevm::tools
