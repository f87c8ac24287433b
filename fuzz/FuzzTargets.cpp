#include "fuzz/FuzzTargets.h"

#include <atomic>
#include <bit>
#include <cctype>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "compiler/frontend/GlslFrontEnd.h"
#include "compiler/preprocess/Preprocessor.h"
#include "lanevm/lanevm.hpp"
#include "tools/JsonData.h"
#include "vm/Serialization.h"

namespace lanevm::fuzz {

namespace {

// The contexts of every backend this CPU has, made once.
std::vector<Context>& everyBackend() {
  static std::vector<Context> contexts = [] {
    std::vector<Context> list;
    for (const std::string& b : backendNames()) try {
        list.emplace_back(1, b.c_str());
        list.back().setLimit("maxLoopIterations", 256);
      } catch (const Error&) {
      }
    return list;
  }();
  return contexts;
}

// Components of a GL type, and the setter kind its words go through.
uint32_t componentsOf(lvm_type t) {
  const std::string name = lvm_type_name(t);
  if (name.rfind("mat", 0) == 0) return uint32_t(name[3] - '0') * uint32_t(name.back() - '0');
  return std::isdigit(static_cast<unsigned char>(name.back())) ? uint32_t(name.back() - '0') : 1;
}

// Every uniform and input of a program from words (the fuzzer's own bytes),
// through the typed setters and input pointers, then a draw of each stage.
void drawWithWords(const Program& program, const std::vector<uint32_t>& words, size_t count) {
  State state(program);
  size_t at = 0;
  auto next = [&](size_t n) {
    std::vector<uint32_t> v(n);
    for (auto& w : v) w = words.empty() ? 0 : words[at++ % words.size()];
    return v;
  };
  for (const auto& u : program.uniforms()) {
    if (u.location < 0) continue;
    const std::string type = lvm_type_name(u.type);
    const uint32_t elements = u.array_size ? u.array_size : 1;
    std::vector<double> numbers;
    for (uint32_t w : next(size_t(componentsOf(u.type)) * elements)) {
      if (type.rfind("sampler", 0) == 0) numbers.push_back(double(w % 4));  // a valid unit
      else if (type[0] == 'u') numbers.push_back(double(w));
      else if (type[0] == 'i' || type[0] == 'b') numbers.push_back(double(int32_t(w)));
      else numbers.push_back(double(std::bit_cast<float>(w)));
    }
    lvm_uniform_numbers(state.get(), u.location, numbers.size(), numbers.data());
  }
  std::vector<std::vector<uint32_t>> buffers;
  for (lvm_stage stage : {LVM_STAGE_VERTEX, LVM_STAGE_FRAGMENT}) {
    if (!program.hasStage(stage)) continue;
    const auto inputs = program.inputs(stage);
    for (uint32_t k = 0; k < inputs.size(); ++k) {
      const std::string type = lvm_type_name(inputs[k].type);
      const uint32_t n = componentsOf(inputs[k].type) * (inputs[k].array_size ? inputs[k].array_size : 1);
      buffers.push_back(next(size_t(n) * count));
      const int32_t rows = type.rfind("mat", 0) == 0 ? type.back() - '0' : int32_t(componentsOf(inputs[k].type));
      lvm_input_pointer(state.get(), stage, k, rows,
                        type[0] == 'u' ? LVM_COMPONENT_UNSIGNED_INT : type[0] == 'i' ? LVM_COMPONENT_INT : LVM_COMPONENT_FLOAT,
                        0, 0, buffers.back().data(), buffers.back().size() * 4, 0);
    }
    const auto outputs = program.outputs(stage);
    for (uint32_t k = 0; k < outputs.size(); ++k) {
      buffers.emplace_back(size_t(componentsOf(outputs[k].type)) * (outputs[k].array_size ? outputs[k].array_size : 1) * count);
      lvm_output_buffer(state.get(), stage, k, buffers.back().data(), 0, buffers.back().size() * 4);
    }
    lvm_draw(state.get(), stage, 0, count);
  }
}

}  // namespace

void compileSource(const uint8_t* data, size_t size) {
  if (size == 0) return;
  static Context context(1);
  const bool fragment = data[0] & 1;
  const lvm_mode mode = data[0] & 2 ? LVM_MODE_RELAXED : LVM_MODE_AUTO;
  const uint32_t flags = data[0] & 4 ? LVM_PROGRAM_NO_OPTIMIZE : 0;
  const Shader shader = Shader::glsl(std::string_view(reinterpret_cast<const char*>(data + 1), size - 1));
  std::optional<Program> program;
  try {
    program.emplace(context, fragment ? Shader() : shader, fragment ? shader : Shader(), mode, flags);
  } catch (const Error& e) {
    if (e.status() != LVM_ERROR_COMPILE) __builtin_trap();  // a source is compiled or refused, nothing else
    return;
  }
  // What compiles round-trips through .lvm, verified again, to the same code.
  const lvm_stage stage = fragment ? LVM_STAGE_FRAGMENT : LVM_STAGE_VERTEX;
  const std::vector<uint8_t> lvm = program->lvmFile(stage);
  const Shader file = Shader::lvm(lvm.data(), lvm.size());
  const Program back(context, fragment ? Shader() : file, fragment ? file : Shader());
  if (back.disassembly(stage) != program->disassembly(stage)) __builtin_trap();
}

void preprocessSource(const uint8_t* data, size_t size) {
  if (size == 0) return;
  const Stage stage = data[0] & 1 ? Stage::Fragment : Stage::Vertex;
  compiler::PreprocessOptions options;
  options.predefinedMacros = [stage](const compiler::GlslVersion& v) { return compiler::predefinedMacros(v, stage); };
  compiler::PreprocessedSource out;
  compiler::Diagnostics diagnostics;
  if (!compiler::preprocess(std::string_view(reinterpret_cast<const char*>(data + 1), size - 1), options, out,
                            diagnostics))
    return;
  std::istringstream lines(out.text);
  for (std::string line; std::getline(lines, line);) {
    const size_t hash = line.find('#');
    if (hash == std::string::npos) continue;
    const bool passedOn = hash == 0 && (line.rfind("#version", 0) == 0 || line.rfind("#extension", 0) == 0 ||
                                        line.rfind("#pragma", 0) == 0 || line.rfind("#line", 0) == 0);
    if (!passedOn) __builtin_trap();  // a directive the preprocessor should have handled, or made
  }
}

// Gives a one-stage file's mutated payload a right size and checksum, so
// that mutations get past the CRC to the reader and the verifier (the CRC
// itself is tested).
void fixStage(uint8_t* bytes, size_t size) {
  if (size < 16) return;
  const uint32_t payload = uint32_t(size - 16), crc = vm::crc32(bytes + 16, payload);
  for (int k = 0; k < 4; ++k) {
    bytes[8 + k] = uint8_t(payload >> (8 * k));
    bytes[12 + k] = uint8_t(crc >> (8 * k));
  }
}

void runBytecode(const uint8_t* data, size_t size) {
  std::vector<uint8_t> bytes(data, data + size);
  if (bytes.size() >= 12 && std::memcmp(bytes.data(), "LVMP", 4) == 0) {
    // A linked program: each stage's size kept within the file, and each fixed.
    for (size_t at = 12; at + 4 <= bytes.size();) {
      uint32_t n = 0;
      for (int k = 0; k < 4; ++k) n |= uint32_t(bytes[at + k]) << (8 * k);
      n = uint32_t(std::min<size_t>(n, bytes.size() - at - 4));
      for (int k = 0; k < 4; ++k) bytes[at + k] = uint8_t(n >> (8 * k));
      fixStage(bytes.data() + at + 4, n);
      at += 4 + n;
    }
  } else {
    fixStage(bytes.data(), bytes.size());
  }
  uint32_t stages = 0;
  if (lvm_lvm_stages(bytes.data(), bytes.size(), &stages) != LVM_OK) return;
  const bool vertex = stages & (1u << LVM_STAGE_VERTEX);
  // Data from the input's own bytes, so that the fuzzer steers it too.
  std::vector<uint32_t> words(64);
  for (size_t i = 0; i < words.size(); ++i) words[i] = size ? uint32_t(data[i % size]) * 0x01010101u ^ uint32_t(i) : 0u;
  for (Context& context : everyBackend()) {
    const Shader file = Shader::lvm(bytes.data(), bytes.size());
    try {
      const Program program(context, vertex ? file : Shader(), vertex ? Shader() : file);
      drawWithWords(program, words, 19);
    } catch (const Error& e) {
      // The reader or the verifier refuses it, or a linked file's stages
      // (mutated apart) fail to link again, or it runs.
      if (e.status() != LVM_ERROR_INVALID_PROGRAM && e.status() != LVM_ERROR_LINK) __builtin_trap();
      return;
    }
  }
}

void setRunData(const uint8_t* data, size_t size) {
  static Context context(1);
  // Fixed function's vertex shader, with the rasterizer's fragment shader
  // for it, whose samplers the data's textures reach.
  static const Program program = [] {
    auto source = [](const char* path) {
      std::ifstream in(std::string(LANEVM_SOURCE_DIR) + path);
      std::ostringstream s;
      s << in.rdbuf();
      return s.str();
    };
    return Program(context, Shader::glsl(source("/samples/shaders/fixed_function.vert"), "fixed_function.vert"),
                   Shader::glsl(source("/samples/rasterizer/shaders/fixed_function.frag"), "fixed_function.frag"));
  }();
  State state(program);
  tools::RunData run;
  std::string error, json;
  if (!run.read(std::string(reinterpret_cast<const char*>(data), size), context, program, state, LVM_STAGE_VERTEX, 64,
                error))
    return;
  tools::runAndWrite(program, state, LVM_STAGE_VERTEX, run.count(), json, error);
}

namespace {

// The bytes a call takes its arguments from; zeros once they run out.
class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool done() const { return at_ >= size_; }
  uint8_t u8() { return at_ < size_ ? data_[at_++] : 0; }
  uint32_t u32() { return uint32_t(u8()) | uint32_t(u8()) << 8 | uint32_t(u8()) << 16 | uint32_t(u8()) << 24; }
  // Small numbers mostly, now and then a large or an extreme one.
  uint64_t size(uint64_t usual) {
    const uint8_t kind = u8();
    if (kind < 200) return u8() % (usual + 1);
    if (kind < 250) return u32();
    return kind & 1 ? UINT64_MAX - u8() : uint64_t(1) << (u8() % 64);
  }
  template <class T> T pick(std::initializer_list<T> list) { return list.begin()[u8() % list.size()]; }

