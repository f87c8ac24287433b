// The C interface (lanevm/lanevm.h) over the runtime's objects: every entry
// point checks its handles and pointers, runs the call, and turns any
// exception into a status and this thread's last error. Nothing throws past
// this file.
#include <algorithm>
#include <cstring>
#include <new>
#include <string>
#include <thread>

#include "lanevm/lanevm.h"
#include "runtime/ApiError.h"
#include "runtime/Context.h"
#include "runtime/LinkedProgram.h"
#include "runtime/ProgramState.h"
#include "runtime/TextureStorage.h"
#include "vm/Disassembler.h"
#include "vm/Serialization.h"

using lanevm::Stage;
using lanevm::runtime::ApiError;
using lanevm::runtime::fail;

struct lvm_context {
  std::shared_ptr<lanevm::runtime::Context> impl;
};
struct lvm_program {
  std::shared_ptr<const lanevm::runtime::LinkedProgram> impl;
};
struct lvm_state {
  std::unique_ptr<lanevm::runtime::ProgramState> impl;
  lvm_program program;  // the program it was made for, held with it
};
struct lvm_texture {
  std::shared_ptr<lanevm::runtime::TextureStorage> impl;
};
struct lvm_profile {
  std::shared_ptr<lanevm::runtime::ProfileObject> impl;
};

namespace {

thread_local std::string lastError;

template <class F>
lvm_status guarded(F&& f) {
  try {
    f();
    return LVM_OK;
  } catch (const ApiError& e) {
    lastError = e.what();
    return e.status();
  } catch (const std::bad_alloc&) {
    lastError = "out of memory";
    return LVM_ERROR_OUT_OF_MEMORY;
  } catch (const std::exception& e) {
    lastError = std::string("internal error: ") + e.what();
    return LVM_ERROR_INVALID_OPERATION;
  }
}

// The same for entry points that answer with a value: `fallback` on failure.
template <class T, class F>
T answered(T fallback, F&& f) {
  T value = fallback;
  guarded([&] { value = f(); });
  return value;
}

template <class T>
T& need(T* handle, const char* what) {
  if (handle == nullptr) fail(LVM_ERROR_INVALID_ARGUMENT, std::string(what) + " is NULL");
  return *handle;
}

void needPointer(const void* p, const char* what) {
  if (p == nullptr) fail(LVM_ERROR_INVALID_ARGUMENT, std::string(what) + " is NULL");
}

Stage toStage(lvm_stage s) {
  if (s != LVM_STAGE_VERTEX && s != LVM_STAGE_FRAGMENT) fail(LVM_ERROR_INVALID_ARGUMENT, "unknown stage " + std::to_string(int(s)));
  return s == LVM_STAGE_VERTEX ? Stage::Vertex : Stage::Fragment;
}

lanevm::runtime::ProgramState& state(lvm_state* s) { return *need(s, "the state").impl; }

void describe(const lanevm::runtime::UniformEntry& e, lvm_variable_info& info) {
  info.name = e.name.c_str();
  info.type = lanevm::runtime::glType(e.type);
  info.array_size = e.arraySize;
  info.location = e.location;
  info.precision = lvm_precision(e.precision);
  info.interpolation = LVM_INTERPOLATION_SMOOTH;
  info.plane = -1;
  info.layout_location = -1;
}

void describe(const lanevm::runtime::InterfaceEntry& e, int32_t index, lvm_variable_info& info) {
  info.name = e.name.c_str();
  info.type = lanevm::runtime::glType(e.type);
  info.array_size = e.arraySize;
  info.location = index;
  info.precision = lvm_precision(e.precision);
  info.interpolation = e.interpolation == lanevm::Interpolation::Flat ? LVM_INTERPOLATION_FLAT : LVM_INTERPOLATION_SMOOTH;
  info.plane = e.plane;
  info.layout_location = e.layoutLocation;
}

lanevm::runtime::ComponentType componentType(lvm_component_type t) {
  using lanevm::runtime::ComponentType;
  switch (t) {
    case LVM_COMPONENT_BYTE: return ComponentType::Int8;
    case LVM_COMPONENT_UNSIGNED_BYTE: return ComponentType::UInt8;
    case LVM_COMPONENT_SHORT: return ComponentType::Int16;
    case LVM_COMPONENT_UNSIGNED_SHORT: return ComponentType::UInt16;
    case LVM_COMPONENT_INT: return ComponentType::Int32;
    case LVM_COMPONENT_UNSIGNED_INT: return ComponentType::UInt32;
    case LVM_COMPONENT_FLOAT: return ComponentType::Float32;
    case LVM_COMPONENT_HALF_FLOAT: return ComponentType::Float16;
    case LVM_COMPONENT_FIXED: return ComponentType::Fixed;
    case LVM_COMPONENT_MAX_ENUM: break;
  }
  fail(LVM_ERROR_INVALID_ARGUMENT, "unknown component type " + std::to_string(int(t)));
}

using Setter = lanevm::runtime::ProgramState::Setter;
using lanevm::runtime::LinkedProgram;

// lvm_input and lvm_output: entry `index` of one of a stage's lists.
lvm_status describeEntry(const lvm_program* program, lvm_stage stage, uint32_t index, lvm_variable_info* info,
                         const std::vector<lanevm::runtime::InterfaceEntry>& (LinkedProgram::*list)(lanevm::Stage) const,
                         const char* what) {
  return guarded([&] {
    needPointer(info, "the info");
    const auto& entries = (need(program, "the program").impl.get()->*list)(toStage(stage));
    if (index >= entries.size()) fail(LVM_ERROR_NOT_FOUND, std::string("no ") + what + " " + std::to_string(index));
    describe(entries[index], int32_t(index), *info);
  });
}

}  // namespace

