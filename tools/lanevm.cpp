// The lanevm command line: compile GLSL to bytecode, inspect it, run it.
// Exit codes: 0 success, 1 the input has errors, 2 bad usage.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <iostream>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "compiler/Compiler.h"
#include "conform/DeqpRunner.h"
#include "runtime/ShaderData.h"
#include "tools/JsonData.h"
#include "vm/Disassembler.h"
#include "vm/Backend.h"
#include "vm/Interpreter.h"
#include "vm/Serialization.h"

namespace {

using namespace lanevm;

bool readFile(const std::string& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  text = s.str();
  return true;
}

void printVariables(const char* title, const std::vector<Variable>& vars) {
  if (vars.empty()) return;
  std::printf("%s:\n", title);
  for (const auto& v : vars) {
    std::string type = glslName(v.type);
    if (v.arraySize) type += "[" + std::to_string(v.arraySize) + "]";
    const char* precision = precisionName(v.precision);
    std::string line = "  " + v.name;
    line.resize(std::max<size_t>(line.size() + 1, 31), ' ');
    line += precision;
    line.resize(std::max<size_t>(line.size() + 1, 40), ' ');
    line += type;
    if (!v.staticallyUsed) line += "  (unused)";
    std::printf("%s\n", line.c_str());
  }
}

void printReflection(const Reflection& r) {
  std::printf("stage: %s, GLSL %s%d\n", stageName(r.stage), r.es ? "ES " : "", r.glslVersion);
  printVariables("attributes", r.attributes);
  printVariables("uniforms", r.uniforms);
  printVariables("samplers", r.samplers);
  printVariables("varyings in", r.varyingsIn);
  printVariables(r.stage == Stage::Vertex ? "varyings out" : "outputs", r.varyingsOut);
  struct Bit { uint32_t bit; const char* name; };
  const Bit bits[] = {{kWritesPosition, "writes gl_Position"}, {kWritesPointSize, "writes gl_PointSize"},
                      {kWritesFragColor, "writes gl_FragColor"}, {kWritesFragData, "writes gl_FragData"},
                      {kWritesFragDepth, "writes gl_FragDepth"}, {kUsesDiscard, "uses discard"},
                      {kReadsDepthRange, "reads gl_DepthRange"}, {kReadsFragCoord, "reads gl_FragCoord"},
                      {kReadsFrontFacing, "reads gl_FrontFacing"}, {kReadsPointCoord, "reads gl_PointCoord"}};
  std::printf("built-ins:");
  bool any = false;
  for (const auto& b : bits)
    if (r.builtins & b.bit) std::printf("%s %s", any ? "," : "", b.name), any = true;
  std::printf("%s\n", any ? "" : " none");
}

struct SourceOptions {
  std::string stage;
  bool strict = false, relaxed = false, noOptimize = false;
};

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Compiles a GLSL file; prints the diagnostics. Exit code through `code` on failure.
bool compileFile(const std::string& file, const SourceOptions& o, compiler::CompiledShader& shader, int& code) {
  compiler::CompileOptions options;
  options.fileName = file;
  if (o.stage == "vert") {
    options.stage = Stage::Vertex;
  } else if (o.stage == "frag") {
    options.stage = Stage::Fragment;
  } else if (!compiler::stageFromFileName(file, options.stage)) {
    std::fprintf(stderr, "lanevm: cannot tell the stage of %s: name it .vert or .frag, or give --stage\n",
                 file.c_str());
    return code = 2, false;
  }
  options.mode = o.strict ? compiler::Mode::Strict : o.relaxed ? compiler::Mode::Relaxed : compiler::Mode::Auto;
  options.optimize = !o.noOptimize;
  std::string source;
  if (!readFile(file, source)) {
    std::fprintf(stderr, "%s: error: cannot read the file\n", file.c_str());
    return code = 1, false;
  }
  shader = compiler::compileGlsl(source, options);
  std::fputs(compiler::format(shader.diagnostics).c_str(), stderr);
  return shader.ok() || (code = 1, false);
}

// A verified program from a .lvm file or from GLSL source.
std::optional<vm::VerifiedProgram> loadProgram(const std::string& file, const SourceOptions& o, int& code) {
  vm::Program program;
  if (endsWith(file, ".lvm")) {
    std::string bytes, error;
    if (!readFile(file, bytes)) {
      std::fprintf(stderr, "%s: error: cannot read the file\n", file.c_str());
      return code = 1, std::nullopt;
    }
    if (!vm::readProgram(std::vector<uint8_t>(bytes.begin(), bytes.end()), program, error)) {
      std::fprintf(stderr, "%s: error: %s\n", file.c_str(), error.c_str());
      return code = 1, std::nullopt;
    }
  } else {
    compiler::CompiledShader shader;
    if (!compileFile(file, o, shader, code)) return std::nullopt;
    program = std::move(*shader.program);
  }
  std::string error;
  auto verified = vm::verify(std::move(program), error);
  if (!verified) {
    std::fprintf(stderr, "%s: error: the bytecode is rejected by the verifier: %s\n", file.c_str(), error.c_str());
    code = 1;
  }
  return verified;
}

int runCompile(const std::string& file, const SourceOptions& o, const std::string& outFile, bool spirvDis,
               bool reflect) {
  compiler::CompiledShader shader;
  int code = 0;
  if (!compileFile(file, o, shader, code)) return code;
  if (reflect) printReflection(shader.reflection);
  if (spirvDis) std::fputs(compiler::disassembleSpirv(shader.spirv).c_str(), stdout);
  const vm::Program& p = *shader.program;
  if (!outFile.empty()) {
    const std::vector<uint8_t> bytes = vm::writeProgram(p);
    std::ofstream out(outFile, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    if (!out) {
      std::fprintf(stderr, "%s: error: cannot write the file\n", outFile.c_str());
      return 1;
    }
  }
  if (!reflect && !spirvDis)
    std::printf("%s: ok, bytecode %zu bytes (%zu code + %zu preshader + %zu constants), SPIR-V %zu bytes, "
                "%u temporary registers\n",
                file.c_str(), p.bytecodeBytes(), p.code.size() * 2, p.preshader.size() * 2, p.constants.size() * 4,
                shader.spirv.size() * 4, unsigned(p.layout.temporaries));
  return 0;
}

int runDisasm(const std::string& file, const SourceOptions& o) {
  int code = 0;
  auto program = loadProgram(file, o, code);
  if (!program) return code;
  std::fputs(vm::disassemble(program->program()).c_str(), stdout);
  return 0;
}

int runShader(const std::string& file, const SourceOptions& o, const std::string& dataFile,
              const std::string& backend, const std::string& outFile, uint64_t maxIterations) {
  int code = 0;
  auto program = loadProgram(file, o, code);
  if (!program) return code;
  const vm::Program& p = program->program();
  std::string text, error;
  if (!readFile(dataFile, text)) {
    std::fprintf(stderr, "%s: error: cannot read the file\n", dataFile.c_str());
    return 1;
  }
  constexpr size_t kMaxCount = size_t(1) << 24;
  size_t count = 0;
  runtime::UniformValues uniforms(p);
  std::vector<uint32_t> inputs, outputs;
  std::vector<uint8_t> killed;
  try {
    if (!tools::readRunData(text, p, kMaxCount, count, uniforms, inputs, error)) {
      std::fprintf(stderr, "%s: error: %s\n", dataFile.c_str(), error.c_str());
      return 1;
    }
    outputs.resize(count * p.layout.outputs);
    killed.resize(count);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "%s: error: out of memory for a draw of %zu vertices\n", dataFile.c_str(), count);
    return 1;
  }
  vm::Backend chosen;
  if (!vm::chooseBackend(backend, chosen, error)) {
    std::fprintf(stderr, "lanevm: %s\n", error.c_str());
    return 2;
  }
  vm::DrawState draw;
  draw.uniforms = uniforms.words().data();
  draw.limits.maxLoopIterations = maxIterations;
  const vm::ExecResult result = vm::run(chosen, *program, draw, inputs.data(), outputs.data(), killed.data(), count);
  if (!result.ok) {
    std::fprintf(stderr, "%s: error: %s\n", file.c_str(), result.error.c_str());
    return 1;
  }
  const std::string json = tools::writeRunOutput(p, outputs, killed, count);
  if (outFile.empty()) {
    std::fputs(json.c_str(), stdout);
    return 0;
  }
  std::ofstream out(outFile, std::ios::binary);
  out << json;
  if (!out) {
    std::fprintf(stderr, "%s: error: cannot write the file\n", outFile.c_str());
    return 1;
  }
  return 0;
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
               const std::string& expectedFile) {
  std::vector<vm::Backend> backends;
  if (allBackends) {
    for (vm::Backend b : vm::kAllBackends)
      if (vm::cpuSupports(b)) backends.push_back(b);
  } else {
    vm::Backend b;
    std::string error;
    if (!vm::chooseBackend(backendName, b, error)) {
      std::fprintf(stderr, "lanevm: %s\n", error.c_str());
      return 2;
    }
    backends.push_back(b);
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
      if (!conform::parseDeqp(text, file, parsed, error)) {
        std::fprintf(stderr, "%s\n", error.c_str());
        return 1;
      }
      cases.insert(cases.end(), parsed.begin(), parsed.end());
    }
  size_t passed = 0, failed = 0, skipped = 0, expectedFailures = 0;
  for (vm::Backend b : backends)
    for (const auto& c : cases)
      for (const auto& r : conform::runCase(c, b)) {
        const std::string tag = backends.size() > 1 ? std::string("[") + vm::backendName(b) + "] " : "";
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
  return failed ? 1 : 0;
}

void addSourceOptions(CLI::App* command, SourceOptions& o) {
  command->add_option("--stage", o.stage, "Shader stage, when the extension does not say")
      ->check(CLI::IsMember({"vert", "frag"}));
  auto* strictFlag =
      command->add_flag("--strict", o.strict, "Enforce GLSL ES 1.00 Appendix A (default for #version 100)");
  command->add_flag("--relaxed", o.relaxed, "Accept while/do-while and general loops and indexing")
      ->excludes(strictFlag);
  command->add_flag("--no-optimize", o.noOptimize, "Only inline calls; keep glslang's SPIR-V otherwise");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lanevm: OpenGL ES shaders on the CPU, without a JIT"};
  app.require_subcommand(1);

  std::string file, outFile, dataFile, backend;
  SourceOptions source;
  bool spirvDis = false, reflect = false;
  uint64_t maxIterations = vm::ExecutionLimits{}.maxLoopIterations;

  CLI::App* compile = app.add_subcommand("compile", "Compile a GLSL shader to bytecode and report errors");
  compile->add_option("file", file, "GLSL source (.vert or .frag)")->required();
  addSourceOptions(compile, source);
  compile->add_option("-o,--output", outFile, "Write the program as a .lvm file");
  compile->add_flag("--spirv-dis", spirvDis, "Print the SPIR-V assembly");
  compile->add_flag("--reflect", reflect, "Print attributes, uniforms, samplers, varyings, built-ins");

  CLI::App* disasm = app.add_subcommand("disasm", "Print the bytecode of a shader or a .lvm file, with source lines");
  disasm->add_option("file", file, "GLSL source (.vert, .frag) or a .lvm program")->required();
  addSourceOptions(disasm, source);

  CLI::App* run = app.add_subcommand("run", "Run a shader on vertices from a JSON file; print the outputs as JSON");
  run->add_option("file", file, "GLSL source (.vert, .frag) or a .lvm program")->required();
  addSourceOptions(run, source);
  run->add_option("--input", dataFile, "DATA.json: {\"count\": N, \"attributes\": {...}, \"uniforms\": {...}}")
      ->required();
  run->add_option("--output", outFile, "Write the outputs here instead of to stdout");
  run->add_option("--backend", backend, "scalar, sse4, avx2 or avx512 (default: LANEVM_BACKEND, else the best this CPU has)")
      ->check(CLI::IsMember({"scalar", "sse4", "avx2", "avx512"}));
  run->add_option("--max-loop-iterations", maxIterations, "Loop iterations one invocation may run");

  CLI::App* opcodes = app.add_subcommand("opcodes", "Print the instruction set as a Markdown table");

  std::vector<std::string> conformPaths;
  std::string expectedFailures;
  bool allBackends = false;
  CLI::App* conform = app.add_subcommand("conform", "Run dEQP shader-library .test files on the VM");
  conform->add_option("paths", conformPaths, ".test files, or folders of them")->required();
  auto* backendOption = conform->add_option("--backend", backend, "scalar, sse4, avx2 or avx512 (default: the best)")
      ->check(CLI::IsMember({"scalar", "sse4", "avx2", "avx512"}));
  conform->add_flag("--all-backends", allBackends, "Run every case on every backend this CPU has")->excludes(backendOption);
  conform->add_option("--expected-failures", expectedFailures, "Cases allowed to fail, one a line: NAME # WHY");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (*compile) return runCompile(file, source, outFile, spirvDis, reflect);
  if (*disasm) return runDisasm(file, source);
  if (*run) return runShader(file, source, dataFile, backend, outFile, maxIterations);
  if (*opcodes) return std::fputs(vm::opcodeTableMarkdown().c_str(), stdout) < 0;
  if (*conform) return runConform(conformPaths, backend, allBackends, expectedFailures);
  return 2;
}
