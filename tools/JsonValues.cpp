#include "tools/JsonValues.h"

#include <bit>
#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

namespace lanevm::tools {

using nlohmann::json;

bool readNumbers(const json& j, std::vector<double>& out, const std::string& where, std::string& error) {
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

namespace {

std::string floatText(float f) {
  if (std::isnan(f)) return "\"nan\"";
  if (std::isinf(f)) return f > 0 ? "\"inf\"" : "\"-inf\"";
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, f);
  return std::string(buf, end);
}

}  // namespace

std::string componentText(uint32_t bits, char kind) {
  switch (kind) {
    case 'f': return floatText(std::bit_cast<float>(bits));
    case 'i': return std::to_string(int32_t(bits));
    case 'b': return bits ? "true" : "false";
    default: return std::to_string(bits);
  }
}

bool componentWord(double value, char kind, uint32_t& word, std::string& why) {
  if (kind == 'f') {
    word = std::bit_cast<uint32_t>(float(value));
    return true;
  }
  if (kind == 'b') {
    word = value != 0 ? ~0u : 0u;
    return true;
  }
  const bool whole = value == std::floor(value);
  if (!whole || (kind == 'u' ? value < 0 || value > 4294967295.0 : value < -2147483648.0 || value > 2147483647.0)) {
    why = std::to_string(value) + " is not " + (kind == 'u' ? "a uint" : "an int");
    return false;
  }
  word = kind == 'u' ? uint32_t(value) : uint32_t(int32_t(value));
  return true;
}

std::string outputsText(size_t count, const std::vector<OutputColumn>& columns, const uint8_t* discarded) {
  std::string out = "{\"count\": " + std::to_string(count) + ", \"outputs\": {";
  for (size_t k = 0; k < columns.size(); ++k) {
    const OutputColumn& column = columns[k];
    out += std::string(k ? ",\n" : "\n") + "  \"" + column.name + "\": [";
    for (size_t i = 0; i < count; ++i) {
      const uint32_t* words = column.words + column.first + i * column.stride;
      out += i ? ", " : "";
      if (column.components > 1) out += "[";
      for (uint32_t c = 0; c < column.components; ++c) out += (c ? ", " : "") + componentText(words[c], column.kind);
      if (column.components > 1) out += "]";
    }
    out += "]";
  }
  out += "\n}";
  if (discarded) {
    out += ", \"discarded\": [";
    for (size_t i = 0; i < count; ++i) out += std::string(i ? ", " : "") + (discarded[i] ? "true" : "false");
    out += "]";
  }
  return out + "}\n";
}

}  // namespace lanevm::tools
