// lanevm for C++: the C API (lanevm.h) with owning handles and exceptions.
// Every call that fails throws lanevm::Error with the status and the
// message; handles are move-only and release what they hold. Header-only:
// it calls nothing but lanevm.h.
//
//   lanevm::Context context;                      // threads: one per core
//   lanevm::Program program(context, lanevm::Shader::glsl(source));
//   lanevm::State state(program);
//   state.uniform("u_mvp_matrix", {mvp, 16});            // typed as the uniform is
//   state.input(LVM_STAGE_VERTEX, "a_position", positions, bytes, {3});  // 3 floats a vertex
//   state.output(LVM_STAGE_VERTEX, "gl_Position", clip, 0, clipBytes);
//   state.draw(LVM_STAGE_VERTEX, 0, count);
#ifndef LANEVM_LANEVM_HPP
#define LANEVM_LANEVM_HPP

#include <functional>
#include <initializer_list>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "lanevm/lanevm.h"

namespace lanevm {

class Error : public std::runtime_error {
 public:
  Error(lvm_status status, const std::string& message) : std::runtime_error(message), status_(status) {}
  lvm_status status() const { return status_; }

 private:
  lvm_status status_;
};

inline void check(lvm_status status) {
  if (status != LVM_OK) throw Error(status, lvm_last_error());
}

// A run of values the caller owns, for the setters: a pointer and a count,
// an array, a std::vector or std::array. (The setters take braced lists
// too, as std::initializer_list.)
template <class T>
class Values {
 public:
  Values(const T* data, size_t size) : data_(data), size_(size) {}
  template <size_t N>
  Values(const T (&array)[N]) : data_(array), size_(N) {}
  template <class C, class = std::enable_if_t<std::is_same_v<decltype(std::data(std::declval<const C&>())), const T*>>>
  Values(const C& c) : data_(std::data(c)), size_(std::size(c)) {}
  const T* data() const { return data_; }
  size_t size() const { return size_; }

 private:
  const T* data_;
  size_t size_;
};

// How a vertex buffer holds an input (glVertexAttribPointer's arguments
// but the buffer): `components` (1 to 4) of `type` a vertex, normalised or
// not, vertices `stride` bytes apart (0: tightly packed), vertex 0 at
// `offset`. The default is 4 floats.
struct VertexLayout {
  int32_t components = 4;
  lvm_component_type type = LVM_COMPONENT_FLOAT;
  bool normalized = false;
  size_t stride = 0, offset = 0;
};

// A move-only owner of a C handle.
template <class T, void (*Destroy)(T*)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(T* h) : h_(h) {}
  Handle(Handle&& o) noexcept : h_(std::exchange(o.h_, nullptr)) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) reset(std::exchange(o.h_, nullptr));
    return *this;
  }
  ~Handle() { reset(nullptr); }
  T* get() const { return h_; }

 protected:
  void reset(T* h) {
    if (h_) Destroy(h_);
    h_ = h;
  }
  T* h_ = nullptr;
};

// Every backend lanevm knows (lvm_backend_name), whether or not this CPU runs it.
inline std::vector<std::string> backendNames() {
  std::vector<std::string> names;
  for (uint32_t i = 0; const char* name = lvm_backend_name(i); ++i) names.push_back(name);
  return names;
}

class Context : public Handle<lvm_context, lvm_context_destroy> {
 public:
  // threads 0: one per core; backend nullptr: LANEVM_BACKEND or the best.
  explicit Context(uint32_t threads = 0, const char* backend = nullptr) {
    const lvm_context_desc desc{threads, backend};
    check(lvm_context_create(&desc, &h_));
  }
  std::string backend() const { return lvm_context_backend(h_); }
  uint32_t threads() const { return lvm_context_threads(h_); }
  void setLimit(const char* name, int64_t value) { check(lvm_context_set_limit(h_, name, value)); }
  int64_t limit(const char* name) const {
    int64_t v = 0;
    check(lvm_context_get_limit(h_, name, &v));
    return v;
  }
  void useEs2MinimumLimits() { check(lvm_context_use_es2_minimum_limits(h_)); }
  // fn(task, thread) for every task below `count`, on the context's threads
  // (lvm_context_parallel_for). fn must not throw.
  void parallelFor(size_t count, const std::function<void(size_t task, uint32_t thread)>& fn) {
    check(lvm_context_parallel_for(h_, count,
                                   [](void* user, size_t task, uint32_t thread) {
                                     (*static_cast<const std::function<void(size_t, uint32_t)>*>(user))(task, thread);
                                   },
                                   const_cast<void*>(static_cast<const void*>(&fn))));
  }
};