extern "C" {

const char* lvm_status_name(lvm_status status) {
  switch (status) {
    case LVM_OK: return "LVM_OK";
    case LVM_ERROR_INVALID_ARGUMENT: return "LVM_ERROR_INVALID_ARGUMENT";
    case LVM_ERROR_INVALID_OPERATION: return "LVM_ERROR_INVALID_OPERATION";
    case LVM_ERROR_NOT_FOUND: return "LVM_ERROR_NOT_FOUND";
    case LVM_ERROR_OUT_OF_RANGE: return "LVM_ERROR_OUT_OF_RANGE";
    case LVM_ERROR_COMPILE: return "LVM_ERROR_COMPILE";
    case LVM_ERROR_LINK: return "LVM_ERROR_LINK";
    case LVM_ERROR_INVALID_PROGRAM: return "LVM_ERROR_INVALID_PROGRAM";
    case LVM_ERROR_EXECUTION: return "LVM_ERROR_EXECUTION";
    case LVM_ERROR_UNSUPPORTED: return "LVM_ERROR_UNSUPPORTED";
    case LVM_ERROR_OUT_OF_MEMORY: return "LVM_ERROR_OUT_OF_MEMORY";
    case LVM_STATUS_MAX_ENUM: break;
  }
  return "unknown status";
}

const char* lvm_last_error(void) { return lastError.c_str(); }

namespace {

// Every basic type GL names, once each, with its GLSL spelling.
struct NamedType {
  lvm_type gl;
  lanevm::BasicType type;
  std::string name;
};
const NamedType* namedType(lvm_type type) {
  static const std::vector<NamedType> types = [] {
    std::vector<NamedType> list;
    auto add = [&](const lanevm::BasicType& t) { list.push_back({lanevm::runtime::glType(t), t, lanevm::glslName(t)}); };
    for (auto kind : {lanevm::ScalarKind::Float, lanevm::ScalarKind::Int, lanevm::ScalarKind::UInt, lanevm::ScalarKind::Bool})
      for (uint8_t columns = 1; columns <= 4; ++columns)
        for (uint8_t rows = 1; rows <= 4; ++rows)
          if (columns == 1 || (kind == lanevm::ScalarKind::Float && rows > 1)) add({kind, rows, columns, lanevm::SamplerDim::None});
    for (auto dim : {lanevm::SamplerDim::Tex2D, lanevm::SamplerDim::Cube, lanevm::SamplerDim::Tex3D,
                     lanevm::SamplerDim::Tex2DArray, lanevm::SamplerDim::Tex2DShadow, lanevm::SamplerDim::CubeShadow,
                     lanevm::SamplerDim::Tex2DArrayShadow})
      add({lanevm::ScalarKind::Sampler, 1, 1, dim});
    for (auto sampled : {lanevm::ScalarKind::Int, lanevm::ScalarKind::UInt})
      for (auto dim : {lanevm::SamplerDim::Tex2D, lanevm::SamplerDim::Cube, lanevm::SamplerDim::Tex3D,
                       lanevm::SamplerDim::Tex2DArray})
        add({lanevm::ScalarKind::Sampler, 1, 1, dim, sampled});
    return list;
  }();
  for (const NamedType& t : types)
    if (t.gl == type) return &t;
  return nullptr;
}

}  // namespace

const char* lvm_type_name(lvm_type type) {
  const NamedType* t = namedType(type);
  return t ? t->name.c_str() : "";
}

uint32_t lvm_type_components(lvm_type type) {
  const NamedType* t = namedType(type);
  return t ? uint32_t(t->type.rows) * t->type.columns : 0;
}

uint32_t lvm_type_column_size(lvm_type type) {
  const NamedType* t = namedType(type);
  return t ? t->type.rows : 0;
}

lvm_status lvm_context_create(const lvm_context_desc* desc, lvm_context** context) {
  return guarded([&] {
    needPointer(context, "the context pointer");
    const lvm_context_desc defaults{};
    const lvm_context_desc& d = desc ? *desc : defaults;
    uint32_t threads = d.threads ? d.threads : std::max(1u, std::thread::hardware_concurrency());
    if (threads > 256) fail(LVM_ERROR_OUT_OF_RANGE, "at most 256 threads, not " + std::to_string(threads));
    lanevm::vm::Backend backend;
    std::string error;
    if (!lanevm::vm::chooseBackend(d.backend ? d.backend : "", backend, error))
      fail(error.rfind("unknown", 0) == 0 ? LVM_ERROR_INVALID_ARGUMENT : LVM_ERROR_UNSUPPORTED, error);
    auto made = std::make_unique<lvm_context>();
    made->impl = std::make_shared<lanevm::runtime::Context>(threads, backend);
    *context = made.release();
  });
}

void lvm_context_destroy(lvm_context* context) { delete context; }

const char* lvm_backend_name(uint32_t index) {
  return index < std::size(lanevm::vm::kAllBackends) ? lanevm::vm::backendName(lanevm::vm::kAllBackends[index]) : nullptr;
}

const char* lvm_context_backend(const lvm_context* context) {
  return answered<const char*>("", [&] { return lanevm::vm::backendName(need(context, "the context").impl->backend()); });
}

uint32_t lvm_context_threads(const lvm_context* context) {
  return answered<uint32_t>(0, [&] { return uint32_t(need(context, "the context").impl->pool().threads()); });
}

lvm_status lvm_context_set_limit(lvm_context* context, const char* name, int64_t value) {
  return guarded([&] {
    needPointer(name, "the limit's name");
    need(context, "the context").impl->setLimit(name, value);
  });
}

lvm_status lvm_context_get_limit(const lvm_context* context, const char* name, int64_t* value) {
  return guarded([&] {
    needPointer(name, "the limit's name");
    needPointer(value, "the value pointer");
    *value = need(context, "the context").impl->limit(name);
  });
}

lvm_status lvm_context_use_es2_minimum_limits(lvm_context* context) {
  return guarded([&] { need(context, "the context").impl->useEs2MinimumLimits(); });
}

lvm_status lvm_program_create(lvm_context* context, const lvm_program_desc* desc, lvm_program** program) {
  return guarded([&] {
    needPointer(program, "the program pointer");
    needPointer(desc, "the program description");
    auto linked = std::make_shared<const lanevm::runtime::LinkedProgram>(need(context, "the context").impl, *desc);
    auto made = std::make_unique<lvm_program>();
    made->impl = std::move(linked);
    *program = made.release();
  });
}

void lvm_program_destroy(lvm_program* program) { delete program; }

int lvm_program_has_stage(const lvm_program* program, lvm_stage stage) {
  return answered(0, [&] { return need(program, "the program").impl->stage(toStage(stage)) ? 1 : 0; });
}

const char* lvm_program_log(const lvm_program* program) {
  return answered<const char*>("", [&] { return need(program, "the program").impl->log().c_str(); });
}

int32_t lvm_uniform_location(const lvm_program* program, const char* name) {
  return answered<int32_t>(-1, [&] {
    needPointer(name, "the name");
    return need(program, "the program").impl->uniformLocation(name);
  });
}

uint32_t lvm_active_uniform_count(const lvm_program* program) {
  return answered<uint32_t>(0, [&] { return uint32_t(need(program, "the program").impl->uniforms().size()); });
}

lvm_status lvm_active_uniform(const lvm_program* program, uint32_t index, lvm_variable_info* info) {
  return guarded([&] {
    needPointer(info, "the info");
    const auto& list = need(program, "the program").impl->uniforms();
    if (index >= list.size()) fail(LVM_ERROR_NOT_FOUND, "no active uniform " + std::to_string(index));
    describe(list[index], *info);
  });
}

lvm_status lvm_uniform_at(const lvm_program* program, int32_t location, lvm_variable_info* info, uint32_t* element) {
  return guarded([&] {
    needPointer(info, "the info");
    uint32_t at = 0;
    const lanevm::runtime::UniformEntry* e = need(program, "the program").impl->atLocation(location, at);
    if (!e) fail(LVM_ERROR_NOT_FOUND, "no uniform has location " + std::to_string(location));
    describe(*e, *info);
    if (element) *element = at;
  });
}

int32_t lvm_input_location(const lvm_program* program, lvm_stage stage, const char* name) {
  return answered<int32_t>(-1, [&] {
    needPointer(name, "the name");
    return need(program, "the program").impl->inputLocation(toStage(stage), name);
  });
}

uint32_t lvm_input_count(const lvm_program* program, lvm_stage stage) {
  return answered<uint32_t>(0, [&] { return uint32_t(need(program, "the program").impl->inputs(toStage(stage)).size()); });
}

lvm_status lvm_input(const lvm_program* program, lvm_stage stage, uint32_t index, lvm_variable_info* info) {
  return describeEntry(program, stage, index, info, &LinkedProgram::inputs, "input");
}

int32_t lvm_output_location(const lvm_program* program, lvm_stage stage, const char* name) {
  return answered<int32_t>(-1, [&] {
    needPointer(name, "the name");
    return need(program, "the program").impl->outputLocation(toStage(stage), name);
  });
}

uint32_t lvm_output_count(const lvm_program* program, lvm_stage stage) {
  return answered<uint32_t>(0, [&] { return uint32_t(need(program, "the program").impl->outputs(toStage(stage)).size()); });
}

lvm_status lvm_output(const lvm_program* program, lvm_stage stage, uint32_t index, lvm_variable_info* info) {
  return describeEntry(program, stage, index, info, &LinkedProgram::outputs, "output");
}

int lvm_declares_uniform(const lvm_program* program, const char* name) {
  return answered(0, [&] {
    needPointer(name, "the name");
    return need(program, "the program").impl->declaresUniform(name) ? 1 : 0;
  });
}

int lvm_declares_output(const lvm_program* program, lvm_stage stage, const char* name) {
  return answered<int>(0, [&] {
    needPointer(name, "the name");
    return need(program, "the program").impl->declaresOutput(toStage(stage), name) ? 1 : 0;
  });
}

int lvm_declares_input(const lvm_program* program, lvm_stage stage, const char* name) {
  return answered(0, [&] {
    needPointer(name, "the name");
    return need(program, "the program").impl->declaresInput(toStage(stage), name) ? 1 : 0;
  });
}

int32_t lvm_uniform_block_index(const lvm_program* program, const char* name) {
  return answered<int32_t>(-1, [&] {
    needPointer(name, "the name");
    const auto& blocks = need(program, "the program").impl->blocks();
    for (size_t i = 0; i < blocks.size(); ++i)
      if (blocks[i].name == name) return int32_t(i);
    return -1;
  });
}

lvm_status lvm_uniform_block_size(const lvm_program* program, uint32_t block, size_t* size) {
  return guarded([&] {
    needPointer(size, "the size pointer");
    const auto& blocks = need(program, "the program").impl->blocks();
    if (block >= blocks.size()) fail(LVM_ERROR_NOT_FOUND, "no uniform block " + std::to_string(block));
    *size = blocks[block].size;
  });
}

const char* lvm_program_disassembly(const lvm_program* program, lvm_stage stage) {
  return answered<const char*>(nullptr, [&]() -> const char* {
    const auto* s = need(program, "the program").impl->stage(toStage(stage));
    return s ? s->disassembly().c_str() : nullptr;
  });
}

const uint8_t* lvm_program_lvm(const lvm_program* program, lvm_stage stage, size_t* size) {
  if (size) *size = 0;
  return answered<const uint8_t*>(nullptr, [&]() -> const uint8_t* {
    const auto* s = need(program, "the program").impl->stage(toStage(stage));
    if (!s) return nullptr;
    if (size) *size = s->lvm().size();
    return s->lvm().data();
  });
}

const uint8_t* lvm_program_save(const lvm_program* program, uint32_t flags, size_t* size) {
  if (size) *size = 0;
  return answered<const uint8_t*>(nullptr, [&]() -> const uint8_t* {
    if (flags & ~uint32_t(LVM_SAVE_STRIP)) fail(LVM_ERROR_INVALID_ARGUMENT, "unknown save flags " + std::to_string(flags));
    const std::vector<uint8_t>& file = need(program, "the program").impl->file(flags & LVM_SAVE_STRIP);
    if (size) *size = file.size();
    return file.data();
  });
}

lvm_status lvm_lvm_stages(const void* data, size_t size, uint32_t* stages) {
  return guarded([&] {
    needPointer(data, "the data");
    needPointer(stages, "the stages pointer");
    const auto* bytes = static_cast<const uint8_t*>(data);
    std::vector<lanevm::vm::StageCode> programs;
    std::string error;
    if (!lanevm::vm::readLvmFile(std::vector<uint8_t>(bytes, bytes + size), programs, error))
      fail(LVM_ERROR_INVALID_PROGRAM, error);
    uint32_t bits = 0;
    for (const auto& p : programs)
      bits |= 1u << (p.stage == lanevm::Stage::Vertex ? LVM_STAGE_VERTEX : LVM_STAGE_FRAGMENT);
    *stages = bits;
  });
}

const uint32_t* lvm_program_spirv(const lvm_program* program, lvm_stage stage, size_t* word_count) {
  if (word_count) *word_count = 0;
  return answered<const uint32_t*>(nullptr, [&]() -> const uint32_t* {
    const auto* s = need(program, "the program").impl->stage(toStage(stage));
    if (!s || s->spirv().empty()) return nullptr;
    if (word_count) *word_count = s->spirv().size();
    return s->spirv().data();
  });
}

const char* lvm_program_spirv_assembly(const lvm_program* program, lvm_stage stage) {
  return answered<const char*>(nullptr, [&]() -> const char* {
    const auto* s = need(program, "the program").impl->stage(toStage(stage));
    return s && !s->spirv().empty() ? s->spirvAssembly().c_str() : nullptr;
  });
}

lvm_status lvm_program_stats_get(const lvm_program* program, lvm_stage stage, lvm_program_stats* stats) {
  return guarded([&] {
    needPointer(stats, "the stats");
    const auto* s = need(program, "the program").impl->stage(toStage(stage));
    if (!s) fail(LVM_ERROR_INVALID_OPERATION, std::string("the program has no ") + lanevm::stageName(toStage(stage)) + " shader");
    const lanevm::vm::StageCode& p = s->program();
    stats->code_bytes = p.code.size() * 2;
    stats->preshader_bytes = p.preshader.size() * 2;
    stats->constant_bytes = p.constants.size() * 4;
    stats->spirv_bytes = s->spirv().size() * 4;
    stats->temporary_registers = p.layout.temporaries;
  });
}


const char* lvm_opcode_table(void) {
  static const std::string table = lanevm::vm::opcodeTableMarkdown();
  return table.c_str();
}

const char* lvm_compiler_pass(uint32_t index) {
  const lanevm::runtime::ShaderCompiler* compiler = lanevm::runtime::shaderCompiler();
  return compiler ? compiler->tracedPass(index) : nullptr;
}

const char* lvm_program_trace(const lvm_program* program, lvm_stage stage, const char* pass) {
  return answered<const char*>(nullptr, [&]() -> const char* {
    needPointer(pass, "the pass");
    const auto* s = need(program, "the program").impl->stage(toStage(stage));
    if (!s) return nullptr;
    for (const auto& t : s->trace())
      if (t.pass == pass) return t.text.c_str();
    return nullptr;
  });
}

lvm_status lvm_texture_create(lvm_context* context, lvm_texture_target target, lvm_texture** texture) {
  return guarded([&] {
    needPointer(texture, "the texture pointer");
    need(context, "the context");
    if (target != LVM_TEXTURE_2D && target != LVM_TEXTURE_CUBE_MAP && target != LVM_TEXTURE_3D &&
        target != LVM_TEXTURE_2D_ARRAY)
      fail(LVM_ERROR_INVALID_ARGUMENT, "unknown texture target " + std::to_string(int(target)));
    auto made = std::make_unique<lvm_texture>();
    made->impl = std::make_shared<lanevm::runtime::TextureStorage>(target);
    *texture = made.release();
  });
}

void lvm_texture_destroy(lvm_texture* texture) { delete texture; }

lvm_status lvm_texture_image(lvm_texture* texture, lvm_face face, uint32_t level, lvm_texture_format format,
                             uint32_t width, uint32_t height, const void* data, size_t size) {
  return guarded([&] { need(texture, "the texture").impl->image(face, level, format, width, height, data, size); });
}

lvm_status lvm_texture_image_3d(lvm_texture* texture, uint32_t level, lvm_texture_format format, uint32_t width,
                                uint32_t height, uint32_t depth, const void* data, size_t size) {
  return guarded([&] { need(texture, "the texture").impl->image3D(level, format, width, height, depth, data, size); });
}

lvm_status lvm_texture_generate_mipmap(lvm_texture* texture) {
  return guarded([&] { need(texture, "the texture").impl->generateMipmap(); });
}

lvm_status lvm_texture_parameter(lvm_texture* texture, lvm_texture_param parameter, int32_t value) {
  return guarded([&] { need(texture, "the texture").impl->parameter(parameter, value); });
}

int lvm_texture_complete(const lvm_texture* texture) {
  return answered(0, [&] { return need(texture, "the texture").impl->complete() ? 1 : 0; });
}

lvm_status lvm_state_create(const lvm_program* program, lvm_state** out) {
  return guarded([&] {
    needPointer(out, "the state pointer");
    auto made = std::make_unique<lvm_state>();
    made->impl = std::make_unique<lanevm::runtime::ProgramState>(need(program, "the program").impl);
    made->program.impl = program->impl;
    *out = made.release();
  });
}

void lvm_state_destroy(lvm_state* s) { delete s; }

const lvm_program* lvm_state_program(const lvm_state* s) {
  return answered<const lvm_program*>(nullptr, [&] { return &need(s, "the state").program; });
}

#define LANEVM_UNIFORM_SCALARS(suffix, T, setter)                                                             \
  lvm_status lvm_uniform1##suffix(lvm_state* s, int32_t l, T x) {                                            \
    const T v[] = {x};                                                                                       \
    return guarded([&] { state(s).uniform(l, setter, 1, 1, 1, v); });                                        \
  }                                                                                                          \
  lvm_status lvm_uniform2##suffix(lvm_state* s, int32_t l, T x, T y) {                                       \
    const T v[] = {x, y};                                                                                    \
    return guarded([&] { state(s).uniform(l, setter, 1, 2, 1, v); });                                        \
  }                                                                                                          \
  lvm_status lvm_uniform3##suffix(lvm_state* s, int32_t l, T x, T y, T z) {                                  \
    const T v[] = {x, y, z};                                                                                 \
    return guarded([&] { state(s).uniform(l, setter, 1, 3, 1, v); });                                        \
  }                                                                                                          \
  lvm_status lvm_uniform4##suffix(lvm_state* s, int32_t l, T x, T y, T z, T w) {                             \
    const T v[] = {x, y, z, w};                                                                              \
    return guarded([&] { state(s).uniform(l, setter, 1, 4, 1, v); });                                        \
  }                                                                                                          \
  lvm_status lvm_uniform1##suffix##v(lvm_state* s, int32_t l, uint32_t n, const T* v) {                      \
    return guarded([&] { state(s).uniform(l, setter, 1, 1, n, v); });                                        \
  }                                                                                                          \
  lvm_status lvm_uniform2##suffix##v(lvm_state* s, int32_t l, uint32_t n, const T* v) {                      \
    return guarded([&] { state(s).uniform(l, setter, 1, 2, n, v); });                                        \
  }                                                                                                          \
  lvm_status lvm_uniform3##suffix##v(lvm_state* s, int32_t l, uint32_t n, const T* v) {                      \
    return guarded([&] { state(s).uniform(l, setter, 1, 3, n, v); });                                        \
  }                                                                                                          \
  lvm_status lvm_uniform4##suffix##v(lvm_state* s, int32_t l, uint32_t n, const T* v) {                      \
    return guarded([&] { state(s).uniform(l, setter, 1, 4, n, v); });                                        \
  }
