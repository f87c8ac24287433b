// A program as the API sees it: one or two verified stages, linked, and the
// tables GL's program queries answer from. Uniforms both stages declare are
// one uniform with one location; samplers are uniforms whose values are
// texture units. Immutable once made, so any thread may read it.
#pragma once

#include <array>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lanevm/lanevm.h"
#include "runtime/Context.h"

namespace lanevm::runtime {

constexpr size_t kStages = 2;
inline size_t stageIndex(Stage s) { return s == Stage::Vertex ? 0 : 1; }

struct UniformEntry {
  std::string name;
  BasicType type;
  uint32_t arraySize = 0;
  Precision precision = Precision::None;
  int32_t location = -1;  // -1 for a member of a uniform block (set through the block)
  // Where each stage keeps it: an index into that stage's program uniforms
  // (or, for a sampler, its first sampler slot); -1 where it is not.
  std::array<int32_t, kStages> binding{-1, -1};
  uint32_t firstUnit = 0;  // samplers: the first of their elements' places in a state's unit table
  uint32_t elements() const { return arraySize ? arraySize : 1; }
  bool isSampler() const { return type.kind == ScalarKind::Sampler; }
};

// An input or output of a stage, at its index.
struct InterfaceEntry {
  std::string name;
  BasicType type;
  uint32_t arraySize = 0;
  Precision precision = Precision::None;
  uint32_t binding = 0;  // into the stage program's inputs or outputs
  Interpolation interpolation = Interpolation::Smooth;  // a fragment input's, on the plane path
  int32_t plane = -1;  // a fragment input's first plane on the plane path; -1: a built-in, or not a fragment input
  int32_t layoutLocation = -1;  // layout(location = n) as declared; -1: none
};

struct BlockEntry {
  std::string name;
  uint32_t size = 0;  // bytes
  std::array<int32_t, kStages> block{-1, -1};  // each stage program's block index
};

// What a stage is, and the tools' views of it, made when first asked for.
class ProgramStage {
 public:
  explicit ProgramStage(std::shared_ptr<const CompiledStage> compiled) : compiled_(std::move(compiled)) {}
  const vm::VerifiedCode& verified() const { return *compiled_->program; }
  const vm::StageCode& program() const { return verified().program(); }
  const Reflection& reflection() const { return compiled_->reflection; }
  const std::vector<uint32_t>& spirv() const { return compiled_->spirv; }
  const std::vector<TracedPass>& trace() const { return compiled_->trace; }
  const std::string& disassembly() const;
  const std::string& spirvAssembly() const;
  const std::vector<uint8_t>& lvm() const;

 private:
  std::shared_ptr<const CompiledStage> compiled_;
  mutable std::once_flag disassembled_, assembled_, serialized_;
  mutable std::string disassembly_, spirvAssembly_;
  mutable std::vector<uint8_t> lvm_;
};

class LinkedProgram {
 public:
  // Compiles (through the context's cache) or reads each stage, and links.
  // Throws ApiError: LVM_ERROR_COMPILE, _LINK or _INVALID_PROGRAM with the log.
  LinkedProgram(std::shared_ptr<Context> context, const lvm_program_desc& desc);

  const std::shared_ptr<Context>& context() const { return context_; }
  const ProgramStage* stage(Stage s) const { return stages_[stageIndex(s)] ? &*stages_[stageIndex(s)] : nullptr; }
  const std::string& log() const { return log_; }

  const std::vector<UniformEntry>& uniforms() const { return uniforms_; }
  int32_t uniformLocation(std::string_view name) const;
  // The uniform a location names, and the element; null for none.
  const UniformEntry* atLocation(int32_t location, uint32_t& element) const;
  uint32_t samplerUnits() const { return samplerUnits_; }  // places in a state's unit table

  const std::vector<InterfaceEntry>& inputs(Stage s) const { return inputs_[stageIndex(s)]; }
  const std::vector<InterfaceEntry>& outputs(Stage s) const { return outputs_[stageIndex(s)]; }
  int32_t inputLocation(Stage s, std::string_view name) const;
  int32_t outputLocation(Stage s, std::string_view name) const;

  const std::vector<BlockEntry>& blocks() const { return blocks_; }

  // How the plane path fills the fragment stage's inputs (vm::planeInputs),
  // and the planes a primitive gives it.
  struct PlanePath {
    std::vector<vm::PlaneInput> inputs;
    uint32_t planes = 0;
  };
  const PlanePath& planePath() const { return planePath_; }

  // Whether a shader declares it, used or not (lvm_declares_uniform, _input, _output).
  bool declaresUniform(std::string_view name) const;
  bool declaresInput(Stage s, std::string_view name) const;
  bool declaresOutput(Stage s, std::string_view name) const;

  // The whole program as one .lvm file (both stages linked, or the one it
  // has), stripped of what only tools read or not: made once each.
  const std::vector<uint8_t>& file(bool strip) const;

 private:
  void addStage(Stage s, const ProgramStage& stage);

  std::shared_ptr<Context> context_;
  std::array<std::optional<ProgramStage>, kStages> stages_;
  std::string log_;
  std::vector<UniformEntry> uniforms_;
  std::vector<std::pair<uint32_t, uint32_t>> locations_;  // location -> uniform, element
  uint32_t samplerUnits_ = 0;
  std::array<std::vector<InterfaceEntry>, kStages> inputs_, outputs_;
  std::vector<BlockEntry> blocks_;
  PlanePath planePath_;
  mutable std::once_flag saved_[2];
  mutable std::vector<uint8_t> file_[2];
};

// GL's type number of a basic type (LVM_FLOAT_VEC3, LVM_SAMPLER_2D).
lvm_type glType(const BasicType& type);

}  // namespace lanevm::runtime
