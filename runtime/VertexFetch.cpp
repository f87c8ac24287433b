#include "runtime/VertexFetch.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <type_traits>

#include "vm/LaneOps.h"

namespace lanevm::runtime {

namespace {

template <typename T>
T load(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof v);  // vertex buffers need not be aligned
  return v;
}

// One component to the input word, for each component type: a template per
// type so that the per-vertex loop holds no switch.
// One component as a float or integer input word.
template <ComponentType kType>
uint32_t number(const unsigned char* p, bool normalized, ScalarKind kind) {
  if constexpr (kType == ComponentType::Float32) {
    return load<uint32_t>(p);
  } else if constexpr (kType == ComponentType::Float16) {
    return vm::lanes::h2f(load<uint16_t>(p));
  } else if constexpr (kType == ComponentType::Fixed) {
    // 16.16: exact in double, then one rounding to float.
    return std::bit_cast<uint32_t>(float(double(load<int32_t>(p)) / 65536.0));
  } else {
    using T = std::conditional_t<kType == ComponentType::Int8, int8_t,
              std::conditional_t<kType == ComponentType::UInt8, uint8_t,
              std::conditional_t<kType == ComponentType::Int16, int16_t,
              std::conditional_t<kType == ComponentType::UInt16, uint16_t,
              std::conditional_t<kType == ComponentType::Int32, int32_t, uint32_t>>>>>;
    const T c = load<T>(p);
    if (kind != ScalarKind::Float) return uint32_t(c);  // int inputs keep their value (and uint their bits)
    if (!normalized) return std::bit_cast<uint32_t>(float(c));
    // One correctly rounded division: in float when c and 2^b - 1 are
    // exact in float (b <= 16), else in double, whose quotient is then rounded.
    using Wide = std::conditional_t<(sizeof(T) <= 2), float, double>;
    const Wide q = Wide(c) / Wide(std::numeric_limits<T>::max());
    return std::bit_cast<uint32_t>(float(std::max(q, Wide(-1))));
  }
}

// One component to the input word, for each component type: a template per
// type so that the per-vertex loop holds no switch. A bool is true where
// the value is not zero (of either sign).
template <ComponentType kType>
uint32_t convert(const unsigned char* p, bool normalized, ScalarKind kind) {
  constexpr bool isFloat = kType == ComponentType::Float32 || kType == ComponentType::Float16 || kType == ComponentType::Fixed;
  if (kind != ScalarKind::Bool) return number<kType>(p, normalized, kind);
  const uint32_t bits = number<kType>(p, false, isFloat ? ScalarKind::Float : ScalarKind::Int);
  return (isFloat ? bits & 0x7fffffffu : bits) ? vm::kTrue : 0u;
}

template <ComponentType kType>
void fetch(const vm::Binding& b, uint32_t wordsPerInvocation, const AttributeFormat& f, const unsigned char* base,
           size_t stride, const uint32_t* ids, size_t first, size_t count, uint32_t* words) {
  const size_t bytes = componentBytes(kType);
  const uint32_t columns = b.type.columns * (b.arraySize ? b.arraySize : 1);
  const int kept = std::min(f.components, int(b.type.rows));
  for (size_t v = 0; v < count; ++v) {
    const unsigned char* vertex = base + (ids ? ids[v] : first + v) * stride;
    uint32_t* row = words + v * wordsPerInvocation + b.first;
    for (uint32_t c = 0; c < columns; ++c)
      for (int k = 0; k < kept; ++k)
        row[c * b.type.rows + k] = convert<kType>(vertex + (c * f.components + k) * bytes, f.normalized, b.type.kind);
  }
}

}  // namespace

size_t componentBytes(ComponentType type) {
  switch (type) {
    case ComponentType::Int8: case ComponentType::UInt8: return 1;
    case ComponentType::Float16: case ComponentType::Int16: case ComponentType::UInt16: return 2;
    case ComponentType::Float32: case ComponentType::Int32: case ComponentType::UInt32: case ComponentType::Fixed:
      return 4;
  }
  return 4;
}

