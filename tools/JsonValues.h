// The JSON numbers both runners read and write (`lanevm run` on the public
// API, `lanevm-run-lvm` on the VM alone), so that they accept and print the
// same files: a value is a number or a list of numbers (booleans count as
// 0 and 1), and a float prints so that it reads back to the same float32,
// NaN and the infinities as the strings "nan", "inf" and "-inf".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace lanevm::tools {

// False, with `where` in the error, unless `j` is a number or a list of numbers.
bool readNumbers(const nlohmann::json& j, std::vector<double>& out, const std::string& where, std::string& error);

// One component's word as JSON: kind 'f' float, 'i' int, 'u' uint, 'b' bool.
std::string componentText(uint32_t bits, char kind);

// A word from a number given for a component of `kind`; false with a reason
// when an int or uint is not whole or out of range. A bool becomes the VM's
// bool: 0 or all ones.
bool componentWord(double value, char kind, uint32_t& word, std::string& why);

// One output variable's column (one element of an array): invocation i's
// `components` words start at words[first + i * stride]. (An index, not a
// pointer: a draw of 0 invocations has no buffer to point into.)
struct OutputColumn {
  std::string name;  // "v_color", "gl_FragData[1]"
  char kind;         // as componentText's
  uint32_t components;
  const uint32_t* words;
  size_t first, stride;
};

// {"count": N, "outputs": {NAME: [...], ...}}, a component list per
// invocation (a bare number for a scalar), and for a fragment stage
// ("discarded" not null) "discarded": [true, false, ...].
std::string outputsText(size_t count, const std::vector<OutputColumn>& columns, const uint8_t* discarded);

}  // namespace lanevm::tools
