#include "runtime/ShaderData.h"

#include <bit>
#include <cmath>

namespace lanevm::runtime {

namespace {

std::string typeText(const vm::Binding& b) {
  return glslName(b.type) + (b.arraySize ? "[" + std::to_string(b.arraySize) + "]" : "");
}

std::string namesOf(const std::vector<vm::Binding>& list) {
  std::string names;
  for (const auto& b : list) names += (names.empty() ? "" : ", ") + b.name;
  return names.empty() ? "none" : names;
}

// Finds `name` as a whole binding or as "array[k]"; sets the element range.
const vm::Binding* find(const std::vector<vm::Binding>& list, const std::string& name, uint32_t& firstElement,
                        uint32_t& elements, std::string& error, const char* what) {
  for (const auto& b : list)
    if (b.name == name) {
      firstElement = 0, elements = b.arraySize ? b.arraySize : 1;
      return &b;
    }
  const size_t open = name.rfind('[');
  if (open != std::string::npos && name.back() == ']') {
    const std::string base = name.substr(0, open), digits = name.substr(open + 1, name.size() - open - 2);
    for (const auto& b : list)
      if (b.name == base && b.arraySize) {
        if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) break;
        const uint32_t k = uint32_t(std::stoul(digits));
        if (k >= b.arraySize) {
          error = std::string(what) + " '" + base + "' has " + std::to_string(b.arraySize) + " elements; [" +
                  digits + "] is out of range";
          return nullptr;
        }
        firstElement = k, elements = 1;
        return &b;
      }
  }
  std::string members;
  for (const auto& b : list)
    if (b.name.rfind(name + ".", 0) == 0 || b.name.rfind(name + "[", 0) == 0) members += (members.empty() ? "" : ", ") + b.name;
  error = members.empty() ? std::string("no ") + what + " named '" + name + "' (" + what + "s: " + namesOf(list) + ")"
                          : "'" + name + "' is a struct or an array of structs: set its members (" + members + ")";
  return nullptr;
}

// Declared in the source but optimised away: GL calls such a variable
// inactive and ignores data for it, so this is not an error.
bool inactive(const std::vector<Variable>& declared, const std::string& name) {
  std::string base = name;
  if (const size_t open = base.find('['); open != std::string::npos && base.back() == ']' &&
                                          base.find('.', open) == std::string::npos)
    base = base.substr(0, open);
  for (const auto& v : declared)
    if (v.name == name || v.name == base) return true;
  return false;
}

}  // namespace

bool toComponent(double v, ScalarKind kind, uint32_t& bits, std::string& error) {
  switch (kind) {
    case ScalarKind::Float: bits = std::bit_cast<uint32_t>(static_cast<float>(v)); return true;
    case ScalarKind::Bool: bits = v != 0.0 ? vm::kTrue : 0u; return true;
    case ScalarKind::Int:
      if (v != std::floor(v) || v < -2147483648.0 || v > 2147483647.0) {
        error = std::to_string(v) + " is not an int";
        return false;
      }
      bits = uint32_t(int32_t(v));
      return true;
    case ScalarKind::UInt:
      if (v != std::floor(v) || v < 0 || v > 4294967295.0) {
        error = std::to_string(v) + " is not a uint";
        return false;
      }
      bits = uint32_t(v);
      return true;
    case ScalarKind::Sampler: break;
  }
  error = "samplers take no values here";
  return false;
}

UniformValues::UniformValues(const vm::Program& p) : program_(p), words_(p.layout.uniforms, 0u) {
  for (const auto& b : p.uniforms)
    if (b.name == "gl_DepthRange.far" || b.name == "gl_DepthRange.diff") words_[b.first] = std::bit_cast<uint32_t>(1.0f);
}

bool UniformValues::set(const std::string& name, const Numbers& values, std::string& error) {
  uint32_t first = 0, elements = 0;
  const vm::Binding* b = find(program_.uniforms, name, first, elements, error, "uniform");
  if (!b) return inactive(program_.reflection.uniforms, name);
  const size_t expected = size_t(elements) * b->stride;
  if (values.size() != expected) {
    error = "uniform '" + name + "' is " + (elements > 1 || !b->arraySize ? "a " + typeText(*b) : "one " + glslName(b->type)) +
            ": expected " + std::to_string(expected) + " numbers, got " + std::to_string(values.size());
    return false;
  }
  std::vector<uint32_t> bits(values.size());
  for (size_t i = 0; i < values.size(); ++i)
    if (!toComponent(values[i], b->type.kind, bits[i], error)) {
      error = "uniform '" + name + "' number " + std::to_string(i) + ": " + error;
      return false;
    }
  std::copy(bits.begin(), bits.end(), words_.begin() + b->first + first * b->stride);
  return true;
}

