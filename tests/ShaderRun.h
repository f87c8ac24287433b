// Running a shader in a test: compile it, set uniforms and inputs by GL
// name, run every invocation on the scalar reference, read outputs back.
// Any failure to set data is a test failure that names the data.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "TestUtil.h"
#include "runtime/ShaderData.h"
#include "vm/Interpreter.h"

namespace lanevm::test {

class ShaderRun {
 public:
  ShaderRun(const std::string& source, size_t count, Stage stage = Stage::Vertex,
            compiler::Mode mode = compiler::Mode::Auto, bool optimize = true)
      : count_(count) {
    compiler::CompiledShader shader = compile(source, stage, mode, {}, optimize);
    EXPECT_TRUE(compiles(shader));
    if (!shader.ok()) return;
    std::string error;
    program_ = vm::verify(*shader.program, error);
    EXPECT_TRUE(program_) << error;
    if (!program_) return;
    uniforms_.emplace(program_->program());
    inputs_.emplace(program_->program(), count);
  }

  bool ok() const { return program_.has_value(); }
  const vm::Program& program() const { return program_->program(); }

  void uniform(const std::string& name, const std::vector<double>& values) {
    std::string error;
    if (!ok()) return;
    EXPECT_TRUE(uniforms_->set(name, values, error)) << error;
  }
  void uniform(const std::string& name, const glm::mat4& m) { uniform(name, flat(&m[0][0], 16)); }
  void uniform(const std::string& name, const glm::mat3& m) { uniform(name, flat(&m[0][0], 9)); }
  void uniform(const std::string& name, const glm::vec4& v) { uniform(name, flat(&v[0], 4)); }
  void uniform(const std::string& name, const glm::vec3& v) { uniform(name, flat(&v[0], 3)); }
  void uniform(const std::string& name, float v) { uniform(name, std::vector<double>{v}); }
  void uniform(const std::string& name, bool v) { uniform(name, std::vector<double>{v ? 1.0 : 0.0}); }
  void uniform(const std::string& name, int v) { uniform(name, std::vector<double>{double(v)}); }

  void input(const std::string& name, const std::vector<std::vector<double>>& perInvocation) {
    std::string error;
    if (!ok()) return;
    EXPECT_TRUE(inputs_->set(name, perInvocation, error)) << error;
  }
  template <class V> void input(const std::string& name, const std::vector<V>& values) {
    std::vector<std::vector<double>> rows;
    for (const V& v : values) rows.push_back(flat(&v[0], V::length()));
    input(name, rows);
  }

  // Runs; false (and a test failure) if the interpreter reports an error.
  bool run(uint64_t maxLoopIterations = vm::ExecutionLimits{}.maxLoopIterations,
           const std::vector<const vm::Texture*>& textures = {}) {
    if (!ok()) return false;
    const vm::Program& p = program();
    outputs_.assign(count_ * p.layout.outputs, 0u);
    killed_.assign(count_, 0);
    vm::DrawState draw;
    draw.uniforms = uniforms_->words().data();
    draw.textures = textures.data();
    draw.textureCount = textures.size();
    draw.limits.maxLoopIterations = maxLoopIterations;
    result_ = vm::runScalar(*program_, draw, inputs_->words().data(), outputs_.data(), killed_.data(), count_);
    return result_.ok;
  }
  const vm::ExecResult& result() const { return result_; }
  bool killed(size_t invocation) const { return killed_[invocation] != 0; }

  // Component c of output `name` (an element of an array: "v_texcoord[1]"... give arrayElement).
  uint32_t bits(const std::string& name, size_t invocation, uint32_t component, uint32_t element = 0) const {
    const vm::Binding* b = program().findOutput(name);
    EXPECT_NE(b, nullptr) << "no output " << name;
    if (!b) return 0;
    return outputs_[invocation * program().layout.outputs + b->first + element * b->stride + component];
  }
  float f(const std::string& name, size_t invocation, uint32_t component = 0, uint32_t element = 0) const {
    return std::bit_cast<float>(bits(name, invocation, component, element));
  }
  int32_t i(const std::string& name, size_t invocation, uint32_t component = 0) const {
    return int32_t(bits(name, invocation, component));
  }
  glm::vec4 vec4(const std::string& name, size_t invocation, uint32_t element = 0) const {
    return {f(name, invocation, 0, element), f(name, invocation, 1, element), f(name, invocation, 2, element),
            f(name, invocation, 3, element)};
  }
  glm::vec3 vec3(const std::string& name, size_t invocation) const {
    return {f(name, invocation, 0), f(name, invocation, 1), f(name, invocation, 2)};
  }

 private:
  static std::vector<double> flat(const float* p, size_t n) { return std::vector<double>(p, p + n); }

  size_t count_;
  std::optional<vm::VerifiedProgram> program_;
  std::optional<runtime::UniformValues> uniforms_;
  std::optional<runtime::VertexInputs> inputs_;
  std::vector<uint32_t> outputs_;
  std::vector<uint8_t> killed_;
  vm::ExecResult result_;
};

}  // namespace lanevm::test
