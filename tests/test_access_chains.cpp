// Every access-chain shape up to three index levels, against a C++ model of
// GLSL's layout and of lanevm's clamp, on every backend this CPU has.
//
// The shapes: arrays of scalars, vectors and matrices; matrices by column
// and by element; vectors by component; structs holding arrays, arrays of
// structs holding arrays, and arrays of structs holding arrays of structs.
// Each index level is a constant, a uniform or a per-invocation value, so
// one chain is lowered every way the compiler can: folded, one ldx, an ldx
// whose index the preshader computes, the whole load in the preshader. The
// chains are read from locals, uniforms, vertex inputs and fragment inputs,
// and written to locals and vertex outputs; the run-time indices fall in
// range, below it and above it. Out of range, each index is clamped to its
// own level's range (docs/robustness.md's table), and the model clamps
// the same way.
#include <gtest/gtest.h>

#include <bit>
#include <functional>
#include <random>
#include <sstream>

#include "TestUtil.h"
#include "vm/Backend.h"

namespace lanevm::test {
namespace {

// A GLSL type as a tree.
struct Type {
  enum Kind { Float, Vec, Mat, Array, Struct } kind = Float;
  uint32_t n = 1;                    // Vec: components; Mat: columns; Array: length
  uint32_t rows = 1;                 // Mat: rows
  std::vector<Type> children{};      // Array: the element; Struct: the members
  std::vector<std::string> names{};  // Struct: the members' names
  std::string structName{};
};

Type scalar() { return {}; }
Type vec(uint32_t n) { return {Type::Vec, n}; }
Type mat(uint32_t columns, uint32_t rows) { return {Type::Mat, columns, rows}; }
Type array(Type element, uint32_t n) { return {Type::Array, n, 1, {std::move(element)}}; }
Type record(std::string name, std::vector<std::pair<std::string, Type>> members) {
  Type t{Type::Struct};
  t.structName = std::move(name);
  for (auto& [member, type] : members) {
    t.names.push_back(member);
    t.children.push_back(std::move(type));
  }
  return t;
}

uint32_t components(const Type& t) {
  switch (t.kind) {
    case Type::Float: return 1;
    case Type::Vec: return t.n;
    case Type::Mat: return t.n * t.rows;
    case Type::Array: return t.n * components(t.children[0]);
    case Type::Struct: {
      uint32_t sum = 0;
      for (const Type& m : t.children) sum += components(m);
      return sum;
    }
  }
  return 0;
}

// What an index step selects from: its element type, count and stride.
Type elementOf(const Type& t) {
  if (t.kind == Type::Array) return t.children[0];
  if (t.kind == Type::Mat) return vec(t.rows);
  return scalar();
}

std::string typeName(const Type& t) {
  switch (t.kind) {
    case Type::Float: return "float";
    case Type::Vec: return "vec" + std::to_string(t.n);
    case Type::Mat: return t.n == t.rows ? "mat" + std::to_string(t.n)
                                         : "mat" + std::to_string(t.n) + "x" + std::to_string(t.rows);
    case Type::Struct: return t.structName;
    case Type::Array: break;
  }
  return "?";
}

std::string declaration(const Type& t, const std::string& name) {
  if (t.kind == Type::Array) return typeName(t.children[0]) + " " + name + "[" + std::to_string(t.n) + "]";
  return typeName(t) + " " + name;
}

// Struct definitions, innermost first.
void structDefinitions(const Type& t, std::string& out) {
  for (const Type& c : t.children) structDefinitions(c, out);
  if (t.kind != Type::Struct || out.find("struct " + t.structName + " ") != std::string::npos) return;
  out += "struct " + t.structName + " {";
  for (size_t m = 0; m < t.children.size(); ++m) out += " " + declaration(t.children[m], t.names[m]) + ";";
  out += " };\n";
}

// One step of a chain: a struct member, or an index whose value is a
// constant, a uniform (u_idx's component for its level) or the
// invocation's own (a_idx or v_idx).
enum class Source { Constant, Uniform, Invocation };
struct Step {
  bool member = false;
  uint32_t memberIndex = 0;
  Source source = Source::Constant;
};
using Chain = std::vector<Step>;

// Every component of a variable, with its GLSL path of constant indices,
// in the order of the flat layout.
void leafPaths(const Type& t, const std::string& path, std::vector<std::string>& out) {
  switch (t.kind) {
    case Type::Float: out.push_back(path); return;
    case Type::Vec:
      for (uint32_t c = 0; c < t.n; ++c) out.push_back(path + "[" + std::to_string(c) + "]");
      return;
    case Type::Mat:
      for (uint32_t c = 0; c < t.n; ++c)
        for (uint32_t r = 0; r < t.rows; ++r) out.push_back(path + "[" + std::to_string(c) + "][" + std::to_string(r) + "]");
      return;
    case Type::Array:
      for (uint32_t e = 0; e < t.n; ++e) leafPaths(t.children[0], path + "[" + std::to_string(e) + "]", out);
      return;
    case Type::Struct:
      for (size_t m = 0; m < t.children.size(); ++m) leafPaths(t.children[m], path + "." + t.names[m], out);
      return;
  }
}

// The interface bindings GL names for a variable (vm::Binding): arrays of
// basic types are one binding each, arrays of structs one per element. Each
// is its GL name, its flat offset, its element's components and its count.
struct Leaf {
  std::string name;
  uint32_t offset, components, count;
};
void bindings(const Type& t, const std::string& name, uint32_t offset, std::vector<Leaf>& out) {
  if (t.kind == Type::Struct) {
    for (size_t m = 0; m < t.children.size(); ++m) {
      bindings(t.children[m], name + "." + t.names[m], offset, out);
      offset += components(t.children[m]);
    }
  } else if (t.kind == Type::Array && t.children[0].kind == Type::Struct) {
    for (uint32_t e = 0; e < t.n; ++e)
      bindings(t.children[0], name + "[" + std::to_string(e) + "]", offset + e * components(t.children[0]), out);
  } else if (t.kind == Type::Array) {
    out.push_back({name, offset, components(t.children[0]), t.n});
  } else {
    out.push_back({name, offset, components(t), 1});
  }
}

// The chain as GLSL, and where it lands for given index values: the flat
// offset of its first component and its type, each index clamped to its
// own level.
const char* const kLevel = "xyz";
std::string chainText(const Type& root, const Chain& chain, const std::string& invocationIndex) {
  std::string s;
  const Type* t = &root;
  Type element;
  size_t level = 0;
  for (const Step& step : chain) {
    if (step.member) {
      s += "." + t->names[step.memberIndex];
      t = &t->children[step.memberIndex];
      continue;
    }
    const uint32_t count = t->n;
    switch (step.source) {
      case Source::Constant: s += "[" + std::to_string(count - 1 - uint32_t(level) % count) + "]"; break;
      case Source::Uniform: s += std::string("[u_idx.") + kLevel[level] + "]"; break;
      case Source::Invocation: s += "[" + invocationIndex + "." + kLevel[level] + "]"; break;
    }
    element = elementOf(*t);
    t = t->kind == Type::Array ? &t->children[0] : &element;
    ++level;
  }
  return s;
}

struct Place {
  uint32_t offset = 0;
  Type type;
};
Place resolve(const Type& root, const Chain& chain, const int32_t uniformIdx[3], const int32_t invocationIdx[3]) {
  Place p{0, root};
  size_t level = 0;
  for (const Step& step : chain) {
    if (step.member) {
      for (uint32_t m = 0; m < step.memberIndex; ++m) p.offset += components(p.type.children[m]);
      p.type = Type(p.type.children[step.memberIndex]);
      continue;
    }
    const int32_t count = int32_t(p.type.n);
    int32_t i = step.source == Source::Constant  ? count - 1 - int32_t(level) % count
                : step.source == Source::Uniform ? uniformIdx[level]
                                                 : invocationIdx[level];
    i = std::clamp(i, 0, count - 1);
    const Type element = elementOf(p.type);
    p.offset += uint32_t(i) * components(element);
    p.type = element;
    ++level;
  }
  return p;
}

// A shape: a type and the chains to take through it. Each chain's index
// steps take every combination of the three sources.
struct Shape {
  std::string name;
  Type type;
  std::vector<Chain> chains;
};

Step at() { return {}; }
Step member(uint32_t m) { return {true, m, Source::Constant}; }

std::vector<Shape> shapes() {
  const Type inner = record("Inner", {{"v", array(vec(3), 2)}});
  return {
      {"float[4]", array(scalar(), 4), {{at()}}},
      {"vec3[3]", array(vec(3), 3), {{at()}, {at(), at()}}},
      {"vec4", vec(4), {{at()}}},
      {"mat3", mat(3, 3), {{at()}, {at(), at()}}},
      {"mat3x2[2]", array(mat(3, 2), 2), {{at(), at()}, {at(), at(), at()}}},
      {"mat4[2]", array(mat(4, 4), 2), {{at(), at()}, {at(), at(), at()}}},
      {"struct{float,vec2[3]}", record("A", {{"x", scalar()}, {"b", array(vec(2), 3)}}),
       {{member(1), at()}, {member(1), at(), at()}}},
      {"struct{vec2,float[3],mat2}[2]",
       array(record("B", {{"y", vec(2)}, {"b", array(scalar(), 3)}, {"m", mat(2, 2)}}), 2),
       {{at(), member(0), at()}, {at(), member(1), at()}, {at(), member(2), at()}, {at(), member(2), at(), at()}}},
      {"struct{float,struct{vec3[2]}[2]}[2]", array(record("C", {{"p", scalar()}, {"q", array(inner, 2)}}), 2),
       {{at(), member(1), at(), member(0), at()}}},
      {"struct{float,struct{vec3[2]}[2]}", record("C", {{"p", scalar()}, {"q", array(inner, 2)}}),
       {{member(1), at(), member(0), at()}, {member(1), at(), member(0), at(), at()}}},
  };
}

// Every assignment of sources to a chain's index steps.
std::vector<Chain> patterns(const Chain& chain) {
  std::vector<Chain> out{{}};
  for (const Step& step : chain) {
    std::vector<Chain> next;
    for (const Chain& prefix : out)
      for (Source s : step.member ? std::vector<Source>{Source::Constant}
                                  : std::vector<Source>{Source::Constant, Source::Uniform, Source::Invocation}) {
        Chain c = prefix;
        c.push_back(step);
        c.back().source = s;
        next.push_back(c);
      }
    out = std::move(next);
  }
  return out;
}

bool supported(const Type& t, const std::string& where) {
  if (where == "uniform" || where == "local") return true;
  if (where == "vertex input") return t.kind == Type::Vec || t.kind == Type::Mat;
  // Interface blocks and varyings: no structs (their arrays are not GLSL ES 3.00 varyings).
  return t.kind != Type::Struct && !(t.kind == Type::Array && t.children[0].kind == Type::Struct);
}

// The values the model gives the variable's flat component k in invocation v.
float initial(uint32_t k, size_t v) { return float(k + 1) + 64.0f * float(v % 5); }
float written(uint32_t c) { return -1.0f - float(c); }

// One compiled case, run on every backend against the model.
class Case {
 public:
  // `variable` is the tested variable's type.
  Case(std::string source, Stage stage, const Type& variable)
      : source_(std::move(source)), stage_(stage), variable_(variable) {}