// One stage's shader: GLSL text, a SPIR-V binary or a .lvm file's bytes.
// It keeps its own copy of the data.
class Shader {
 public:
  Shader() = default;
  static Shader glsl(std::string_view source, std::string name = {}) { return {LVM_SOURCE_GLSL, source, std::move(name)}; }
  static Shader spirv(const std::vector<uint32_t>& words, std::string name = {}) {
    return {LVM_SOURCE_SPIRV, std::string_view(reinterpret_cast<const char*>(words.data()), words.size() * 4), std::move(name)};
  }
  static Shader lvm(const void* bytes, size_t size, std::string name = {}) {
    return {LVM_SOURCE_LVM, std::string_view(static_cast<const char*>(bytes), size), std::move(name)};
  }
  lvm_shader_desc desc() const {
    if (kind_ == LVM_SOURCE_NONE) return lvm_shader_desc{LVM_SOURCE_NONE, nullptr, 0, nullptr};
    return {kind_, data_.data(), data_.size(), name_.empty() ? nullptr : name_.c_str()};
  }

 private:
  Shader(lvm_source_kind kind, std::string_view data, std::string name) : kind_(kind), data_(data), name_(std::move(name)) {}
  lvm_source_kind kind_ = LVM_SOURCE_NONE;
  std::string data_, name_;
};

