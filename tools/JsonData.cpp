#include "tools/JsonData.h"

#include "tools/JsonValues.h"

#include <algorithm>
#include <cstring>
#include <set>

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

// The formats a texture's texels may be written in: GL's name in lower
// case, its components a texel, and what each is: 'b' a byte (0 to 255),
// 'f' a float, 'i' an int, 'u' a uint (componentWord's kinds).
struct TexelFormat {
  const char* name;
  lvm_texture_format format;
  uint32_t components;
  char kind;
};
constexpr TexelFormat kTexelFormats[] = {
    {"rgba8", LVM_RGBA8, 4, 'b'},          {"rgb8", LVM_RGB8, 3, 'b'},         {"luminance", LVM_LUMINANCE, 1, 'b'},
    {"luminance_alpha", LVM_LUMINANCE_ALPHA, 2, 'b'}, {"alpha", LVM_ALPHA, 1, 'b'}, {"rgba32f", LVM_RGBA32F, 4, 'f'},
    {"depth32f", LVM_DEPTH_COMPONENT32F, 1, 'f'}, {"rgba32i", LVM_RGBA32I, 4, 'i'}, {"rgba32ui", LVM_RGBA32UI, 4, 'u'}};

struct NamedValue {
  const char* name;
  int32_t value;
};
constexpr NamedValue kFilters[] = {{"nearest", LVM_NEAREST},
                                   {"linear", LVM_LINEAR},
                                   {"nearest_mipmap_nearest", LVM_NEAREST_MIPMAP_NEAREST},
                                   {"linear_mipmap_nearest", LVM_LINEAR_MIPMAP_NEAREST},
                                   {"nearest_mipmap_linear", LVM_NEAREST_MIPMAP_LINEAR},
                                   {"linear_mipmap_linear", LVM_LINEAR_MIPMAP_LINEAR}};
constexpr NamedValue kWraps[] = {{"repeat", LVM_REPEAT}, {"clamp_to_edge", LVM_CLAMP_TO_EDGE},
                                 {"mirrored_repeat", LVM_MIRRORED_REPEAT}};
constexpr NamedValue kCompareFuncs[] = {{"never", LVM_NEVER},   {"less", LVM_LESS},         {"equal", LVM_EQUAL},
                                        {"lequal", LVM_LEQUAL}, {"greater", LVM_GREATER},   {"notequal", LVM_NOTEQUAL},
                                        {"gequal", LVM_GEQUAL}, {"always", LVM_ALWAYS}};
struct Target {
  const char* name;
  lvm_texture_target target;
};
constexpr Target kTargets[] = {{"2d", LVM_TEXTURE_2D}, {"cube", LVM_TEXTURE_CUBE_MAP}, {"3d", LVM_TEXTURE_3D},
                               {"2d_array", LVM_TEXTURE_2D_ARRAY}};

template <size_t N>
bool namedValue(const json& t, const char* key, const NamedValue (&names)[N], const std::string& where, int32_t& value,
                std::string& error) {
  if (!t.contains(key)) return true;
  std::string known;
  for (const NamedValue& n : names) {
    if (t[key].is_string() && t[key].get<std::string>() == n.name) {
      value = n.value;
      return true;
    }
    known += (known.empty() ? "" : ", ") + std::string(n.name);
  }
  error = where + "." + key + " must be one of " + known;
  return false;
}

uint32_t dimension(const json& t, const char* key, const std::string& where, std::string& error) {
  if (!t.contains(key) || !t[key].is_number_integer() || t[key].get<int64_t>() < 1 || t[key].get<int64_t>() > 16384) {
    error = where + "." + key + " must be a whole number from 1 to 16384";
    return 0;
  }
  return t[key].get<uint32_t>();
}

// One image's texels as the bytes lvm_texture_image takes.