LANEVM_UNIFORM_SCALARS(f, float, Setter::Float)
LANEVM_UNIFORM_SCALARS(i, int32_t, Setter::Int)
LANEVM_UNIFORM_SCALARS(ui, uint32_t, Setter::UInt)
#undef LANEVM_UNIFORM_SCALARS

#define LANEVM_UNIFORM_MATRIX(name, columns, rows)                                                            \
  lvm_status lvm_uniform_matrix##name##fv(lvm_state* s, int32_t l, uint32_t n, int transpose, const float* v) { \
    return guarded([&] { state(s).uniform(l, Setter::Float, columns, rows, n, v, transpose != 0); });        \
  }
LANEVM_UNIFORM_MATRIX(2, 2, 2)
LANEVM_UNIFORM_MATRIX(3, 3, 3)
LANEVM_UNIFORM_MATRIX(4, 4, 4)
LANEVM_UNIFORM_MATRIX(2x3, 2, 3)
LANEVM_UNIFORM_MATRIX(3x2, 3, 2)
LANEVM_UNIFORM_MATRIX(2x4, 2, 4)
LANEVM_UNIFORM_MATRIX(4x2, 4, 2)
LANEVM_UNIFORM_MATRIX(3x4, 3, 4)
LANEVM_UNIFORM_MATRIX(4x3, 4, 3)
#undef LANEVM_UNIFORM_MATRIX

