// Vertex fetch: one input from a user's buffer, in any of GL's attribute
// formats, into a program's input registers. The description is
// glVertexAttribPointer's (component type, size, normalized, stride) plus
// the buffer's length, so that a draw never reads past the end of a buffer:
// a draw checks every input first (checkFormat, fitsBuffer), then fetches.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "vm/StageCode.h"

namespace lanevm::runtime {

enum class ComponentType : uint8_t { Float32, Float16, Int8, UInt8, Int16, UInt16, Int32, UInt32, Fixed };

struct AttributeFormat {
  ComponentType type = ComponentType::Float32;
  int components = 4;        // 1 to 4; the rest of a vector input come from (0, 0, 0, 1)
  bool normalized = false;   // integers to [0, 1] or [-1, 1], as GL's normalized flag
  size_t stride = 0;         // bytes from one vertex to the next; 0: tightly packed
  size_t offset = 0;         // bytes from the buffer's start to vertex 0
};

size_t componentBytes(ComponentType type);
// "float32x3", "unorm8x4", "snorm16x2", "int32x1", "fixedx2": how the benchmark and errors name a format.
std::string formatName(const AttributeFormat& format);

// Whether `format` can feed `binding`: "" if so, else why not. A float
// input takes any format: integers convert, normalized ones by GL ES 3.0's
// rules (c / (2^b - 1), and max(c / (2^(b-1) - 1), -1) when signed), 16.16
// fixed as c / 65536. An int or uint input takes integer types only, not
// normalized, as glVertexAttribIPointer. A bool input (gl_FrontFacing)
// takes any type: true where the value is not zero.
std::string checkFormat(const vm::Binding& binding, const AttributeFormat& format);

// Bytes one vertex of the input reads, and the stride between vertices.
size_t vertexBytes(const vm::Binding& binding, const AttributeFormat& format);
size_t vertexStride(const vm::Binding& binding, const AttributeFormat& format);

// Whether vertices 0 to `lastVertex` all lie inside a buffer of `bufferBytes`
// (checked without overflow).
bool fitsBuffer(const vm::Binding& binding, const AttributeFormat& format, size_t bufferBytes, size_t lastVertex);

// Writes `binding` (an input of a program whose invocations take
// `wordsPerInvocation` input words) for `count` invocations into
// `inputWords`: invocation i reads vertex ids[i], or first + i when `ids` is
// null. A matrix input takes all its columns, one after another in each
// vertex. The format and the buffer must have been checked.
void fetchVertices(const vm::Binding& binding, uint32_t wordsPerInvocation, const AttributeFormat& format,
                   const void* buffer, const uint32_t* ids, size_t first, size_t count, uint32_t* inputWords);

// All of the above for vertices 0 to count - 1: false, with the reason, for
// a format that does not fit the input or a buffer too short; nothing is
// written then.
bool fetchAttribute(const vm::Binding& binding, uint32_t wordsPerInvocation, const AttributeFormat& format,
                    const void* buffer, size_t bufferBytes, size_t count, uint32_t* inputWords, std::string& error);

}  // namespace lanevm::runtime