class Program : public Handle<lvm_program, lvm_program_destroy> {
 public:
  Program(Context& context, const Shader& vertex, const Shader& fragment = {}, lvm_mode mode = LVM_MODE_AUTO,
          uint32_t flags = 0) {
    const lvm_program_desc desc{vertex.desc(), fragment.desc(), mode, flags};
    check(lvm_program_create(context.get(), &desc, &h_));
  }
  bool hasStage(lvm_stage stage) const { return lvm_program_has_stage(h_, stage) != 0; }
  std::string log() const { return lvm_program_log(h_); }
  int32_t uniformLocation(const char* name) const { return lvm_uniform_location(h_, name); }
  int32_t inputLocation(lvm_stage stage, const char* name) const { return lvm_input_location(h_, stage, name); }
  int32_t outputLocation(lvm_stage stage, const char* name) const { return lvm_output_location(h_, stage, name); }
  // Declared, active or not (lvm_declares_uniform, _input, _output).
  bool declaresUniform(const char* name) const { return lvm_declares_uniform(h_, name) != 0; }
  bool declaresInput(lvm_stage stage, const char* name) const { return lvm_declares_input(h_, stage, name) != 0; }
  bool declaresOutput(lvm_stage stage, const char* name) const { return lvm_declares_output(h_, stage, name) != 0; }
  std::vector<lvm_variable_info> uniforms() const {
    std::vector<lvm_variable_info> list(lvm_active_uniform_count(h_));
    for (uint32_t i = 0; i < list.size(); ++i) check(lvm_active_uniform(h_, i, &list[i]));
    return list;
  }
  std::vector<lvm_variable_info> inputs(lvm_stage stage) const {
    std::vector<lvm_variable_info> list(lvm_input_count(h_, stage));
    for (uint32_t i = 0; i < list.size(); ++i) check(lvm_input(h_, stage, i, &list[i]));
    return list;
  }
  std::vector<lvm_variable_info> outputs(lvm_stage stage) const {
    std::vector<lvm_variable_info> list(lvm_output_count(h_, stage));
    for (uint32_t i = 0; i < list.size(); ++i) check(lvm_output(h_, stage, i, &list[i]));
    return list;
  }
  // The plane path's planes a primitive holds, and a stage's LVM_STAGE_* flags.
  uint32_t planeCount() const { return lvm_fragment_plane_count(h_); }
  uint32_t stageFlags(lvm_stage stage) const { return lvm_program_stage_flags(h_, stage); }
  int32_t blockIndex(const char* name) const { return lvm_uniform_block_index(h_, name); }
  size_t blockSize(uint32_t block) const {
    size_t size = 0;
    check(lvm_uniform_block_size(h_, block, &size));
    return size;
  }
  std::string disassembly(lvm_stage stage) const {
    const char* text = lvm_program_disassembly(h_, stage);
    return text ? text : "";
  }
  // The whole program as one .lvm file to ship (lvm_program_save); load it
  // as Program(context, Shader::lvm(bytes, size)).
  std::vector<uint8_t> save(bool strip = false) const {
    size_t size = 0;
    const uint8_t* bytes = lvm_program_save(h_, strip ? LVM_SAVE_STRIP : 0, &size);
    if (!bytes) throw Error(LVM_ERROR_INVALID_OPERATION, lvm_last_error());
    return std::vector<uint8_t>(bytes, bytes + size);
  }
  std::vector<uint8_t> lvmFile(lvm_stage stage) const {
    size_t size = 0;
    const uint8_t* bytes = lvm_program_lvm(h_, stage, &size);
    return bytes ? std::vector<uint8_t>(bytes, bytes + size) : std::vector<uint8_t>();
  }
  std::vector<uint32_t> spirv(lvm_stage stage) const {
    size_t count = 0;
    const uint32_t* words = lvm_program_spirv(h_, stage, &count);
    return words ? std::vector<uint32_t>(words, words + count) : std::vector<uint32_t>();
  }
  // A pass's output, for a program made with LVM_PROGRAM_TRACE; "" if none.
  std::string trace(lvm_stage stage, const char* pass) const {
    const char* text = lvm_program_trace(h_, stage, pass);
    return text ? text : "";
  }
  std::string spirvAssembly(lvm_stage stage) const {
    const char* text = lvm_program_spirv_assembly(h_, stage);
    return text ? text : "";
  }
};

class Texture : public Handle<lvm_texture, lvm_texture_destroy> {
 public:
  Texture(Context& context, lvm_texture_target target) { check(lvm_texture_create(context.get(), target, &h_)); }
  void image(lvm_face face, uint32_t level, lvm_texture_format format, uint32_t width, uint32_t height,
             const void* data, size_t size) {
    check(lvm_texture_image(h_, face, level, format, width, height, data, size));
  }
  void image3D(uint32_t level, lvm_texture_format format, uint32_t width, uint32_t height, uint32_t depth,
               const void* data, size_t size) {
    check(lvm_texture_image_3d(h_, level, format, width, height, depth, data, size));
  }
  void generateMipmap() { check(lvm_texture_generate_mipmap(h_)); }
  void parameter(lvm_texture_param p, int32_t value) { check(lvm_texture_parameter(h_, p, value)); }
  bool complete() const { return lvm_texture_complete(h_) != 0; }
};

// A profile of a program stage's draws (lvm_profile_create); a state counts
// into it while State::profile has it attached.
class Profile : public Handle<lvm_profile, lvm_profile_destroy> {
 public:
  Profile(const Program& program, lvm_stage stage) { check(lvm_profile_create(program.get(), stage, &h_)); }
  std::string json() {
    const char* text = lvm_profile_json(h_);
    if (!text) throw Error(LVM_ERROR_INVALID_OPERATION, lvm_last_error());
    return text;
  }
  void reset() { check(lvm_profile_reset(h_)); }
};

class State : public Handle<lvm_state, lvm_state_destroy> {
 public:
  explicit State(const Program& program) {
    check(lvm_state_create(program.get(), &h_));
    program_ = lvm_state_program(h_);
  }