lvm_status lvm_uniform_numbers(lvm_state* s, int32_t location, size_t count, const double* values) {
  return guarded([&] { state(s).uniformNumbers(location, count, values); });
}

lvm_status lvm_uniform_block(lvm_state* s, uint32_t block, const void* data, size_t size) {
  return guarded([&] { state(s).uniformBlock(block, data, size); });
}

lvm_status lvm_depth_range(lvm_state* s, float nearValue, float farValue) {
  return guarded([&] { state(s).depthRange(nearValue, farValue); });
}

lvm_status lvm_bind_texture(lvm_state* s, uint32_t unit, const lvm_texture* texture) {
  return guarded([&] { state(s).bindTexture(unit, texture ? texture->impl : nullptr); });
}

lvm_status lvm_input_pointer(lvm_state* s, lvm_stage stage, uint32_t index, int32_t size, lvm_component_type type,
                             int normalized, size_t stride, const void* buffer, size_t buffer_size, size_t offset) {
  return guarded([&] {
    lanevm::runtime::AttributeFormat f;
    f.type = componentType(type);
    if (size < 1 || size > 4) fail(LVM_ERROR_OUT_OF_RANGE, "an input has 1 to 4 components a column, not " + std::to_string(size));
    f.components = size;
    f.normalized = normalized != 0;
    f.stride = stride;
    f.offset = offset;
    state(s).inputPointer(toStage(stage), index, f, buffer, buffer_size);
  });
}

