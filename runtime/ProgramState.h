// One user's values for a program: the uniform words of each stage, the
// texture units, where each input is read from and each output written to.
// Uniform setters follow glUniform's type rules; a draw checks every buffer
// against the draw's range before it runs an invocation. A state is one
// thread's; its draws run on the context's pool.
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "lanevm/lanevm.h"
#include "runtime/Inspection.h"
#include "runtime/LinkedProgram.h"
#include "runtime/TextureStorage.h"
#include "runtime/VertexFetch.h"

namespace lanevm::runtime {

class ProgramState {
 public:
  explicit ProgramState(std::shared_ptr<const LinkedProgram> program);

  const LinkedProgram& program() const { return *program_; }

  // The glUniform family: `components` values an element (a matrix: columns
  // x rows), `count` elements, of the kind the setter's name says. Throws ApiError.
  enum class Setter : uint8_t { Float, Int, UInt };
  void uniform(int32_t location, Setter setter, uint32_t columns, uint32_t rows, uint32_t count, const void* values,
               bool transpose = false);
  void uniformNumbers(int32_t location, size_t count, const double* values);
  void uniformBlock(uint32_t block, const void* data, size_t size);
  void depthRange(float nearValue, float farValue);
  void bindTexture(uint32_t unit, std::shared_ptr<const TextureStorage> texture);

  void inputPointer(Stage stage, uint32_t index, const AttributeFormat& format, const void* buffer, size_t size);
  void disableInput(Stage stage, uint32_t index);
  void inputValue(Stage stage, uint32_t index, const uint32_t value[4], ScalarKind kind);
  void outputBuffer(Stage stage, uint32_t index, void* buffer, size_t stride, size_t size);
  void outputPlanes(Stage stage, uint32_t index, void* buffer, size_t planeStride, size_t size);
  void outputRgba8(Stage stage, uint32_t index, void* buffer, size_t stride, size_t elementStride, size_t size);
  // The index -1 (as lvm_input_location gives an inactive name) is accepted
  // and ignored by the input and output setters, as GL ignores location -1.
  static constexpr uint32_t kInactive = UINT32_MAX;
  void discardBuffer(uint8_t* flags, size_t size);

  // lanevm's tools: a profile of the stage's draws (of this program and
  // stage), or a trace of one invocation; null and nullopt stop them.
  void setProfile(Stage stage, std::shared_ptr<ProfileObject> profile);
  void setTrace(Stage stage, std::optional<TraceRequest> trace);

  // Invocations first .. first + count - 1, or, with `ids`, those vertices.
  void draw(Stage stage, size_t first, size_t count);
  void drawIndexed(const void* indices, lvm_index_type type, size_t count);
  // The plane path: the fragment stage over quads (lvm_draw_quads).
  void drawQuads(const lvm_primitive* primitives, size_t primitiveCount, const lvm_quad* quads, size_t quadCount,
                 uint8_t* coverage);

  // Where a draw runs: split across the context's pool, or on the calling
  // thread alone (a state an embedder's own worker draws with).
  enum class Threading : uint8_t { Pool, Caller };
  void setThreading(Threading threading) { threading_ = threading; }

  // A state with the same values, bindings and threading, for another
  // thread: everything but the tools (a profile or trace stays with this
  // one). Clones share this state's plans, made now if the uniforms changed.
  std::unique_ptr<ProgramState> clone() const;

  struct ChunkBuffers;

 private:
  struct Input {
    bool enabled = false;
    AttributeFormat format;
    const void* buffer = nullptr;
    size_t size = 0;
    std::array<uint32_t, 4> value{};  // when disabled, in every column
  };
  // Invocation i's component c at buffer + i * stride + c * componentStride.
  struct Output {
    void* buffer = nullptr;
    size_t stride = 0, size = 0;
    size_t componentStride = 4;  // Rgba8: between an array's elements
    vm::OutputFormat format = vm::OutputFormat::Words;
  };
  struct StageState {
    std::vector<uint32_t> uniforms;  // the uniform region as set
    uint64_t version = 1;            // bumped when a uniform changes
    // The plan for the uniforms as set, made when a draw (or a clone) needs it.
    mutable std::shared_ptr<const vm::DrawPlan> plan;
    mutable uint64_t planVersion = 0;
    std::vector<Input> inputs;
    std::vector<Output> outputs;
    std::shared_ptr<ProfileObject> profile;
    std::optional<TraceRequest> trace;
  };

  StageState& stageState(Stage stage);  // throws for a stage the program lacks
  const vm::Binding& outputBinding(Stage stage, uint32_t index);  // throws for an index it lacks
  const UniformEntry& located(int32_t location, uint32_t& element) const;
  void writeUniform(const UniformEntry& e, uint32_t element, uint32_t component, uint32_t bits);
  // The stage's plan for the uniforms as set (made if they changed).
  const vm::DrawPlan& preparedPlan(Stage stage) const;
  // Every output buffer and the discard buffer, for invocation `last`.
  void checkOutputs(Stage stage, size_t last) const;
  // Runs the invocations `ids` names (or first ..), after every check.
  void run(Stage stage, const uint32_t* ids, size_t first, size_t count, size_t last);
  // Runs `count` invocations in chunks, each given its inputs by
  // `chunkInputs(start, n, ids, buffers)`, its outputs where the state's
  // buffers are; the plan, textures, tools and threads as the state says.
  using ChunkInputs = std::function<void(size_t start, size_t n, const uint32_t* ids, ChunkBuffers& buffers)>;
  void execute(Stage stage, const uint32_t* ids, size_t first, size_t count, const ChunkInputs& chunkInputs);
  std::vector<const vm::TextureView*> textures(Stage stage) const;

  std::shared_ptr<const LinkedProgram> program_;
  std::array<StageState, kStages> stages_;
  std::vector<uint32_t> samplerUnits_;  // one per sampler element, LinkedProgram::samplerUnits()
  std::vector<std::shared_ptr<const TextureStorage>> units_;
  uint8_t* discard_ = nullptr;
  size_t discardSize_ = 0;
  Threading threading_ = Threading::Pool;
};

}  // namespace lanevm::runtime