  // outputsWant(v, uniformIdx, invocationIdx) gives the words each output
  // binding should hold, by name.
  using Expectation =
      std::function<std::map<std::string, std::vector<float>>(size_t, const int32_t*, const int32_t*)>;

  void check(const Expectation& expect) {
    SCOPED_TRACE(source_);
    compiler::Limits limits;
    limits.maxVaryingVectors = 256;
    limits.maxDrawBuffers = 64;
    const auto shader = compile(source_, stage_, compiler::Mode::Auto, limits);
    ASSERT_TRUE(compiles(shader));
    const vm::VerifiedCode& program = *shader.program;
    const vm::StageCode& p = program.program();
    const size_t count = 70;
    std::mt19937 gen(uint32_t(std::hash<std::string>{}(source_)));
    std::uniform_int_distribution<int32_t> index(-2, 5);
    // Per invocation: three indices, then the tested variable if it is an input.
    std::vector<std::array<int32_t, 3>> invocationIdx(count);
    for (auto& i : invocationIdx) i = {index(gen), index(gen), index(gen)};
    std::vector<Leaf> leaves;
    bindings(variable_, "x", 0, leaves);
    std::vector<uint32_t> inputs(count * p.layout.inputs, 0);
    for (const vm::Binding& b : p.inputs) {
      for (size_t v = 0; v < count; ++v) {
        uint32_t* row = &inputs[v * p.layout.inputs + b.first];
        if (b.name == "a_idx" || b.name == "v_idx") {
          for (uint32_t c = 0; c < 3; ++c) row[c] = uint32_t(invocationIdx[v][c]);
        } else if (b.name == "a_base") {
          row[0] = std::bit_cast<uint32_t>(64.0f * float(v % 5));
        } else {
          ASSERT_TRUE(fillBinding(b, leaves, row, v)) << "input " << b.name;
        }
      }
    }
    const std::vector<std::array<int32_t, 3>> uniformDraws = {
        {0, 1, 2}, {1, 0, 1}, {-1, 9, -5}, {5, -2, 3}, {2, 2, 7}, {-7, 1, 0}};
    for (const auto& uniformIdx : uniformDraws) {
      std::vector<uint32_t> uniforms(p.layout.uniforms, 0);
      for (const vm::Binding& b : p.uniforms) {
        if (b.name == "u_idx") {
          for (uint32_t c = 0; c < 3; ++c) uniforms[b.first + c] = uint32_t(uniformIdx[c]);
        } else {
          ASSERT_TRUE(fillBinding(b, leaves, &uniforms[b.first], 0)) << "uniform " << b.name;
        }
      }
      vm::DrawState draw;
      draw.uniforms = uniforms.data();
      for (vm::Backend backend : vm::kAllBackends) {
        if (!vm::cpuSupports(backend)) continue;
        SCOPED_TRACE(std::string("backend ") + vm::backendName(backend) + ", u_idx = (" +
                     std::to_string(uniformIdx[0]) + ", " + std::to_string(uniformIdx[1]) + ", " +
                     std::to_string(uniformIdx[2]) + ")");
        std::vector<uint32_t> outputs(count * p.layout.outputs, 0xdeadbeef);
        std::vector<uint8_t> killed(count, 0);
        const vm::ExecResult result = vm::run(backend, program, draw, inputs.data(), outputs.data(), killed.data(), count);
        ASSERT_TRUE(result.ok) << result.error;
        for (size_t v = 0; v < count; ++v) {
          const auto want = expect(v, uniformIdx.data(), invocationIdx[v].data());
          for (const auto& [name, words] : want) {
            const vm::Binding* b = nullptr;
            for (const vm::Binding& o : p.outputs)
              if (o.name == name) b = &o;
            ASSERT_TRUE(b) << "no output " << name;
            for (size_t w = 0; w < words.size(); ++w) {
              const uint32_t e = uint32_t(w / b->type.components()), c = uint32_t(w % b->type.components());
              const float got = std::bit_cast<float>(outputs[v * p.layout.outputs + b->first + e * b->stride + c]);
              ASSERT_EQ(got, words[w]) << "invocation " << v << " (indices " << invocationIdx[v][0] << ", "
                                       << invocationIdx[v][1] << ", " << invocationIdx[v][2] << "), output " << name
                                       << " word " << w;
            }
          }
        }
      }
    }
  }