lvm_status lvm_disable_input(lvm_state* s, lvm_stage stage, uint32_t index) {
  return guarded([&] { state(s).disableInput(toStage(stage), index); });
}

lvm_status lvm_input_value4f(lvm_state* s, lvm_stage stage, uint32_t index, float x, float y, float z, float w) {
  return guarded([&] {
    const float v[] = {x, y, z, w};
    uint32_t bits[4];
    std::memcpy(bits, v, sizeof bits);
    state(s).inputValue(toStage(stage), index, bits, lanevm::ScalarKind::Float);
  });
}

lvm_status lvm_input_value4i(lvm_state* s, lvm_stage stage, uint32_t index, int32_t x, int32_t y, int32_t z, int32_t w) {
  return guarded([&] {
    const uint32_t bits[] = {uint32_t(x), uint32_t(y), uint32_t(z), uint32_t(w)};
    state(s).inputValue(toStage(stage), index, bits, lanevm::ScalarKind::Int);
  });
}

lvm_status lvm_input_value4ui(lvm_state* s, lvm_stage stage, uint32_t index, uint32_t x, uint32_t y, uint32_t z,
                              uint32_t w) {
  return guarded([&] {
    const uint32_t bits[] = {x, y, z, w};
    state(s).inputValue(toStage(stage), index, bits, lanevm::ScalarKind::UInt);
  });
}