  // Any uniform by GL name from numbers (lvm_uniform_numbers). A declared
  // but inactive name is ignored, as GL ignores location -1; a name no
  // shader declares is an error.
  void set(const char* name, const double* values, size_t count) {
    check(lvm_uniform_numbers(h_, uniformLocationOf(name), count, values));
  }
  void set(const char* name, const float* values, size_t count) {
    const std::vector<double> numbers(values, values + count);
    set(name, numbers.data(), numbers.size());
  }
  void set(const char* name, std::initializer_list<double> values) { set(name, values.begin(), values.size()); }
  void uniformMatrix4(const char* name, const float* columns, uint32_t count = 1) {
    check(lvm_uniform_matrix4fv(h_, uniformLocationOf(name), count, 0, columns));
  }
  void uniformBlock(const char* name, const void* data, size_t size) {
    const int32_t block = lvm_uniform_block_index(program_, name);
    if (block < 0) throw Error(LVM_ERROR_NOT_FOUND, std::string("no uniform block named '") + name + "'");
    check(lvm_uniform_block(h_, uint32_t(block), data, size));
  }
  // Uniforms by GL name or location, typed as glUniform* is: floats for
  // float vectors and matrices (columns, as glUniformMatrix*fv without
  // transpose), ints for ints, bools and samplers, uints for uints; the
  // values make whole elements, an array's from the location on. A
  // location of -1 is ignored, as GL ignores it.
  void uniform(const char* name, Values<float> values) { uniform(uniformLocationOf(name), values); }
  void uniform(const char* name, Values<int32_t> values) { uniform(uniformLocationOf(name), values); }
  void uniform(const char* name, Values<uint32_t> values) { uniform(uniformLocationOf(name), values); }
  template <class T>
  void uniform(const char* name, std::initializer_list<T> values) {
    uniform(name, Values<T>(values.begin(), values.size()));
  }
  template <class T>
  void uniform(int32_t location, std::initializer_list<T> values) {
    uniform(location, Values<T>(values.begin(), values.size()));
  }
  void uniform(int32_t location, Values<float> values) {
    const uint32_t elements = elementsAt(location, values.size());
    if (!elements) return;
    const float* v = values.data();
    switch (typeAt(location)) {
      case LVM_FLOAT: return check(lvm_uniform1fv(h_, location, elements, v));
      case LVM_FLOAT_VEC2: return check(lvm_uniform2fv(h_, location, elements, v));
      case LVM_FLOAT_VEC3: return check(lvm_uniform3fv(h_, location, elements, v));
      case LVM_FLOAT_VEC4: return check(lvm_uniform4fv(h_, location, elements, v));
      case LVM_FLOAT_MAT2: return check(lvm_uniform_matrix2fv(h_, location, elements, 0, v));
      case LVM_FLOAT_MAT3: return check(lvm_uniform_matrix3fv(h_, location, elements, 0, v));
      case LVM_FLOAT_MAT4: return check(lvm_uniform_matrix4fv(h_, location, elements, 0, v));
      case LVM_FLOAT_MAT2x3: return check(lvm_uniform_matrix2x3fv(h_, location, elements, 0, v));
      case LVM_FLOAT_MAT3x2: return check(lvm_uniform_matrix3x2fv(h_, location, elements, 0, v));
      case LVM_FLOAT_MAT2x4: return check(lvm_uniform_matrix2x4fv(h_, location, elements, 0, v));
      case LVM_FLOAT_MAT4x2: return check(lvm_uniform_matrix4x2fv(h_, location, elements, 0, v));
      case LVM_FLOAT_MAT3x4: return check(lvm_uniform_matrix3x4fv(h_, location, elements, 0, v));
      case LVM_FLOAT_MAT4x3: return check(lvm_uniform_matrix4x3fv(h_, location, elements, 0, v));
      default: return check(lvm_uniform1fv(h_, location, elements, v));  // refused with the uniform's type named
    }
  }
  void uniform(int32_t location, Values<int32_t> values) {
    static constexpr VectorSetter<int32_t> kSetters[4] = {lvm_uniform1iv, lvm_uniform2iv, lvm_uniform3iv,
                                                          lvm_uniform4iv};
    uniformVectors(location, values, kSetters);
  }
  void uniform(int32_t location, Values<uint32_t> values) {
    static constexpr VectorSetter<uint32_t> kSetters[4] = {lvm_uniform1uiv, lvm_uniform2uiv, lvm_uniform3uiv,
                                                           lvm_uniform4uiv};
    uniformVectors(location, values, kSetters);
  }
  // A sampler uniform's texture unit (glUniform1i), and the texture there.
  void sampler(const char* name, uint32_t unit) {
    const int32_t value[1] = {int32_t(unit)};
    uniform(name, Values<int32_t>(value));
  }
  void bindTexture(uint32_t unit, const Texture& texture) { check(lvm_bind_texture(h_, unit, texture.get())); }
  void unbindTexture(uint32_t unit) { check(lvm_bind_texture(h_, unit, nullptr)); }
  void depthRange(float nearValue, float farValue) { check(lvm_depth_range(h_, nearValue, farValue)); }