 private:
  const uint8_t* data_;
  size_t size_, at_ = 0;
};

const char* const kSources[] = {
    "uniform mat4 m;\nuniform vec4 c[3];\nuniform struct { vec3 d; float e; } s;\nattribute vec4 p;\nattribute vec2 t;\n"
    "varying vec4 v;\nvoid main() { v = c[int(t.x)] + vec4(s.d, s.e); gl_Position = m * p; gl_PointSize = t.y; }\n",
    "#version 300 es\nlayout(std140) uniform B { mat3 n; vec2 q[2]; bool f; };\nin ivec3 i;\nin uvec2 u;\nin mat2 w;\n"
    "flat out ivec3 o;\nvoid main() { o = i + ivec3(u, 1); gl_Position = vec4(n[0] * float(f), q[1].x) + w[1].xyxy; }\n",
    "attribute vec4 p;\nvoid main() { float x = p.x; while (x < 1e30) x = x * 2.0 + 1.0; gl_Position = vec4(x); }\n",
    "void main() { gl_Position = undefined; }\n",
    "#version 300 es\nuniform highp sampler3D s3;\nuniform highp sampler2DArray sa;\nuniform highp sampler2DShadow sh;\n"
    "uniform highp isampler2D si;\nin vec4 p;\n"
    "void main() { gl_Position = textureLodOffset(s3, p.xyz, p.w, ivec3(1, 0, -1)) + texture(sa, p.xyz)\n"
    "  + texelFetch(s3, ivec3(p.xyz), 0) + vec4(textureSize(sa, 0), 1.0) + texture(sh, p.xyz) + vec4(texture(si, p.xy)); }\n",
};
const char* const kFragment =
    "precision mediump float;\nuniform sampler2D tex;\nuniform samplerCube cube;\nvarying vec4 v;\n"
    "void main() { if (v.x > 0.5) discard; gl_FragColor = texture2D(tex, v.xy) + textureCube(cube, v.xyz); }\n";

}  // namespace

