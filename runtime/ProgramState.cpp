#include "runtime/ProgramState.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "runtime/ApiError.h"

namespace lanevm::runtime {

namespace {

// One number as a component of `kind`, checked as JSON data and scripting
// languages need: ints and uints whole and in range.
uint32_t toComponent(double v, ScalarKind kind, const std::string& what) {
  switch (kind) {
    case ScalarKind::Float: return std::bit_cast<uint32_t>(static_cast<float>(v));
    case ScalarKind::Bool: return v != 0.0 ? vm::kTrue : 0u;
    case ScalarKind::Int:
      if (v != std::floor(v) || v < -2147483648.0 || v > 2147483647.0)
        fail(LVM_ERROR_OUT_OF_RANGE, what + ": " + std::to_string(v) + " is not an int");
      return uint32_t(int32_t(v));
    case ScalarKind::UInt:
    case ScalarKind::Sampler:
      if (v != std::floor(v) || v < 0 || v > 4294967295.0)
        fail(LVM_ERROR_OUT_OF_RANGE, what + ": " + std::to_string(v) + " is not a uint");
      return uint32_t(v);
  }
  return 0;
}

const char* setterName(ProgramState::Setter s) {
  return s == ProgramState::Setter::Float ? "float" : s == ProgramState::Setter::Int ? "int" : "uint";
}

}  // namespace

ProgramState::ProgramState(std::shared_ptr<const LinkedProgram> program) : program_(std::move(program)) {
  for (Stage s : {Stage::Vertex, Stage::Fragment}) {
    const ProgramStage* stage = program_->stage(s);
    if (!stage) continue;
    StageState& ss = stages_[stageIndex(s)];
    ss.uniforms.assign(stage->program().layout.uniforms, 0u);
    for (const InterfaceEntry& e : program_->inputs(s)) {
      Input& in = ss.inputs.emplace_back();
      // GL's current value of a generic attribute: (0, 0, 0, 1).
      const bool isFloat = e.type.kind == ScalarKind::Float;
      in.value = {0, 0, 0, isFloat ? std::bit_cast<uint32_t>(1.0f) : 1u};
    }
    ss.outputs.resize(program_->outputs(s).size());
  }
  samplerUnits_.assign(program_->samplerUnits(), 0u);
  depthRange(0.0f, 1.0f);
}

ProgramState::StageState& ProgramState::stageState(Stage stage) {
  if (!program_->stage(stage))
    fail(LVM_ERROR_INVALID_OPERATION, std::string("the program has no ") + stageName(stage) + " shader");
  return stages_[stageIndex(stage)];
}

const UniformEntry& ProgramState::located(int32_t location, uint32_t& element) const {
  const UniformEntry* e = program_->atLocation(location, element);
  if (!e) fail(LVM_ERROR_INVALID_OPERATION, "no uniform has location " + std::to_string(location));
  return *e;
}

void ProgramState::writeUniform(const UniformEntry& e, uint32_t element, uint32_t component, uint32_t bits) {
  for (Stage s : {Stage::Vertex, Stage::Fragment}) {
    const int32_t binding = e.binding[stageIndex(s)];
    if (binding < 0) continue;
    StageState& ss = stages_[stageIndex(s)];
    const vm::Binding& b = program_->stage(s)->program().uniforms[size_t(binding)];
    ss.uniforms[b.first + element * b.stride + component] = bits;
    ++ss.version;
  }
}

void ProgramState::uniform(int32_t location, Setter setter, uint32_t columns, uint32_t rows, uint32_t count,
                    const void* values, bool transpose) {
  if (location == -1) return;  // GL ignores location -1
  if (values == nullptr && count > 0) fail(LVM_ERROR_INVALID_ARGUMENT, "the values are NULL");
  uint32_t element = 0;
  const UniformEntry& e = located(location, element);
  const BasicType& t = e.type;
  const std::string setterText = columns > 1 ? "a " + std::to_string(columns) + "x" + std::to_string(rows) + " matrix"
                                             : std::to_string(rows) + " " + setterName(setter) + (rows > 1 ? "s" : "");
  if (count > 1 && e.arraySize == 0)
    fail(LVM_ERROR_INVALID_OPERATION, "uniform '" + e.name + "' is not an array: it takes one element, not " +
                                          std::to_string(count));
  if (e.isSampler()) {
    if (setter != Setter::Int || columns != 1 || rows != 1)
      fail(LVM_ERROR_INVALID_OPERATION, "sampler '" + e.name + "' takes a texture unit, set with lvm_uniform1i");
    const int64_t units = program_->context()->limit("gl_MaxCombinedTextureImageUnits");
    for (uint32_t k = 0; k < count && element + k < e.elements(); ++k) {
      const int32_t unit = static_cast<const int32_t*>(values)[k];
      if (unit < 0 || unit >= units)
        fail(LVM_ERROR_OUT_OF_RANGE, "sampler '" + e.name + "': unit " + std::to_string(unit) + " is not below " +
                                         "gl_MaxCombinedTextureImageUnits = " + std::to_string(units));
    }
    for (uint32_t k = 0; k < count && element + k < e.elements(); ++k)
      samplerUnits_[e.firstUnit + element + k] = uint32_t(static_cast<const int32_t*>(values)[k]);
    return;
  }
  const bool shapeFits = columns == t.columns && rows == t.rows;
  const bool kindFits = t.kind == ScalarKind::Bool || (setter == Setter::Float && t.kind == ScalarKind::Float) ||
                        (setter == Setter::Int && t.kind == ScalarKind::Int) ||
                        (setter == Setter::UInt && t.kind == ScalarKind::UInt);
  if (!shapeFits || !kindFits || (columns > 1 && setter != Setter::Float))
    fail(LVM_ERROR_INVALID_OPERATION, "uniform '" + e.name + "' is a " + glslName(t, e.arraySize) + ": a setter of " +
                                          setterText + " does not fit it");
  const uint32_t n = columns * rows;
  // Elements past the end of the array are ignored, as GL does.
  for (uint32_t k = 0; k < count && element + k < e.elements(); ++k)
    for (uint32_t c = 0; c < columns; ++c)
      for (uint32_t r = 0; r < rows; ++r) {
        const size_t from = size_t(k) * n + (transpose ? r * columns + c : c * rows + r);
        uint32_t bits;
        std::memcpy(&bits, static_cast<const uint8_t*>(values) + from * 4, 4);
        if (t.kind == ScalarKind::Bool)
          bits = (setter == Setter::Float ? std::bit_cast<float>(bits) != 0.0f : bits != 0) ? vm::kTrue : 0u;
        writeUniform(e, element + k, c * rows + r, bits);
      }
}

void ProgramState::uniformNumbers(int32_t location, size_t count, const double* values) {
  if (location == -1) return;
  if (values == nullptr && count > 0) fail(LVM_ERROR_INVALID_ARGUMENT, "the values are NULL");
  uint32_t element = 0;
  const UniformEntry& e = located(location, element);
  const uint32_t n = e.isSampler() ? 1 : e.type.components();
  if (count % n != 0 || (count / n > 1 && e.arraySize == 0) || count / n > e.elements() - element) {
    const std::string expected = e.arraySize == 0 ? std::to_string(n)
                                                  : "a multiple of " + std::to_string(n) + ", at most " +
                                                        std::to_string(size_t(n) * (e.elements() - element));
    fail(LVM_ERROR_INVALID_OPERATION, "uniform '" + e.name + "' is a " + glslName(e.type, e.arraySize) +
                                          (element ? " (from element " + std::to_string(element) + ")" : "") +
                                          ": expected " + expected + " numbers, got " + std::to_string(count));
  }
  if (e.isSampler()) {
    std::vector<int32_t> units;
    for (size_t k = 0; k < count; ++k) units.push_back(int32_t(toComponent(values[k], ScalarKind::Int, e.name)));
    return uniform(location, Setter::Int, 1, 1, uint32_t(count), units.data());
  }
  std::vector<uint32_t> bits(count);
  for (size_t k = 0; k < count; ++k)
    bits[k] = toComponent(values[k], e.type.kind, "uniform '" + e.name + "' number " + std::to_string(k));
  for (size_t k = 0; k < count; ++k) writeUniform(e, element + uint32_t(k / n), uint32_t(k % n), bits[k]);
}

void ProgramState::uniformBlock(uint32_t block, const void* data, size_t size) {
  const auto& blocks = program_->blocks();
  if (block >= blocks.size())
    fail(LVM_ERROR_NOT_FOUND, "the program has " + std::to_string(blocks.size()) + " uniform blocks; " +
                                  std::to_string(block) + " is not one");
  const BlockEntry& be = blocks[block];
  if (data == nullptr) fail(LVM_ERROR_INVALID_ARGUMENT, "the block's data is NULL");
  if (size < be.size)
    fail(LVM_ERROR_OUT_OF_RANGE, "uniform block '" + be.name + "' takes " + std::to_string(be.size) +
                                     " bytes in its std140 layout; the buffer has " + std::to_string(size));
  const auto* bytes = static_cast<const uint8_t*>(data);
  for (Stage s : {Stage::Vertex, Stage::Fragment}) {
    const int32_t index = be.block[stageIndex(s)];
    if (index < 0) continue;
    const vm::StageCode& p = program_->stage(s)->program();
    StageState& ss = stages_[stageIndex(s)];
    for (const vm::BlockMember& m : p.blockMembers) {
      if (m.block != uint32_t(index)) continue;
      const vm::Binding& b = p.uniforms[m.uniform];
      for (uint32_t e = 0; e < (b.arraySize ? b.arraySize : 1); ++e)
        for (uint32_t c = 0; c < b.type.columns; ++c)
          for (uint32_t r = 0; r < b.type.rows; ++r) {
            uint32_t bits;
            std::memcpy(&bits, bytes + m.byteOffset(e, c, r), 4);  // the verifier bounds every offset by the size
            if (b.type.kind == ScalarKind::Bool) bits = bits ? vm::kTrue : 0u;
            ss.uniforms[b.first + e * b.stride + c * b.type.rows + r] = bits;
          }
    }
    ++ss.version;
  }
}

void ProgramState::depthRange(float nearValue, float farValue) {
  const float n = std::clamp(nearValue, 0.0f, 1.0f), f = std::clamp(farValue, 0.0f, 1.0f);
  for (Stage s : {Stage::Vertex, Stage::Fragment}) {
    if (!program_->stage(s)) continue;
    StageState& ss = stages_[stageIndex(s)];
    for (const vm::Binding& b : program_->stage(s)->program().uniforms) {
      const float v = b.name == "gl_DepthRange.near" ? n : b.name == "gl_DepthRange.far" ? f : f - n;
      if (b.name.rfind("gl_DepthRange.", 0) == 0) {
        ss.uniforms[b.first] = std::bit_cast<uint32_t>(v);
        ++ss.version;
      }
    }
  }
}

void ProgramState::bindTexture(uint32_t unit, std::shared_ptr<const TextureStorage> texture) {
  const int64_t units = program_->context()->limit("gl_MaxCombinedTextureImageUnits");
  if (unit >= units)
    fail(LVM_ERROR_OUT_OF_RANGE, "texture unit " + std::to_string(unit) + " is not below gl_MaxCombinedTextureImageUnits = " +
                                     std::to_string(units));
  if (units_.size() <= unit) units_.resize(unit + 1);
  units_[unit] = std::move(texture);
}

void ProgramState::inputPointer(Stage stage, uint32_t index, const AttributeFormat& format, const void* buffer, size_t size) {
  StageState& ss = stageState(stage);
  if (index == kInactive) return;
  const auto& entries = program_->inputs(stage);
  if (index >= entries.size())
    fail(LVM_ERROR_NOT_FOUND, std::string("the ") + stageName(stage) + " shader has " + std::to_string(entries.size()) +
                                  " inputs; " + std::to_string(index) + " is not one");
  if (buffer == nullptr) fail(LVM_ERROR_INVALID_ARGUMENT, "input '" + entries[index].name + "': the buffer is NULL");
  const vm::Binding& b = program_->stage(stage)->program().inputs[entries[index].binding];
  if (std::string why = checkFormat(b, format); !why.empty()) fail(LVM_ERROR_INVALID_OPERATION, why);
  Input& in = ss.inputs[index];
  in.enabled = true;
  in.format = format;
  in.buffer = buffer;
  in.size = size;
}

void ProgramState::disableInput(Stage stage, uint32_t index) {
  StageState& ss = stageState(stage);
  if (index == kInactive) return;
  if (index >= ss.inputs.size()) fail(LVM_ERROR_NOT_FOUND, "no input " + std::to_string(index));
  ss.inputs[index].enabled = false;
}

void ProgramState::inputValue(Stage stage, uint32_t index, const uint32_t value[4], ScalarKind kind) {
  StageState& ss = stageState(stage);
  if (index == kInactive) return;
  const auto& entries = program_->inputs(stage);
  if (index >= entries.size()) fail(LVM_ERROR_NOT_FOUND, "no input " + std::to_string(index));
  const ScalarKind want = entries[index].type.kind == ScalarKind::Bool ? ScalarKind::Float : entries[index].type.kind;
  if (kind != want)
    fail(LVM_ERROR_INVALID_OPERATION, "input '" + entries[index].name + "' is a " + glslName(entries[index].type) +
                                          ": its value is set with lvm_input_value4" +
                                          (want == ScalarKind::Float ? "f" : want == ScalarKind::Int ? "i" : "ui"));
  for (int k = 0; k < 4; ++k)
    ss.inputs[index].value[k] = entries[index].type.kind == ScalarKind::Bool
                                    ? (std::bit_cast<float>(value[k]) != 0.0f ? vm::kTrue : 0u)
                                    : value[k];
}

const vm::Binding& ProgramState::outputBinding(Stage stage, uint32_t index) {
  stageState(stage);
  const auto& entries = program_->outputs(stage);
  if (index >= entries.size())
    fail(LVM_ERROR_NOT_FOUND, std::string("the ") + stageName(stage) + " shader has " + std::to_string(entries.size()) +
                                  " outputs; " + std::to_string(index) + " is not one");
  return program_->stage(stage)->program().outputs[entries[index].binding];
}

void ProgramState::outputBuffer(Stage stage, uint32_t index, void* buffer, size_t stride, size_t size) {
  if (index == kInactive) {
    stageState(stage);
    return void();
  }
  const vm::Binding& b = outputBinding(stage, index);
  const size_t bytes = size_t(b.registers()) * 4;
  if (buffer != nullptr && stride != 0 && stride < bytes)
    fail(LVM_ERROR_OUT_OF_RANGE, "output '" + program_->outputs(stage)[index].name + "' takes " +
                                     std::to_string(bytes) + " bytes an invocation: a stride of " +
                                     std::to_string(stride) + " would overlap them");
  stageState(stage).outputs[index] = {buffer, stride ? stride : bytes, buffer ? size : 0, 4};
}

void ProgramState::outputPlanes(Stage stage, uint32_t index, void* buffer, size_t planeStride, size_t size) {
  if (index == kInactive) {
    stageState(stage);
    return void();
  }
  const vm::Binding& b = outputBinding(stage, index);
  if (buffer != nullptr && b.registers() > 1 && planeStride < 4)
    fail(LVM_ERROR_OUT_OF_RANGE, "output '" + program_->outputs(stage)[index].name +
                                     "': planes must be at least one word (4 bytes) apart, not " +
                                     std::to_string(planeStride));
  stageState(stage).outputs[index] = {buffer, 4, buffer ? size : 0, planeStride};
}

void ProgramState::outputRgba8(Stage stage, uint32_t index, void* buffer, size_t stride, size_t elementStride, size_t size) {
  if (index == kInactive) {
    stageState(stage);
    return void();
  }
  outputBinding(stage, index);
  for (const auto& [given, what] : {std::pair{stride, "an invocation"}, std::pair{elementStride, "an element"}})
    if (buffer != nullptr && given != 0 && given < 4)
      fail(LVM_ERROR_OUT_OF_RANGE, "output '" + program_->outputs(stage)[index].name + "': an RGBA8 colour takes 4 bytes " +
                                       what + ", not a stride of " + std::to_string(given));
  stageState(stage).outputs[index] = {buffer, stride ? stride : 4, buffer ? size : 0, elementStride ? elementStride : 4,
                                      vm::OutputFormat::Rgba8};
}

std::unique_ptr<ProgramState> ProgramState::clone() const {
  for (Stage s : {Stage::Vertex, Stage::Fragment})
    if (program_->stage(s)) preparedPlan(s);
  auto copy = std::make_unique<ProgramState>(*this);
  for (StageState& ss : copy->stages_) {
    ss.profile.reset();
    ss.trace.reset();
  }
  return copy;
}

void ProgramState::discardBuffer(uint8_t* flags, size_t size) {
  discard_ = flags;
  discardSize_ = flags ? size : 0;
}

void ProgramState::setProfile(Stage stage, std::shared_ptr<ProfileObject> profile) {
  StageState& ss = stageState(stage);
  if (profile && (&profile->program() != program_.get() || profile->stage() != stage))
    fail(LVM_ERROR_INVALID_ARGUMENT, "the profile is of another program or stage than the state's");
  if (profile && ss.trace) fail(LVM_ERROR_INVALID_OPERATION, "the stage is being traced: stop the trace first");
  ss.profile = std::move(profile);
}

void ProgramState::setTrace(Stage stage, std::optional<TraceRequest> trace) {
  StageState& ss = stageState(stage);
  if (trace && ss.profile) fail(LVM_ERROR_INVALID_OPERATION, "the stage is being profiled: stop the profile first");
  ss.trace = trace;
}

}  // namespace lanevm::runtime