VertexInputs::VertexInputs(const vm::Program& p, size_t count)
    : program_(p), count_(count), words_(count * p.layout.inputs, 0u) {
  const uint32_t one = std::bit_cast<uint32_t>(1.0f);
  for (size_t v = 0; v < count; ++v) {
    uint32_t* row = words_.data() + v * p.layout.inputs;
    for (const auto& b : p.inputs) {
      if (b.name == "gl_VertexID") row[b.first] = uint32_t(v);
      // Each column of a matrix input is a generic attribute of its own.
      if (b.type.kind == ScalarKind::Float && b.type.rows == 4)
        for (uint32_t e = 0; e < b.registers() / 4; ++e) row[b.first + e * 4 + 3] = one;
    }
  }
}

const vm::Binding* VertexInputs::lookup(const std::string& name, uint32_t& first, uint32_t& elements,
                                        std::string& error) const {
  if (const vm::Binding* b = find(program_.inputs, name, first, elements, error, "input")) return b;
  const auto& declared = program_.stage == Stage::Vertex ? program_.reflection.attributes : program_.reflection.varyingsIn;
  if (inactive(declared, name)) error.clear();
  return nullptr;
}

bool VertexInputs::set(const std::string& name, const std::vector<Numbers>& values, std::string& error) {
  uint32_t first = 0, elements = 0;
  const vm::Binding* b = lookup(name, first, elements, error);
  if (!b) return error.empty();
  if (values.size() != count_) {
    error = "input '" + name + "' has " + std::to_string(values.size()) + " values for " + std::to_string(count_) +
            " vertices";
    return false;
  }
  const uint32_t size = elements * b->stride;
  const bool partial = !b->type.isMatrix() && elements == 1;
  for (size_t v = 0; v < count_; ++v) {
    const Numbers& n = values[v];
    if (n.size() > size || n.empty() || (!partial && n.size() != size)) {
      error = "input '" + name + "' is a " + typeText(*b) + ": vertex " + std::to_string(v) + " has " +
              std::to_string(n.size()) + " numbers, expected " + (partial ? "1 to " : "") + std::to_string(size);
      return false;
    }
    uint32_t* row = words_.data() + v * program_.layout.inputs + b->first + first * b->stride;
    for (size_t c = 0; c < n.size(); ++c)
      if (!toComponent(n[c], b->type.kind, row[c], error)) {
        error = "input '" + name + "' vertex " + std::to_string(v) + ": " + error;
        return false;
      }
  }
  return true;
}

bool VertexInputs::setAttribute(const std::string& name, const AttributeFormat& format, const void* buffer,
                                size_t bufferBytes, std::string& error) {
  uint32_t first = 0, elements = 0;
  const vm::Binding* b = lookup(name, first, elements, error);
  if (!b) return error.empty();
  vm::Binding target = *b;
  target.first = uint16_t(b->first + first * b->stride);
  target.arraySize = elements > 1 ? elements : 0;
  return fetchAttribute(target, program_.layout.inputs, format, buffer, bufferBytes, count_, words_.data(), error);
}

std::vector<OutputColumn> readOutputs(const vm::Program& p, const std::vector<uint32_t>& words, size_t count) {
  std::vector<OutputColumn> columns;
  for (const auto& b : p.outputs) {
    const uint32_t elements = b.arraySize ? b.arraySize : 1;
    for (uint32_t e = 0; e < elements; ++e) {
      OutputColumn c{b.arraySize ? b.name + "[" + std::to_string(e) + "]" : b.name, b.type, {}};
      for (size_t v = 0; v < count; ++v) {
        const uint32_t* at = words.data() + v * p.layout.outputs + b.first + e * b.stride;
        c.values.emplace_back(at, at + b.stride);
      }
      columns.push_back(std::move(c));
    }
  }
  return columns;
}

}  // namespace lanevm::runtime