lvm_status lvm_output_buffer(lvm_state* s, lvm_stage stage, uint32_t index, void* buffer, size_t stride,
                             size_t buffer_size) {
  return guarded([&] { state(s).outputBuffer(toStage(stage), index, buffer, stride, buffer_size); });
}

lvm_status lvm_output_planes(lvm_state* s, lvm_stage stage, uint32_t index, void* buffer, size_t plane_stride,
                             size_t buffer_size) {
  return guarded([&] { state(s).outputPlanes(toStage(stage), index, buffer, plane_stride, buffer_size); });
}

lvm_status lvm_output_rgba8(lvm_state* s, lvm_stage stage, uint32_t index, void* buffer, size_t stride,
                            size_t element_stride, size_t buffer_size) {
  return guarded([&] { state(s).outputRgba8(toStage(stage), index, buffer, stride, element_stride, buffer_size); });
}

lvm_status lvm_discard_buffer(lvm_state* s, uint8_t* flags, size_t size) {
  return guarded([&] { state(s).discardBuffer(flags, size); });
}

lvm_status lvm_draw(lvm_state* s, lvm_stage stage, size_t first, size_t count) {
  return guarded([&] { state(s).draw(toStage(stage), first, count); });
}

lvm_status lvm_draw_indexed(lvm_state* s, const void* indices, lvm_index_type type, size_t count) {
  return guarded([&] { state(s).drawIndexed(indices, type, count); });
}

