// The data a program runs on, set by GL name: uniform values, per-vertex
// inputs, and the outputs read back. Every setter checks the name, the type
// and the shape against the program's interface tables and says what is
// wrong, so no value lands outside the register region it belongs to.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vm/Interpreter.h"
#include "vm/Program.h"
#include "runtime/VertexFetch.h"

namespace lanevm::runtime {

// Numbers as they arrive from JSON or a C caller. Floats are rounded to
// float32; ints and uints must be whole and in range; a bool is true when
// non-zero.
using Numbers = std::vector<double>;

class UniformValues {
 public:
  // All uniforms start at 0, except gl_DepthRange, which starts at (0, 1, 1).
  explicit UniformValues(const vm::Program& program);

  // `name` is a leaf ("light.position", "u_lights[2].color"), an array under
  // its bare name with every element in one flat list ("palette"), or one
  // element of an array ("palette[3]"). A uniform the source declares but
  // the optimiser removed is inactive: setting it does nothing, as in GL.
  bool set(const std::string& name, const Numbers& values, std::string& error);
  const std::vector<uint32_t>& words() const { return words_; }

 private:
  const vm::Program& program_;
  std::vector<uint32_t> words_;
};

class VertexInputs {
 public:
  // `count` invocations; every input starts at GL's current value (0, 0, 0, 1);
  // gl_VertexID counts from 0.
  VertexInputs(const vm::Program& program, size_t count);

  // One list per invocation. A vector input may be given fewer components,
  // as glVertexAttribPointer allows; the rest come from (0, 0, 0, 1).
  // Inactive inputs are accepted and ignored, as uniforms are.
  bool set(const std::string& name, const std::vector<Numbers>& perInvocation, std::string& error);
  // The same from a vertex buffer in any GL attribute format, as
  // glVertexAttribPointer points at one (runtime/VertexFetch.h).
  bool setAttribute(const std::string& name, const AttributeFormat& format, const void* buffer, size_t bufferBytes,
                    std::string& error);
  const std::vector<uint32_t>& words() const { return words_; }
  size_t count() const { return count_; }

 private:
  // The binding `name` refers to, or null: with `error` empty for an input
  // the source declares but the optimiser removed.
  const vm::Binding* lookup(const std::string& name, uint32_t& first, uint32_t& elements, std::string& error) const;

  const vm::Program& program_;
  size_t count_;
  std::vector<uint32_t> words_;
};

// One output, read back: an element of an output array is its own entry ("v_texcoord[1]").
struct OutputColumn {
  std::string name;
  BasicType type;
  std::vector<std::vector<uint32_t>> values;  // per invocation, the components' bits
};

std::vector<OutputColumn> readOutputs(const vm::Program& program, const std::vector<uint32_t>& outputWords,
                                      size_t count);

// Converts one number to a component of `kind`; false with a reason if it does not fit.
bool toComponent(double value, ScalarKind kind, uint32_t& bits, std::string& error);

}  // namespace lanevm::runtime