// Rows from the bottom (t = 0) as GL has them, and for a 3D texture or a
// 2D array, slice (layer) 0 first.
bool readTexels(const json& texels, const TexelFormat& f, uint32_t width, uint32_t height, uint32_t depth,
                const std::string& where, std::vector<uint8_t>& out, std::string& error) {
  const size_t count = size_t(width) * height * depth;
  if (!texels.is_array() || texels.size() != count) {
    error = where + " must list " + std::to_string(count) + " texels (" + std::to_string(width) + " by " +
            std::to_string(height) + (depth > 1 ? " by " + std::to_string(depth) : "") + ", rows from the bottom)";
    return false;
  }
  out.clear();
  for (size_t i = 0; i < count; ++i) {
    std::vector<double> c;
    const std::string at = where + "[" + std::to_string(i) + "]";
    if (!readNumbers(texels[i], c, at, error)) return false;
    if (c.size() != f.components) {
      error = at + " has " + std::to_string(c.size()) + " components; " + f.name + " has " + std::to_string(f.components);
      return false;
    }
    for (double v : c) {
      if (f.kind == 'b') {
        if (!(v >= 0 && v <= 255) || v != double(int(v))) {
          error = at + ": " + f.name + " components are whole numbers from 0 to 255";
          return false;
        }
        out.push_back(uint8_t(v));
        continue;
      }
      uint32_t word = 0;
      std::string why;
      if (!componentWord(v, f.kind, word, why)) {
        error = at + ": " + why;
        return false;
      }
      const auto* b = reinterpret_cast<const uint8_t*>(&word);
      out.insert(out.end(), b, b + 4);
    }
  }
  return true;
}

}  // namespace