void callApi(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  lvm_context* context = nullptr;
  const lvm_context_desc desc{uint32_t(1 + in.u8() % 2), in.pick<const char*>({nullptr, "scalar", "sse4", "avx512", "bogus"})};
  if (lvm_context_create(&desc, &context) != LVM_OK) return;
  lvm_context_set_limit(context, "maxLoopIterations", 64);
  std::vector<lvm_program*> programs;
  std::vector<lvm_state*> states;
  std::vector<lvm_texture*> textures;
  alignas(16) static uint8_t buffer[4096];   // inputs, indices, texels, blocks and uniform values
  alignas(16) static uint8_t outputs[4096];
  for (size_t i = 0; i < sizeof buffer; ++i) buffer[i] = uint8_t(in.u8() ^ i);
  auto program = [&]() { return programs.empty() ? nullptr : programs[in.u8() % programs.size()]; };
  auto state = [&]() { return states.empty() ? nullptr : states[in.u8() % states.size()]; };
  auto stage = [&]() { return in.pick({LVM_STAGE_VERTEX, LVM_STAGE_FRAGMENT, lvm_stage(7)}); };
  auto bytes = [&](size_t& n) {  // a part of `buffer`, its true size
    const size_t offset = in.size(sizeof buffer) % sizeof buffer;
    n = std::min<size_t>(in.size(sizeof buffer), sizeof buffer - offset);
    return buffer + offset;
  };
  for (int calls = 0; calls < 64 && !in.done(); ++calls) {
    size_t n = 0;
    switch (in.u8() % 24) {
      case 0: {
        lvm_program_desc d{};
        d.vertex = {LVM_SOURCE_GLSL, kSources[in.u8() % std::size(kSources)], 0, nullptr};
        if (in.u8() & 1) d.fragment = {LVM_SOURCE_GLSL, kFragment, 0, nullptr};
        d.mode = lvm_mode(in.u8() % 4);
        d.flags = in.u8() % 5;
        lvm_program* p = nullptr;
        if (lvm_program_create(context, &d, &p) == LVM_OK) programs.push_back(p);
        break;
      }
      case 1: {
        lvm_state* s = nullptr;
        if (lvm_state_create(program(), &s) == LVM_OK) states.push_back(s);
        break;
      }
      case 2: {
        const int32_t location = int32_t(int8_t(in.u8()));
        const uint32_t count = uint32_t(in.size(8));
        // Each setter reads at most count * 16 words of `buffer`.
        const auto* f = reinterpret_cast<const float*>(buffer);
        const auto* i = reinterpret_cast<const int32_t*>(buffer);
        const auto* u = reinterpret_cast<const uint32_t*>(buffer);
        if (count > 8) break;
        switch (in.u8() % 8) {
          case 0: lvm_uniform4fv(state(), location, count, f); break;
          case 1: lvm_uniform1iv(state(), location, count, i); break;
          case 2: lvm_uniform2uiv(state(), location, count, u); break;
          case 3: lvm_uniform_matrix4fv(state(), location, count, in.u8() & 1, f); break;
          case 4: lvm_uniform_matrix3fv(state(), location, count, 0, f); break;
          case 5: lvm_uniform3f(state(), location, f[0], f[1], f[2]); break;
          case 6: lvm_uniform1i(state(), location, int32_t(in.u32())); break;
          default: {
            const double numbers[4] = {double(f[0]), double(i[1]), double(int8_t(in.u8())), 1e300};
            lvm_uniform_numbers(state(), location, in.u8() % 5, numbers);
          }
        }
        break;
      }
      case 3: {
        const uint8_t* p = bytes(n);
        lvm_input_pointer(state(), stage(), in.u8() % 6, int32_t(int8_t(in.u8())) % 6,
                          in.pick({LVM_COMPONENT_FLOAT, LVM_COMPONENT_BYTE, LVM_COMPONENT_UNSIGNED_SHORT, LVM_COMPONENT_INT,
                                   LVM_COMPONENT_HALF_FLOAT, LVM_COMPONENT_FIXED, lvm_component_type(0)}),
                          in.u8() & 1, in.size(64), in.u8() & 7 ? p : nullptr, n, in.size(64));
        break;
      }
      case 4: {
        const size_t offset = in.size(sizeof outputs) % sizeof outputs;
        const size_t limit = std::min<size_t>(in.size(sizeof outputs), sizeof outputs - offset);
        lvm_output_buffer(state(), stage(), in.u8() % 6, in.u8() & 7 ? outputs + offset : nullptr, in.size(128), limit);
        break;
      }
      case 5: {
        // A draw whose range overflows is refused at once; any other really
        // runs (without buffers, nothing bounds it), so those stay small.
        const size_t first = in.size(300), count = in.size(300);
        if (count <= 4096 || first > SIZE_MAX - count) lvm_draw(state(), stage(), first, count);
        break;
      }
      case 6: {
        const uint8_t* p = bytes(n);
        const lvm_index_type type = in.pick({LVM_INDEX_UINT8, LVM_INDEX_UINT16, LVM_INDEX_UINT32, lvm_index_type(5)});
        const size_t width = type == LVM_INDEX_UINT8 ? 1 : type == LVM_INDEX_UINT16 ? 2 : 4;
        lvm_draw_indexed(state(), p, type, std::min<size_t>(in.size(64), n / width));
        break;
      }
      case 7: {
        lvm_texture* t = nullptr;
        if (lvm_texture_create(context, in.pick({LVM_TEXTURE_2D, LVM_TEXTURE_CUBE_MAP, LVM_TEXTURE_3D, LVM_TEXTURE_2D_ARRAY,
                                                 lvm_texture_target(1)}),
                               &t) == LVM_OK)
          textures.push_back(t);
        break;
      }
      case 8: {
        if (textures.empty()) break;
        const uint8_t* p = bytes(n);
        lvm_texture* t = textures[in.u8() % textures.size()];
        const lvm_texture_format format =
            in.pick({LVM_RGBA8, LVM_RGB565, LVM_ALPHA, LVM_RGBA16F, LVM_RGBA32F, LVM_DEPTH_COMPONENT16, LVM_RGB16I,
                     LVM_RGBA32UI, LVM_SRGB8_ALPHA8, lvm_texture_format(9)});
        if (in.u8() & 1)
          lvm_texture_image(t, in.pick({LVM_FACE_2D, LVM_FACE_POSITIVE_X, LVM_FACE_NEGATIVE_Z, lvm_face(3)}),
                            uint32_t(in.size(4)), format, uint32_t(in.size(8)), uint32_t(in.size(8)), in.u8() & 7 ? p : nullptr, n);
        else
          lvm_texture_image_3d(t, uint32_t(in.size(4)), format, uint32_t(in.size(8)), uint32_t(in.size(8)),
                               uint32_t(in.size(8)), in.u8() & 7 ? p : nullptr, n);
        break;
      }
      case 9:
        if (!textures.empty()) {
          lvm_texture* t = textures[in.u8() % textures.size()];
          if (in.u8() & 1) lvm_texture_generate_mipmap(t);
          lvm_texture_parameter(t, in.pick({LVM_TEXTURE_MIN_FILTER, LVM_TEXTURE_WRAP_S, LVM_TEXTURE_WRAP_R,
                                            LVM_TEXTURE_COMPARE_MODE, LVM_TEXTURE_COMPARE_FUNC, LVM_TEXTURE_BASE_LEVEL,
                                            LVM_TEXTURE_MAX_LEVEL, LVM_TEXTURE_MAX_LOD, LVM_TEXTURE_SWIZZLE_G,
                                            LVM_TEXTURE_CUBE_MAP_SEAMLESS, lvm_texture_param(0)}),
                                int32_t(in.pick<int>({LVM_LINEAR_MIPMAP_LINEAR, LVM_NEAREST, LVM_REPEAT, LVM_COMPARE_REF_TO_TEXTURE,
                                                      LVM_GEQUAL, LVM_ALPHA, 1, 3, -2, 0})));
          lvm_bind_texture(state(), uint32_t(in.size(40)), t);
        }
        break;
      case 10: {
        const uint8_t* p = bytes(n);
        lvm_uniform_block(state(), uint32_t(in.size(2)), in.u8() & 7 ? p : nullptr, n);
        break;
      }
      case 11:
        lvm_context_set_limit(context, in.pick<const char*>({"gl_MaxVertexUniformVectors", "maxTemporaryRegisters",
                                                             "maxLoopIterations", "gl_MaxCombinedTextureImageUnits", "x"}),
                              int64_t(in.size(5000)) - 10);
        break;
      case 12: lvm_depth_range(state(), float(int8_t(in.u8())) / 50, float(int8_t(in.u8())) / 50); break;
      case 13: {
        size_t s = 0;
        lvm_variable_info info;
        lvm_program_stats stats;
        const lvm_program* p = program();
        lvm_uniform_location(p, in.pick<const char*>({"m", "c[2]", "c[3]", "s.d", "tex", "q", "", "B.n"}));
        lvm_active_uniform(p, in.u8() % 8, &info);
        lvm_input(p, stage(), in.u8() % 4, &info);
        lvm_output(p, stage(), in.u8() % 4, &info);
        lvm_program_disassembly(p, stage());
        lvm_program_lvm(p, stage(), &s);
        lvm_program_stats_get(p, stage(), &stats);
        lvm_uniform_block_size(p, in.u8() % 2, &s);
        break;
      }
      case 15: {
        // The plane path: primitives whose planes are `buffer`'s words (more
        // than any test program's fragment shader takes), quads from bytes.
        lvm_primitive primitives[3];
        const auto* planes = reinterpret_cast<const lvm_plane*>(buffer);
        for (lvm_primitive& prim : primitives) {
          const float* f = reinterpret_cast<const float*>(buffer + in.u8() * 4);
          prim = {f[0], f[1], {f[2], f[3], f[4]}, {f[5], f[6], f[7]}, in.u8() & 7 ? planes : nullptr, int(in.u8() & 1),
                  f[8], f[9], in.u8() & 1 ? f[10] : 0.0f};
        }
        lvm_quad quads[16];
        const size_t count = in.size(16) % 17;
        for (size_t q = 0; q < count; ++q)
          quads[q] = {in.u8() & 15 ? int32_t(int8_t(in.u8())) : int32_t(in.u32()), int32_t(int8_t(in.u8())),
                      uint32_t(in.size(3)), uint32_t(in.u8() % 18)};
        lvm_draw_quads(state(), in.u8() & 7 ? primitives : nullptr, in.u8() % 4, in.u8() & 7 ? quads : nullptr,
                       in.u8() & 15 ? count : size_t(in.u32()), in.u8() & 1 ? outputs : nullptr);
        lvm_fragment_plane_count(program());
        break;
      }
      case 16: {
        const size_t offset = in.size(sizeof outputs) % sizeof outputs;
        const size_t limit = std::min<size_t>(in.size(sizeof outputs), sizeof outputs - offset);
        lvm_output_rgba8(state(), stage(), in.u8() % 4, in.u8() & 7 ? outputs + offset : nullptr, in.size(16),
                         in.size(64), limit);
        break;
      }
      case 17: {
        lvm_state* clone = nullptr;
        if (lvm_state_clone(state(), &clone) == LVM_OK) states.push_back(clone);
        lvm_state_set_threading(state(), in.pick({LVM_THREADING_POOL, LVM_THREADING_CALLER, lvm_threading(9)}));
        break;
      }
      case 18: {
        // A task that reads its numbers back: the thread is below the pool's count.
        struct Tasks {
          uint32_t threads;
          std::atomic<size_t> ran{0};
        } tasks{lvm_context_threads(context)};
        auto task = [](void* user, size_t, uint32_t thread) {
          auto* t = static_cast<Tasks*>(user);
          if (thread >= t->threads) __builtin_trap();
          ++t->ran;
        };
        const size_t count = in.size(40) % 41;
        lvm_context_parallel_for(in.u8() & 7 ? context : nullptr, count, in.u8() & 7 ? +task : nullptr, &tasks);
        break;
      }
      case 19: {
        // A program saved (stripped or not, with bad flags too) and loaded back as
        // the one file of a linked program, or the fuzzer's bytes as one.
        size_t size = 0;
        const uint8_t* saved = lvm_program_save(program(), in.pick<uint32_t>({0, LVM_SAVE_STRIP, 6}), &size);
        const uint8_t* file = saved && (in.u8() & 3) ? saved : bytes(size);
        uint32_t stages = 0;
        lvm_lvm_stages(file, size, &stages);
        lvm_program_desc d{};
        d.vertex = {LVM_SOURCE_LVM, file, size, nullptr};
        if (in.u8() & 1) d.fragment = {LVM_SOURCE_GLSL, kFragment, 0, nullptr};
        lvm_program* p = nullptr;
        if (lvm_program_create(context, &d, &p) == LVM_OK) programs.push_back(p);
        break;
      }
      case 20: {
        lvm_variable_info info{};
        uint32_t element = 0;
        lvm_uniform_at(program(), int32_t(int8_t(in.u8())), in.u8() & 7 ? &info : nullptr, in.u8() & 1 ? &element : nullptr);
        break;
      }
      case 21: {
        const char* name = in.pick<const char*>({"v", "v_color", "gl_Position", "gl_FragColor", "nothing", nullptr});
        lvm_declares_output(program(), stage(), name);
        lvm_declares_input(program(), stage(), name);
        lvm_declares_uniform(program(), name);
        break;
      }
      case 22: {
        // The index -1 of an inactive name, given to every setter that takes an index.
        const uint32_t inactive = UINT32_MAX;
        const lvm_stage st = stage();
        lvm_input_pointer(state(), st, inactive, int32_t(in.u8() % 6), LVM_COMPONENT_FLOAT, 0, 0, bytes(n), n, 0);
        lvm_input_value4f(state(), st, inactive, 1, 2, 3, 4);
        lvm_disable_input(state(), st, inactive);
        lvm_output_buffer(state(), st, inactive, outputs, 0, sizeof outputs);
        lvm_output_planes(state(), st, inactive, outputs, 16, sizeof outputs);
        lvm_output_rgba8(state(), st, inactive, outputs, 0, 0, sizeof outputs);
        break;
      }
      case 14:
        if (!states.empty() && (in.u8() & 3) == 0) {
          const size_t k = in.u8() % states.size();
          lvm_state_destroy(states[k]);
          states.erase(states.begin() + long(k));
        }
        break;
      default:
        if (!programs.empty() && (in.u8() & 3) == 0) {  // a state keeps its program alive
          const size_t k = in.u8() % programs.size();
          lvm_program_destroy(programs[k]);
          programs.erase(programs.begin() + long(k));
        }
        break;
    }
  }
  for (auto* s : states) lvm_state_destroy(s);
  for (auto* p : programs) lvm_program_destroy(p);
  for (auto* t : textures) lvm_texture_destroy(t);
  lvm_context_destroy(context);
}

}  // namespace lanevm::fuzz