  // Inputs and outputs by name, or by index (lvm_input_location,
  // lvm_output_location). A declared but inactive name is ignored; a name
  // the stage does not declare is an error.
  void input(lvm_stage stage, const char* name, const void* buffer, size_t bufferSize, const VertexLayout& layout = {}) {
    input(stage, inputIndexOf(stage, name), buffer, bufferSize, layout);
  }
  void input(lvm_stage stage, int32_t index, const void* buffer, size_t bufferSize, const VertexLayout& layout = {}) {
    check(lvm_input_pointer(h_, stage, uint32_t(index), layout.components, layout.type, layout.normalized,
                            layout.stride, buffer, bufferSize, layout.offset));
  }
  void output(lvm_stage stage, const char* name, void* buffer, size_t stride, size_t bufferSize) {
    output(stage, outputIndexOf(stage, name), buffer, stride, bufferSize);
  }
  void output(lvm_stage stage, int32_t index, void* buffer, size_t stride, size_t bufferSize) {
    check(lvm_output_buffer(h_, stage, uint32_t(index), buffer, stride, bufferSize));
  }
  void outputPlanes(lvm_stage stage, const char* name, void* buffer, size_t planeStride, size_t bufferSize) {
    outputPlanes(stage, outputIndexOf(stage, name), buffer, planeStride,
                 bufferSize);
  }
  void outputPlanes(lvm_stage stage, int32_t index, void* buffer, size_t planeStride, size_t bufferSize) {
    check(lvm_output_planes(h_, stage, uint32_t(index), buffer, planeStride, bufferSize));
  }
  void outputRgba8(lvm_stage stage, const char* name, void* buffer, size_t stride, size_t elementStride,
                   size_t bufferSize) {
    outputRgba8(stage, outputIndexOf(stage, name), buffer, stride,
                elementStride, bufferSize);
  }
  void outputRgba8(lvm_stage stage, int32_t index, void* buffer, size_t stride, size_t elementStride,
                   size_t bufferSize) {
    check(lvm_output_rgba8(h_, stage, uint32_t(index), buffer, stride, elementStride, bufferSize));
  }
  void discards(uint8_t* flags, size_t size) { check(lvm_discard_buffer(h_, flags, size)); }
  void draw(lvm_stage stage, size_t first, size_t count) { check(lvm_draw(h_, stage, first, count)); }
  void drawIndexed(const void* indices, lvm_index_type type, size_t count) {
    check(lvm_draw_indexed(h_, indices, type, count));
  }
  // The plane path (lvm_draw_quads).
  void drawQuads(const lvm_primitive* primitives, size_t primitiveCount, const lvm_quad* quads, size_t quadCount,
                 uint8_t* coverage = nullptr) {
    check(lvm_draw_quads(h_, primitives, primitiveCount, quads, quadCount, coverage));
  }
  void threading(lvm_threading threading) { check(lvm_state_set_threading(h_, threading)); }
  // A state with this one's values, for another thread (lvm_state_clone).
  State clone() const {
    lvm_state* copy = nullptr;
    check(lvm_state_clone(h_, &copy));
    return State(copy);
  }

