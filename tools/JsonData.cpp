#include "tools/JsonData.h"

#include "tools/JsonValues.h"

#include <algorithm>
#include <cstring>

#include <nlohmann/json.hpp>

namespace lanevm::tools {

using nlohmann::json;

namespace {

// The scalar kind and the shape of a GL type number.
struct Shape {
  char kind;  // 'f' float, 'i' int, 'u' uint, 'b' bool
  uint32_t columns, rows;
  uint32_t components() const { return columns * rows; }
};
Shape shapeOf(lvm_type t) {
  switch (t) {
    case LVM_FLOAT: return {'f', 1, 1};
    case LVM_FLOAT_VEC2: return {'f', 1, 2};
    case LVM_FLOAT_VEC3: return {'f', 1, 3};
    case LVM_FLOAT_VEC4: return {'f', 1, 4};
    case LVM_INT: return {'i', 1, 1};
    case LVM_INT_VEC2: return {'i', 1, 2};
    case LVM_INT_VEC3: return {'i', 1, 3};
    case LVM_INT_VEC4: return {'i', 1, 4};
    case LVM_UNSIGNED_INT: return {'u', 1, 1};
    case LVM_UNSIGNED_INT_VEC2: return {'u', 1, 2};
    case LVM_UNSIGNED_INT_VEC3: return {'u', 1, 3};
    case LVM_UNSIGNED_INT_VEC4: return {'u', 1, 4};
    case LVM_BOOL: return {'b', 1, 1};
    case LVM_BOOL_VEC2: return {'b', 1, 2};
    case LVM_BOOL_VEC3: return {'b', 1, 3};
    case LVM_BOOL_VEC4: return {'b', 1, 4};
    case LVM_FLOAT_MAT2: return {'f', 2, 2};
    case LVM_FLOAT_MAT3: return {'f', 3, 3};
    case LVM_FLOAT_MAT4: return {'f', 4, 4};
    case LVM_FLOAT_MAT2x3: return {'f', 2, 3};
    case LVM_FLOAT_MAT3x2: return {'f', 3, 2};
    case LVM_FLOAT_MAT2x4: return {'f', 2, 4};
    case LVM_FLOAT_MAT4x2: return {'f', 4, 2};
    case LVM_FLOAT_MAT3x4: return {'f', 3, 4};
    case LVM_FLOAT_MAT4x3: return {'f', 4, 3};
    default: return {'i', 1, 1};
  }
}

std::string namesOf(const std::vector<lvm_variable_info>& list) {
  std::string names;
  for (const auto& v : list) names += (names.empty() ? "" : ", ") + std::string(v.name);
  return names.empty() ? "none" : names;
}

// Why a name with no location is not an inactive variable: a struct to be
// set member by member, or no such variable at all.
std::string unknownName(const std::string& kind, const std::string& name, const std::vector<lvm_variable_info>& list) {
  std::string members;
  for (const auto& v : list)
    if (std::string(v.name).rfind(name + ".", 0) == 0 || std::string(v.name).rfind(name + "[", 0) == 0)
      members += (members.empty() ? "" : ", ") + std::string(v.name);
  if (!members.empty()) return "'" + name + "' is a struct or an array of structs: set its members (" + members + ")";
  return "no " + kind + " named '" + name + "' (" + kind + "s: " + namesOf(list) + ")";
}

}  // namespace

bool RunData::read(const std::string& text, const Program& program, State& state, lvm_stage stage, size_t maxCount,
                   std::string& error, bool ignoreUnknown) {
  const json data = json::parse(text, nullptr, false);
  if (data.is_discarded() || !data.is_object()) {
    error = "the data is not a JSON object";
    return false;
  }
  for (auto it = data.begin(); it != data.end(); ++it)
    if (it.key() != "count" && it.key() != "attributes" && it.key() != "inputs" && it.key() != "uniforms") {
      error = "unknown key '" + it.key() + "' (expected count, attributes, uniforms)";
      return false;
    }
  if (!data.contains("count") || !data["count"].is_number_integer() || data["count"].get<int64_t>() < 0) {
    error = "'count' must be a whole number of vertices, 0 or more";
    return false;
  }
  if (data["count"].get<uint64_t>() > maxCount) {
    error = "'count' is " + std::to_string(data["count"].get<uint64_t>()) + ", more than the " +
            std::to_string(maxCount) + " this command runs";
    return false;
  }
  count_ = data["count"].get<size_t>();
  const auto inputs = program.inputs(stage);
  try {
    for (const char* key : {"attributes", "inputs"}) {
      if (!data.contains(key)) continue;
      const json& list = data[key];
      if (!list.is_object()) {
        error = std::string("'") + key + "' must be an object";
        return false;
      }
      for (auto it = list.begin(); it != list.end(); ++it) {
        const std::string where = std::string(key) + "." + it.key();
        const int32_t index = program.inputLocation(stage, it.key().c_str());
        if (index < 0) {
          if (ignoreUnknown || program.declaresInput(stage, it.key().c_str())) continue;  // inactive
          error = "no input named '" + it.key() + "' (inputs: " + namesOf(inputs) + ")";
          return false;
        }
        const lvm_variable_info& info = inputs[size_t(index)];
        const Shape shape = shapeOf(info.type);
        if (!it->is_array()) {
          error = where + ": expected one list per vertex";
          return false;
        }
        if (it->size() != count_) {
          error = "input '" + it.key() + "' has " + std::to_string(it->size()) + " values for " +
                  std::to_string(count_) + " vertices";
          return false;
        }
        // A vector may be given fewer components, as glVertexAttribPointer
        // allows; the rest come from (0, 0, 0, 1). A matrix is given whole.
        const bool partial = shape.columns == 1;
        const uint32_t size = shape.components();
        std::vector<uint32_t>& buffer = buffers_.emplace_back(count_ * size);
        for (size_t v = 0; v < count_; ++v) {
          std::vector<double> n;
          if (!readNumbers((*it)[v], n, where + "[" + std::to_string(v) + "]", error)) return false;
          if (n.size() > size || n.empty() || (!partial && n.size() != size)) {
            error = "input '" + it.key() + "': vertex " + std::to_string(v) + " has " + std::to_string(n.size()) +
                    " numbers, expected " + (partial ? "1 to " : "") + std::to_string(size);
            return false;
          }
          for (uint32_t c = 0; c < size; ++c) {
            const double value = c < n.size() ? n[c] : c == 3 ? 1.0 : 0.0;
            std::string why;
            if (!componentWord(value, shape.kind == 'b' ? 'f' : shape.kind, buffer[v * size + c], why)) {
              error = "input '" + it.key() + "' vertex " + std::to_string(v) + ": " + why;
              return false;
            }
          }
        }
        const lvm_component_type type = shape.kind == 'f' || shape.kind == 'b' ? LVM_COMPONENT_FLOAT
                                        : shape.kind == 'u'                    ? LVM_COMPONENT_UNSIGNED_INT
                                                                               : LVM_COMPONENT_INT;
        check(lvm_input_pointer(state.get(), stage, uint32_t(index), int32_t(shape.rows), type, 0, 0, buffer.data(),
                                buffer.size() * 4, 0));
      }
    }
    if (data.contains("uniforms")) {
      const json& list = data["uniforms"];
      if (!list.is_object()) {
        error = "'uniforms' must be an object";
        return false;
      }
      const auto uniforms = program.uniforms();
      for (auto it = list.begin(); it != list.end(); ++it) {
        std::vector<double> values;
        if (!readNumbers(*it, values, "uniforms." + it.key(), error)) return false;
        const int32_t location = program.uniformLocation(it.key().c_str());
        if (location < 0) {
          const std::string why = unknownName("uniform", it.key(), uniforms);
          const bool structRoot = why.rfind("no ", 0) != 0;
          if (!structRoot && (ignoreUnknown || program.declaresUniform(it.key().c_str()))) continue;  // inactive
          error = why;
          return false;
        }
        check(lvm_uniform_numbers(state.get(), location, values.size(), values.data()));
      }
    }
  } catch (const Error& e) {
    error = e.what();
    return false;
  }
  return true;
}

bool runAndWrite(const Program& program, State& state, lvm_stage stage, size_t count, std::string& out,
                 std::string& error) {
  const auto outputs = program.outputs(stage);
  std::vector<std::vector<uint32_t>> buffers;
  std::vector<uint8_t> discarded(count);
  try {
    for (size_t o = 0; o < outputs.size(); ++o) {
      const uint32_t words = shapeOf(outputs[o].type).components() * (outputs[o].array_size ? outputs[o].array_size : 1);
      buffers.emplace_back(count * words);
      check(lvm_output_buffer(state.get(), stage, uint32_t(o), buffers.back().data(), 0, buffers.back().size() * 4));
    }
    if (stage == LVM_STAGE_FRAGMENT) state.discards(discarded.data(), discarded.size());
    state.draw(stage, 0, count);
  } catch (const Error& e) {
    error = e.what();
    return false;
  } catch (const std::bad_alloc&) {
    error = "out of memory for a draw of " + std::to_string(count) + " invocations";
    return false;
  }
  std::vector<OutputColumn> columns;
  for (size_t o = 0; o < outputs.size(); ++o) {
    const Shape shape = shapeOf(outputs[o].type);
    const uint32_t elements = outputs[o].array_size ? outputs[o].array_size : 1;
    for (uint32_t e = 0; e < elements; ++e)
      columns.push_back({outputs[o].array_size ? std::string(outputs[o].name) + "[" + std::to_string(e) + "]"
                                               : std::string(outputs[o].name),
                         shape.kind, shape.components(), buffers[o].data(), size_t(e) * shape.components(),
                         size_t(elements) * shape.components()});
  }
  out = outputsText(count, columns, stage == LVM_STAGE_FRAGMENT ? discarded.data() : nullptr);
  return true;
}

}  // namespace lanevm::tools