// "textures": {"SAMPLER": {...}}: each texture on a unit of its own, in the
// order listed, and the sampler uniform set to it. docs/tools.md has the
// keys. Without a min_filter, "linear" or, with mipmaps,
// "linear_mipmap_linear" (GL's NEAREST_MIPMAP_LINEAR default would make a
// texture without mipmaps incomplete); "nearest" for integer textures and
// depth without a compare function, the only filter GLES lets them have.
bool RunData::readTextures(const json& list, Context& context, const Program& program, State& state,
                           std::string& error, bool ignoreUnknown) {
  if (!list.is_object()) {
    error = "'textures' must be an object";
    return false;
  }
  const auto uniforms = program.uniforms();
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string where = "textures." + it.key();
    const json& t = *it;
    if (!t.is_object()) {
      error = where + " must be an object";
      return false;
    }
    for (auto key = t.begin(); key != t.end(); ++key)
      if (!std::set<std::string>{"target", "format", "width", "height", "depth", "texels", "faces", "levels",
                                 "mipmaps", "min_filter", "mag_filter", "wrap_s", "wrap_t", "wrap_r", "compare_func"}
               .count(key.key())) {
        error = where + ": unknown key '" + key.key() +
                "' (expected target, format, width, height, depth, texels, faces, levels, mipmaps, min_filter, "
                "mag_filter, wrap_s, wrap_t, wrap_r, compare_func)";
        return false;
      }
    if (program.uniformLocation(it.key().c_str()) < 0) {
      if (ignoreUnknown || program.declaresUniform(it.key().c_str())) continue;  // inactive
      error = unknownName("sampler", it.key(), uniforms);
      return false;
    }
    const Target* target = nullptr;
    const std::string targetName = t.contains("target") && t["target"].is_string() ? t["target"].get<std::string>() : "2d";
    for (const Target& k : kTargets)
      if (targetName == k.name) target = &k;
    if (!target || (t.contains("target") && !t["target"].is_string())) {
      error = where + ".target must be 2d, cube, 3d or 2d_array";
      return false;
    }
    const bool cube = target->target == LVM_TEXTURE_CUBE_MAP;
    const bool layered = target->target == LVM_TEXTURE_3D || target->target == LVM_TEXTURE_2D_ARRAY;
    const std::string formatName = t.contains("format") && t["format"].is_string() ? t["format"].get<std::string>() : "rgba8";
    const TexelFormat* format = nullptr;
    std::string known;
    for (const TexelFormat& f : kTexelFormats) {
      if (formatName == f.name) format = &f;
      known += (known.empty() ? "" : ", ") + std::string(f.name);
    }
    if (!format || (t.contains("format") && !t["format"].is_string())) {
      error = where + ".format must be one of " + known;
      return false;
    }
    Texture& texture = textures_.emplace_back(context, target->target);
    // Level `level` from `image`, every face of it.
    auto upload = [&](const json& image, uint32_t level, const std::string& at) {
      const uint32_t width = dimension(image, "width", at, error), height = width ? dimension(image, "height", at, error) : 0;
      const uint32_t depth = layered && height ? dimension(image, "depth", at, error) : 1;
      if (!width || !height || !depth) return false;
      const char* key = cube ? "faces" : "texels";
      if (!image.contains(key) || (cube && (!image[key].is_array() || image[key].size() != 6))) {
        error = at + (cube ? ".faces must list six faces' texels (+x, -x, +y, -y, +z, -z)" : ".texels is missing");
        return false;
      }
      std::vector<uint8_t> bytes;
      for (uint32_t face = 0; face < (cube ? 6u : 1u); ++face) {
        const json& texels = cube ? image[key][face] : image[key];
        const std::string place = at + "." + key + (cube ? "[" + std::to_string(face) + "]" : "");
        if (!readTexels(texels, *format, width, height, depth, place, bytes, error)) return false;
        if (layered)
          texture.image3D(level, format->format, width, height, depth, bytes.data(), bytes.size());
        else
          texture.image(cube ? lvm_face(LVM_FACE_POSITIVE_X + face) : LVM_FACE_2D, level, format->format, width, height,
                        bytes.data(), bytes.size());
      }
      return true;
    };
    if (!upload(t, 0, where)) return false;
    bool mipmapped = false;
    if (t.contains("levels")) {
      if (!t["levels"].is_array()) {
        error = where + ".levels must be a list of the levels below level 0";
        return false;
      }
      for (size_t l = 0; l < t["levels"].size(); ++l)
        if (!upload(t["levels"][l], uint32_t(l + 1), where + ".levels[" + std::to_string(l) + "]")) return false;
      mipmapped = !t["levels"].empty();
    }
    if (t.contains("mipmaps")) {
      if (t["mipmaps"] != "generate") {
        error = where + ".mipmaps must be \"generate\"";
        return false;
      }
      texture.generateMipmap();
      mipmapped = true;
    }
    // Integer textures, and depth without comparison, filter NEAREST only (GLES 3.0's completeness).
    const bool nearestOnly =
        format->kind == 'i' || format->kind == 'u' || (format->format == LVM_DEPTH_COMPONENT32F && !t.contains("compare_func"));
    int32_t minFilter = nearestOnly ? (mipmapped ? LVM_NEAREST_MIPMAP_NEAREST : LVM_NEAREST)
                        : mipmapped ? LVM_LINEAR_MIPMAP_LINEAR
                                    : LVM_LINEAR;
    int32_t magFilter = nearestOnly ? LVM_NEAREST : LVM_LINEAR;
    int32_t wrapS = LVM_REPEAT, wrapT = LVM_REPEAT, wrapR = LVM_REPEAT, compareFunc = 0;
    if (!namedValue(t, "min_filter", kFilters, where, minFilter, error) ||
        !namedValue(t, "mag_filter", kFilters, where, magFilter, error) ||
        !namedValue(t, "wrap_s", kWraps, where, wrapS, error) || !namedValue(t, "wrap_t", kWraps, where, wrapT, error) ||
        !namedValue(t, "wrap_r", kWraps, where, wrapR, error) ||
        !namedValue(t, "compare_func", kCompareFuncs, where, compareFunc, error))
      return false;
    if (magFilter != LVM_NEAREST && magFilter != LVM_LINEAR) {
      error = where + ".mag_filter must be nearest or linear";
      return false;
    }
    texture.parameter(LVM_TEXTURE_MIN_FILTER, minFilter);
    texture.parameter(LVM_TEXTURE_MAG_FILTER, magFilter);
    texture.parameter(LVM_TEXTURE_WRAP_S, wrapS);
    texture.parameter(LVM_TEXTURE_WRAP_T, wrapT);
    texture.parameter(LVM_TEXTURE_WRAP_R, wrapR);
    if (compareFunc) {  // a compare function turns comparison on
      texture.parameter(LVM_TEXTURE_COMPARE_MODE, LVM_COMPARE_REF_TO_TEXTURE);
      texture.parameter(LVM_TEXTURE_COMPARE_FUNC, compareFunc);
    }
    const uint32_t unit = uint32_t(textures_.size() - 1);
    state.sampler(it.key().c_str(), unit);
    state.bindTexture(unit, texture);
  }
  return true;
}

bool RunData::read(const std::string& text, Context& context, const Program& program, State& state, lvm_stage stage,
                   size_t maxCount, std::string& error, bool ignoreUnknown) {
  const json data = json::parse(text, nullptr, false);
  if (data.is_discarded() || !data.is_object()) {
    error = "the data is not a JSON object";
    return false;
  }
  for (auto it = data.begin(); it != data.end(); ++it)
    if (it.key() != "count" && it.key() != "attributes" && it.key() != "inputs" && it.key() != "uniforms" &&
        it.key() != "textures") {
      error = "unknown key '" + it.key() + "' (expected count, attributes, uniforms, textures)";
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
    if (data.contains("textures") && !readTextures(data["textures"], context, program, state, error, ignoreUnknown))
      return false;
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
