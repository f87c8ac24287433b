// The SIMD interpreter, written once over a lane type F (8, 16 or 32 lanes) and
// instantiated by each backend's file. A register is one SoA column of W
// lanes; a batch is W invocations run together.
//
// Divergence: an execution mask says which lanes are active. Writes under a
// partial mask blend into the old register value, so inactive lanes keep
// theirs. if/else splits the mask and restores it at endif; a loop runs
// while any lane is active, with per-lane break and continue masks; ret and
// kill remove lanes for the rest of the invocation. Two things keep
// coherent code cheap:
//   - an if on a constant or uniform register never gets here: each draw
//     runs a copy of the code with those decided (vm/UniformBranches.h);
//   - an if whose condition is the same for every active lane takes one
//     side without masking (all on) or skips the other (all off); a break
//     or continue that leaves no lane active jumps out at once.
//
// Dispatch: direct threading with computed goto (GCC's and Clang's labels
// as values). Every handler ends in its own indirect jump, which the branch
// predictor learns per opcode pair, instead of one shared switch jump; the
// handlers are written once, in step(), and each label calls it with a
// constant opcode so that the compiler folds the switch away. The same
// step() also runs from a plain switch loop: where `plan.threaded` is false
// (for the benchmark), and on a compiler without labels as values. An
// observed run (the profiler, the tracer: vm/inspect/) goes through
// executeObserved, a loop of its own that reports each step; run<false>
// never reaches it, so an unobserved draw runs the same code as before.
//
// Nothing here is specific to an instruction set. The lane header included
// before this file gives the lane types and, with internal linkage, the
// vertex I/O primitives: rowsToLanes(rows[4], to, toStride) reads four
// words at each of four rows into four registers' four lanes, and
// lanesToRows(from, fromStride, rows[4]) writes them back.
#pragma once

#if defined(__GNUC__)
#define LANEVM_LABELS_AS_VALUES 1
#else
#define LANEVM_LABELS_AS_VALUES 0
#endif

#include <array>
#include <cstring>
#include <new>
#include <type_traits>

#include "vm/Opcodes.h"
#include "vm/TextureSampling.h"
#include "vm/simd/SimdJob.h"

