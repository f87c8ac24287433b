#include "vm/Serialization.h"

#include <cstring>

namespace lanevm::vm {

uint32_t crc32(const uint8_t* data, size_t size) {
  uint32_t crc = 0xffffffffu;
  for (size_t i = 0; i < size; ++i) {
    crc ^= data[i];
    for (int b = 0; b < 8; ++b) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

namespace {

class Writer {
 public:
  std::vector<uint8_t> bytes;
  void u8(uint8_t v) { bytes.push_back(v); }
  void u16(uint16_t v) {
    u8(uint8_t(v));
    u8(uint8_t(v >> 8));
  }
  void u32(uint32_t v) {
    u16(uint16_t(v));
    u16(uint16_t(v >> 16));
  }
  void str(const std::string& s) {
    u32(uint32_t(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  template <class T, class F> void list(const std::vector<T>& items, F each) {
    u32(uint32_t(items.size()));
    for (const auto& item : items) each(item);
  }
  void type(const BasicType& t) {
    u8(uint8_t(t.kind));
    u8(t.rows);
    u8(t.columns);
    u8(uint8_t(t.sampler));
    u8(uint8_t(t.sampled));
  }
  void variable(const Variable& v) {
    str(v.name);
    type(v.type);
    u8(uint8_t(v.precision));
    u32(v.arraySize);
    u8(v.staticallyUsed);
    u8(uint8_t(v.interpolation));
    u8(v.rowMajor);
    u32(uint32_t(v.location));
  }
  void binding(const Binding& b) {
    str(b.name);
    type(b.type);
    u32(b.arraySize);
    u16(b.first);
    u16(b.stride);
  }
};

class Reader {
 public:
  Reader(const uint8_t* p, size_t n, uint16_t version = kLvmVersion) : p_(p), n_(n), version_(version) {}
  bool ok() const { return ok_; }
  const std::string& why() const { return why_; }

  uint8_t u8() { return need(1) ? p_[at_++] : 0; }
  uint16_t u16() { uint16_t lo = u8(); return uint16_t(lo | u8() << 8); }
  uint32_t u32() { uint32_t lo = u16(); return lo | uint32_t(u16()) << 16; }
  std::string str() {
    const uint32_t size = u32();
    if (!need(size)) return {};
    std::string s(reinterpret_cast<const char*>(p_ + at_), size);
    at_ += size;
    return s;
  }
  // `minBytes`: the least an item can take, to refuse counts the file cannot hold.
  template <class T, class F> void list(std::vector<T>& items, size_t minBytes, F each) {
    const uint32_t count = u32();
    if (!ok_ || uint64_t(count) * minBytes > n_ - at_) return fail("a list count runs past the end of the file");
    items.resize(count);
    for (auto& item : items) each(item);
  }
  template <class E> E enumOf(uint8_t max, const char* what) {
    const uint8_t v = u8();
    if (v > max) fail(std::string("invalid ") + what);
    return static_cast<E>(v);
  }
  BasicType type() {
    BasicType t;
    t.kind = enumOf<ScalarKind>(uint8_t(ScalarKind::Sampler), "scalar kind");
    t.rows = u8();
    t.columns = u8();
    t.sampler = enumOf<SamplerDim>(uint8_t(SamplerDim::Tex2DArrayShadow), "sampler dimension");
    t.sampled = version_ >= 6 ? enumOf<ScalarKind>(uint8_t(ScalarKind::Sampler), "sampled kind") : ScalarKind::Float;
    return t;
  }
  void variable(Variable& v) {
    v.name = str();
    v.type = type();
    v.precision = enumOf<Precision>(uint8_t(Precision::High), "precision");
    v.arraySize = u32();
    v.staticallyUsed = u8() != 0;
    v.interpolation = enumOf<Interpolation>(uint8_t(Interpolation::Flat), "interpolation");
    v.rowMajor = u8() != 0;
    v.location = version_ >= 5 ? int32_t(u32()) : -1;
  }
  void binding(Binding& b) {
    b.name = str();
    b.type = type();
    b.arraySize = u32();
    b.first = u16();
    b.stride = u16();
  }
  bool atEnd() const { return at_ == n_; }
  uint16_t version() const { return version_; }
  void fail(const std::string& why) {
    if (ok_) why_ = why;
    ok_ = false;
  }

 private:
  bool need(size_t size) {
    if (ok_ && size <= n_ - at_) return true;
    fail("the file ends in the middle of the program");
    return false;
  }
  const uint8_t* p_;
  size_t n_;
  size_t at_ = 0;
  uint16_t version_;
  bool ok_ = true;
  std::string why_;
};

constexpr size_t kHeaderBytes = 16;
constexpr char kMagic[4] = {'L', 'V', 'M', '1'};

void writeReflection(Writer& w, const Reflection& r) {
  w.u8(uint8_t(r.stage));
  w.u32(uint32_t(r.glslVersion));
  w.u8(r.es);
  for (const auto* list : {&r.attributes, &r.uniforms, &r.samplers, &r.varyingsIn, &r.varyingsOut})
    w.list(*list, [&](const Variable& v) { w.variable(v); });
  w.list(r.blocks, [&](const BlockLayout& b) {
    w.str(b.name);
    w.u8(uint8_t(b.packing));
    w.u8(b.rowMajor);
  });
  w.u32(r.builtins);
}

void readReflection(Reader& in, Reflection& r) {
  r.stage = in.enumOf<Stage>(uint8_t(Stage::Fragment), "stage");
  r.glslVersion = int(in.u32());
  r.es = in.u8() != 0;
  for (auto* list : {&r.attributes, &r.uniforms, &r.samplers, &r.varyingsIn, &r.varyingsOut})
    in.list(*list, 15, [&](Variable& v) { in.variable(v); });
  in.list(r.blocks, 6, [&](BlockLayout& b) {
    b.name = in.str();
    b.packing = in.enumOf<BlockPacking>(uint8_t(BlockPacking::Std140), "block layout");
    b.rowMajor = in.u8() != 0;
  });
  r.builtins = in.u32();
}

}  // namespace

std::vector<uint8_t> writeProgram(const StageCode& p) {
  Writer w;
  w.u8(uint8_t(p.stage));
  const RegisterLayout& l = p.layout;
  w.u16(l.constants);
  w.u16(l.uniforms);
  w.u16(l.inputs);
  w.u16(l.outputs);
  w.u16(l.temporaries);
  w.list(p.constants, [&](uint32_t c) { w.u32(c); });
  w.list(p.code, [&](uint16_t c) { w.u16(c); });
  w.list(p.preshader, [&](uint16_t c) { w.u16(c); });
  w.u16(p.derivedUniforms);
  for (const auto* list : {&p.uniforms, &p.inputs, &p.outputs}) w.list(*list, [&](const Binding& b) { w.binding(b); });
  w.list(p.samplers, [&](const SamplerBinding& s) {
    w.str(s.name);
    w.u8(uint8_t(s.dim));
    w.u8(uint8_t(s.sampled));
  });
  w.list(p.uniformBlocks, [&](const UniformBlock& b) {
    w.str(b.name);
    w.u32(b.size);
  });
  w.list(p.blockMembers, [&](const BlockMember& m) {
    w.u32(m.block);
    w.u32(m.uniform);
    w.u32(m.offset);
    w.u32(m.arrayStride);
    w.u32(m.matrixStride);
    w.u8(m.rowMajor);
  });
  for (const auto* lines : {&p.lines, &p.preshaderLines})
    w.list(*lines, [&](const LineEntry& e) {
      w.u32(e.offset);
      w.u32(e.line);
    });
  writeReflection(w, p.reflection);
  w.str(p.sourceName);
  w.str(p.source);

  Writer file;
  for (char c : kMagic) file.u8(uint8_t(c));
  file.u16(kLvmVersion);
  file.u16(0);
  file.u32(uint32_t(w.bytes.size()));
  file.u32(crc32(w.bytes.data(), w.bytes.size()));
  file.bytes.insert(file.bytes.end(), w.bytes.begin(), w.bytes.end());
  return file.bytes;
}

bool readProgram(const std::vector<uint8_t>& bytes, StageCode& p, std::string& error) {
  if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, 4) != 0) {
    error = "not a lanevm program (.lvm): bad magic";
    return false;
  }
  Reader header(bytes.data() + 4, kHeaderBytes - 4);
  const uint16_t version = header.u16(), reserved = header.u16();
  const uint32_t size = header.u32(), checksum = header.u32();
  if (version < kOldestLvmVersion || version > kLvmVersion) {
    error = "unsupported .lvm format version " + std::to_string(version) + " (this build reads " +
            std::to_string(kOldestLvmVersion) + " to " + std::to_string(kLvmVersion) + ")";
    return false;
  }
  if (reserved != 0) {
    error = "the header's reserved bytes 6-7 are not 0";
    return false;
  }
  if (size != bytes.size() - kHeaderBytes) {
    error = "the file is " + std::to_string(bytes.size()) + " bytes but its header says " +
            std::to_string(size + kHeaderBytes) + " (truncated or padded)";
    return false;
  }
  const uint8_t* payload = bytes.data() + kHeaderBytes;
  if (crc32(payload, size) != checksum) {
    error = "checksum mismatch: the file is corrupt";
    return false;
  }
  Reader in(payload, size, version);
  p = StageCode{};
  p.stage = in.enumOf<Stage>(uint8_t(Stage::Fragment), "stage");
  RegisterLayout& l = p.layout;
  l.constants = in.u16();
  l.uniforms = in.u16();
  l.inputs = in.u16();
  l.outputs = in.u16();
  l.temporaries = in.u16();
  in.list(p.constants, 4, [&](uint32_t& c) { c = in.u32(); });
  in.list(p.code, 2, [&](uint16_t& c) { c = in.u16(); });
  in.list(p.preshader, 2, [&](uint16_t& c) { c = in.u16(); });
  p.derivedUniforms = in.u16();
  for (auto* list : {&p.uniforms, &p.inputs, &p.outputs}) in.list(*list, 16, [&](Binding& b) { in.binding(b); });
  in.list(p.samplers, 5, [&](SamplerBinding& s) {
    s.name = in.str();
    s.dim = in.enumOf<SamplerDim>(uint8_t(SamplerDim::Tex2DArrayShadow), "sampler dimension");
    s.sampled = in.version() >= 6 ? in.enumOf<ScalarKind>(uint8_t(ScalarKind::Sampler), "sampled kind") : ScalarKind::Float;
  });
  in.list(p.uniformBlocks, 8, [&](UniformBlock& b) {
    b.name = in.str();
    b.size = in.u32();
  });
  in.list(p.blockMembers, 21, [&](BlockMember& m) {
    m.block = in.u32();
    m.uniform = in.u32();
    m.offset = in.u32();
    m.arrayStride = in.u32();
    m.matrixStride = in.u32();
    m.rowMajor = in.u8() != 0;
  });
  for (auto* lines : {&p.lines, &p.preshaderLines})
    in.list(*lines, 8, [&](LineEntry& e) {
      e.offset = in.u32();
      e.line = in.u32();
    });
  readReflection(in, p.reflection);
  p.sourceName = in.str();
  p.source = in.str();
  if (in.ok() && !in.atEnd()) in.fail("bytes left over after the program");
  if (!in.ok()) {
    error = in.why();
    return false;
  }
  return true;
}

namespace {
constexpr char kLinkedMagic[4] = {'L', 'V', 'M', 'P'};
constexpr size_t kLinkedHeaderBytes = 12;
}  // namespace

std::vector<uint8_t> writeLinkedProgram(const std::vector<const StageCode*>& stages) {
  Writer file;
  for (char c : kLinkedMagic) file.u8(uint8_t(c));
  file.u16(kLvmVersion);
  file.u16(0);
  file.u32(uint32_t(stages.size()));
  for (const StageCode* p : stages) {
    const std::vector<uint8_t> one = writeProgram(*p);
    file.u32(uint32_t(one.size()));
    file.bytes.insert(file.bytes.end(), one.begin(), one.end());
  }
  return file.bytes;
}

bool readLvmFile(const std::vector<uint8_t>& bytes, std::vector<StageCode>& stages, std::string& error) {
  stages.clear();
  if (bytes.size() < 4 || std::memcmp(bytes.data(), kLinkedMagic, 4) != 0) {
    StageCode one;
    if (!readProgram(bytes, one, error)) return false;
    stages.push_back(std::move(one));
    return true;
  }
  if (bytes.size() < kLinkedHeaderBytes) {
    error = "the file ends in the middle of its header";
    return false;
  }
  Reader header(bytes.data() + 4, kLinkedHeaderBytes - 4);
  const uint16_t version = header.u16(), reserved = header.u16();
  const uint32_t count = header.u32();
  if (version < kOldestLvmVersion || version > kLvmVersion) {
    error = "unsupported .lvm format version " + std::to_string(version);
    return false;
  }
  if (reserved != 0) {
    error = "the header's reserved bytes 6-7 are not 0";
    return false;
  }
  if (count < 1 || count > 2) {
    error = "a linked program has 1 or 2 stages, not " + std::to_string(count);
    return false;
  }
  size_t at = kLinkedHeaderBytes;
  for (uint32_t k = 0; k < count; ++k) {
    if (bytes.size() - at < 4) {
      error = "the file ends before stage " + std::to_string(k);
      return false;
    }
    Reader sizeReader(bytes.data() + at, 4);
    const uint32_t size = sizeReader.u32();
    at += 4;
    if (size > bytes.size() - at) {
      error = "stage " + std::to_string(k) + " runs past the end of the file";
      return false;
    }
    StageCode p;
    const std::vector<uint8_t> stage(bytes.begin() + ptrdiff_t(at), bytes.begin() + ptrdiff_t(at + size));
    if (!readProgram(stage, p, error)) {
      error = "stage " + std::to_string(k) + ": " + error;
      return false;
    }
    if (!stages.empty() && stages.back().stage >= p.stage) {
      error = "a linked program's stages are a vertex and then a fragment shader";
      return false;
    }
    stages.push_back(std::move(p));
    at += size;
  }
  if (at != bytes.size()) {
    error = "bytes left over after the last stage";
    return false;
  }
  return true;
}

StageCode stripped(StageCode program) {
  program.source.clear();
  program.sourceName.clear();
  program.lines.clear();
  program.preshaderLines.clear();
  program.locals.clear();
  return program;
}

}  // namespace lanevm::vm
