// Helpers shared by the compiler tests: compile a snippet, find a diagnostic.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "compiler/Compiler.h"

namespace lanevm::test {

inline compiler::CompiledShader compile(const std::string& source, Stage stage = Stage::Vertex,
                                        compiler::Mode mode = compiler::Mode::Auto,
                                        const compiler::Limits& limits = {}, bool optimize = true) {
  compiler::CompileOptions options;
  options.optimize = optimize;
  options.stage = stage;
  options.mode = mode;
  options.fileName = "test.glsl";
  options.limits = limits;
  return compiler::compileGlsl(source, options);
}

// The seed's shaders, samples/shaders/ (the vertex shaders of its chapter
// and a fragment shader to pair them with).
inline constexpr const char* kSeedShaders[] = {
    "transform.vert", "directional_light.vert",    "spot_light.vert",     "cube_map_texgen.vert", "skinning.vert",
    "texture_enable.vert", "texture_enable_const.vert", "fixed_function.vert", "color.frag"};

inline std::string readSample(const std::string& name) {
  std::ifstream in(std::string(LANEVM_SOURCE_DIR) + "/samples/shaders/" + name);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The shader failed with an error at line:column whose message contains `text`.
inline ::testing::AssertionResult failsAt(const compiler::CompiledShader& shader, int line, int column,
                                          const std::string& text) {
  if (shader.ok()) return ::testing::AssertionFailure() << "compiled, expected an error";
  for (const auto& d : shader.diagnostics)
    if (d.line == line && d.column == column && d.message.find(text) != std::string::npos)
      return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "no error at " << line << ":" << column << " containing '"
                                       << text << "'; got:\n" << compiler::format(shader.diagnostics);
}

inline ::testing::AssertionResult compiles(const compiler::CompiledShader& shader) {
  if (shader.ok()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << compiler::format(shader.diagnostics);
}

}  // namespace lanevm::test
