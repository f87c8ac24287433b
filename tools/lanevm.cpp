// The lanevm command line: compile GLSL, inspect what the compiler produced.
// Exit codes: 0 success, 1 the input has errors, 2 bad usage.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

#include "compiler/Compiler.h"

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

int runCompile(const std::string& file, const std::string& stageName, bool strict, bool relaxed,
               bool noOptimize, bool spirvDis, bool reflect) {
  compiler::CompileOptions options;
  options.fileName = file;
  if (stageName == "vert") {
    options.stage = Stage::Vertex;
  } else if (stageName == "frag") {
    options.stage = Stage::Fragment;
  } else if (!compiler::stageFromFileName(file, options.stage)) {
    std::fprintf(stderr, "lanevm: cannot tell the stage of %s: name it .vert or .frag, or give --stage\n",
                 file.c_str());
    return 2;
  }
  options.mode = strict ? compiler::Mode::Strict : relaxed ? compiler::Mode::Relaxed : compiler::Mode::Auto;
  options.optimize = !noOptimize;

  std::string source;
  if (!readFile(file, source)) {
    std::fprintf(stderr, "%s: error: cannot read the file\n", file.c_str());
    return 1;
  }
  const compiler::CompiledShader shader = compiler::compileGlsl(source, options);
  std::fputs(compiler::format(shader.diagnostics).c_str(), stderr);
  if (!shader.ok()) return 1;
  if (reflect) printReflection(shader.reflection);
  if (spirvDis) std::fputs(compiler::disassembleSpirv(shader.spirv).c_str(), stdout);
  if (!reflect && !spirvDis)
    std::printf("%s: ok, %zu bytes of SPIR-V\n", file.c_str(), shader.spirv.size() * 4);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"lanevm: OpenGL ES shaders on the CPU, without a JIT"};
  app.require_subcommand(1);

  std::string file, stage;
  bool strict = false, relaxed = false, noOptimize = false, spirvDis = false, reflect = false;
  CLI::App* compile = app.add_subcommand("compile", "Compile a GLSL shader and report errors");
  compile->add_option("file", file, "GLSL source (.vert or .frag)")->required();
  compile->add_option("--stage", stage, "Shader stage, when the extension does not say")
      ->check(CLI::IsMember({"vert", "frag"}));
  auto* strictFlag = compile->add_flag("--strict", strict, "Enforce GLSL ES 1.00 Appendix A (default for #version 100)");
  compile->add_flag("--relaxed", relaxed, "Accept while/do-while and general loops and indexing")
      ->excludes(strictFlag);
  compile->add_flag("--no-optimize", noOptimize, "Keep glslang's SPIR-V unoptimised");
  compile->add_flag("--spirv-dis", spirvDis, "Print the SPIR-V assembly");
  compile->add_flag("--reflect", reflect, "Print attributes, uniforms, samplers, varyings, built-ins");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (*compile) return runCompile(file, stage, strict, relaxed, noOptimize, spirvDis, reflect);
  return 2;
}