namespace lanevm::vm::simd {

// Small helpers of this file's own (internal linkage), so that nothing
// compiled here with a backend's instruction set is shared with other files.
namespace {
// Each opcode's length, as data computed by the compiler: a handler's
// `pc + kUnits[op]` is an add of a constant.
constexpr auto kUnits = [] {
  std::array<uint8_t, kOpCount> units{};
  for (uint16_t op = 0; op < kOpCount; ++op) units[op] = uint8_t(instructionUnits(static_cast<Op>(op)));
  return units;
}();
// samplesAtOperand as data too, by stage (fragment or not) and opcode.
constexpr auto kSamplesAtOperand = [] {
  std::array<std::array<bool, kOpCount>, 2> at{};
  for (uint16_t op = 0; op < kOpCount; ++op)
    for (bool fragment : {false, true}) at[fragment][op] = samplesAtOperand(static_cast<Op>(op), fragment);
  return at;
}();
inline float asFloat(uint32_t bits) {
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}
inline int32_t clampTo(int32_t v, int32_t lo, int32_t hi) { return v < lo ? lo : v > hi ? hi : v; }

}  // namespace

template <class F> class SimdInterpreter {
  using I = typename math::LaneTraits<F>::I;
  using Lane = Ops<F>;
  // Texture lookups read each lane's four texel words with one load and a
  // 4x4 transpose, as the vertex inputs do, instead of a gather a component.
  struct Texels {
    static void read(const uint32_t* texels, I texel, F out[4]) {
      alignas(64) int32_t at[W];
      alignas(64) uint32_t components[4][W];
      texel.store(at);
      for (uint32_t l = 0; l < W; l += 4) {
        const uint8_t* const four[4] = {reinterpret_cast<const uint8_t*>(texels + size_t(at[l]) * 4),
                                        reinterpret_cast<const uint8_t*>(texels + size_t(at[l + 1]) * 4),
                                        reinterpret_cast<const uint8_t*>(texels + size_t(at[l + 2]) * 4),
                                        reinterpret_cast<const uint8_t*>(texels + size_t(at[l + 3]) * 4)};
        rowsToLanes(four, &components[0][l], W);
      }
      for (int c = 0; c < 4; ++c) out[c] = F::load(components[c]);
    }
  };
  using Sampler = math::TextureSampler<F, Texels>;
  static constexpr uint32_t W = math::LaneTraits<F>::kLanes;
  static_assert(W <= 32, "lane masks are 32-bit words");

 public:
  SimdInterpreter() {
    alignas(64) int32_t lanes[W];
    for (uint32_t l = 0; l < W; ++l) lanes[l] = int32_t(l);
    laneIndex_ = I::load(lanes);
  }
  ~SimdInterpreter() { ::operator delete(file_, std::align_val_t(64)); }
  SimdInterpreter(const SimdInterpreter&) = delete;
  SimdInterpreter& operator=(const SimdInterpreter&) = delete;

  // SIZE_MAX, or the first invocation that ran past the loop budget. Such
  // an invocation stops there and writes nothing; every other invocation
  // runs to its end and is written, as on the scalar reference. With an
  // observer, each batch and instruction is reported to it.
  template <bool kObserved = false>
  size_t run(const SimdPlan& plan, const SimdBatch& batch, const SimdObserver* observer = nullptr) {
    if (plan.id != loaded_) load(plan);
    plan_ = &plan;
    batch_ = &batch;
    // Input registers are read-only to the code: those no stream covers
    // stay 0, and a constant stream's stay what it says, for the whole call.
    std::memset(reg(uint16_t(inputBase_)), 0, size_t(plan.inputRegisters) * W * 4);
    const Invocations& calls = batch.calls;
    for (size_t k = 0; k < calls.inputCount; ++k) {
      const InputStream& s = calls.inputs[k];
      if (s.stride != 0) continue;
      for (uint32_t c = 0; c < s.components; ++c) {
        uint32_t word;
        std::memcpy(&word, static_cast<const uint8_t*>(s.base) + 4 * c, 4);
        for (uint32_t l = 0; l < W; ++l) reg(uint16_t(inputBase_ + s.firstRegister + c))[l] = word;
      }
    }
    size_t failed = SIZE_MAX;
    for (size_t first = 0; first < calls.count; first += W) {
      const uint32_t n = calls.count - first < W ? uint32_t(calls.count - first) : W;
      loadBatch(first, n);
      if constexpr (kObserved) {
        BatchEvent event{first, n, W};
        observer->batchStart(observer->context, event);
        executeObserved(*observer);
        observer->batchEnd(observer->context, event);
      } else {
        execute();
      }
      storeBatch(first, n);
      if (overBits_ && failed == SIZE_MAX) failed = first + uint32_t(__builtin_ctz(overBits_));
    }
    return failed;
  }

 private:
  struct Frame {
    I saved;        // the mask when the if or loop began
    I pending;      // if: the lanes waiting for the else side; loop: lanes that continued
    I broken;       // loop: lanes that broke out
    int outerLoop;  // loop: the frame of the enclosing loop, -1 if none
  };

  uint32_t* reg(uint16_t r) const { return file_ + size_t(r) * W; }
  F getF(uint16_t r) const { return F::load(reg(r)); }
  I getI(uint16_t r) const { return I::load(reg(r)); }
  template <class T> T get(uint16_t r) const {
    if constexpr (std::is_same_v<T, F>) return getF(r);
    else return getI(r);
  }
  void put(uint16_t r, I v) {
    if (full_) v.store(reg(r));
    else select(exec_, v, getI(r)).store(reg(r));
  }
  void put(uint16_t r, F v) { put(r, bitsOf(v)); }
  static uint32_t target(const uint16_t* o) { return uint32_t(o[0]) | uint32_t(o[1]) << 16; }

  void setExec(I mask) {
    exec_ = mask;
    const uint32_t bits = laneBits(mask);
    full_ = bits == batchBits_;
    any_ = bits != 0;
  }
  // Lanes an if or loop may hand back: alive, and not gone from the innermost loop.
  I live(I mask) const {
    I m = mask & alive_;
    if (loop_ >= 0) m = m & notBits(frames_[loop_].broken | frames_[loop_].pending);
    return m;
  }
  // True when no lane is left in this iteration of the innermost loop: not
  // active, and not waiting in an if to be handed back at its else or endif.
  // (Every lane of the iteration was in the outermost such if's saved mask.)
  bool iterationEmpty() const {
    const I rest = depth_ > loop_ + 1 ? live(frames_[loop_ + 1].saved) : live(exec_);
    return !laneBits(rest);
  }

  // A plan's registers below the inputs, broadcast to every lane once: the
  // machine keeps them from one call to the next while the plan is the same.
  void load(const SimdPlan& plan) {
    const uint32_t total = plan.constantRegisters + plan.uniformRegisters + plan.inputRegisters +
                           plan.outputRegisters + plan.temporaryRegisters;
    if (total > capacity_) {
      ::operator delete(file_, std::align_val_t(64));
      file_ = nullptr;
      capacity_ = 0;
      file_ = static_cast<uint32_t*>(::operator new(size_t(total) * W * 4 + 64, std::align_val_t(64)));
      capacity_ = total;
    }
    total_ = total;
    inputBase_ = plan.constantRegisters + plan.uniformRegisters;
    outputBase_ = inputBase_ + plan.inputRegisters;
    end_ = 0;
    while (plan.code[end_] != kOpCount) end_ += kUnits[plan.code[end_]];
    for (uint32_t r = 0; r < inputBase_; ++r) {
      const uint32_t v = r < plan.constantRegisters ? plan.constants[r] : plan.uniforms[r - plan.constantRegisters];
      for (uint32_t l = 0; l < W; ++l) reg(uint16_t(r))[l] = v;
    }
    loaded_ = plan.id;
  }

  // A whole batch of a stream's rows, four rows and four components at a
  // time: move(at, g, l) gets the addresses of component g of rows l to
  // l + 3. Two things keep it cheap:
  //   - overlapping groups: a row of 4k + r components (k >= 1) moves as
  //     k + 1 groups of four, the last starting at components - 4, so that
  //     it ends with the row and moves r words twice, the same each time,
  //     instead of r words one lane at a time;
  //   - rows one stride apart (no ids) are instantiated apart from indexed
  //     rows, so that the common case computes no index a row.
  template <class Byte, class Stream, class Move> static void forEachRowGroup(const Stream& s, size_t first, Move move) {
    Byte* const base = static_cast<Byte*>(s.base);
    const auto groups = [&](auto row) {
      for (uint32_t l = 0; l < W; l += 4) {
        Byte* const four[4] = {row(l), row(l + 1), row(l + 2), row(l + 3)};
        for (uint32_t group = 0; group < s.components; group += 4) {
          const uint32_t g = group + 4 <= s.components ? group : s.components - 4;
          Byte* const at[4] = {four[0] + 4 * g, four[1] + 4 * g, four[2] + 4 * g, four[3] + 4 * g};
          move(at, g, l);
        }
      }
    };
    if (s.ids) {
      groups([&](uint32_t l) { return base + size_t(s.ids[first + l]) * s.stride; });
    } else {
      Byte* const rows = base + first * s.stride;
      const size_t stride = s.stride;
      groups([rows, stride](uint32_t l) { return rows + l * stride; });
    }
  }

  void loadBatch(size_t first, uint32_t n) {
    batchBits_ = n == 32 ? ~0u : (1u << n) - 1;
    alignas(64) int32_t lanes[W];
    for (uint32_t l = 0; l < W; ++l) lanes[l] = l < n ? -1 : 0;
    alive_ = I::load(lanes);
    setExec(alive_);
    killedBits_ = 0;
    overBits_ = 0;
    depth_ = 0;
    loop_ = -1;
    iterations_ = 0;
    laneIterations_ = I(0);
    const Invocations& calls = batch_->calls;
    for (size_t k = 0; k < calls.inputCount; ++k) {
      const InputStream& s = calls.inputs[k];
      if (s.stride == 0) continue;  // loaded once for the call
      const auto row = [&](uint32_t l) {
        return static_cast<const uint8_t*>(s.base) + (s.ids ? s.ids[first + l] : first + l) * s.stride;
      };
      uint32_t c = 0;
      if (n == W && s.components >= 4) {  // a whole batch: four components of four rows at a time
        uint32_t* const to = reg(uint16_t(inputBase_ + s.firstRegister));
        forEachRowGroup<const uint8_t>(s, first, [&](const uint8_t* const at[4], uint32_t g, uint32_t l) {
          rowsToLanes(at, to + g * W + l, W);
        });
        c = s.components;
      }
      for (; c < s.components; ++c) {
        uint32_t* dst = reg(uint16_t(inputBase_ + s.firstRegister + c));
        for (uint32_t l = 0; l < W; ++l) {
          if (l < n) std::memcpy(&dst[l], row(l) + 4 * c, 4);
          else dst[l] = 0;
        }
      }
    }
    if (calls.quads) loadPlanes(first, n);
    std::memset(reg(uint16_t(outputBase_)), 0, size_t(total_ - outputBase_) * W * 4);
  }

  // The plane path (vm/Streams.h): each plane input evaluated at every
  // lane's pixel centre, straight into its registers, by the formula the
  // scalar reference uses. Lanes 4k .. 4k + 3 are quad (first / 4) + k.
  // Runs of quads that share a primitive: a batch's coefficients are
  // broadcast from its first run's primitive and blended in from each later
  // run's, lanes 4 * start on, so that a batch of one primitive (nearly
  // every batch) costs a broadcast, and one of three costs two blends more,
  // never a vector built lane by lane in memory. Each coefficient is one
  // float read from the caller's primitive or planes, then broadcast. The
  // lanes past the call take the last run's primitive at pixels near
  // (0, 0), and are never stored.
  struct Run {
    const uint8_t* primitive;  // the caller's, QuadPrimitive's layout
    const uint8_t* planes;     // its planes, Plane's layout
  };
  struct BatchPlanes {
    Run runs[W / 4];
    I from[W / 4];  // each run's lanes: this mask on
    uint32_t count;
    F x, y;  // each lane's pixel centre less its primitive's origin
  };
  static float floatAt(const uint8_t* at) {
    float f;
    std::memcpy(&f, at, 4);
    return f;
  }
  template <class Get> [[gnu::always_inline]] inline F perLane(const BatchPlanes& b, Get get) const {
    F v(get(b.runs[0]));
    for (uint32_t r = 1; r < b.count; ++r) v = select(b.from[r], F(get(b.runs[r])), v);
    return v;
  }
  // The plane at the address `plane` gives each run, at each lane's pixel.
  template <class Get> [[gnu::always_inline]] inline F planeAt(const BatchPlanes& b, Get plane) const {
    const F a0 = perLane(b, [&](const Run& r) { return floatAt(plane(r) + offsetof(Plane, a0)); });
    const F dx = perLane(b, [&](const Run& r) { return floatAt(plane(r) + offsetof(Plane, dx)); });
    const F dy = perLane(b, [&](const Run& r) { return floatAt(plane(r) + offsetof(Plane, dy)); });
    return Lane::FADD(Lane::FADD(a0, Lane::FMUL(dx, b.x)), Lane::FMUL(dy, b.y));
  }

  void loadPlanes(size_t first, uint32_t n) {
    const QuadInputs& q = *batch_->calls.quads;
    BatchPlanes b;
    b.count = 0;
    // Each lane's pixel: its quad's corner, broadcast into the quad's four
    // lanes by selects (a vector loaded from words just stored one by one
    // would wait on the stores), plus the lane's place in the quad.
    I xs = laneIndex_ & I(1), ys = shiftRight(laneIndex_, 1) & I(1);
    const I quadOfLane = shiftRight(laneIndex_, 2);
    uint32_t runPrimitive = 0;
    for (uint32_t k = 0; 4 * k < n; ++k) {
      const Quad quad = quadAt(q, first / 4 + k);
      if (k == 0 || quad.primitive != runPrimitive) {
        runPrimitive = quad.primitive;
        Run& run = b.runs[b.count];
        run.primitive = static_cast<const uint8_t*>(q.primitives) + size_t(quad.primitive) * sizeof(QuadPrimitive);
        const void* planes;
        std::memcpy(&planes, run.primitive + offsetof(QuadPrimitive, planes), sizeof planes);
        run.planes = static_cast<const uint8_t*>(planes);
        b.from[b.count++] = Lane::ILT(I(int32_t(4 * k) - 1), laneIndex_);
      }
      const I mine = Lane::IEQ(quadOfLane, I(int32_t(k)));
      xs = Lane::IADD(xs, mine & I(quad.x));
      ys = Lane::IADD(ys, mine & I(quad.y));
    }
    const F half(0.5f);
    const F px = Lane::FADD(Lane::I2F(xs), half), py = Lane::FADD(Lane::I2F(ys), half);
    b.x = Lane::FSUB(px, perLane(b, [](const Run& r) { return floatAt(r.primitive + offsetof(QuadPrimitive, originX)); }));
    b.y = Lane::FSUB(py, perLane(b, [](const Run& r) { return floatAt(r.primitive + offsetof(QuadPrimitive, originY)); }));
    const F w = planeAt(b, [](const Run& r) { return r.primitive + offsetof(QuadPrimitive, invW); });
    const F clipW = Lane::FDIV(F(1.0f), w);
    for (size_t k = 0; k < q.inputCount; ++k) {
      const PlaneInput& in = q.inputs[k];
      uint32_t* to = reg(uint16_t(inputBase_ + in.firstRegister));
      switch (in.kind) {
        case PlaneInput::Kind::Smooth:
          for (uint32_t c = 0; c < in.components; ++c)
            Lane::FMUL(planeAt(b, [&](const Run& r) { return r.planes + (in.plane + c) * sizeof(Plane); }), clipW)
                .store(to + c * W);
          break;
        case PlaneInput::Kind::Flat:
          for (uint32_t c = 0; c < in.components; ++c)
            perLane(b, [&](const Run& r) { return floatAt(r.planes + (in.plane + c) * sizeof(Plane)); }).store(to + c * W);
          break;
        case PlaneInput::Kind::FragCoord: {
          const F v[4] = {px, py, planeAt(b, [](const Run& r) { return r.primitive + offsetof(QuadPrimitive, z); }), w};
          for (uint32_t c = 0; c < in.components; ++c) v[c].store(to + c * W);
          break;
        }
        case PlaneInput::Kind::FrontFacing:  // a bool's true is all ones
          perLane(b, [](const Run& r) {
            int32_t facing;
            std::memcpy(&facing, r.primitive + offsetof(QuadPrimitive, frontFacing), 4);
            return asFloat(facing ? ~0u : 0u);
          }).store(to);
          break;
        case PlaneInput::Kind::PointCoord: {
          const F size = perLane(b, [](const Run& r) { return floatAt(r.primitive + offsetof(QuadPrimitive, pointSize)); });
          const I point = Lane::FLT(F(0.0f), size);
          const F s = Lane::FADD(half, Lane::FDIV(Lane::FSUB(px, perLane(b, [](const Run& r) { return floatAt(r.primitive + offsetof(QuadPrimitive, pointX)); })), size));
          const F t = Lane::FSUB(half, Lane::FDIV(Lane::FSUB(py, perLane(b, [](const Run& r) { return floatAt(r.primitive + offsetof(QuadPrimitive, pointY)); })), size));
          const F v[2] = {floatOf(point & bitsOf(s)), floatOf(point & bitsOf(t))};
          for (uint32_t c = 0; c < in.components; ++c) v[c].store(to + c * W);
          break;
        }
      }
    }
  }

  void storeBatch(size_t first, uint32_t n) {
    const Invocations& calls = batch_->calls;
    // The lanes whose outputs are written: all of the call's, or on the
    // plane path the covered ones that did not discard.
    uint32_t stored = batchBits_ & ~overBits_;
    if (calls.quads) {
      uint32_t covered = 0;
      for (uint32_t k = 0; 4 * k < n; ++k) covered |= (quadAt(*calls.quads, first / 4 + k).coverage & 15u) << (4 * k);
      stored = covered & ~killedBits_ & ~overBits_;
      if (uint8_t* coverage = calls.quads->coverage)
        for (uint32_t k = 0; 4 * k < n; ++k) coverage[first / 4 + k] = uint8_t((stored >> (4 * k)) & 15u);
    }
    for (size_t k = 0; k < calls.outputCount; ++k) {
      const OutputStream& s = calls.outputs[k];
      const auto row = [&](uint32_t l) {
        return static_cast<uint8_t*>(s.base) + (s.ids ? s.ids[first + l] : first + l) * s.stride;
      };
      if (s.format == OutputFormat::Rgba8) {
        alignas(64) uint32_t words[W];
        packRgba8(s).store(words);
        if (stored == (W == 32 ? ~0u : (1u << W) - 1) && !s.ids && s.stride == 4) {  // a whole batch: one copy
          std::memcpy(row(0), words, sizeof words);
          continue;
        }
        for (uint32_t left = stored & batchBits_; left; left &= left - 1) {  // the set bits only
          const uint32_t l = uint32_t(__builtin_ctz(left));
          std::memcpy(row(l), &words[l], 4);
        }
        continue;
      }
      if (stored != batchBits_) {
        for (uint32_t c = 0; c < s.components; ++c) {
          const uint32_t* src = reg(uint16_t(outputBase_ + s.firstRegister + c));
          for (uint32_t left = stored & batchBits_; left; left &= left - 1) {
            const uint32_t l = uint32_t(__builtin_ctz(left));
            std::memcpy(row(l) + c * s.componentStride, &src[l], 4);
          }
        }
        continue;
      }
      if (!s.ids && s.stride == 4) {  // planar: each component's lanes are consecutive words
        for (uint32_t c = 0; c < s.components; ++c)
          std::memcpy(static_cast<uint8_t*>(s.base) + c * s.componentStride + first * 4,
                      reg(uint16_t(outputBase_ + s.firstRegister + c)), size_t(n) * 4);
        continue;
      }
      uint32_t c = 0;
      if (n == W && s.componentStride == 4 && s.components >= 4) {
        const uint32_t* const from = reg(uint16_t(outputBase_ + s.firstRegister));
        forEachRowGroup<uint8_t>(s, first, [&](uint8_t* const at[4], uint32_t g, uint32_t l) {
          lanesToRows(from + g * W + l, W, at);
        });
        c = s.components;
      }
      for (; c < s.components; ++c) {
        const uint32_t* src = reg(uint16_t(outputBase_ + s.firstRegister + c));
        for (uint32_t l = 0; l < n; ++l) std::memcpy(row(l) + c * s.componentStride, &src[l], 4);
      }
    }
    if (calls.killed)
      for (uint32_t l = 0; l < n; ++l) calls.killed[first + l] = (killedBits_ >> l) & 1;
  }

  // An Rgba8 output's words (vm/Streams.h), every lane at once. The value
  // converted is in [0.5, 255.5], where truncation is the floor and the
  // plain conversion F2I, and the shifts are by constants: the scalar
  // reference's bits, cheaper.
  I packRgba8(const OutputStream& s) const {
    constexpr float kMissing[4] = {0, 0, 0, 1};
    I word(0);
    for (uint32_t c = 0; c < 4; ++c) {
      const F v = c < s.components ? getF(uint16_t(outputBase_ + s.firstRegister + c)) : F(kMissing[c]);
      const F unit = Lane::FMIN(Lane::FMAX(v, F(0.0f)), F(1.0f));
      word = word | shiftLeft(toInt(Lane::FADD(Lane::FMUL(unit, F(255.0f)), F(0.5f))), int(8 * c));
    }
    return word;
  }

  const TextureView* texture(uint16_t slot) const {
    return slot < batch_->textureCount ? batch_->textures[slot] : nullptr;
  }

  // A lookup's four results, written after all four are computed (a
  // destination may be a coordinate).
  void putTexel(const uint16_t* d, const typename Sampler::Rgba& texel) {
    for (int c = 0; c < 4; ++c) put(d[c], texel.c[c]);
  }
  float laneF(uint16_t r, uint32_t l) const { return asFloat(reg(r)[l]); }
  int32_t laneI(uint16_t r, uint32_t l) const { return int32_t(reg(r)[l]); }
  // An indexed access's index in every lane, clamped to 0..n-1 (an inactive
  // lane's index may be anything, and is clamped like the rest), and the
  // word each lane reads of register `first` + index * `stride`.
  I clampedIndex(uint16_t r, uint16_t n) const { return Lane::IMIN(Lane::IMAX(getI(r), I(0)), I(int32_t(n) - 1)); }
  I laneWords(I index, uint32_t first, uint32_t stride) const {
    return Lane::IADD(Lane::IMUL(index, I(int32_t(stride * W))), Lane::IADD(I(int32_t(first * W)), laneIndex_));
  }
  uint32_t clampIndex(uint16_t r, uint32_t l, uint16_t n) const {
    return uint32_t(clampTo(laneI(r, l), 0, int32_t(n) - 1));
  }

  // One instruction; returns the offset of the next, or end_ to stop.
  [[gnu::always_inline]] inline uint32_t step(Op op, uint32_t pc, const uint16_t* o) {
    switch (op) {
#define LANEVM_SIMD1(name, n, mn, R, A, doc) \
  case Op::name: put(o[0], Lane::name(get<T_##A>(o[1]))); break;
#define LANEVM_SIMD2(name, n, mn, R, A, B, doc) \
  case Op::name: put(o[0], Lane::name(get<T_##A>(o[1]), get<T_##B>(o[2]))); break;
#define LANEVM_SIMD3(name, n, mn, R, A, B, C, doc) \
  case Op::name: put(o[0], Lane::name(get<T_##A>(o[1]), get<T_##B>(o[2]), get<T_##C>(o[3]))); break;
      LANEVM_UNARY_OPS(LANEVM_SIMD1)
      LANEVM_BINARY_OPS(LANEVM_SIMD2)
      LANEVM_TERNARY_OPS(LANEVM_SIMD3)
#undef LANEVM_SIMD1
#undef LANEVM_SIMD2
#undef LANEVM_SIMD3
      case Op::DP3: {
        const F a[3] = {getF(o[1]), getF(o[2]), getF(o[3])}, b[3] = {getF(o[4]), getF(o[5]), getF(o[6])};
        put(o[0], Lane::DP3(a, b));
        break;
      }
      case Op::DP4: {
        const F a[4] = {getF(o[1]), getF(o[2]), getF(o[3]), getF(o[4])};
        const F b[4] = {getF(o[5]), getF(o[6]), getF(o[7]), getF(o[8])};
        put(o[0], Lane::DP4(a, b));
        break;
      }
      case Op::NRM3: {
        const F a[3] = {getF(o[3]), getF(o[4]), getF(o[5])};
        F d[3];
        Lane::NRM3(a, d);  // all read before any write
        for (int c = 0; c < 3; ++c) put(o[c], d[c]);
        break;
      }
      case Op::LDX: {
        put(o[0], gatherWords(file_, laneWords(clampedIndex(o[2], o[3]), o[1], o[4])));
        break;
      }
      case Op::LDX4: {
        const I index = clampedIndex(o[5], o[6]);
        alignas(64) uint32_t columns[4][W];
        if (o[4] >= plan_->constantRegisters && o[4] < inputBase_) {
          // From a uniform array (a bone palette): each lane's element is four
          // consecutive words of the uniform table, so one 128-bit load per
          // lane and a 4x4 transpose instead of four gathers.
          alignas(64) int32_t at[W];
          auto row = [&](int32_t word) { return reinterpret_cast<const uint8_t*>(plan_->uniforms + word); };
          Lane::IADD(Lane::IMUL(index, I(int32_t(o[7]))), I(int32_t(o[4] - plan_->constantRegisters))).store(at);
          for (uint32_t l = 0; l < W; l += 4) {
            const uint8_t* const four[4] = {row(at[l]), row(at[l + 1]), row(at[l + 2]), row(at[l + 3])};
            rowsToLanes(four, &columns[0][l], W);
          }
        } else {
          const I words = laneWords(index, o[4], o[7]);
          for (int c = 0; c < 4; ++c) gatherWords(file_ + c * W, words).store(columns[c]);
        }
        for (int c = 0; c < 4; ++c) put(o[c], I::load(columns[c]));  // all read before any write
        break;
      }
      case Op::STX: {
        const uint32_t active = laneBits(exec_);
        for (uint32_t l = 0; l < W; ++l)
          if ((active >> l) & 1) reg(uint16_t(o[0] + clampIndex(o[1], l, o[3]) * o[4]))[l] = reg(o[2])[l];
        break;
      }
      case Op::TEX2D: case Op::TEX2DBIAS: case Op::TEX2DLOD: {
        const bool atOperand = kSamplesAtOperand[plan_->fragment][uint8_t(op)];
        putTexel(o, Sampler(texture(o[4])).sample2D(getF(o[5]), getF(o[6]), atOperand ? getF(o[7]) : F(0.0f)));
        break;
      }
      case Op::TEXCUBE: case Op::TEXCUBEBIAS: case Op::TEXCUBELOD: {
        const bool atOperand = kSamplesAtOperand[plan_->fragment][uint8_t(op)];
        const F r[3] = {getF(o[5]), getF(o[6]), getF(o[7])};
        putTexel(o, Sampler(texture(o[4])).sampleCube(r, atOperand ? getF(o[8]) : F(0.0f)));
        break;
      }
      case Op::TEX2DGRAD:
        putTexel(o, Sampler(texture(o[4])).sample2DGrad(getF(o[5]), getF(o[6]), getF(o[7]), getF(o[8]), getF(o[9]),
                                                         getF(o[10]), getF(o[11])));
        break;
      case Op::TEX2DLODOFFSET:
        putTexel(o, Sampler(texture(o[4])).sample2D(getF(o[5]), getF(o[6]), getF(o[9]), {getI(o[7]), getI(o[8])}));
        break;
      case Op::TEX2DGRADOFFSET:
        putTexel(o, Sampler(texture(o[4])).sample2DGrad(getF(o[5]), getF(o[6]), getF(o[7]), getF(o[8]), getF(o[9]),
                                                         getF(o[10]), getF(o[13]), {getI(o[11]), getI(o[12])}));
        break;
      case Op::TEXCUBEGRAD: {
        const F r[3] = {getF(o[5]), getF(o[6]), getF(o[7])};
        const F dx[3] = {getF(o[8]), getF(o[9]), getF(o[10])};
        const F dy[3] = {getF(o[11]), getF(o[12]), getF(o[13])};
        putTexel(o, Sampler(texture(o[4])).sampleCubeGrad(r, dx, dy, getF(o[14])));
        break;
      }
      case Op::DFDX: case Op::DFDY: {
        // A batch is whole quads (lanes 4k .. 4k + 3), the partner lane is
        // the quad's other pixel of the row (dFdx) or column (dFdy), and an
        // inactive lane is replaced by the lane asking, as in the scalar
        // reference. Lane by lane: derivatives are rare enough.
        const uint32_t partner = op == Op::DFDX ? 1 : 2, active = laneBits(exec_);
        alignas(64) float d[W];
        for (uint32_t l = 0; l < W; ++l) {
          auto at = [&](uint32_t lane) { return laneF(o[1], (active >> lane) & 1 ? lane : l); };
          d[l] = at(l | partner) - at(l & ~partner);
        }
        put(o[0], F::load(d));
        break;
      }
      case Op::TEXSIZE: case Op::TEXSIZE3: {
        const uint32_t n = op == Op::TEXSIZE3 ? 3 : 2;  // the destinations, then the slot and the level
        alignas(64) int32_t sizes[3][W];
        for (uint32_t l = 0; l < W; ++l) {
          const auto size = levelSize(texture(o[n]), laneI(o[n + 1], l));
          for (uint32_t c = 0; c < n; ++c) sizes[c][l] = size[c];
        }
        for (uint32_t c = 0; c < n; ++c) put(o[c], I::load(sizes[c]));
        break;
      }
      case Op::TEXFETCH:
        putTexel(o, Sampler(texture(o[4])).fetch(getI(o[5]), getI(o[6]), I(0), getI(o[7])));
        break;
      case Op::TEXFETCH3:
        putTexel(o, Sampler(texture(o[4])).fetch(getI(o[5]), getI(o[6]), getI(o[7]), getI(o[8])));
        break;
      case Op::TEX3DLOD:
        putTexel(o, Sampler(texture(o[4])).sample3D(getF(o[5]), getF(o[6]), getF(o[7]), getF(o[11]),
                                                     {getI(o[8]), getI(o[9]), getI(o[10])}));
        break;
      case Op::TEX3DGRAD: {
        const F dx[3] = {getF(o[8]), getF(o[9]), getF(o[10])};
        const F dy[3] = {getF(o[11]), getF(o[12]), getF(o[13])};
        putTexel(o, Sampler(texture(o[4])).sample3DGrad(getF(o[5]), getF(o[6]), getF(o[7]), dx, dy, getF(o[17]),
                                                         {getI(o[14]), getI(o[15]), getI(o[16])}));
        break;
      }
      case Op::TEX2DARRAYLOD:
        putTexel(o, Sampler(texture(o[4])).sample2DArray(getF(o[5]), getF(o[6]), getF(o[7]), getF(o[10]),
                                                          {getI(o[8]), getI(o[9])}));
        break;
      case Op::TEX2DSHADOWLOD:
        put(o[0], Sampler(texture(o[1])).shadow2D(getF(o[2]), getF(o[3]), getF(o[4]), getF(o[7]), {getI(o[5]), getI(o[6])}));
        break;
      case Op::TEX2DSHADOWGRAD:
        put(o[0], Sampler(texture(o[1])).shadow2DGrad(getF(o[2]), getF(o[3]), getF(o[4]), getF(o[5]), getF(o[6]), getF(o[7]),
                                                      getF(o[8]), getF(o[11]), {getI(o[9]), getI(o[10])}));
        break;
      case Op::TEXCUBESHADOWLOD: {
        const F r[3] = {getF(o[2]), getF(o[3]), getF(o[4])};
        put(o[0], Sampler(texture(o[1])).shadowCube(r, getF(o[5]), getF(o[6])));
        break;
      }
      case Op::TEXCUBESHADOWGRAD: {
        const F r[3] = {getF(o[2]), getF(o[3]), getF(o[4])};
        const F dx[3] = {getF(o[6]), getF(o[7]), getF(o[8])};
        const F dy[3] = {getF(o[9]), getF(o[10]), getF(o[11])};
        put(o[0], Sampler(texture(o[1])).shadowCubeGrad(r, getF(o[5]), dx, dy, getF(o[12])));
        break;
      }
      case Op::TEX2DARRAYSHADOWLOD:
        put(o[0], Sampler(texture(o[1])).shadow2DArray(getF(o[2]), getF(o[3]), getF(o[4]), getF(o[5]), getF(o[8]),
                                                       {getI(o[6]), getI(o[7])}));
        break;
      case Op::TEX2DARRAYSHADOWGRAD:
        put(o[0], Sampler(texture(o[1])).shadow2DArrayGrad(getF(o[2]), getF(o[3]), getF(o[4]), getF(o[5]), getF(o[6]),
                                                           getF(o[7]), getF(o[8]), getF(o[9]), getF(o[12]),
                                                           {getI(o[10]), getI(o[11])}));
        break;
      case Op::TEX2DARRAYGRAD:
        putTexel(o, Sampler(texture(o[4])).sample2DArrayGrad(getF(o[5]), getF(o[6]), getF(o[7]), getF(o[8]), getF(o[9]),
                                                              getF(o[10]), getF(o[11]), getF(o[14]), {getI(o[12]), getI(o[13])}));
        break;

      case Op::IF: {
        Frame& f = frames_[depth_++];
        f.saved = exec_;
        const I c = getI(o[0]);
        const I taken = exec_ & c;
        f.pending = exec_ & notBits(c);
        const uint32_t takenBits = laneBits(taken);
        if (takenBits == 0) {  // all off: straight to the else side
          setExec(f.pending);
          return target(o + 1);
        }
        if (takenBits != laneBits(exec_)) setExec(taken);  // all on: nothing to mask
        break;
      }
      case Op::ELSE: {
        Frame& f = frames_[depth_ - 1];
        setExec(live(f.pending));
        if (!any_) return target(o);
        break;
      }
      case Op::ENDIF: {
        Frame& f = frames_[--depth_];
        setExec(live(f.saved));
        break;
      }
      case Op::LOOP: {
        Frame& f = frames_[depth_];
        f.saved = exec_;
        f.pending = I(0);
        f.broken = I(0);
        f.outerLoop = loop_;
        loop_ = depth_++;
        break;
      }
      case Op::BREAK: case Op::BRKIF: case Op::BRKIFNOT: {
        Frame& loop = frames_[loop_];
        I leaving = exec_;
        if (op != Op::BREAK) leaving = op == Op::BRKIF ? exec_ & getI(o[0]) : exec_ & notBits(getI(o[0]));
        if (!laneBits(leaving)) break;
        loop.broken = loop.broken | leaving;
        setExec(exec_ & notBits(leaving));
        // Every lane of the loop gone at once: leave it now.
        if (!laneBits(loop.pending) && iterationEmpty()) {
          depth_ = loop_;
          loop_ = loop.outerLoop;
          setExec(live(loop.saved));
          return target(o + (op == Op::BREAK ? 0 : 1));
        }
        break;
      }
      case Op::CONTINUE: {
        Frame& loop = frames_[loop_];
        loop.pending = loop.pending | exec_;
        setExec(I(0));
        if (iterationEmpty()) {
          depth_ = loop_ + 1;
          return target(o);
        }
        break;
      }
      case Op::LOOPCONT: {
        Frame& loop = frames_[loop_];
        setExec((exec_ | loop.pending) & alive_);
        loop.pending = I(0);
        break;
      }
      case Op::ENDLOOP: {
        Frame& loop = frames_[loop_];
        if (any_) countIteration();
        if (!laneBits(alive_)) return end_;
        if (any_) return target(o);
        depth_ = loop_;
        loop_ = loop.outerLoop;
        setExec(live(loop.saved));
        break;
      }
      case Op::RET: case Op::KILL:
        if (op == Op::KILL) killedBits_ |= laneBits(exec_);
        alive_ = alive_ & notBits(exec_);
        setExec(I(0));
        if (!laneBits(alive_)) return end_;
        break;
    }
    return pc + kUnits[uint16_t(op)];
  }

  // The budget counted as the scalar reference counts it, each lane's own
  // loop iterations, so that a lane stops past it (and writes nothing)
  // exactly where it would there. The batch's iterations bound every
  // lane's, so the lanes are looked at only once the batch is past it.
  void countIteration() {
    laneIterations_ = Lane::ISUB(laneIterations_, exec_);  // an active lane is all ones: -1
    if (++iterations_ <= batch_->maxLoopIterations) return;
    const I over = exec_ & Lane::ILT(I(int32_t(std::min<uint64_t>(batch_->maxLoopIterations, INT32_MAX))), laneIterations_);
    if (!laneBits(over)) return;
    overBits_ |= laneBits(over);
    alive_ = alive_ & notBits(over);
    setExec(exec_ & notBits(over));
  }

  void execute() {
    const uint16_t* code = plan_->code;
    uint32_t pc = 0;
    if (!LANEVM_LABELS_AS_VALUES || !plan_->threaded) {
      while (code[pc] != kOpCount) pc = step(static_cast<Op>(code[pc]), pc, code + pc + 1);
      return;
    }
#if LANEVM_LABELS_AS_VALUES
#define LANEVM_LABEL(name, ...) &&op_##name,
    static const void* const kLabels[] = {LANEVM_UNARY_OPS(LANEVM_LABEL) LANEVM_BINARY_OPS(LANEVM_LABEL)
                                              LANEVM_TERNARY_OPS(LANEVM_LABEL) LANEVM_SPECIAL_OPS(LANEVM_LABEL) &&done};
#undef LANEVM_LABEL
    goto *kLabels[code[pc]];
#define LANEVM_HANDLER(name, ...)                     \
  op_##name : pc = step(Op::name, pc, code + pc + 1); \
  goto *kLabels[code[pc]];
    LANEVM_UNARY_OPS(LANEVM_HANDLER)
    LANEVM_BINARY_OPS(LANEVM_HANDLER)
    LANEVM_TERNARY_OPS(LANEVM_HANDLER)
    LANEVM_SPECIAL_OPS(LANEVM_HANDLER)
#undef LANEVM_HANDLER
  done:
    return;
#endif
  }

  // One instruction at a time through step(), each reported after it ran.
  void executeObserved(const SimdObserver& observer) {
    const uint16_t* code = plan_->code;
    for (uint32_t pc = 0; code[pc] != kOpCount;) {
      const uint32_t before = laneBits(exec_), overBefore = overBits_;
      const uint32_t next = step(static_cast<Op>(code[pc]), pc, code + pc + 1);
      observer.step(observer.context, {pc, next, before, laneBits(exec_), overBits_ & ~overBefore, file_});
      pc = next;
    }
  }

  // The table's value types: floats, and 32-bit words for the rest.
  using T_F = F;
  using T_I = I;
  using T_U = I;
  using T_B = I;
  using T_W = I;

  const SimdPlan* plan_ = nullptr;
  const SimdBatch* batch_ = nullptr;
  uint64_t loaded_ = 0;  // the plan whose registers the file holds
  uint32_t total_ = 0, capacity_ = 0, inputBase_ = 0, outputBase_ = 0, end_ = 0;
  uint32_t* file_ = nullptr;
  I exec_{}, alive_{};
  I laneIndex_{};  // 0, 1, … W - 1
  bool full_ = true, any_ = true;
  uint32_t batchBits_ = 0, killedBits_ = 0;
  Frame frames_[kMaxNesting + 1];
  int depth_ = 0, loop_ = -1;
  uint64_t iterations_ = 0;  // the batch's loop iterations
  I laneIterations_{};       // each lane's
  uint32_t overBits_ = 0;    // the lanes past the budget
};

}  // namespace lanevm::vm::simd

// A backend's entry points, for its own file: LANEVM_SIMD_BACKEND(kAvx2, avx2::F8).
#define LANEVM_SIMD_BACKEND(name, lanes)                                                   \
  namespace lanevm::vm::simd {                                                          \
  namespace {                                                                           \
  using Machine = SimdInterpreter<lanes>;                                               \
  }                                                                                     \
  const SimdBackend name = {                                                            \
      [] { return static_cast<void*>(new Machine()); },                                 \
      [](void* m) { delete static_cast<Machine*>(m); },                                 \
      [](void* m, const SimdPlan& plan, const SimdBatch& batch) { return static_cast<Machine*>(m)->run(plan, batch); }, \
      [](void* m, const SimdPlan& plan, const SimdBatch& batch, const SimdObserver& observer) {                          \
        return static_cast<Machine*>(m)->run<true>(plan, batch, &observer);                                            \
      }};                                                                                                              \
  }