std::string formatName(const AttributeFormat& f) {
  static const char* const kNames[] = {"float32", "float16", "int8", "uint8", "int16", "uint16", "int32", "uint32",
                                       "fixed"};
  std::string name = kNames[size_t(f.type)];
  if (f.normalized && f.type != ComponentType::Float32 && f.type != ComponentType::Float16 && f.type != ComponentType::Fixed)
    name = (name[0] == 'u' ? "unorm" : "snorm") + name.substr(name[0] == 'u' ? 4 : 3);
  return name + "x" + std::to_string(f.components);
}

std::string checkFormat(const vm::Binding& b, const AttributeFormat& f) {
  const bool isFloat = f.type == ComponentType::Float32 || f.type == ComponentType::Float16 || f.type == ComponentType::Fixed;
  // As glVertexAttribPointer: 1 to 4 for any input, components past the
  // input's dropped and missing ones from (0, 0, 0, 1).
  if (f.components < 1 || f.components > 4)
    return "input '" + b.name + "': a vertex format has 1 to 4 components a column, not " + std::to_string(f.components);
  if ((b.type.kind == ScalarKind::Int || b.type.kind == ScalarKind::UInt) && (isFloat || f.normalized))
    return "input '" + b.name + "' is an integer input: it takes integer formats only, not normalized (got " +
           formatName(f) + ")";
  if (b.type.kind == ScalarKind::Sampler) return "input '" + b.name + "' cannot be fed from a vertex buffer";
  return {};
}

size_t vertexBytes(const vm::Binding& b, const AttributeFormat& f) {
  return size_t(b.type.columns) * (b.arraySize ? b.arraySize : 1) * size_t(f.components) * componentBytes(f.type);
}

size_t vertexStride(const vm::Binding& b, const AttributeFormat& f) { return f.stride ? f.stride : vertexBytes(b, f); }

bool fitsBuffer(const vm::Binding& b, const AttributeFormat& f, size_t bufferBytes, size_t lastVertex) {
  // The last vertex ends at offset + lastVertex * stride + vertexBytes.
  const size_t bytes = vertexBytes(b, f), stride = vertexStride(b, f);
  return f.offset <= bufferBytes && bytes <= bufferBytes - f.offset &&
         lastVertex <= (bufferBytes - f.offset - bytes) / stride;
}

void fetchVertices(const vm::Binding& b, uint32_t wordsPerInvocation, const AttributeFormat& f, const void* buffer,
                   const uint32_t* ids, size_t first, size_t count, uint32_t* inputWords) {
  const auto* base = static_cast<const unsigned char*>(buffer) + f.offset;
  const size_t stride = vertexStride(b, f);
  switch (f.type) {
#define LANEVM_FETCH(T) \
  case ComponentType::T: fetch<ComponentType::T>(b, wordsPerInvocation, f, base, stride, ids, first, count, inputWords); break;
    LANEVM_FETCH(Float32) LANEVM_FETCH(Float16) LANEVM_FETCH(Int8) LANEVM_FETCH(UInt8)
    LANEVM_FETCH(Int16) LANEVM_FETCH(UInt16) LANEVM_FETCH(Int32) LANEVM_FETCH(UInt32) LANEVM_FETCH(Fixed)
#undef LANEVM_FETCH
  }
}

bool fetchAttribute(const vm::Binding& b, uint32_t wordsPerInvocation, const AttributeFormat& f, const void* buffer,
                    size_t bufferBytes, size_t count, uint32_t* inputWords, std::string& error) {
  error = checkFormat(b, f);
  if (!error.empty()) return false;
  if (count > 0 && !fitsBuffer(b, f, bufferBytes, count - 1)) {
    error = "input '" + b.name + "': " + std::to_string(count) + " vertices of " + formatName(f) + " at offset " +
            std::to_string(f.offset) + ", stride " + std::to_string(vertexStride(b, f)) + " need more than the buffer's " +
            std::to_string(bufferBytes) + " bytes";
    return false;
  }
  fetchVertices(b, wordsPerInvocation, f, buffer, nullptr, 0, count, inputWords);
  return true;
}

}  // namespace lanevm::runtime
