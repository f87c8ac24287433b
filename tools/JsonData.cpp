#include "tools/JsonData.h"

#include <bit>
#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

namespace lanevm::tools {

using nlohmann::json;

namespace {

bool numbers(const json& j, runtime::Numbers& out, const std::string& where, std::string& error) {
  if (j.is_number() || j.is_boolean()) {
    out = {j.is_boolean() ? double(j.get<bool>()) : j.get<double>()};
    return true;
  }
  if (!j.is_array()) {
    error = where + ": expected a number or a list of numbers";
    return false;
  }
  out.clear();
  for (const auto& e : j) {
    if (!e.is_number() && !e.is_boolean()) {
      error = where + ": expected numbers, found " + std::string(e.type_name());
      return false;
    }
    out.push_back(e.is_boolean() ? double(e.get<bool>()) : e.get<double>());
  }
  return true;
}

std::string floatText(float f) {
  if (std::isnan(f)) return "\"nan\"";
  if (std::isinf(f)) return f > 0 ? "\"inf\"" : "\"-inf\"";
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, f);
  return std::string(buf, end);
}

std::string componentText(uint32_t bits, ScalarKind kind) {
  switch (kind) {
    case ScalarKind::Float: return floatText(std::bit_cast<float>(bits));
    case ScalarKind::Int: return std::to_string(int32_t(bits));
    case ScalarKind::Bool: return bits ? "true" : "false";
    default: return std::to_string(bits);
  }
}

}  // namespace

bool readRunData(const std::string& text, const vm::Program& program, size_t maxCount, size_t& count,
                 runtime::UniformValues& uniforms, std::vector<uint32_t>& inputWords, std::string& error) {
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
  count = data["count"].get<size_t>();
  runtime::VertexInputs inputs(program, count);
  for (const char* key : {"attributes", "inputs"}) {
    if (!data.contains(key)) continue;
    const json& list = data[key];
    if (!list.is_object()) return error = std::string("'") + key + "' must be an object", false;
    for (auto it = list.begin(); it != list.end(); ++it) {
      const std::string where = std::string(key) + "." + it.key();
      if (!it->is_array()) return error = where + ": expected one list per vertex", false;
      std::vector<runtime::Numbers> perVertex;
      for (size_t v = 0; v < it->size(); ++v) {
        perVertex.emplace_back();
        if (!numbers((*it)[v], perVertex.back(), where + "[" + std::to_string(v) + "]", error)) return false;
      }
      if (!inputs.set(it.key(), perVertex, error)) return false;
    }
  }
  if (data.contains("uniforms")) {
    const json& list = data["uniforms"];
    if (!list.is_object()) return error = "'uniforms' must be an object", false;
    for (auto it = list.begin(); it != list.end(); ++it) {
      runtime::Numbers values;
      if (!numbers(*it, values, "uniforms." + it.key(), error) || !uniforms.set(it.key(), values, error)) return false;
    }
  }
  inputWords = inputs.words();
  return true;
}

std::string writeRunOutput(const vm::Program& program, const std::vector<uint32_t>& outputWords,
                           const std::vector<uint8_t>& killed, size_t count) {
  std::string out = "{\"count\": " + std::to_string(count) + ", \"outputs\": {";
  bool firstColumn = true;
  for (const auto& column : runtime::readOutputs(program, outputWords, count)) {
    out += std::string(firstColumn ? "\n" : ",\n") + "  \"" + column.name + "\": [";
    firstColumn = false;
    for (size_t v = 0; v < column.values.size(); ++v) {
      const auto& comps = column.values[v];
      out += v ? ", " : "";
      if (comps.size() > 1) out += "[";
      for (size_t c = 0; c < comps.size(); ++c) out += (c ? ", " : "") + componentText(comps[c], column.type.kind);
      if (comps.size() > 1) out += "]";
    }
    out += "]";
  }
  out += "\n}";
  if (program.stage == Stage::Fragment) {
    out += ", \"discarded\": [";
    for (size_t v = 0; v < count; ++v) out += std::string(v ? ", " : "") + (killed[v] ? "true" : "false");
    out += "]";
  }
  return out + "}\n";
}

}  // namespace lanevm::tools
