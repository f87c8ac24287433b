// The lanevm command line: compile GLSL to bytecode, inspect it, run it,
// run dEQP's cases. Everything goes through the public API (lanevm.hpp).
// Exit codes: 0 success, 1 the input has errors, 2 bad usage.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "conform/DeqpRunner.h"
#include "lanevm/lanevm.hpp"
#include "tools/CommandSupport.h"
#include "tools/Inspect.h"

namespace {

using namespace lanevm;
using namespace lanevm::tools;

void printVariables(const char* title, const std::vector<lvm_variable_info>& vars) {
  if (vars.empty()) return;
  static const char* const kPrecisions[] = {"", "lowp", "mediump", "highp"};
  std::printf("%s:\n", title);
  for (const auto& v : vars) {
    std::string line = "  " + std::string(v.name);
    line.resize(std::max<size_t>(line.size() + 1, 31), ' ');
    line += kPrecisions[v.precision];
    line.resize(std::max<size_t>(line.size() + 1, 40), ' ');
    line += lvm_type_name(v.type);
    if (v.array_size) line += "[" + std::to_string(v.array_size) + "]";
    std::printf("%s\n", line.c_str());
  }
}

// A vertex and a fragment shader compiled and linked into one .lvm file.
int runLink(const std::string& vertexFile, const std::string& fragmentFile, const SourceOptions& o,
            const std::string& outFile, bool strip) {
  Context context(1);
  if (!applyLimits(context, o.limits)) return 2;
  std::string vertex, fragment;
  for (const auto& [path, text] : {std::pair{&vertexFile, &vertex}, std::pair{&fragmentFile, &fragment}})
    if (!readFile(*path, *text)) {
      std::fprintf(stderr, "%s: error: cannot read the file\n", path->c_str());
      return 1;
    }
  try {
    const Program p(context, Shader::glsl(vertex, vertexFile), Shader::glsl(fragment, fragmentFile), programMode(o),
                    programFlags(o));
    std::fputs(p.log().c_str(), stderr);  // warnings
    const std::vector<uint8_t> bytes = p.save(strip);
    if (!outFile.empty() && !writeFile(outFile, bytes.data(), bytes.size())) return 1;
    std::printf("%s + %s: ok, linked, %zu bytes as a .lvm file%s\n", vertexFile.c_str(), fragmentFile.c_str(),
                bytes.size(), strip ? " (stripped)" : "");
    return 0;
  } catch (const Error& e) {
    std::fputs(e.what(), stderr);
    return 1;
  }
}

int runCompile(const std::string& file, const SourceOptions& o, const std::string& outFile, bool spirvDis,
               bool reflect, bool strip) {
  Context context(1);
  if (!applyLimits(context, o.limits)) return 2;
  int code = 0;
  auto loaded = load(context, file, o, code);
  if (!loaded) return code;
  const Program& p = loaded->program;
  const lvm_stage stage = loaded->stage;
  if (reflect) {
    std::printf("stage: %s\n", stage == LVM_STAGE_VERTEX ? "vertex" : "fragment");
    printVariables(stage == LVM_STAGE_VERTEX ? "attributes" : "inputs", p.inputs(stage));
    printVariables("uniforms", p.uniforms());
    printVariables(stage == LVM_STAGE_VERTEX ? "varyings out" : "outputs", p.outputs(stage));
  }
  if (spirvDis) std::fputs(p.spirvAssembly(stage).c_str(), stdout);
  for (uint32_t i = 0; const char* pass = lvm_compiler_pass(i); ++i) {
    if (o.printAfter != "all" && o.printAfter != pass) continue;
    const char* text = lvm_program_trace(p.get(), stage, pass);
    std::printf("; ---- after %s%s\n%s", pass, text ? "" : ": did not run (--no-optimize?)", text ? text : "");
  }
  if (!outFile.empty()) {
    const std::vector<uint8_t> bytes = p.save(strip);
    if (!writeFile(outFile, bytes.data(), bytes.size())) return 1;
  }
  if (!reflect && !spirvDis && o.printAfter.empty()) {
    lvm_program_stats s{};
    check(lvm_program_stats_get(p.get(), stage, &s));
    std::printf("%s: ok, bytecode %zu bytes (%zu code + %zu preshader + %zu constants), SPIR-V %zu bytes, "
                "%u temporary registers\n",
                file.c_str(), s.code_bytes + s.preshader_bytes + s.constant_bytes, s.code_bytes, s.preshader_bytes,
                s.constant_bytes, s.spirv_bytes, s.temporary_registers);
  }
  return 0;
}

int runDisasm(const std::string& file, const SourceOptions& o) {
  Context context(1);
  if (!applyLimits(context, o.limits)) return 2;
  int code = 0;
  auto loaded = load(context, file, o, code);
  if (!loaded) return code;
  const Program& p = loaded->program;
  const bool linked = p.hasStage(LVM_STAGE_VERTEX) && p.hasStage(LVM_STAGE_FRAGMENT);
  for (lvm_stage stage : {LVM_STAGE_VERTEX, LVM_STAGE_FRAGMENT}) {
    if (!p.hasStage(stage)) continue;
    if (linked) std::printf("; ---- %s stage\n", stage == LVM_STAGE_VERTEX ? "vertex" : "fragment");
    std::fputs(p.disassembly(stage).c_str(), stdout);
  }
  return 0;
}

int runShader(const DrawOptions& o, const std::string& outFile) {
  PreparedDraw draw;
  int code = 0;
  if (!prepareDraw(o, draw, code)) return code;
  std::string json, error;
  if (!tools::runAndWrite(draw.loaded->program, *draw.state, draw.loaded->stage, draw.data.count(), json, error)) {
    std::fprintf(stderr, "%s: error: %s\n", o.file.c_str(), error.c_str());
    return 1;
  }
  if (outFile.empty()) {
    std::fputs(json.c_str(), stdout);
    return 0;
  }
  return writeFile(outFile, json.data(), json.size()) ? 0 : 1;
}

// Every .test file under `path` (a file, or a folder searched recursively), sorted.
std::vector<std::string> testFiles(const std::string& path) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    for (const auto& e : fs::recursive_directory_iterator(path, ec))
      if (e.is_regular_file() && e.path().extension() == ".test") files.push_back(e.path().string());
  } else {
    files.push_back(path);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// name -> reason, from lines "NAME  # REASON"; blank lines and lines starting with # are comments.
std::map<std::string, std::string> readExpectedFailures(const std::string& file, bool& ok) {
  std::map<std::string, std::string> list;
  std::string text;
  ok = file.empty() || readFile(file, text);
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    const size_t hash = line.find('#', start);
    std::string name = line.substr(start, hash == std::string::npos ? std::string::npos : hash - start);
    name.erase(name.find_last_not_of(" \t") + 1);
    list[name] = hash == std::string::npos ? "" : line.substr(hash + 1);
  }
  return list;
}

