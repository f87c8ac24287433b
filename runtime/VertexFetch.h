// Vertex fetch: one attribute from a user's vertex buffer, in any of GL's
// attribute formats, into a program's input registers. The description is
// glVertexAttribPointer's (component type, size, normalized, stride) plus
// the buffer's length, so that a draw never reads past the end of a buffer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "vm/Program.h"

namespace lanevm::runtime {

enum class ComponentType : uint8_t { Float32, Float16, Int8, UInt8, Int16, UInt16, Int32, UInt32 };

struct AttributeFormat {
  ComponentType type = ComponentType::Float32;
  int components = 4;        // 1 to 4; the rest of a vector input come from (0, 0, 0, 1)
  bool normalized = false;   // integers to [0, 1] or [-1, 1], as GL's normalized flag
  size_t stride = 0;         // bytes from one vertex to the next; 0: tightly packed
  size_t offset = 0;         // bytes from the buffer's start to vertex 0
};

size_t componentBytes(ComponentType type);
// "float32", "unorm8", "snorm16", "int32"…: how the benchmark and errors name a format.
std::string formatName(const AttributeFormat& format);

// Writes `binding` (an input of a program whose invocations take
// `wordsPerInvocation` input words) for `count` invocations into
// `inputWords`. A float input takes any format: integers convert, normalized
// ones by GL ES 3.0's rules (c / (2^b - 1), and max(c / (2^(b-1) - 1), -1)
// when signed). An int or uint input takes integer types only, not
// normalized, as glVertexAttribIPointer. A matrix input takes all its
// columns, one after another in each vertex. False, with the reason, for a
// format that does not fit the input or a buffer of `bufferBytes` too short
// for `count` vertices; nothing is written then.
bool fetchAttribute(const vm::Binding& binding, uint32_t wordsPerInvocation, const AttributeFormat& format,
                    const void* buffer, size_t bufferBytes, size_t count, uint32_t* inputWords, std::string& error);

}  // namespace lanevm::runtime
