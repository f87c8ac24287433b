// The scalar reference interpreter: one invocation at a time, a switch over
// the opcode table, written to be obviously right rather than fast.
#include <algorithm>
#include <bit>
#include <cstring>
#include <vector>

#include "vm/Interpreter.h"
#include "vm/LaneOps.h"
#include "vm/TextureSampling.h"

namespace lanevm::vm {

namespace {

// The table's value types on one lane: floats, and 32-bit words for the rest.
using T_F = float;
using T_I = int32_t;
using T_U = int32_t;
using T_B = int32_t;
using T_W = int32_t;
using Lane = Ops<float>;
using Sampler = math::TextureSampler<float>;

uint32_t target(const uint16_t* o) { return uint32_t(o[0]) | uint32_t(o[1]) << 16; }

const TextureView* texture(const DrawResources& resources, uint16_t slot) {
  return slot < resources.textureCount ? resources.textures[slot] : nullptr;
}

// The plane path's inputs for invocation i: lane i % 4 of quad i / 4, by
// the formula of vm/Streams.h (the SIMD backends compute the same bits).
void fillPlaneInputs(const QuadInputs& q, size_t i, uint32_t* inputs) {
  const Quad quad = quadAt(q, i / 4);
  const uint32_t lane = uint32_t(i % 4);
  const QuadPrimitive p = primitiveAt(q, quad.primitive);
  const float px = float(quad.x + int32_t(lane & 1)) + 0.5f, py = float(quad.y + int32_t(lane >> 1)) + 0.5f;
  const float x = px - p.originX, y = py - p.originY;
  const auto at = [&](const Plane& plane) { return (plane.a0 + plane.dx * x) + plane.dy * y; };
  const float w = at(p.invW), clipW = 1.0f / w;
  for (size_t k = 0; k < q.inputCount; ++k) {
    const PlaneInput& in = q.inputs[k];
    uint32_t* to = inputs + in.firstRegister;
    switch (in.kind) {
      case PlaneInput::Kind::Smooth:
        for (uint32_t c = 0; c < in.components; ++c) to[c] = std::bit_cast<uint32_t>(at(planeOf(p, in.plane + c)) * clipW);
        break;
      case PlaneInput::Kind::Flat:
        for (uint32_t c = 0; c < in.components; ++c) to[c] = std::bit_cast<uint32_t>(planeOf(p, in.plane + c).a0);
        break;
      case PlaneInput::Kind::FragCoord: {
        const float v[4] = {px, py, at(p.z), w};
        for (uint32_t c = 0; c < in.components; ++c) to[c] = std::bit_cast<uint32_t>(v[c]);
        break;
      }
      case PlaneInput::Kind::FrontFacing: to[0] = p.frontFacing ? kTrue : 0; break;
      case PlaneInput::Kind::PointCoord: {
        const bool point = p.pointSize > 0.0f;
        const float v[2] = {point ? 0.5f + (px - p.pointX) / p.pointSize : 0.0f,
                            point ? 0.5f - (py - p.pointY) / p.pointSize : 0.0f};
        for (uint32_t c = 0; c < in.components; ++c) to[c] = std::bit_cast<uint32_t>(v[c]);
        break;
      }
    }
  }
}

// An Rgba8 output's word (vm/Streams.h), through the VM's own operations.
uint32_t packRgba8(const uint32_t* components, uint32_t count) {
  constexpr float kMissing[4] = {0, 0, 0, 1};
  uint32_t word = 0;
  for (uint32_t c = 0; c < 4; ++c) {
    const float v = c < count ? std::bit_cast<float>(components[c]) : kMissing[c];
    const float unit = Lane::FMIN(Lane::FMAX(v, 0.0f), 1.0f);
    word |= uint32_t(Lane::F2I(Lane::FLOOR(Lane::FADD(Lane::FMUL(unit, 255.0f), 0.5f)))) << (8 * c);
  }
  return word;
}

}  // namespace

void ScalarMachine::putTexel(const uint16_t* d, const float* rgba) {
  for (int c = 0; c < 4; ++c) put<float>(d[c], rgba[c]);
}

uint32_t ScalarMachine::arrayIndex(uint16_t indexReg, uint16_t count) const {
  return uint32_t(std::clamp<int32_t>(get<int32_t>(indexReg), 0, int32_t(count) - 1));
}

void ScalarMachine::execute(const std::vector<uint16_t>& program, const DrawResources& resources, LaneRun& lane) {
  const uint16_t* code = program.data();
  const uint32_t size = uint32_t(program.size());
  const bool fragment = program_->stage == Stage::Fragment;
  uint32_t& pc = lane.pc;
  lane.stop = Stop::Done;
  while (pc < size) {
    const Op op = static_cast<Op>(code[pc]);
    const uint16_t* o = code + pc + 1;
    uint32_t next = pc + instructionUnits(op);
    switch (op) {
#define LANEVM_RUN1(name, n, mn, R, A, doc) \
case Op::name: put<T_##R>(o[0], Lane::name(get<T_##A>(o[1]))); break;
#define LANEVM_RUN2(name, n, mn, R, A, B, doc) \
case Op::name: put<T_##R>(o[0], Lane::name(get<T_##A>(o[1]), get<T_##B>(o[2]))); break;
#define LANEVM_RUN3(name, n, mn, R, A, B, C, doc) \
case Op::name: put<T_##R>(o[0], Lane::name(get<T_##A>(o[1]), get<T_##B>(o[2]), get<T_##C>(o[3]))); break;
      LANEVM_UNARY_OPS(LANEVM_RUN1)
      LANEVM_BINARY_OPS(LANEVM_RUN2)
      LANEVM_TERNARY_OPS(LANEVM_RUN3)
#undef LANEVM_RUN1
#undef LANEVM_RUN2
#undef LANEVM_RUN3
      case Op::DP3: {
        const float a[3] = {get<float>(o[1]), get<float>(o[2]), get<float>(o[3])};
        const float b[3] = {get<float>(o[4]), get<float>(o[5]), get<float>(o[6])};
        put<float>(o[0], Lane::DP3(a, b));
        break;
      }
      case Op::NRM3: {
        const float a[3] = {get<float>(o[3]), get<float>(o[4]), get<float>(o[5])};
        float d[3];
        Lane::NRM3(a, d);  // all read before any write
        for (int c = 0; c < 3; ++c) put<float>(o[c], d[c]);
        break;
      }
      case Op::DP4: {
        const float a[4] = {get<float>(o[1]), get<float>(o[2]), get<float>(o[3]), get<float>(o[4])};
        const float b[4] = {get<float>(o[5]), get<float>(o[6]), get<float>(o[7]), get<float>(o[8])};
        put<float>(o[0], Lane::DP4(a, b));
        break;
      }
      case Op::LDX: regs_[o[0]] = regs_[o[1] + arrayIndex(o[2], o[3]) * o[4]]; break;
      case Op::LDX4: {
        const uint32_t at = o[4] + arrayIndex(o[5], o[6]) * o[7];
        const uint32_t v[4] = {regs_[at], regs_[at + 1], regs_[at + 2], regs_[at + 3]};  // all read before any write
        for (int c = 0; c < 4; ++c) regs_[o[c]] = v[c];
        break;
      }
      case Op::STX: regs_[o[0] + arrayIndex(o[1], o[3]) * o[4]] = regs_[o[2]]; break;
      case Op::TEX2D: case Op::TEX2DBIAS: case Op::TEX2DLOD:
        putTexel(o, Sampler(texture(resources, o[4])).sample2D(get<float>(o[5]), get<float>(o[6]),
                                                                samplesAtOperand(op, fragment) ? get<float>(o[7]) : 0.0f).c);
        break;
      case Op::TEXCUBE: case Op::TEXCUBEBIAS: case Op::TEXCUBELOD: {
        const float r[3] = {get<float>(o[5]), get<float>(o[6]), get<float>(o[7])};
        putTexel(o, Sampler(texture(resources, o[4])).sampleCube(r, samplesAtOperand(op, fragment) ? get<float>(o[8]) : 0.0f).c);
        break;
      }
      case Op::TEX2DGRAD:
        putTexel(o, Sampler(texture(resources, o[4])).sample2DGrad(get<float>(o[5]), get<float>(o[6]), get<float>(o[7]),
                                                                    get<float>(o[8]), get<float>(o[9]), get<float>(o[10]),
                                                                    get<float>(o[11])).c);
        break;
      case Op::TEX2DLODOFFSET:
        putTexel(o, Sampler(texture(resources, o[4])).sample2D(get<float>(o[5]), get<float>(o[6]), get<float>(o[9]),
                                                                {get<int32_t>(o[7]), get<int32_t>(o[8])}).c);
        break;
      case Op::TEX2DGRADOFFSET:
        putTexel(o, Sampler(texture(resources, o[4])).sample2DGrad(get<float>(o[5]), get<float>(o[6]), get<float>(o[7]),
                                                                    get<float>(o[8]), get<float>(o[9]), get<float>(o[10]),
                                                                    get<float>(o[13]), {get<int32_t>(o[11]), get<int32_t>(o[12])}).c);
        break;
      case Op::TEXCUBEGRAD: {
        const float r[3] = {get<float>(o[5]), get<float>(o[6]), get<float>(o[7])};
        const float dx[3] = {get<float>(o[8]), get<float>(o[9]), get<float>(o[10])};
        const float dy[3] = {get<float>(o[11]), get<float>(o[12]), get<float>(o[13])};
        putTexel(o, Sampler(texture(resources, o[4])).sampleCubeGrad(r, dx, dy, get<float>(o[14])).c);
        break;
      }
      case Op::DFDX: case Op::DFDY: lane.stop = Stop::AtQuadRow; return;
      case Op::TEXSIZE: case Op::TEXSIZE3: {
        const uint32_t n = op == Op::TEXSIZE3 ? 3 : 2;  // the destinations, then the slot and the level
        const auto size = levelSize(texture(resources, o[n]), get<int32_t>(o[n + 1]));
        for (uint32_t c = 0; c < n; ++c) put<int32_t>(o[c], size[c]);
        break;
      }
      case Op::TEXFETCH:
        putTexel(o, Sampler(texture(resources, o[4])).fetch(get<int32_t>(o[5]), get<int32_t>(o[6]), 0, get<int32_t>(o[7])).c);
        break;
      case Op::TEXFETCH3:
        putTexel(o, Sampler(texture(resources, o[4])).fetch(get<int32_t>(o[5]), get<int32_t>(o[6]), get<int32_t>(o[7]),
                                                             get<int32_t>(o[8])).c);
        break;
      case Op::TEX3DLOD:
        putTexel(o, Sampler(texture(resources, o[4])).sample3D(get<float>(o[5]), get<float>(o[6]), get<float>(o[7]),
                                                                get<float>(o[11]),
                                                                {get<int32_t>(o[8]), get<int32_t>(o[9]), get<int32_t>(o[10])}).c);
        break;
      case Op::TEX3DGRAD: {
        const float dx[3] = {get<float>(o[8]), get<float>(o[9]), get<float>(o[10])};
        const float dy[3] = {get<float>(o[11]), get<float>(o[12]), get<float>(o[13])};
        putTexel(o, Sampler(texture(resources, o[4])).sample3DGrad(get<float>(o[5]), get<float>(o[6]), get<float>(o[7]), dx, dy,
                                                                    get<float>(o[17]),
                                                                    {get<int32_t>(o[14]), get<int32_t>(o[15]), get<int32_t>(o[16])}).c);
        break;
      }
      case Op::TEX2DARRAYLOD:
        putTexel(o, Sampler(texture(resources, o[4])).sample2DArray(get<float>(o[5]), get<float>(o[6]), get<float>(o[7]),
                                                                     get<float>(o[10]), {get<int32_t>(o[8]), get<int32_t>(o[9])}).c);
        break;
      case Op::TEX2DSHADOWLOD:
        put<float>(o[0], Sampler(texture(resources, o[1])).shadow2D(get<float>(o[2]), get<float>(o[3]), get<float>(o[4]),
                                                                    get<float>(o[7]), {get<int32_t>(o[5]), get<int32_t>(o[6])}));
        break;
      case Op::TEX2DSHADOWGRAD:
        put<float>(o[0], Sampler(texture(resources, o[1])).shadow2DGrad(get<float>(o[2]), get<float>(o[3]), get<float>(o[4]),
                                                                        get<float>(o[5]), get<float>(o[6]), get<float>(o[7]),
                                                                        get<float>(o[8]), get<float>(o[11]),
                                                                        {get<int32_t>(o[9]), get<int32_t>(o[10])}));
        break;
      case Op::TEXCUBESHADOWLOD: {
        const float r[3] = {get<float>(o[2]), get<float>(o[3]), get<float>(o[4])};
        put<float>(o[0], Sampler(texture(resources, o[1])).shadowCube(r, get<float>(o[5]), get<float>(o[6])));
        break;
      }
      case Op::TEXCUBESHADOWGRAD: {
        const float r[3] = {get<float>(o[2]), get<float>(o[3]), get<float>(o[4])};
        const float dx[3] = {get<float>(o[6]), get<float>(o[7]), get<float>(o[8])};
        const float dy[3] = {get<float>(o[9]), get<float>(o[10]), get<float>(o[11])};
        put<float>(o[0], Sampler(texture(resources, o[1])).shadowCubeGrad(r, get<float>(o[5]), dx, dy, get<float>(o[12])));
        break;
      }
      case Op::TEX2DARRAYSHADOWLOD:
        put<float>(o[0], Sampler(texture(resources, o[1])).shadow2DArray(get<float>(o[2]), get<float>(o[3]), get<float>(o[4]),
                                                                         get<float>(o[5]), get<float>(o[8]),
                                                                         {get<int32_t>(o[6]), get<int32_t>(o[7])}));
        break;
      case Op::TEX2DARRAYSHADOWGRAD:
        put<float>(o[0], Sampler(texture(resources, o[1])).shadow2DArrayGrad(
                             get<float>(o[2]), get<float>(o[3]), get<float>(o[4]), get<float>(o[5]), get<float>(o[6]),
                             get<float>(o[7]), get<float>(o[8]), get<float>(o[9]), get<float>(o[12]),
                             {get<int32_t>(o[10]), get<int32_t>(o[11])}));
        break;
      case Op::TEX2DARRAYGRAD:
        putTexel(o, Sampler(texture(resources, o[4])).sample2DArrayGrad(get<float>(o[5]), get<float>(o[6]), get<float>(o[7]),
                                                                         get<float>(o[8]), get<float>(o[9]), get<float>(o[10]),
                                                                         get<float>(o[11]), get<float>(o[14]),
                                                                         {get<int32_t>(o[12]), get<int32_t>(o[13])}).c);
        break;
      case Op::IF: if (!regs_[o[0]]) next = target(o + 1); break;
      case Op::ELSE: next = target(o); break;
      case Op::BREAK: next = target(o); break;
      case Op::BRKIF: if (regs_[o[0]]) next = target(o + 1); break;
      case Op::BRKIFNOT: if (!regs_[o[0]]) next = target(o + 1); break;
      case Op::CONTINUE: next = target(o); break;
      case Op::ENDLOOP:
        if (++lane.iterations > resources.limits.maxLoopIterations) {
          lane.stop = Stop::OverBudget;
          return;
        }
        next = target(o);
        break;
      case Op::ENDIF: case Op::LOOP: case Op::LOOPCONT: break;
      case Op::RET: return;
      case Op::KILL: lane.stop = Stop::Killed; return;
    }
    pc = next;
  }
}

// dFdx: the right pixel of the lane's row (lane | 1) minus the left (lane &
// ~1); dFdy: the upper of its column (lane | 2) minus the lower. A lane not
// in `active` is replaced by the lane asking, as the SIMD backends do.
void ScalarMachine::runQuadRow(uint32_t pc, uint32_t active) {
  const uint16_t* o = program_->code.data() + pc + 1;
  const uint32_t partner = static_cast<Op>(program_->code[pc]) == Op::DFDX ? 1 : 2;
  float result[4] = {};
  for (uint32_t l = 0; l < 4; ++l) {
    if (!((active >> l) & 1)) continue;
    auto at = [&](uint32_t lane) {
      return std::bit_cast<float>(files_[(active >> lane) & 1 ? lane : l][o[1]]);
    };
    result[l] = at(l | partner) - at(l & ~partner);
  }
  for (uint32_t l = 0; l < 4; ++l)
    if ((active >> l) & 1) files_[l][o[0]] = std::bit_cast<uint32_t>(result[l]);
}

std::vector<uint32_t> uniformsAfterPreshader(const VerifiedCode& verified, const uint32_t* uniforms) {
  const StageCode& p = verified.program();
  std::vector<uint32_t> region(p.layout.uniforms, 0u);
  std::copy_n(uniforms, p.layout.uniforms - p.derivedUniforms, region.begin());
  ScalarMachine machine;
  machine.load(p, region.data());
  ScalarMachine::LaneRun lane;
  machine.execute(p.preshader, DrawResources{}, lane);
  return std::vector<uint32_t>(machine.regs_ + p.layout.uniformBase(), machine.regs_ + p.layout.inputBase());
}

void ScalarMachine::load(const StageCode& program, const uint32_t* uniforms) {
  program_ = &program;
  quads_ = false;
  for (uint32_t pc = 0; pc < program.code.size(); pc += instructionUnits(static_cast<Op>(program.code[pc])))
    quads_ = quads_ || has(static_cast<Op>(program.code[pc]), kQuad);
  const RegisterLayout& l = program.layout;
  files_[0].assign(l.total(), 0u);
  std::copy(program.constants.begin(), program.constants.end(), files_[0].begin());
  std::copy_n(uniforms, l.uniforms, files_[0].begin() + l.uniformBase());
  for (uint32_t lane = 1; lane < 4; ++lane) files_[lane] = quads_ ? files_[0] : std::vector<uint32_t>{};
  regs_ = files_[0].data();
}

Invocations rows(const StageCode& p, const uint32_t* inputs, uint32_t* outputs, uint8_t* killed, size_t count,
                 RowStreams& storage) {
  storage.input = {inputs, size_t(p.layout.inputs) * 4, nullptr, 0, p.layout.inputs};
  storage.output = {outputs, size_t(p.layout.outputs) * 4, nullptr, 0, p.layout.outputs};
  // No stream for an empty region, whose rows may be null.
  return {count, &storage.input, p.layout.inputs ? 1u : 0u, &storage.output, p.layout.outputs ? 1u : 0u, killed};
}

ExecResult ScalarMachine::run(const DrawResources& resources, const Invocations& calls) {
  const RegisterLayout& l = program_->layout;
  const size_t group = quads_ ? 4 : 1;
  ExecResult result;
  for (size_t first = 0; first < calls.count; first += group) {
    const uint32_t n = uint32_t(std::min(group, calls.count - first));
    LaneRun lanes[4];
    for (uint32_t lane = 0; lane < n; ++lane) {
      const size_t i = first + lane;
      regs_ = files_[lane].data();
      std::fill(regs_ + l.inputBase(), regs_ + l.total(), 0u);
      for (size_t k = 0; k < calls.inputCount; ++k) {
        const InputStream& s = calls.inputs[k];
        const auto* from = static_cast<const uint8_t*>(s.base) + (s.ids ? s.ids[i] : i) * s.stride;
        std::memcpy(&regs_[l.inputBase() + s.firstRegister], from, size_t(s.components) * 4);
      }
      if (calls.quads) fillPlaneInputs(*calls.quads, i, regs_ + l.inputBase());
      execute(program_->code, resources, lanes[lane]);
    }
    // The lanes waiting at the lowest offset run its kQuad row, then go on.
    for (;;) {
      uint32_t pc = UINT32_MAX, active = 0;
      for (uint32_t lane = 0; lane < n; ++lane)
        if (lanes[lane].stop == Stop::AtQuadRow) pc = std::min(pc, lanes[lane].pc);
      if (pc == UINT32_MAX) break;
      for (uint32_t lane = 0; lane < n; ++lane)
        if (lanes[lane].stop == Stop::AtQuadRow && lanes[lane].pc == pc) active |= 1u << lane;
      runQuadRow(pc, active);
      for (uint32_t lane = 0; lane < n; ++lane)
        if ((active >> lane) & 1) {
          regs_ = files_[lane].data();
          lanes[lane].pc += instructionUnits(static_cast<Op>(program_->code[pc]));
          execute(program_->code, resources, lanes[lane]);
        }
    }
    for (uint32_t lane = 0; lane < n; ++lane) {
      const size_t i = first + lane;
      regs_ = files_[lane].data();
      const bool killed = lanes[lane].stop == Stop::Killed;
      // An invocation past the loop budget stopped there and writes nothing.
      const bool over = lanes[lane].stop == Stop::OverBudget;
      if (over && result.ok)
        result = {false, i, "invocation " + std::to_string(i) + " ran more than " +
                                std::to_string(resources.limits.maxLoopIterations) + " loop iterations (the execution budget)"};
      if (calls.killed) calls.killed[i] = killed;
      // The plane path writes a covered lane that did not discard, only.
      if (calls.quads) {
        const uint32_t bit = 1u << (i % 4);
        uint8_t* coverage = calls.quads->coverage;
        const uint32_t covered = quadAt(*calls.quads, i / 4).coverage;
        if (coverage && i % 4 == 0) coverage[i / 4] = uint8_t(covered & 15);
        if (coverage && (killed || over)) coverage[i / 4] &= uint8_t(~bit);
        if (killed || !(covered & bit)) continue;
      }
      if (over) continue;
      for (size_t o = 0; o < calls.outputCount; ++o) {
        const OutputStream& s = calls.outputs[o];
        auto* to = static_cast<uint8_t*>(s.base) + (s.ids ? s.ids[i] : i) * s.stride;
        const uint32_t* from = &regs_[l.outputBase() + s.firstRegister];
        if (s.format == OutputFormat::Rgba8) {
          const uint32_t word = packRgba8(from, s.components);
          std::memcpy(to, &word, 4);
          continue;
        }
        for (uint32_t c = 0; c < s.components; ++c) std::memcpy(to + c * s.componentStride, &from[c], 4);
      }
    }
  }
  return result;
}

ExecResult runScalar(const VerifiedCode& verified, const DrawState& draw, const uint32_t* inputs,
                     uint32_t* outputs, uint8_t* killed, size_t count) {
  ScalarMachine machine;
  machine.load(verified.program(), uniformsAfterPreshader(verified, draw.uniforms).data());
  RowStreams streams;
  return machine.run(draw, rows(verified.program(), inputs, outputs, killed, count, streams));
}

}  // namespace lanevm::vm