int runConform(const std::vector<std::string>& paths, const std::string& backendName, bool allBackends,
               const std::string& expectedFile, const std::string& dumpDir, const std::string& precision) {
  std::vector<std::string> backends;
  if (allBackends) {
    for (uint32_t i = 0; const char* b = lvm_backend_name(i); ++i) {
      lvm_context* probe = nullptr;
      const lvm_context_desc desc{1, b};
      if (lvm_context_create(&desc, &probe) == LVM_OK) backends.push_back(b);
      lvm_context_destroy(probe);
    }
  } else {
    backends.push_back(backendName);
  }
  std::vector<Context> contexts;
  try {
    for (const auto& b : backends) contexts.emplace_back(1, b.empty() ? nullptr : b.c_str());
  } catch (const Error& e) {
    std::fprintf(stderr, "lanevm: %s\n", e.what());
    return 2;
  }
  bool listOk = true;
  const auto expected = readExpectedFailures(expectedFile, listOk);
  if (!listOk) {
    std::fprintf(stderr, "%s: error: cannot read the file\n", expectedFile.c_str());
    return 1;
  }
  std::vector<conform::DeqpCase> cases;
  for (const auto& path : paths)
    for (const auto& file : testFiles(path)) {
      std::string text, error;
      if (!readFile(file, text)) {
        std::fprintf(stderr, "%s: error: cannot read the file\n", file.c_str());
        return 1;
      }
      std::vector<conform::DeqpCase> parsed;
      if (!conform::parseDeqp(text, file, parsed, error, readFile)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 1;
      }
      cases.insert(cases.end(), parsed.begin(), parsed.end());
    }
  // Each program's stages as .lvm files, named by variant: the compiler's
  // output for every case, to compare before and after a compiler change.
  // Names that recur (two files may name a case alike) get -2, -3, ...
  // With the programs, each draw's data as VARIANT.sampleK.vert.json and
  // .frag.json, for lanevm-run-lvm to run the same draws on the VM alone.
  bool dumped = true;
  std::map<std::string, int> seen;
  std::map<std::string, std::string> baseOf;  // a variant's file names, for its draws
  conform::CaseObservers dump;
  if (!dumpDir.empty()) {
    dump.program = [&](const std::string& variant, const Program& program) {
      const int n = ++seen[variant];
      const std::string base = baseOf[variant] = dumpDir + "/" + variant + (n > 1 ? "-" + std::to_string(n) : "");
      for (lvm_stage s : {LVM_STAGE_VERTEX, LVM_STAGE_FRAGMENT}) {
        if (!program.hasStage(s)) continue;
        const std::vector<uint8_t> bytes = program.lvmFile(s);
        dumped &= writeFile(base + (s == LVM_STAGE_VERTEX ? ".vert.lvm" : ".frag.lvm"), bytes.data(), bytes.size());
      }
    };
    dump.draw = [&](const std::string& variant, lvm_stage stage, size_t sample, const std::string& data) {
      const std::string path =
          baseOf[variant] + ".sample" + std::to_string(sample) + (stage == LVM_STAGE_VERTEX ? ".vert.json" : ".frag.json");
      dumped &= writeFile(path, data.data(), data.size());
    };
  }
  size_t passed = 0, failed = 0, skipped = 0, expectedFailures = 0;
  for (Context& context : contexts)
    for (const auto& c : cases)
      for (const auto& r : conform::runCase(c, context, dump, precision == "emulate" ? LVM_PROGRAM_EMULATE_PRECISION : 0)) {
        const std::string tag = contexts.size() > 1 ? "[" + context.backend() + "] " : "";
        using O = conform::CaseResult::Outcome;
        if (r.outcome == O::Pass) {
          ++passed;
          std::printf("PASS %s%s\n", tag.c_str(), r.name.c_str());
        } else if (r.outcome == O::Skip) {
          ++skipped;
          std::printf("SKIP %s%s: %s\n", tag.c_str(), r.name.c_str(), r.reason.c_str());
        } else if (auto it = expected.find(r.name); it != expected.end()) {
          ++expectedFailures;
          std::printf("XFAIL %s%s: %s (listed:%s)\n", tag.c_str(), r.name.c_str(), r.reason.c_str(), it->second.c_str());
        } else {
          ++failed;
          std::printf("FAIL %s%s: %s\n", tag.c_str(), r.name.c_str(), r.reason.c_str());
        }
      }
  if (expectedFailures) std::printf("%zu expected failures (listed in %s)\n", expectedFailures, expectedFile.c_str());
  std::printf("%zu passed, %zu failed, %zu skipped\n", passed, failed, skipped);
  return failed || !dumped ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lanevm: OpenGL ES shaders on the CPU, without a JIT"};
  app.require_subcommand(1);

  std::string file, outFile, backend;
  DrawOptions drawing;
  SourceOptions& source = drawing.source;
  bool spirvDis = false, reflect = false;
  int64_t defaultIterations = 0;
  {
    Context probe(1);
    defaultIterations = probe.limit("maxLoopIterations");
  }
  drawing.maxIterations = uint64_t(defaultIterations);

  CLI::App* compile = app.add_subcommand("compile", "Compile a GLSL shader, or link a vertex and a fragment shader, to "
                                                    "bytecode and report errors");
  std::string fragmentFile;
  bool strip = false;
  compile->add_option("file", file, "GLSL source (.vert or .frag)")->required();
  compile->add_option("fragment", fragmentFile, "a fragment shader to link with the vertex shader `file`");
  addSourceOptions(compile, source);
  compile->add_option("-o,--output", outFile, "Write the program as a .lvm file (a linked program: one file)");
  compile->add_flag("--strip", strip, "Leave the source text, its name and the line table out of the .lvm file");
  compile->add_flag("--spirv-dis", spirvDis, "Print the SPIR-V assembly");
  compile->add_flag("--reflect", reflect, "Print the inputs, uniforms and outputs");
  std::vector<std::string> passes{"all"};
  for (uint32_t i = 0; const char* pass = lvm_compiler_pass(i); ++i) passes.push_back(pass);
  compile->add_option("--print-after", source.printAfter, "Print what a compiler pass made, or every pass's (all)")
      ->check(CLI::IsMember(passes));

  CLI::App* disasm = app.add_subcommand("disasm", "Print the bytecode of a shader or a .lvm file, with source lines");
  disasm->add_option("file", file, "GLSL source (.vert, .frag) or a .lvm program")->required();
  addSourceOptions(disasm, source);

  const std::vector<std::string> backends = backendNames();
  std::string backendList;
  for (const std::string& b : backends) backendList += (backendList.empty() ? "" : ", ") + b;
  // run, profile and trace: a shader on DATA.json's draw.
  auto addDrawOptions = [&](CLI::App* command) {
    command->add_option("file", drawing.file, "GLSL source (.vert, .frag) or a .lvm program")->required();
    addSourceOptions(command, source);
    command->add_option("--input", drawing.dataFile, "DATA.json: {\"count\": N, \"attributes\": {...}, \"uniforms\": {...}}")
        ->required();
    command->add_option("--backend", drawing.backend, backendList + " (default: LANEVM_BACKEND, else the best this CPU has)")
        ->check(CLI::IsMember(backends));
    command->add_option("--max-loop-iterations", drawing.maxIterations, "Loop iterations one invocation may run")
        ->check(CLI::Range(uint64_t(1), uint64_t(INT64_MAX)));
  };
  CLI::App* run = app.add_subcommand("run", "Run a shader on vertices from a JSON file; print the outputs as JSON");
  addDrawOptions(run);
  run->add_option("--output", outFile, "Write the outputs here instead of to stdout");
  run->add_option("--threads", drawing.threads, "Threads the draw is split across; 0 is one per core")
      ->check(CLI::Range(0, 256));

  bool profileJson = false;
  CLI::App* profile = app.add_subcommand(
      "profile", "Run a shader's draw and print, beside its source lines, what the backend's batches ran: instruction "
                 "counts, lane utilisation, uniform, coherent and divergent branches, loop trip counts");
  addDrawOptions(profile);
  profile->add_flag("--json", profileJson, "Print the profile as JSON (lvm_profile_json's)");

  size_t traced = 0;
  CLI::App* trace = app.add_subcommand(
      "trace", "Run a shader's draw and follow one invocation line by line: the values each line produced, by "
               "name, and the stretches its lane was masked off");
  addDrawOptions(trace);
  trace->add_option("--vertex,--invocation", traced, "The invocation to follow (a vertex, or a fragment)")->required();

  CLI::App* opcodes = app.add_subcommand("opcodes", "Print the instruction set as a Markdown table");

  std::vector<std::string> conformPaths;
  std::string dumpDir;
  std::string expectedFailures;
  bool allBackends = false;
  CLI::App* conform = app.add_subcommand("conform", "Run dEQP shader-library .test files on the VM");
  conform->add_option("paths", conformPaths, ".test files, or folders of them")->required();
  auto* backendOption = conform->add_option("--backend", backend, backendList + " (default: the best)")
      ->check(CLI::IsMember(backends));
  conform->add_option("--precision", source.precision,
                      "default (every value highp) or emulate (mediump and lowp rounded to half precision)")
      ->check(CLI::IsMember({"default", "emulate"}));
  conform->add_flag("--all-backends", allBackends, "Run every case on every backend this CPU has")->excludes(backendOption);
  conform->add_option("--expected-failures", expectedFailures, "Cases allowed to fail, one a line: NAME # WHY");
  conform->add_option("--dump-bytecode", dumpDir,
                      "Write each case's programs to DIR as VARIANT.vert.lvm and .frag.lvm, and each draw's data as "
                      "VARIANT.sampleK.vert.json and .frag.json (lanevm run's format)")
      ->check(CLI::ExistingDirectory);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (*compile && !fragmentFile.empty()) return runLink(file, fragmentFile, source, outFile, strip);
  if (*compile) return runCompile(file, source, outFile, spirvDis, reflect, strip);
  if (*disasm) return runDisasm(file, source);
  if (*run) return runShader(drawing, outFile);
  if (*profile) return runProfile(drawing, profileJson);
  if (*trace) {
    source.extraFlags |= LVM_PROGRAM_NAME_LOCALS;
    return runTrace(drawing, traced);
  }
  if (*opcodes) return std::fputs(lvm_opcode_table(), stdout) < 0;
  if (*conform) return runConform(conformPaths, backend, allBackends, expectedFailures, dumpDir, source.precision);
  return 2;
}