uint32_t lvm_program_stage_flags(const lvm_program* program, lvm_stage stage) {
  return answered<uint32_t>(0, [&] {
    const lanevm::runtime::ProgramStage* sp = need(program, "the program").impl->stage(toStage(stage));
    if (!sp) return 0u;
    const lanevm::vm::StageCode& p = sp->program();
    // From the verified code and bindings, which a .lvm file cannot misstate.
    uint32_t flags = p.findOutput("gl_FragDepth") ? uint32_t(LVM_STAGE_WRITES_DEPTH) : 0u;
    for (uint32_t pc = 0; pc < p.code.size(); pc += lanevm::vm::instructionUnits(lanevm::vm::Op(p.code[pc]))) {
      const auto op = lanevm::vm::Op(p.code[pc]);
      if (op == lanevm::vm::Op::KILL) flags |= LVM_STAGE_DISCARDS;
      if (lanevm::vm::has(op, lanevm::vm::kQuad)) flags |= LVM_STAGE_TAKES_DERIVATIVES;
    }
    return flags;
  });
}

uint32_t lvm_fragment_plane_count(const lvm_program* program) {
  return answered<uint32_t>(0, [&] { return need(program, "the program").impl->planePath().planes; });
}

lvm_status lvm_draw_quads(lvm_state* s, const lvm_primitive* primitives, size_t primitive_count, const lvm_quad* quads,
                          size_t quad_count, uint8_t* coverage) {
  return guarded([&] { state(s).drawQuads(primitives, primitive_count, quads, quad_count, coverage); });
}

