// `lanevm run`'s files: DATA.json in (count, attributes, uniforms), the
// outputs out. Every mistake in the input is an error naming the key.
#pragma once

#include <string>

#include "runtime/ShaderData.h"

namespace lanevm::tools {


// Parses `text` and applies it to `uniforms` and the inputs it creates.
bool readRunData(const std::string& text, const vm::Program& program, size_t maxCount, size_t& count,
                 runtime::UniformValues& uniforms, std::vector<uint32_t>& inputWords, std::string& error);

// {"count": N, "outputs": {...}} with floats written so that they read back
// to the same float32 (NaN and infinities as the strings "nan", "inf", "-inf").
std::string writeRunOutput(const vm::Program& program, const std::vector<uint32_t>& outputWords,
                           const std::vector<uint8_t>& killed, size_t count);

}  // namespace lanevm::tools
