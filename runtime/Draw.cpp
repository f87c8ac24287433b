// Draws: every buffer is checked against the draw's range first, then the
// invocations run in chunks across the context's pool, each chunk fetching
// its inputs, running on the thread's executor and writing its outputs
// where the caller asked. A chunk depends on nothing but its invocations, so
// the bits are the same on any number of threads.
#include <algorithm>
#include <cstddef>
#include <cstring>

#include "runtime/ApiError.h"
#include "runtime/ProgramState.h"
#include "vm/CheckedMath.h"

namespace lanevm::runtime {

namespace {

// Draws this small run on the calling thread: the pool costs more than it gives.
constexpr size_t kInlineInvocations = 1024;
// A chunk is a multiple of the widest batch (32), so that only a draw's last batch is partial.
constexpr size_t kMinChunk = 256, kMaxChunk = 4096, kBatch = 32;

vm::Executor& executor(vm::Backend backend) {
  thread_local std::array<std::unique_ptr<vm::Executor>, std::size(vm::kAllBackends)> executors;
  auto& e = executors[size_t(backend)];
  if (!e) e = std::make_unique<vm::Executor>(backend);
  return *e;
}

// Streams whose rows lie side by side in one buffer and whose registers
// follow on, merged into one: an interleaved vertex's attributes are then
// moved as one row, four words at a time, where a three-component
// attribute alone would go word by word. The bits are the same.
template <class Stream> bool followsOn(const Stream& a, const Stream& b) {
  return a.stride != 0 && b.stride == a.stride && b.ids == a.ids &&
         static_cast<const uint8_t*>(b.base) == static_cast<const uint8_t*>(a.base) + 4 * size_t(a.components) &&
         b.firstRegister == a.firstRegister + a.components;
}
template <class Stream, class Mergeable> void mergeFollowingStreams(std::vector<Stream>& streams, Mergeable mergeable) {
  for (size_t i = 0; i < streams.size(); ++i)
    for (size_t j = 0; j < streams.size();) {
      if (j != i && mergeable(streams[i]) && mergeable(streams[j]) && followsOn(streams[i], streams[j])) {
        streams[i].components += streams[j].components;
        streams.erase(streams.begin() + std::ptrdiff_t(j));
        if (j < i) --i;
        j = 0;
      } else {
        ++j;
      }
    }
}

}  // namespace

// A chunk's converted inputs, vertex ids and quads, one set a thread, kept
// from draw to draw, and the streams it hands the executor.
struct ProgramState::ChunkBuffers {
  std::vector<uint32_t> converted, vertexIds;
  std::vector<vm::InputStream> inputs;
  std::vector<vm::OutputStream> outputs;
  vm::QuadInputs quads;
};

namespace {

ProgramState::ChunkBuffers& chunkBuffers() {
  thread_local ProgramState::ChunkBuffers buffers;
  return buffers;
}

// GL's current value of a generic attribute, (0, 0, 0, 1), as float and as int
// words: what a vector input given fewer components has in the rest.
constexpr uint32_t kFloatDefaults[4] = {0, 0, 0, 0x3f800000u};
constexpr uint32_t kIntDefaults[4] = {0, 0, 0, 1};

// A format whose components are already the input's words: read in place.
bool readsInPlace(const vm::Binding& b, const AttributeFormat& f) {
  if (f.normalized) return false;
  if (b.type.kind == ScalarKind::Float) return f.type == ComponentType::Float32;
  return (b.type.kind == ScalarKind::Int || b.type.kind == ScalarKind::UInt) &&
         (f.type == ComponentType::Int32 || f.type == ComponentType::UInt32);
}

// Where a draw's chunk gets an input's words: the caller's buffer (moved to
// the chunk's first vertex), a buffer converted for the chunk, or the same
// words for every vertex.
struct InputSource {
  enum Kind : uint8_t { Buffer, Converted, Constant, VertexId } kind;
  vm::InputStream stream;         // Buffer: at the draw's vertex 0
  uint32_t convertedOffset = 0;   // Converted: words into a vertex of the chunk's buffer
};

}  // namespace

std::vector<const vm::TextureView*> ProgramState::textures(Stage stage) const {
  const vm::StageCode& p = program_->stage(stage)->program();
  std::vector<const vm::TextureView*> slots(p.samplers.size(), nullptr);
  for (const UniformEntry& e : program_->uniforms()) {
    const int32_t first = e.binding[stageIndex(stage)];
    if (!e.isSampler() || first < 0) continue;
    for (uint32_t k = 0; k < e.elements() && size_t(first) + k < slots.size(); ++k) {
      const uint32_t unit = samplerUnits_[e.firstUnit + k];
      const TextureStorage* t = unit < units_.size() ? units_[unit].get() : nullptr;
      // A texture of the other target, or an incomplete one, samples as incomplete.
      if (t && t->complete() && t->dim() == targetOf(e.type.sampler)) slots[size_t(first) + k] = &t->view();
      else if (e.type.sampled != ScalarKind::Float) slots[size_t(first) + k] = &vm::kIncompleteIntegerTexture;
    }
  }
  return slots;
}

void ProgramState::draw(Stage stage, size_t first, size_t count) {
  stageState(stage);
  if (count == 0) return;
  if (first > SIZE_MAX - (count - 1))
    fail(LVM_ERROR_OUT_OF_RANGE, "first " + std::to_string(first) + " + count " + std::to_string(count) + " overflows");
  run(stage, nullptr, first, count, first + count - 1);
}

void ProgramState::drawIndexed(const void* indices, lvm_index_type type, size_t count) {
  stageState(Stage::Vertex);
  if (type != LVM_INDEX_UINT8 && type != LVM_INDEX_UINT16 && type != LVM_INDEX_UINT32)
    fail(LVM_ERROR_INVALID_ARGUMENT, "unknown index type " + std::to_string(int(type)));
  if (count == 0) return;
  if (indices == nullptr) fail(LVM_ERROR_INVALID_ARGUMENT, "the indices are NULL");
  const size_t size = type == LVM_INDEX_UINT8 ? 1 : type == LVM_INDEX_UINT16 ? 2 : 4;
  auto index = [&](size_t i) -> uint32_t {
    const auto* p = static_cast<const uint8_t*>(indices) + i * size;
    if (size == 1) return *p;
    uint32_t v = 0;
    std::memcpy(&v, p, size);  // little-endian: the low bytes
    return v;
  };
  // Each vertex once, in ascending order: a bitmap when the indices are
  // dense enough, else a sort.
  uint32_t maxIndex = 0;
  for (size_t i = 0; i < count; ++i) maxIndex = std::max(maxIndex, index(i));
  std::vector<uint32_t> ids;
  if (size_t(maxIndex) <= 4 * count + 65536) {
    std::vector<uint8_t> seen(size_t(maxIndex) + 1, 0);
    for (size_t i = 0; i < count; ++i) seen[index(i)] = 1;
    for (size_t v = 0; v <= maxIndex; ++v)
      if (seen[v]) ids.push_back(uint32_t(v));
  } else {
    ids.resize(count);
    for (size_t i = 0; i < count; ++i) ids[i] = index(i);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  }
  run(Stage::Vertex, ids.data(), 0, ids.size(), maxIndex);
}

void ProgramState::checkOutputs(Stage stage, size_t last) const {
  const StageState& ss = stages_[stageIndex(stage)];
  const vm::StageCode& p = program_->stage(stage)->program();
  const auto& outputEntries = program_->outputs(stage);
  const char* what = stage == Stage::Vertex ? "vertex" : "invocation";
  for (size_t o = 0; o < outputEntries.size(); ++o) {
    const Output& out = ss.outputs[o];
    if (!out.buffer) continue;
    // An Rgba8 output is one word an element.
    const vm::Binding& b = p.outputs[outputEntries[o].binding];
    const bool rgba8 = out.format == vm::OutputFormat::Rgba8;
    const uint32_t components = rgba8 ? std::max(b.arraySize, 1u) : b.registers();
    // The last component of the last invocation ends the buffer's use.
    const uint64_t end = saturatingAdd(saturatingAdd(saturatingMul(uint64_t(last), uint64_t(out.stride)),
                                                     saturatingMul(uint64_t(components - 1), uint64_t(out.componentStride))),
                                       uint64_t(4));
    if (end > out.size)
      fail(LVM_ERROR_OUT_OF_RANGE, "output '" + outputEntries[o].name + "': " + what + " " + std::to_string(last) +
                                       " ends at byte " + std::to_string(end) + ", past the buffer's " +
                                       std::to_string(out.size));
    // An invocation's elements side by side, or each element a plane of
    // every invocation: either way no word is written twice.
    if (rgba8 && components > 1 && out.stride < uint64_t(components) * out.componentStride &&
        out.componentStride < (uint64_t(last) + 1) * out.stride)
      fail(LVM_ERROR_OUT_OF_RANGE, "output '" + outputEntries[o].name + "': elements " +
                                       std::to_string(out.componentStride) + " bytes apart and invocations " +
                                       std::to_string(out.stride) + " apart overlap by " + what + " " +
                                       std::to_string(last));
    // Planes must not run into each other: invocation `last` of plane c stays before plane c + 1.
    if (!rgba8 && out.componentStride != 4 && components > 1 && (uint64_t(last) + 1) * 4 > out.componentStride)
      fail(LVM_ERROR_OUT_OF_RANGE, "output '" + outputEntries[o].name + "': planes " +
                                       std::to_string(out.componentStride) + " bytes apart hold " +
                                       std::to_string(out.componentStride / 4) + " invocations; " + what + " " +
                                       std::to_string(last) + " needs more");
  }
  if (stage == Stage::Fragment && discard_ && last >= discardSize_)
    fail(LVM_ERROR_OUT_OF_RANGE, "the discard buffer has " + std::to_string(discardSize_) + " flags; invocation " +
                                     std::to_string(last) + " needs more");
}

void ProgramState::run(Stage stage, const uint32_t* ids, size_t first, size_t count, size_t last) {
  StageState& ss = stages_[stageIndex(stage)];
  const vm::StageCode& p = program_->stage(stage)->program();
  const auto& inputEntries = program_->inputs(stage);
  const char* what = stage == Stage::Vertex ? "vertex" : "invocation";

  // Every buffer, for the last invocation the draw reaches, before anything runs.
  for (size_t i = 0; i < inputEntries.size(); ++i) {
    const Input& in = ss.inputs[i];
    const vm::Binding& b = p.inputs[inputEntries[i].binding];
    if (in.enabled && !fitsBuffer(b, in.format, in.size, last))
      fail(LVM_ERROR_OUT_OF_RANGE, "input '" + b.name + "': " + what + " " + std::to_string(last) + " of " +
                                       formatName(in.format) + " at offset " + std::to_string(in.format.offset) +
                                       ", stride " + std::to_string(vertexStride(b, in.format)) +
                                       " lies past the buffer's " + std::to_string(in.size) + " bytes");
  }
  checkOutputs(stage, last);

  // How each input register reaches the machine, for the whole draw.
  std::vector<InputSource> sources;
  uint32_t convertedWords = 0;                              // a vertex of the chunk's converted buffer
  std::vector<int32_t> convertedAt(inputEntries.size(), -1);  // each converted input's words in it
  for (size_t i = 0; i < inputEntries.size(); ++i) {
    const Input& in = ss.inputs[i];
    const vm::Binding& b = p.inputs[inputEntries[i].binding];
    const uint32_t columns = b.registers() / b.type.rows;
    const uint32_t* defaults = b.type.kind == ScalarKind::Float ? kFloatDefaults : kIntDefaults;
    if (!in.enabled) {
      for (uint32_t c = 0; c < columns; ++c)
        sources.push_back({InputSource::Constant, {in.value.data(), 0, nullptr, b.first + c * b.type.rows, b.type.rows}});
    } else if (readsInPlace(b, in.format)) {
      const size_t stride = vertexStride(b, in.format);
      const auto* base = static_cast<const uint8_t*>(in.buffer) + in.format.offset;
      const uint32_t given = uint32_t(in.format.components), kept = std::min(given, uint32_t(b.type.rows));
      for (uint32_t c = 0; c < columns; ++c) {
        sources.push_back({InputSource::Buffer, {base + c * given * 4, stride, nullptr, b.first + c * b.type.rows, kept}});
        if (given < b.type.rows)
          sources.push_back({InputSource::Constant,
                             {defaults + given, 0, nullptr, b.first + c * b.type.rows + given, b.type.rows - given}});
      }
    } else {
      sources.push_back({InputSource::Converted, {nullptr, 0, nullptr, b.first, b.registers()}, convertedWords});
      convertedAt[i] = int32_t(convertedWords);
      convertedWords += b.registers();
    }
  }
  for (const vm::Binding& b : p.inputs)
    if (b.name == "gl_VertexID") sources.push_back({InputSource::VertexId, {nullptr, 4, nullptr, b.first, 1}});
  const bool vertexIds =
      std::any_of(sources.begin(), sources.end(), [](const InputSource& s) { return s.kind == InputSource::VertexId; });

  execute(stage, ids, first, count, [&](size_t start, size_t n, const uint32_t* chunkIds, ChunkBuffers& buf) {
    buf.converted.resize(n * convertedWords);
    // Converted inputs: each vertex's defaults first, then its components.
    for (size_t i = 0; i < inputEntries.size(); ++i) {
      if (convertedAt[i] < 0) continue;
      const Input& in = ss.inputs[i];
      const vm::Binding& b = p.inputs[inputEntries[i].binding];
      const uint32_t* defaults = b.type.kind == ScalarKind::Float ? kFloatDefaults : kIntDefaults;
      for (size_t v = 0; v < n; ++v)
        for (uint32_t r = 0; r < b.registers(); ++r)
          buf.converted[v * convertedWords + uint32_t(convertedAt[i]) + r] = defaults[r % b.type.rows];
      vm::Binding place = b;
      place.first = uint16_t(convertedAt[i]);
      fetchVertices(place, convertedWords, in.format, in.buffer, chunkIds, first + start, n, buf.converted.data());
    }
    if (vertexIds) {
      buf.vertexIds.resize(n);
      for (size_t v = 0; v < n; ++v) buf.vertexIds[v] = uint32_t(chunkIds ? chunkIds[v] : first + start + v);
    }
    for (const InputSource& s : sources) {
      vm::InputStream stream = s.stream;
      switch (s.kind) {
        case InputSource::Buffer:
          if (chunkIds) stream.ids = chunkIds;
          else stream.base = static_cast<const uint8_t*>(stream.base) + (first + start) * stream.stride;
          break;
        case InputSource::Converted:
          stream.base = buf.converted.data() + s.convertedOffset;
          stream.stride = size_t(convertedWords) * 4;
          break;
        case InputSource::VertexId: stream.base = buf.vertexIds.data(); break;
        case InputSource::Constant: break;
      }
      buf.inputs.push_back(stream);
    }
    mergeFollowingStreams(buf.inputs, [](const vm::InputStream&) { return true; });
  });
}

void ProgramState::drawQuads(const lvm_primitive* primitives, size_t primitiveCount, const lvm_quad* quads, size_t quadCount,
                      uint8_t* coverage) {
  stageState(Stage::Fragment);
  if (quadCount == 0) return;
  if (quads == nullptr) fail(LVM_ERROR_INVALID_ARGUMENT, "the quads are NULL");
  if (primitives == nullptr) fail(LVM_ERROR_INVALID_ARGUMENT, "the primitives are NULL");
  if (quadCount > SIZE_MAX / 4) fail(LVM_ERROR_OUT_OF_RANGE, std::to_string(quadCount) + " quads overflow a draw");
  const LinkedProgram::PlanePath& path = program_->planePath();
  // Pixels within 2^24 of the origin are whole floats, and x + 1 cannot overflow.
  constexpr int32_t kMaxPixel = 1 << 24;
  for (size_t q = 0; q < quadCount; ++q) {
    const lvm_quad& quad = quads[q];
    if (quad.primitive >= primitiveCount)
      fail(LVM_ERROR_OUT_OF_RANGE, "quad " + std::to_string(q) + " names primitive " + std::to_string(quad.primitive) +
                                       " of " + std::to_string(primitiveCount));
    // Only the primitives the quads name are read, so only they are checked:
    // a tile's call costs its quads, not the draw's primitives.
    if (path.planes > 0 && primitives[quad.primitive].planes == nullptr)
      fail(LVM_ERROR_INVALID_ARGUMENT, "primitive " + std::to_string(quad.primitive) + ": the planes are NULL, and the " +
                                           "fragment shader's inputs take " + std::to_string(path.planes));
    if (quad.coverage > 15)
      fail(LVM_ERROR_OUT_OF_RANGE, "quad " + std::to_string(q) + ": coverage " + std::to_string(quad.coverage) +
                                       " has bits past the quad's four lanes");
    if (quad.x < -kMaxPixel || quad.x >= kMaxPixel || quad.y < -kMaxPixel || quad.y >= kMaxPixel)
      fail(LVM_ERROR_OUT_OF_RANGE, "quad " + std::to_string(q) + " at (" + std::to_string(quad.x) + ", " +
                                       std::to_string(quad.y) + ") is more than 2^24 pixels from the origin");
  }
  checkOutputs(Stage::Fragment, 4 * quadCount - 1);

  // The caller's structs as they are: lvm_primitive, lvm_plane and lvm_quad
  // have the layouts of the VM's own (which depends on no API) and the VM
  // reads them with copies, so a tile's call reads them in place, however
  // many primitives the draw has.
  static_assert(sizeof(lvm_plane) == sizeof(vm::Plane) && offsetof(lvm_plane, dadx) == offsetof(vm::Plane, dx) &&
                offsetof(lvm_plane, dady) == offsetof(vm::Plane, dy));
  static_assert(sizeof(lvm_primitive) == sizeof(vm::QuadPrimitive) &&
                offsetof(lvm_primitive, origin_y) == offsetof(vm::QuadPrimitive, originY) &&
                offsetof(lvm_primitive, inv_w) == offsetof(vm::QuadPrimitive, invW) &&
                offsetof(lvm_primitive, z) == offsetof(vm::QuadPrimitive, z) &&
                offsetof(lvm_primitive, planes) == offsetof(vm::QuadPrimitive, planes) &&
                offsetof(lvm_primitive, front_facing) == offsetof(vm::QuadPrimitive, frontFacing) &&
                offsetof(lvm_primitive, point_x) == offsetof(vm::QuadPrimitive, pointX) &&
                offsetof(lvm_primitive, point_size) == offsetof(vm::QuadPrimitive, pointSize));
  static_assert(sizeof(lvm_quad) == sizeof(vm::Quad) && offsetof(lvm_quad, x) == offsetof(vm::Quad, x) &&
                offsetof(lvm_quad, y) == offsetof(vm::Quad, y) && offsetof(lvm_quad, primitive) == offsetof(vm::Quad, primitive) &&
                offsetof(lvm_quad, coverage) == offsetof(vm::Quad, coverage));
  execute(Stage::Fragment, nullptr, 0, 4 * quadCount, [&](size_t start, size_t, const uint32_t*, ChunkBuffers& buf) {
    buf.quads = {quads + start / 4, primitives, path.inputs.data(), path.inputs.size(),
                 coverage ? coverage + start / 4 : nullptr};
  });
}

const vm::DrawPlan& ProgramState::preparedPlan(Stage stage) const {
  const StageState& ss = stages_[stageIndex(stage)];
  if (!ss.plan || ss.planVersion != ss.version) {
    ss.plan = vm::makeDrawPlan(program_->context()->backend(), program_->stage(stage)->verified(), ss.uniforms.data());
    ss.planVersion = ss.version;
  }
  return *ss.plan;
}

void ProgramState::execute(Stage stage, const uint32_t* ids, size_t first, size_t count, const ChunkInputs& chunkInputs) {
  StageState& ss = stages_[stageIndex(stage)];
  const ProgramStage& sp = *program_->stage(stage);
  const vm::StageCode& p = sp.program();
  const auto& outputEntries = program_->outputs(stage);
  const char* what = stage == Stage::Vertex ? "vertex" : "invocation";
  const std::shared_ptr<Context>& context = program_->context();
  const vm::DrawPlan& plan = preparedPlan(stage);
  const std::vector<const vm::TextureView*> slots = textures(stage);
  vm::DrawResources resources;
  resources.textures = slots.data();
  resources.textureCount = slots.size();
  resources.limits = context->limits().execution;

  // A profiled or traced draw: one executor call on this thread, observed.
  std::unique_ptr<vm::BatchObserver> watcher;
  std::unique_lock<std::mutex> profileLock;
  if ((ss.profile || ss.trace) && plan.backend() == vm::Backend::Scalar)
    fail(LVM_ERROR_UNSUPPORTED, "the scalar backend runs no batches to profile or trace; choose a SIMD backend");
  if (ss.profile) {
    profileLock = ss.profile->lock();
    watcher = std::make_unique<vm::Profiler>(p, ss.profile->counts());
  } else if (ss.trace) {
    // The traced invocation's place among the draw's, if it is one of them.
    const size_t k = ss.trace->invocation;
    const size_t at = ids ? size_t(std::lower_bound(ids, ids + count, k) - ids) : k - first;
    if (ids ? at < count && ids[at] == k : k >= first && at < count) {
      const TraceRequest request = *ss.trace;
      watcher = std::make_unique<vm::Tracer>(p, at, [request](const vm::TraceLine& line) { deliverTraceLine(line, request); });
    }
  }
  vm::simd::SimdObserver observer;
  const vm::simd::SimdObserver* observing = nullptr;
  if (watcher) {
    watcher->draw(plan);
    observer = watcher->observer();
    observing = &observer;
  }

  // Chunks are whole batches (so whole quads); on the calling thread alone
  // for a small draw, an observed one, or a state that asks for it.
  const size_t threads = context->pool().threads();
  const bool oneChunk = observing || threading_ == Threading::Caller || count <= kInlineInvocations;
  const size_t chunk = oneChunk ? count
                                : std::clamp((count / (threads * 4) + kBatch - 1) / kBatch * kBatch, kMinChunk, kMaxChunk);
  const size_t chunks = (count + chunk - 1) / chunk;
  std::vector<vm::ExecResult> results(chunks);
  auto runChunk = [&](size_t c, size_t) {
    const size_t start = c * chunk, n = std::min(chunk, count - start);
    const uint32_t* chunkIds = ids ? ids + start : nullptr;
    ChunkBuffers& buf = chunkBuffers();
    buf.inputs.clear();
    buf.outputs.clear();
    chunkInputs(start, n, chunkIds, buf);
    for (size_t o = 0; o < outputEntries.size(); ++o) {
      const Output& out = ss.outputs[o];
      if (!out.buffer) continue;
      const vm::Binding& b = p.outputs[outputEntries[o].binding];
      uint8_t* base = static_cast<uint8_t*>(out.buffer) + (chunkIds ? 0 : (first + start) * out.stride);
      if (out.format != vm::OutputFormat::Rgba8) {
        buf.outputs.push_back({base, out.stride, chunkIds, b.first, b.registers(), out.componentStride, out.format});
        continue;
      }
      // An RGBA8 word an element, each element its own stream.
      for (uint32_t e = 0; e < std::max(b.arraySize, 1u); ++e)
        buf.outputs.push_back({base + e * out.componentStride, out.stride, chunkIds, uint32_t(b.first + e * b.stride),
                               std::min<uint32_t>(b.stride, 4u), 4, out.format});
    }
    mergeFollowingStreams(buf.outputs, [](const vm::OutputStream& s) {
      return s.format == vm::OutputFormat::Words && s.componentStride == 4;
    });
    vm::Invocations calls{n, buf.inputs.data(), buf.inputs.size(), buf.outputs.data(), buf.outputs.size(), nullptr};
    if (stage == Stage::Fragment && discard_) calls.killed = discard_ + first + start;
    if (buf.quads.quads) calls.quads = &buf.quads;
    results[c] = executor(plan.backend()).run(plan, resources, calls, observing);
    buf.quads = {};
    if (!results[c].ok) results[c].invocation = chunkIds ? chunkIds[results[c].invocation] : first + start + results[c].invocation;
  };
  if (chunks == 1) runChunk(0, 0);
  else context->pool().run(chunks, runChunk);
  for (const vm::ExecResult& r : results)
    if (!r.ok)
      fail(LVM_ERROR_EXECUTION, std::string(what) + " " + std::to_string(r.invocation) + ": ran more than " +
                                    std::to_string(resources.limits.maxLoopIterations) +
                                    " loop iterations (the limit maxLoopIterations)");
}

}  // namespace lanevm::runtime