lvm_status lvm_state_set_threading(lvm_state* s, lvm_threading threading) {
  return guarded([&] {
    using Threading = lanevm::runtime::ProgramState::Threading;
    if (threading != LVM_THREADING_POOL && threading != LVM_THREADING_CALLER)
      fail(LVM_ERROR_INVALID_ARGUMENT, "unknown threading " + std::to_string(int(threading)));
    state(s).setThreading(threading == LVM_THREADING_POOL ? Threading::Pool : Threading::Caller);
  });
}

lvm_status lvm_state_clone(const lvm_state* s, lvm_state** out) {
  return guarded([&] {
    needPointer(out, "the clone pointer");
    const lvm_state& original = need(s, "the state");
    auto made = std::make_unique<lvm_state>();
    made->impl = original.impl->clone();
    made->program.impl = original.program.impl;
    *out = made.release();
  });
}

lvm_status lvm_context_parallel_for(lvm_context* context, size_t count, lvm_task_fn fn, void* user) {
  return guarded([&] {
    needPointer(reinterpret_cast<const void*>(fn), "the task function");
    need(context, "the context").impl->pool().run(count, [&](size_t task, size_t thread) { fn(user, task, uint32_t(thread)); });
  });
}

lvm_status lvm_profile_create(const lvm_program* program, lvm_stage stage, lvm_profile** out) {
  return guarded([&] {
    needPointer(out, "the profile pointer");
    auto made = std::make_unique<lvm_profile>();
    made->impl = std::make_shared<lanevm::runtime::ProfileObject>(need(program, "the program").impl, toStage(stage));
    *out = made.release();
  });
}

void lvm_profile_destroy(lvm_profile* profile) { delete profile; }

lvm_status lvm_state_set_profile(lvm_state* s, lvm_stage stage, lvm_profile* profile) {
  return guarded([&] { state(s).setProfile(toStage(stage), profile ? profile->impl : nullptr); });
}

lvm_status lvm_profile_reset(lvm_profile* profile) {
  return guarded([&] { need(profile, "the profile").impl->reset(); });
}

const char* lvm_profile_json(lvm_profile* profile) {
  return answered<const char*>(nullptr, [&] { return need(profile, "the profile").impl->json().c_str(); });
}

lvm_status lvm_state_set_trace(lvm_state* s, lvm_stage stage, size_t invocation, lvm_trace_fn fn, void* user) {
  return guarded([&] {
    std::optional<lanevm::runtime::TraceRequest> request;
    if (fn) request = lanevm::runtime::TraceRequest{invocation, fn, user};
    state(s).setTrace(toStage(stage), request);
  });
}

}  // extern "C"