  // lanevm's tools: the stage's draws count into `profile` (nullptr stops),
  // or report invocation K's source lines to `onLine` (empty stops).
  void profile(lvm_stage stage, Profile* profile) {
    check(lvm_state_set_profile(h_, stage, profile ? profile->get() : nullptr));
  }
  using TraceFn = std::function<void(const lvm_trace_line&)>;
  void trace(lvm_stage stage, size_t invocation, TraceFn onLine) {
    if (!onLine) {
      check(lvm_state_set_trace(h_, stage, invocation, nullptr, nullptr));
      traceFn_.reset();
      return;
    }
    auto fn = std::make_unique<TraceFn>(std::move(onLine));
    check(lvm_state_set_trace(h_, stage, invocation,
                              [](void* user, const lvm_trace_line* line) { (*static_cast<TraceFn*>(user))(*line); },
                              fn.get()));
    traceFn_ = std::move(fn);
  }

 private:
  explicit State(lvm_state* adopted) : program_(lvm_state_program(adopted)) { h_ = adopted; }
  // A name's location, -1 for a declared but inactive one; an error for
  // one no shader declares.
  int32_t uniformLocationOf(const char* name) const {
    return found(lvm_uniform_location(program_, name), lvm_declares_uniform(program_, name), "a uniform", name);
  }
  int32_t inputIndexOf(lvm_stage stage, const char* name) const {
    return found(lvm_input_location(program_, stage, name), lvm_declares_input(program_, stage, name), "an input", name);
  }
  int32_t outputIndexOf(lvm_stage stage, const char* name) const {
    return found(lvm_output_location(program_, stage, name), lvm_declares_output(program_, stage, name), "an output",
                 name);
  }
  // The type of the uniform at a location, and the whole elements `count`
  // values make of it (0 for location -1); an error if they are not whole.
  lvm_type typeAt(int32_t location) const {
    lvm_variable_info info{};
    check(lvm_uniform_at(program_, location, &info, nullptr));
    return info.type;
  }
  uint32_t elementsAt(int32_t location, size_t count) const {
    if (location < 0) return 0;
    const uint32_t words = lvm_type_components(typeAt(location));
    if (words == 0 || count % words != 0)
      throw Error(LVM_ERROR_INVALID_OPERATION, std::to_string(count) + " values do not make whole elements of a " +
                                                   lvm_type_name(typeAt(location)));
    return uint32_t(count / words);
  }
  // An int or uint uniform's elements, through the setter of its component
  // count (the 1-component one for any other type, which refuses it, naming it).
  template <class T> using VectorSetter = lvm_status (*)(lvm_state*, int32_t, uint32_t, const T*);
  template <class T> void uniformVectors(int32_t location, Values<T> values, const VectorSetter<T> (&setters)[4]) {
    const uint32_t elements = elementsAt(location, values.size());
    if (!elements) return;
    const uint32_t components = lvm_type_components(typeAt(location));
    const uint32_t k = components >= 2 && components <= 4 ? components - 1 : 0;
    check(setters[k](h_, location, elements, values.data()));
  }
  static int32_t found(int32_t location, int declared, const char* what, const char* name) {
    if (location < 0 && !declared)
      throw Error(LVM_ERROR_NOT_FOUND, std::string("no shader of the program declares ") + what + " named '" + name + "'");
    return location;
  }
  const lvm_program* program_ = nullptr;  // the state's own reference
  std::unique_ptr<TraceFn> traceFn_;      // where the trace's C callback goes
};

}  // namespace lanevm

#endif  // LANEVM_LANEVM_HPP
