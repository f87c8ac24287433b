#include "runtime/LinkedProgram.h"

#include <algorithm>
#include <set>

#include "runtime/ApiError.h"
#include "runtime/Linker.h"
#include "vm/Disassembler.h"
#include "vm/Serialization.h"

namespace lanevm::runtime {

namespace {

const Variable* declared(const std::vector<Variable>& list, const std::string& name) {
  for (const auto& v : list)
    if (v.name == name) return &v;
  return nullptr;
}

// "u_tex[2]" -> "u_tex", 2; "u_tex" -> "u_tex", 0 (and `indexed` false).
std::string arrayBase(const std::string& name, uint32_t& index, bool& indexed) {
  index = 0;
  indexed = false;
  const size_t open = name.rfind('[');
  if (open == std::string::npos || name.back() != ']') return name;
  const std::string digits = name.substr(open + 1, name.size() - open - 2);
  if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return name;
  index = uint32_t(std::stoul(digits));
  indexed = true;
  return name.substr(0, open);
}

// A .lvm file's stages, verified. Given as the vertex shader, a file may
// hold a linked program (both stages, the fragment shader then none).
std::vector<std::shared_ptr<const CompiledStage>> readLvm(const lvm_shader_desc& d, Stage stage) {
  const std::string name = d.name ? d.name : "<lvm>";
  const auto* bytes = static_cast<const uint8_t*>(d.data);
  std::vector<vm::StageCode> programs;
  std::string error;
  if (!vm::readLvmFile(std::vector<uint8_t>(bytes, bytes + d.size), programs, error))
    fail(LVM_ERROR_INVALID_PROGRAM, name + ": " + error);
  if (programs.size() > 1 && stage != Stage::Vertex)
    fail(LVM_ERROR_INVALID_PROGRAM, name + ": a linked program's file is given as the vertex shader, with no fragment shader");
  if (programs.size() == 1 && programs[0].stage != stage)
    fail(LVM_ERROR_INVALID_PROGRAM, name + ": the file holds a " + stageName(programs[0].stage) + " shader, given as the " +
                                        stageName(stage) + " shader");
  std::vector<std::shared_ptr<const CompiledStage>> stages;
  for (vm::StageCode& program : programs) {
    auto compiled = std::make_shared<CompiledStage>();
    compiled->reflection = program.reflection;
    compiled->program = vm::verify(std::move(program), error);
    if (!compiled->program) fail(LVM_ERROR_INVALID_PROGRAM, name + ": the verifier rejects it: " + error);
    stages.push_back(std::move(compiled));
  }
  return stages;
}

}  // namespace

const std::string& ProgramStage::disassembly() const {
  std::call_once(disassembled_, [&] { disassembly_ = vm::disassemble(program()); });
  return disassembly_;
}

const std::string& ProgramStage::spirvAssembly() const {
  std::call_once(assembled_, [&] {
    // SPIR-V is there only where a compiler made it.
    if (!spirv().empty() && shaderCompiler()) spirvAssembly_ = shaderCompiler()->disassembleSpirv(spirv());
  });
  return spirvAssembly_;
}

const std::vector<uint8_t>& ProgramStage::lvm() const {
  std::call_once(serialized_, [&] { lvm_ = vm::writeProgram(program()); });
  return lvm_;
}

LinkedProgram::LinkedProgram(std::shared_ptr<Context> context, const lvm_program_desc& desc)
    : context_(std::move(context)) {
  if (desc.mode != LVM_MODE_AUTO && desc.mode != LVM_MODE_STRICT && desc.mode != LVM_MODE_RELAXED)
    fail(LVM_ERROR_INVALID_ARGUMENT, "unknown mode " + std::to_string(int(desc.mode)));
  if (desc.flags & ~uint32_t(LVM_PROGRAM_NO_OPTIMIZE | LVM_PROGRAM_NO_PRESHADER | LVM_PROGRAM_TRACE | LVM_PROGRAM_WEBGL1 |
                             LVM_PROGRAM_EMULATE_PRECISION | LVM_PROGRAM_NAME_LOCALS))
    fail(LVM_ERROR_INVALID_ARGUMENT, "unknown program flags " + std::to_string(desc.flags));
  const lvm_shader_desc* descs[kStages] = {&desc.vertex, &desc.fragment};
  std::string failures;
  for (size_t i = 0; i < kStages; ++i) {
    const lvm_shader_desc& d = *descs[i];
    const Stage stage = i == 0 ? Stage::Vertex : Stage::Fragment;
    if (d.kind == LVM_SOURCE_NONE) continue;
    if (d.kind != LVM_SOURCE_GLSL && d.kind != LVM_SOURCE_SPIRV && d.kind != LVM_SOURCE_LVM)
      fail(LVM_ERROR_INVALID_ARGUMENT, "unknown source kind " + std::to_string(int(d.kind)));
    if (d.data == nullptr) fail(LVM_ERROR_INVALID_ARGUMENT, std::string(stageName(stage)) + " shader: data is NULL");
    std::shared_ptr<const CompiledStage> compiled;
    if (d.kind == LVM_SOURCE_LVM) {
      const auto stages = readLvm(d, stage);
      if (stages.size() > 1) {  // a linked program: both stages from the vertex shader's file
        if (desc.fragment.kind != LVM_SOURCE_NONE)
          fail(LVM_ERROR_INVALID_ARGUMENT, "the vertex shader's .lvm file holds a linked program: give no fragment shader");
        stages_[0].emplace(stages[0]);
        stages_[1].emplace(stages[1]);
        break;
      }
      compiled = stages[0];
    } else {
      const char* text = static_cast<const char*>(d.data);
      const std::string bytes = d.kind == LVM_SOURCE_GLSL && d.size == 0 ? std::string(text) : std::string(text, d.size);
      const std::string name = d.name ? d.name : std::string("<") + stageName(stage) + " shader>";
      compiled = context_->compile(stage, d.kind == LVM_SOURCE_SPIRV, bytes, name, desc.mode, desc.flags);
    }
    log_ += compiled->log;
    if (!compiled->program) failures += compiled->log;
    else stages_[i].emplace(compiled);
  }
  if (!failures.empty()) fail(LVM_ERROR_COMPILE, failures);
  if (!stages_[0] && !stages_[1]) fail(LVM_ERROR_INVALID_ARGUMENT, "a program needs a vertex or a fragment shader");
  if (stages_[0] && stages_[1]) {
    const std::string link = linkError(stages_[0]->reflection(), stages_[1]->reflection());
    if (!link.empty()) fail(LVM_ERROR_LINK, "link error: " + link);
  }
  for (size_t i = 0; i < kStages; ++i)
    if (stages_[i]) addStage(i == 0 ? Stage::Vertex : Stage::Fragment, *stages_[i]);
  // Locations, in order; a block's members have none (they come with the block).
  for (uint32_t u = 0; u < uniforms_.size(); ++u) {
    UniformEntry& e = uniforms_[u];
    if (e.location == -2) {
      e.location = -1;
      continue;
    }
    e.location = int32_t(locations_.size());
    for (uint32_t k = 0; k < e.elements(); ++k) locations_.push_back({u, k});
    if (e.isSampler()) {
      e.firstUnit = samplerUnits_;
      samplerUnits_ += e.elements();
    }
  }
}

void LinkedProgram::addStage(Stage s, const ProgramStage& stage) {
  const size_t si = stageIndex(s);
  const vm::StageCode& p = stage.program();
  const Reflection& r = stage.reflection();
  auto entry = [&](const std::string& name) -> UniformEntry& {
    for (auto& e : uniforms_)
      if (e.name == name) return e;
    return uniforms_.emplace_back();
  };
  std::set<uint32_t> inBlocks;
  for (const auto& m : p.blockMembers) inBlocks.insert(m.uniform);
  for (uint32_t k = 0; k < p.uniforms.size(); ++k) {
    const vm::Binding& b = p.uniforms[k];
    if (b.name.rfind("gl_", 0) == 0) continue;  // gl_DepthRange: the state's depth range
    UniformEntry& e = entry(b.name);
    // A uniform's elements are written into each stage's binding (State's
    // writeUniform), so the two stages' bytecode must bind it alike; the
    // link rules compared the reflections, which a .lvm file states apart.
    if (e.binding[1 - si] >= 0 && (e.type != b.type || e.arraySize != b.arraySize))
      fail(LVM_ERROR_LINK, "link error: uniform '" + b.name + "' is bound as " + glslName(e.type, e.arraySize) +
                               " by the vertex shader's bytecode and as " + glslName(b.type, b.arraySize) +
                               " by the fragment shader's");
    e.name = b.name;
    e.type = b.type;
    e.arraySize = b.arraySize;
    if (const Variable* v = declared(r.uniforms, b.name)) e.precision = v->precision;
    e.binding[si] = int32_t(k);
    if (inBlocks.count(k)) e.location = -2;  // marks a block member until locations are given
  }
  for (uint32_t slot = 0; slot < p.samplers.size(); ++slot) {
    uint32_t index = 0;
    bool indexed = false;
    const std::string base = arrayBase(p.samplers[slot].name, index, indexed);
    UniformEntry& e = entry(base);
    e.name = base;
    e.type = BasicType{ScalarKind::Sampler, 1, 1, p.samplers[slot].dim, p.samplers[slot].sampled};
    // The size comes from the verified slots (one per element), never from
    // the reflection, which a .lvm file could make claim any size.
    if (const Variable* v = declared(r.samplers, base)) e.precision = v->precision;
    if (indexed) e.arraySize = std::max(e.arraySize, index + 1);
    if (index == 0) e.binding[si] = int32_t(slot);
  }
  const auto& inputDeclared = s == Stage::Vertex ? r.attributes : r.varyingsIn;
  std::vector<int32_t> planes;
  if (s == Stage::Fragment) planePath_.inputs = vm::planeInputs(p, planePath_.planes, &planes);
  for (uint32_t k = 0; k < p.inputs.size(); ++k) {
    const vm::Binding& b = p.inputs[k];
    if (b.name == "gl_VertexID" || b.name == "gl_InstanceID") continue;  // the draw's own
    const Variable* v = declared(inputDeclared, b.name);
    InterfaceEntry entry{b.name, b.type, b.arraySize, v ? v->precision : Precision::None, k};
    entry.layoutLocation = v ? v->location : -1;
    if (s == Stage::Fragment) {
      const vm::PlaneInput::Kind kind = planePath_.inputs[k].kind;
      entry.plane = planes[k];
      entry.interpolation = kind == vm::PlaneInput::Kind::Flat ? Interpolation::Flat : Interpolation::Smooth;
    }
    inputs_[si].push_back(entry);
  }
  for (uint32_t k = 0; k < p.outputs.size(); ++k) {
    const vm::Binding& b = p.outputs[k];
    const Variable* v = declared(r.varyingsOut, b.name);
    InterfaceEntry& entry = outputs_[si].emplace_back(
        InterfaceEntry{b.name, b.type, b.arraySize, v ? v->precision : Precision::None, k});
    entry.layoutLocation = v ? v->location : -1;
  }
  for (uint32_t k = 0; k < p.uniformBlocks.size(); ++k) {
    const vm::UniformBlock& b = p.uniformBlocks[k];
    auto it = std::find_if(blocks_.begin(), blocks_.end(), [&](const BlockEntry& e) { return e.name == b.name; });
    BlockEntry& e = it != blocks_.end() ? *it : blocks_.emplace_back();
    e.name = b.name;
    e.size = std::max(e.size, b.size);
    e.block[si] = int32_t(k);
  }
}

const std::vector<uint8_t>& LinkedProgram::file(bool strip) const {
  std::call_once(saved_[strip], [&] {
    std::vector<vm::StageCode> kept;
    for (const auto& s : stages_)
      if (s) kept.push_back(strip ? vm::stripped(s->program()) : s->program());
    if (kept.size() == 1) {
      file_[strip] = vm::writeProgram(kept[0]);
      return;
    }
    file_[strip] = vm::writeLinkedProgram({&kept[0], &kept[1]});
  });
  return file_[strip];
}

int32_t LinkedProgram::uniformLocation(std::string_view name) const {
  const std::string n(name);
  for (const auto& e : uniforms_)
    if (e.name == n) return e.location;
  uint32_t index = 0;
  bool indexed = false;
  const std::string base = arrayBase(n, index, indexed);
  if (!indexed) return -1;
  for (const auto& e : uniforms_)
    if (e.name == base && e.arraySize > index && e.location >= 0) return e.location + int32_t(index);
  return -1;
}

const UniformEntry* LinkedProgram::atLocation(int32_t location, uint32_t& element) const {
  if (location < 0 || size_t(location) >= locations_.size()) return nullptr;
  element = locations_[size_t(location)].second;
  return &uniforms_[locations_[size_t(location)].first];
}

int32_t LinkedProgram::inputLocation(Stage s, std::string_view name) const {
  const auto& list = inputs_[stageIndex(s)];
  for (size_t i = 0; i < list.size(); ++i)
    if (list[i].name == name) return int32_t(i);
  return -1;
}

int32_t LinkedProgram::outputLocation(Stage s, std::string_view name) const {
  const auto& list = outputs_[stageIndex(s)];
  for (size_t i = 0; i < list.size(); ++i)
    if (list[i].name == name) return int32_t(i);
  return -1;
}

namespace {

// `name` is a declared variable, a struct or array it is part of, or an element of it.
bool declaresName(const std::vector<Variable>& list, std::string_view name) {
  const std::string n(name);
  uint32_t index = 0;
  bool indexed = false;
  const std::string base = arrayBase(n, index, indexed);
  for (const Variable& v : list) {
    if (v.name == n || v.name.rfind(n + ".", 0) == 0 || v.name.rfind(n + "[", 0) == 0) return true;
    if (indexed && v.name == base && index < v.elements()) return true;
  }
  return false;
}

}  // namespace

bool LinkedProgram::declaresUniform(std::string_view name) const {
  for (const auto& s : stages_)
    if (s && (declaresName(s->reflection().uniforms, name) || declaresName(s->reflection().samplers, name))) return true;
  return false;
}

bool LinkedProgram::declaresInput(Stage st, std::string_view name) const {
  const auto& s = stages_[stageIndex(st)];
  if (!s) return false;
  const Reflection& r = s->reflection();
  if (declaresName(st == Stage::Vertex ? r.attributes : r.varyingsIn, name)) return true;
  for (const auto& e : inputs_[stageIndex(st)])  // built-ins are inputs without a declaration
    if (e.name == name) return true;
  return false;
}

bool LinkedProgram::declaresOutput(Stage st, std::string_view name) const {
  const auto& s = stages_[stageIndex(st)];
  if (!s) return false;
  if (declaresName(s->reflection().varyingsOut, name)) return true;
  for (const auto& e : outputs_[stageIndex(st)])  // and built-in outputs
    if (e.name == name) return true;
  return false;
}

lvm_type glType(const BasicType& t) {
  if (t.kind == ScalarKind::Sampler && t.sampled != ScalarKind::Float) {
    const bool isInt = t.sampled == ScalarKind::Int;
    switch (t.sampler) {
      case SamplerDim::Cube: return isInt ? LVM_INT_SAMPLER_CUBE : LVM_UNSIGNED_INT_SAMPLER_CUBE;
      case SamplerDim::Tex3D: return isInt ? LVM_INT_SAMPLER_3D : LVM_UNSIGNED_INT_SAMPLER_3D;
      case SamplerDim::Tex2DArray: return isInt ? LVM_INT_SAMPLER_2D_ARRAY : LVM_UNSIGNED_INT_SAMPLER_2D_ARRAY;
      default: return isInt ? LVM_INT_SAMPLER_2D : LVM_UNSIGNED_INT_SAMPLER_2D;
    }
  }
  if (t.kind == ScalarKind::Sampler) {
    switch (t.sampler) {
      case SamplerDim::Cube: return LVM_SAMPLER_CUBE;
      case SamplerDim::Tex3D: return LVM_SAMPLER_3D;
      case SamplerDim::Tex2DArray: return LVM_SAMPLER_2D_ARRAY;
      case SamplerDim::Tex2DShadow: return LVM_SAMPLER_2D_SHADOW;
      case SamplerDim::CubeShadow: return LVM_SAMPLER_CUBE_SHADOW;
      case SamplerDim::Tex2DArrayShadow: return LVM_SAMPLER_2D_ARRAY_SHADOW;
      default: return LVM_SAMPLER_2D;
    }
  }
  if (t.isMatrix()) {
    static const lvm_type kMatrices[3][3] = {{LVM_FLOAT_MAT2, LVM_FLOAT_MAT2x3, LVM_FLOAT_MAT2x4},
                                             {LVM_FLOAT_MAT3x2, LVM_FLOAT_MAT3, LVM_FLOAT_MAT3x4},
                                             {LVM_FLOAT_MAT4x2, LVM_FLOAT_MAT4x3, LVM_FLOAT_MAT4}};
    return kMatrices[t.columns - 2][t.rows - 2];
  }
  static const lvm_type kVectors[4][4] = {
      {LVM_FLOAT, LVM_FLOAT_VEC2, LVM_FLOAT_VEC3, LVM_FLOAT_VEC4},
      {LVM_INT, LVM_INT_VEC2, LVM_INT_VEC3, LVM_INT_VEC4},
      {LVM_UNSIGNED_INT, LVM_UNSIGNED_INT_VEC2, LVM_UNSIGNED_INT_VEC3, LVM_UNSIGNED_INT_VEC4},
      {LVM_BOOL, LVM_BOOL_VEC2, LVM_BOOL_VEC3, LVM_BOOL_VEC4}};
  return kVectors[size_t(t.kind)][t.rows - 1];
}

}  // namespace lanevm::runtime
