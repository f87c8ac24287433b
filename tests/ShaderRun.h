// Running a shader in a test, through the public API as an embedder would:
// compile it, set uniforms and inputs by GL name, draw every invocation on
// the scalar reference, read outputs back. Any failure to set data is a
// test failure that names the data; a name the shader declares but the
// optimiser removed is accepted, as GL accepts it.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "TestUtil.h"
#include "lanevm/lanevm.hpp"

namespace lanevm::test {

class ShaderRun {
 public:
  ShaderRun(const std::string& source, size_t count, Stage stage = Stage::Vertex,
            compiler::Mode mode = compiler::Mode::Auto, bool optimize = true)
      : count_(count), stage_(stage == Stage::Vertex ? LVM_STAGE_VERTEX : LVM_STAGE_FRAGMENT) {
    const lvm_mode m = mode == compiler::Mode::Strict ? LVM_MODE_STRICT
                       : mode == compiler::Mode::Relaxed ? LVM_MODE_RELAXED
                                                         : LVM_MODE_AUTO;
    try {
      const Shader shader = Shader::glsl(source, "test.glsl");
      program_.emplace(context_, stage_ == LVM_STAGE_VERTEX ? shader : Shader(),
                       stage_ == LVM_STAGE_FRAGMENT ? shader : Shader(), m, optimize ? 0 : LVM_PROGRAM_NO_OPTIMIZE);
      state_.emplace(*program_);
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
    }
  }
  ShaderRun(ShaderRun&&) = default;

  bool ok() const { return state_.has_value(); }
  const Program& program() const { return *program_; }

  void uniform(const std::string& name, const std::vector<double>& values) {
    if (!ok()) return;
    if (program_->uniformLocation(name.c_str()) < 0) {
      EXPECT_TRUE(lvm_declares_uniform(program_->get(), name.c_str())) << "no uniform named " << name;
      return;
    }
    try {
      state_->set(name.c_str(), values.data(), values.size());
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
    }
  }
  void uniform(const std::string& name, const glm::mat4& m) { uniform(name, flat(&m[0][0], 16)); }
  void uniform(const std::string& name, const glm::mat3& m) { uniform(name, flat(&m[0][0], 9)); }
  void uniform(const std::string& name, const glm::vec4& v) { uniform(name, flat(&v[0], 4)); }
  void uniform(const std::string& name, const glm::vec3& v) { uniform(name, flat(&v[0], 3)); }
  void uniform(const std::string& name, float v) { uniform(name, std::vector<double>{v}); }
  void uniform(const std::string& name, bool v) { uniform(name, std::vector<double>{v ? 1.0 : 0.0}); }
  void uniform(const std::string& name, int v) { uniform(name, std::vector<double>{double(v)}); }

  // One list of numbers per invocation, as many components as the input has
  // a column or fewer (the rest from (0, 0, 0, 1)); a matrix whole.
  void input(const std::string& name, const std::vector<std::vector<double>>& perInvocation) {
    if (!ok()) return;
    const int32_t index = program_->inputLocation(stage_, name.c_str());
    if (index < 0) {
      EXPECT_TRUE(lvm_declares_input(program_->get(), stage_, name.c_str())) << "no input named " << name;
      return;
    }
    EXPECT_EQ(perInvocation.size(), count_) << "input " << name;
    const lvm_variable_info info = program_->inputs(stage_)[size_t(index)];
    const std::string type = lvm_type_name(info.type);
    const bool integer = type[0] == 'i' || type[0] == 'u';
    size_t given = 0;
    for (const auto& v : perInvocation) given = std::max(given, v.size());
    std::vector<uint32_t>& buffer = buffers_.emplace_back(count_ * given);
    for (size_t i = 0; i < perInvocation.size() && i < count_; ++i)
      for (size_t c = 0; c < given; ++c) {
        const double value = c < perInvocation[i].size() ? perInvocation[i][c] : c == 3 ? 1.0 : 0.0;
        buffer[i * given + c] = integer ? uint32_t(int32_t(value)) : std::bit_cast<uint32_t>(float(value));
      }
    // A matrix input's columns: its rows' worth of components each.
    const size_t rows = type.rfind("mat", 0) == 0 ? size_t(type.back() - '0') : given;
    try {
      check(lvm_input_pointer(state_->get(), stage_, uint32_t(index), int32_t(rows),
                              integer ? (type[0] == 'u' ? LVM_COMPONENT_UNSIGNED_INT : LVM_COMPONENT_INT)
                                      : LVM_COMPONENT_FLOAT,
                              0, 0, buffer.data(), buffer.size() * 4, 0));
    } catch (const Error& e) {
      ADD_FAILURE() << "input " << name << ": " << e.what();
    }
  }
  template <class V> void input(const std::string& name, const std::vector<V>& values) {
    std::vector<std::vector<double>> rows;
    for (const V& v : values) rows.push_back(flat(&v[0], V::length()));
    input(name, rows);
  }

  // Runs; false (with the error in result()) if the draw fails. Texture k
  // is bound to unit k, and the k-th sampler uniform set to unit k.
  bool run(uint64_t maxLoopIterations = 1u << 20, const std::vector<const Texture*>& textures = {}) {
    if (!ok()) return false;
    try {
      context_.setLimit("maxLoopIterations", int64_t(maxLoopIterations));
      uint32_t unit = 0;
      for (const auto& u : program_->uniforms())
        if ((u.type == LVM_SAMPLER_2D || u.type == LVM_SAMPLER_CUBE) && unit < textures.size())
          check(lvm_uniform1i(state_->get(), u.location, int32_t(unit++)));
      for (size_t k = 0; k < textures.size(); ++k) state_->bindTexture(uint32_t(k), *textures[k]);
      const auto outputs = program_->outputs(stage_);
      outputs_.assign(outputs.size(), {});
      for (size_t o = 0; o < outputs.size(); ++o) {
        outputs_[o].resize(count_ * 64);  // more than any output's components
        check(lvm_output_buffer(state_->get(), stage_, uint32_t(o), outputs_[o].data(), 256, outputs_[o].size() * 4));
      }
      killed_.assign(count_, 0);
      if (stage_ == LVM_STAGE_FRAGMENT) state_->discards(killed_.data(), killed_.size());
      state_->draw(stage_, 0, count_);
    } catch (const Error& e) {
      error_ = e.what();
      return false;
    }
    return true;
  }
  // The draw's error: "vertex 1: ran more than 5000 loop iterations ...".
  const std::string& error() const { return error_; }
  bool killed(size_t invocation) const { return killed_[invocation] != 0; }

  // Component c of element `element` of output `name`.
  uint32_t bits(const std::string& name, size_t invocation, uint32_t component, uint32_t element = 0) const {
    const int32_t o = program_->outputLocation(stage_, name.c_str());
    EXPECT_GE(o, 0) << "no output " << name;
    if (o < 0) return 0;
    const uint32_t components = lvm_type_components(program_->outputs(stage_)[size_t(o)].type);
    return outputs_[size_t(o)][invocation * 64 + element * components + component];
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
  lvm_stage stage_;
  Context context_{1, "scalar"};
  std::optional<Program> program_;
  std::optional<State> state_;
  std::vector<std::vector<uint32_t>> buffers_;
  std::vector<std::vector<uint32_t>> outputs_;
  std::vector<uint8_t> killed_;
  std::string error_;
};

}  // namespace lanevm::test