 private:
  // The model's values for one binding of the tested variable, in the
  // binding's registers.
  bool fillBinding(const vm::Binding& b, const std::vector<Leaf>& leaves, uint32_t* registers, size_t v) {
    for (const Leaf& leaf : leaves) {
      if (leaf.name != b.name) continue;
      for (uint32_t e = 0; e < std::max(b.arraySize, 1u); ++e)
        for (uint32_t c = 0; c < leaf.components; ++c)
          registers[e * b.stride + c] = std::bit_cast<uint32_t>(initial(leaf.offset + e * leaf.components + c, v));
      return true;
    }
    return false;
  }

  std::string source_;
  Stage stage_;
  Type variable_;
};

// The shader's head: the index sources and the struct definitions.
std::string header(const Type& t, Stage stage) {
  std::string s = "#version 300 es\nprecision highp float;\nuniform ivec4 u_idx;\n";
  s += stage == Stage::Vertex ? "in ivec4 a_idx;\nin float a_base;\n" : "flat in ivec4 v_idx;\n";
  structDefinitions(t, s);
  return s;
}

// An expression of the chain's result type, as a vec4 padded with zeros.
std::string asVec4(const std::string& e, const Type& t) {
  const uint32_t n = components(t);
  if (n == 4) return e;
  std::string s = "vec4(" + e;
  for (uint32_t c = n; c < 4; ++c) s += ", 0.0";
  return s + ")";
}

// The variable set from the model, component by component, with constant
// indices: values per invocation come from a_base.
std::string initialise(const Type& t) {
  std::vector<std::string> paths;
  leafPaths(t, "x", paths);
  std::string s;
  for (size_t k = 0; k < paths.size(); ++k) s += "  " + paths[k] + " = a_base + " + std::to_string(k + 1) + ".0;\n";
  return s;
}

// Reads: one shader per shape and storage, each chain and pattern into an
// output r[k] of its own.
void checkReads(const std::string& where) {
  for (const Shape& shape : shapes()) {
    if (!supported(shape.type, where)) continue;
    SCOPED_TRACE(where + " " + shape.name);
    const Stage stage = where == "fragment input" ? Stage::Fragment : Stage::Vertex;
    std::vector<Chain> all;
    for (const Chain& c : shape.chains)
      for (const Chain& p : patterns(c)) all.push_back(p);
    std::string s = header(shape.type, stage);
    const std::string qualifier = where == "uniform" ? "uniform " : where == "local" ? "" : "in ";
    if (!qualifier.empty()) s += qualifier + declaration(shape.type, "x") + ";\n";
    s += "out vec4 r[" + std::to_string(all.size()) + "];\nvoid main() {\n";
    if (where == "local") s += "  " + declaration(shape.type, "x") + ";\n" + initialise(shape.type);
    const std::string invocationIndex = stage == Stage::Vertex ? "a_idx" : "v_idx";
    for (size_t k = 0; k < all.size(); ++k) {
      const int32_t none[3] = {0, 0, 0};
      s += "  r[" + std::to_string(k) + "] = " +
           asVec4("x" + chainText(shape.type, all[k], invocationIndex), resolve(shape.type, all[k], none, none).type) + ";\n";
    }
    if (stage == Stage::Vertex) s += "  gl_Position = vec4(0.0);\n";
    s += "}\n";
    const bool perInvocation = where != "uniform";
    Case(s, stage, shape.type).check([&](size_t v, const int32_t* u, const int32_t* i) {
      std::vector<float> r;
      for (const Chain& chain : all) {
        const Place p = resolve(shape.type, chain, u, i);
        const uint32_t n = components(p.type);
        for (uint32_t c = 0; c < 4; ++c) r.push_back(c < n ? initial(p.offset + c, perInvocation ? v : 0) : 0.0f);
      }
      return std::map<std::string, std::vector<float>>{{"r", r}};
    });
  }
}

// Writes: one shader per chain and pattern. The variable starts as the
// model says, one element is written through the chain, and the whole
// variable comes back (a local through outputs of its own).
void checkWrites(const std::string& where) {
  for (const Shape& shape : shapes()) {
    if (!supported(shape.type, where)) continue;
    for (const Chain& chain : shape.chains)
      for (const Chain& pattern : patterns(chain)) {
        const int32_t none[3] = {0, 0, 0};
        const Type result = resolve(shape.type, pattern, none, none).type;
        const uint32_t n = components(result), total = components(shape.type);
        std::string value = typeName(result) + "(";
        for (uint32_t c = 0; c < n; ++c) value += (c ? ", -" : "-") + std::to_string(c + 1) + ".0";
        value += ")";
        std::string s = header(shape.type, Stage::Vertex);
        if (where == "vertex output") s += "out " + declaration(shape.type, "x") + ";\n";
        else s += "out vec4 o_all[" + std::to_string((total + 3) / 4) + "];\n";
        s += "void main() {\n";
        if (where == "local") s += "  " + declaration(shape.type, "x") + ";\n";
        s += initialise(shape.type);
        s += "  x" + chainText(shape.type, pattern, "a_idx") + " = " + value + ";\n";
        if (where == "local") {
          std::vector<std::string> paths;
          leafPaths(shape.type, "x", paths);
          for (size_t k = 0; k < paths.size(); ++k)
            s += "  o_all[" + std::to_string(k / 4) + "][" + std::to_string(k % 4) + "] = " + paths[k] + ";\n";
          for (size_t k = paths.size(); k % 4; ++k)
            s += "  o_all[" + std::to_string(k / 4) + "][" + std::to_string(k % 4) + "] = 0.0;\n";
        }
        s += "  gl_Position = vec4(0.0);\n}\n";
        SCOPED_TRACE(where + " " + shape.name);
        Case(s, Stage::Vertex, shape.type).check([&](size_t v, const int32_t* u, const int32_t* i) {
          std::vector<float> all;
          for (uint32_t k = 0; k < total; ++k) all.push_back(initial(k, v));
          const Place p = resolve(shape.type, pattern, u, i);
          for (uint32_t c = 0; c < n; ++c) all[p.offset + c] = written(c);
          std::map<std::string, std::vector<float>> want;
          if (where == "local") {
            all.resize((total + 3) / 4 * 4, 0.0f);
            want["o_all"] = all;
          } else {
            std::vector<Leaf> leaves;
            bindings(shape.type, "x", 0, leaves);
            for (const Leaf& leaf : leaves)
              want[leaf.name] = std::vector<float>(all.begin() + leaf.offset,
                                                   all.begin() + leaf.offset + leaf.count * leaf.components);
          }
          return want;
        });
      }
  }
}

TEST(AccessChains, ReadsFromLocals) { checkReads("local"); }
TEST(AccessChains, ReadsFromUniformsAndThroughThePreshader) { checkReads("uniform"); }
TEST(AccessChains, ReadsFromVertexInputs) { checkReads("vertex input"); }
TEST(AccessChains, ReadsFromFragmentInputs) { checkReads("fragment input"); }
TEST(AccessChains, WritesToLocals) { checkWrites("local"); }
TEST(AccessChains, WritesToVertexOutputs) { checkWrites("vertex output"); }

}  // namespace
}  // namespace lanevm::test
