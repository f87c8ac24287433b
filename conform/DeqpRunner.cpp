#include "conform/DeqpRunner.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <optional>

#include "compiler/Compiler.h"
#include "runtime/ShaderData.h"

namespace lanevm::conform {

namespace {

using Storage = DeqpValue::Storage;
using Outcome = CaseResult::Outcome;

bool isFloatBased(const std::string& t) { return t == "float" || t.rfind("vec", 0) == 0 || t.rfind("mat", 0) == 0; }
bool isMatrix(const std::string& t) { return t.rfind("mat", 0) == 0; }
bool isBoolBased(const std::string& t) { return t == "bool" || t.rfind("bvec", 0) == 0; }

// The float type a non-float value travels in (ivec3 -> vec3, bool -> float).
std::string floatTypeOf(const std::string& t) {
  if (isFloatBased(t)) return t;
  const int n = componentCount(t);
  return n == 1 ? "float" : "vec" + std::to_string(n);
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

const std::vector<double>& sample(const DeqpValue& v, size_t i) { return v.samples[v.samples.size() == 1 ? 0 : i]; }

size_t sampleCount(const DeqpCase& c) {
  size_t n = 1;
  for (const auto& v : c.values) n = std::max(n, v.samples.size());
  return n;
}

bool es3(const DeqpCase& c) { return c.version.rfind("300", 0) == 0; }
std::string attributeKeyword(const DeqpCase& c) { return es3(c) ? "in" : "attribute"; }
std::string varyingOut(const DeqpCase& c) { return es3(c) ? "out" : "varying"; }
std::string varyingIn(const DeqpCase& c) { return es3(c) ? "in" : "varying"; }
std::string fragColor(const DeqpCase& c) { return es3(c) ? "dEQP_FragColor" : "gl_FragColor"; }

// dEQP's isOk() overloads for the output types present; non-float types
// exact, floats and matrices within eps.
std::string compareFunctions(const DeqpCase& c) {
  std::string out;
  std::vector<std::string> seen;
  for (const auto& v : c.values) {
    if (v.storage != Storage::Output || std::find(seen.begin(), seen.end(), v.type) != seen.end()) continue;
    seen.push_back(v.type);
    const std::string& t = v.type;
    if (!isFloatBased(t)) {
      out += "bool isOk (" + t + " a, " + t + " b) { return (a == b); }\n";
    } else if (isMatrix(t)) {
      const int columns = t[3] - '0', rows = t.size() > 4 ? t[5] - '0' : columns;
      const std::string column = "vec" + std::to_string(rows);
      std::string diff = "abs(a[0]-b[0])";
      for (int k = 1; k < columns; ++k) diff = "max(" + diff + ", abs(a[" + std::to_string(k) + "]-b[" + std::to_string(k) + "]))";
      out += "bool isOk (" + t + " a, " + t + " b, float eps) { " + column + " diff = " + diff +
             "; return all(lessThanEqual(diff, " + column + "(eps))); }\n";
    } else if (t == "float") {
      out += "bool isOk (float a, float b, float eps) { return (abs(a-b) <= (eps*abs(b) + eps)); }\n";
    } else {
      out += "bool isOk (" + t + " a, " + t + " b, float eps) { return all(lessThanEqual(abs(a-b), (eps*abs(b) + eps))); }\n";
    }
  }
  return out;
}

// RES over every output compared with its ref_ uniform, into the colour.
std::string compareOp(const DeqpCase& c) {
  std::string out;
  for (const auto& v : c.values) {
    if (v.storage != Storage::Output) continue;
    out += out.empty() ? "bool RES = " : "RES = RES && ";
    out += "isOk(" + v.name + ", ref_" + v.name + (isFloatBased(v.type) ? ", 0.05);\n" : ");\n");
  }
  if (out.empty()) return fragColor(c) + " = vec4(1.0);\n";
  return out + fragColor(c) + " = vec4(RES, RES, RES, 1.0);\n";
}

struct Specialized {
  std::string declarations, setup, output;
};

// The case's uniforms, as a program case's ${VERTEX_DECLARATIONS} and
// ${FRAGMENT_DECLARATIONS} declare them (a `both` source declares its own;
// struct members, "s.a", belong to the source's struct).
std::string uniformDeclarations(const DeqpCase& c) {
  std::string out;
  for (const auto& v : c.values)
    if (v.storage == Storage::Uniform && v.name.find('.') == std::string::npos)
      out += "uniform " + v.type + " " + v.name + ";\n";
  return out;
}

// The vertex side: dEQP_Position and an attribute per input (non-float ones
// as a float a_ attribute converted in the setup).
Specialized vertexInputs(const DeqpCase& c) {
  Specialized s;
  s.declarations = attributeKeyword(c) + " highp vec4 dEQP_Position;\n";
  s.output = "gl_Position = dEQP_Position;\n";
  for (const auto& v : c.values) {
    if (v.storage != Storage::Input) continue;
    if (isFloatBased(v.type)) {
      s.declarations += attributeKeyword(c) + " " + v.type + " " + v.name + ";\n";
    } else {
      s.declarations += attributeKeyword(c) + " " + floatTypeOf(v.type) + " a_" + v.name + ";\n";
      s.setup += v.type + " " + v.name + " = " + v.type + "(a_" + v.name + ");\n";
    }
  }
  return s;
}

// The fragment side of a check: a ref_ uniform and a variable per output,
// compared into the colour.
Specialized fragmentChecks(const DeqpCase& c) {
  Specialized s;
  if (es3(c)) s.declarations += "layout(location = 0) out mediump vec4 dEQP_FragColor;\n";
  s.declarations += compareFunctions(c);
  for (const auto& v : c.values)
    if (v.storage == Storage::Output) s.declarations += "uniform " + v.type + " ref_" + v.name + ";\n" + v.type + " " + v.name + ";\n";
  s.output = compareOp(c);
  return s;
}

std::string apply(const std::string& source, const Specialized& s, const std::string& prefix, const std::string& position) {
  std::string out = replaceAll(source, "${" + prefix + "DECLARATIONS}", s.declarations);
  out = replaceAll(out, "${" + prefix + "SETUP}", s.setup);
  out = replaceAll(out, "${" + prefix + "OUTPUT}", s.output);
  out = replaceAll(out, "${FRAG_COLOR}", position);
  return replaceAll(out, "${POSITION_FRAG_COLOR}", position);
}

// The vertex variant of a `both` case: outputs leave through varyings (float
// ones under their own name, others as a float v_ varying).
std::string vertexVariant(const DeqpCase& c) {
  Specialized s = vertexInputs(c);
  for (const auto& v : c.values) {
    if (v.storage != Storage::Output) continue;
    if (isFloatBased(v.type)) {
      s.declarations += varyingOut(c) + " " + v.type + " " + v.name + ";\n";
    } else {
      s.declarations += varyingOut(c) + " " + floatTypeOf(v.type) + " v_" + v.name + ";\n" + v.type + " " + v.name + ";\n";
      s.output += "v_" + v.name + " = " + floatTypeOf(v.type) + "(" + v.name + ");\n";
    }
  }
  return apply(*c.both, s, "", "gl_Position");
}

// The fragment variant: a pass-through vertex shader, and the case's source
// reading its inputs from varyings.
std::pair<std::string, std::string> fragmentVariant(const DeqpCase& c) {
  std::string vs = "#version " + std::string(es3(c) ? "300 es" : "100") + "\nprecision highp float;\nprecision highp int;\n" +
                   attributeKeyword(c) + " highp vec4 dEQP_Position;\n";
  std::string body = "gl_Position = dEQP_Position;\n";
  Specialized s = fragmentChecks(c);
  for (const auto& v : c.values) {
    if (v.storage != Storage::Input) continue;
    const std::string ft = floatTypeOf(v.type), varying = isFloatBased(v.type) ? v.name : "v_" + v.name;
    vs += attributeKeyword(c) + " " + ft + " a_" + v.name + ";\n" + varyingOut(c) + " " + ft + " " + varying + ";\n";
    body += varying + " = a_" + v.name + ";\n";
    s.declarations += varyingIn(c) + " " + ft + " " + varying + ";\n";
    if (!isFloatBased(v.type))  // dEQP's nudge so that interpolated ints do not round down
      s.setup += v.type + " " + v.name + " = " + v.type + "(v_" + v.name + (isBoolBased(v.type) ? "" : " * 1.0025") + ");\n";
  }
  vs += "void main()\n{\n" + body + "}\n";
  return {vs, apply(*c.both, s, "", fragColor(c))};
}

// A case with its own vertex and fragment sources.
std::pair<std::string, std::string> programVariant(const DeqpCase& c) {
  Specialized vs = vertexInputs(c), fs = fragmentChecks(c);
  vs.declarations += uniformDeclarations(c);
  fs.declarations += uniformDeclarations(c);
  return {apply(*c.vertex, vs, "VERTEX_", fragColor(c)), apply(*c.fragment, fs, "FRAGMENT_", fragColor(c))};
}

struct Compiled {
  std::optional<vm::VerifiedProgram> program;
  Reflection reflection;
  std::string log;
};

Compiled compileStage(const std::string& source, Stage stage, compiler::Mode mode, const std::string& name) {
  compiler::CompileOptions options;
  options.stage = stage;
  options.mode = mode;
  options.fileName = name;
  compiler::CompiledShader shader = compiler::compileGlsl(source, options);
  Compiled c;
  c.log = compiler::format(shader.diagnostics);
  c.reflection = shader.reflection;
  if (shader.ok()) {
    std::string error;
    c.program = vm::verify(*shader.program, error);
    if (!c.program) c.log += "verifier: " + error;
  }
  return c;
}

std::string firstLine(const std::string& log) { return log.substr(0, log.find('\n')); }

// GLSL ES 1.00 linking: varyings by name and type, a varying the fragment
// shader uses must be written by the vertex shader, and uniforms of the same
// name (struct members included) must agree in type and precision.
std::string linkError(const Reflection& vs, const Reflection& fs) {
  for (const auto& in : fs.varyingsIn) {
    const Variable* out = nullptr;
    for (const auto& v : vs.varyingsOut)
      if (v.name == in.name) out = &v;
    if (!out && in.staticallyUsed) return "varying '" + in.name + "' is used by the fragment shader but not declared by the vertex shader";
    if (out && (out->type != in.type || out->arraySize != in.arraySize))
      return "varying '" + in.name + "' has different types in the two shaders";
  }
  auto root = [](const std::string& n) { return n.substr(0, n.find_first_of(".[")); };
  for (const auto& a : vs.uniforms)
    for (const auto& b : fs.uniforms) {
      if (root(a.name) != root(b.name)) continue;
      bool matched = false;
      for (const auto& c : fs.uniforms)
        if (c.name == a.name) matched = c.type == a.type && c.arraySize == a.arraySize && c.precision == a.precision;
      for (const auto& c : vs.uniforms)
        if (c.name == b.name) matched = matched && c.type == b.type && c.precision == b.precision;
      if (!matched) return "uniform '" + root(a.name) + "' differs between the two shaders";
    }
  return {};
}

// Runs one invocation; `set` fills in uniforms and inputs.
bool runOnce(const vm::VerifiedProgram& p, vm::Backend backend,
             const std::function<bool(runtime::UniformValues&, runtime::VertexInputs&, std::string&)>& set,
             std::vector<uint32_t>& outputs, bool& killed, std::string& error) {
  runtime::UniformValues uniforms(p.program());
  runtime::VertexInputs inputs(p.program(), 1);
  if (!set(uniforms, inputs, error)) return false;
  outputs.assign(p.program().layout.outputs, 0);
  uint8_t kill = 0;
  vm::DrawState draw;
  draw.uniforms = uniforms.words().data();
  const vm::ExecResult r = vm::run(backend, p, draw, inputs.words().data(), outputs.data(), &kill, 1);
  killed = kill != 0;
  if (!r.ok) error = r.error;
  return r.ok;
}

// A program has a uniform when its source declares it (active or not).
bool declares(const vm::Program& p, const std::string& name) {
  const std::string root = name.substr(0, name.find_first_of(".["));
  for (const auto& u : p.reflection.uniforms)
    if (u.name == name || u.name.substr(0, u.name.find_first_of(".[")) == root) return true;
  return false;
}

// Sets the case's uniforms that this stage declares (GL sets them per
// program; a stage without one simply does not see it), and the ref_ values.
bool setUniforms(const DeqpCase& c, size_t i, const vm::Program& p, runtime::UniformValues& u, std::string& error,
                 bool refs) {
  for (const auto& v : c.values) {
    if (v.storage == Storage::Uniform && declares(p, v.name) && !u.set(v.name, sample(v, i), error)) return false;
    if (refs && v.storage == Storage::Output && !u.set("ref_" + v.name, sample(v, i), error)) return false;
  }
  return true;
}

// dEQP's comparison of a value that came back through a float varying.
bool closeEnough(const DeqpValue& v, const std::vector<double>& expected, const std::vector<uint32_t>& bits) {
  for (size_t k = 0; k < expected.size(); ++k) {
    const double a = std::bit_cast<float>(bits[k]), b = expected[k];
    bool ok;
    if (isBoolBased(v.type)) ok = (a > 0.5) == (b != 0.0);
    else if (!isFloatBased(v.type)) ok = std::floor(a + 0.5) == b;
    else if (isMatrix(v.type)) ok = std::fabs(a - b) <= 0.05;
    else ok = std::fabs(a - b) <= 0.05 * std::fabs(b) + 0.05;
    if (!ok) return false;
  }
  return true;
}

std::string describe(const std::vector<double>& values) {
  std::string s;
  for (double d : values) s += (s.empty() ? "" : ", ") + std::to_string(d);
  return "(" + s + ")";
}

// Feeds the vertex shader's outputs to the fragment shader's inputs of the same name.
bool feedVaryings(const vm::Program& vs, const std::vector<uint32_t>& vsOut, const vm::Program& fs,
                  runtime::VertexInputs& fsIn, std::string& error) {
  for (const auto& in : fs.inputs) {
    if (in.name == "gl_FrontFacing") {
      if (!fsIn.set(in.name, {{1.0}}, error)) return false;
      continue;
    }
    const vm::Binding* out = vs.findOutput(in.name);
    if (!out || out->registers() != in.registers()) continue;
    std::vector<double> values;
    for (uint32_t k = 0; k < in.registers(); ++k) {
      const uint32_t b = vsOut[out->first + k];
      values.push_back(in.type.kind == ScalarKind::Float ? double(std::bit_cast<float>(b)) : double(int32_t(b)));
    }
    if (!fsIn.set(in.name, {values}, error)) return false;
  }
  return true;
}

CaseResult fail(const std::string& name, const std::string& why) { return {name, Outcome::Fail, why}; }

CaseResult checkCompileFailure(const std::string& name, const std::vector<const Compiled*>& stages) {
  for (const Compiled* s : stages)
    if (!s->program) return {name, Outcome::Pass, ""};
  return fail(name, "expected compilation to fail, but the shaders compiled");
}

CaseResult runVertexVariant(const DeqpCase& c, compiler::Mode mode, vm::Backend backend) {
  const std::string name = c.name + ".vertex";
  const Compiled vs = compileStage(vertexVariant(c), Stage::Vertex, mode, name);
  if (c.expect == DeqpCase::Expect::CompileFail) return checkCompileFailure(name, {&vs});
  if (!vs.program) return fail(name, "expected the shader to compile: " + firstLine(vs.log));
  const vm::Program& p = vs.program->program();
  for (size_t i = 0; i < sampleCount(c); ++i) {
    std::vector<uint32_t> out;
    bool killed = false;
    std::string error;
    auto set = [&](runtime::UniformValues& u, runtime::VertexInputs& in, std::string& e) {
      if (!in.set("dEQP_Position", {{0.0, 0.0, 0.0, 1.0}}, e)) return false;
      for (const auto& v : c.values)
        if (v.storage == Storage::Input && !in.set(isFloatBased(v.type) ? v.name : "a_" + v.name, {sample(v, i)}, e))
          return false;
      return setUniforms(c, i, p, u, e, false);
    };
    if (!runOnce(*vs.program, backend, set, out, killed, error)) return fail(name, error);
    for (const auto& v : c.values) {
      if (v.storage != Storage::Output) continue;
      const vm::Binding* b = p.findOutput(isFloatBased(v.type) ? v.name : "v_" + v.name);
      if (!b) return fail(name, "output " + v.name + " is not written");
      const std::vector<uint32_t> got(out.begin() + b->first, out.begin() + b->first + b->registers());
      if (!closeEnough(v, sample(v, i), got)) {
        std::vector<double> shown;
        for (uint32_t bits : got) shown.push_back(std::bit_cast<float>(bits));
        return fail(name, "sample " + std::to_string(i) + ": " + v.name + " is " + describe(shown) + ", expected " +
                              describe(sample(v, i)));
      }
    }
  }
  return {name, Outcome::Pass, ""};
}

// A vertex and a fragment shader run as a pipeline: the fragment shader
// checks the outputs and writes white when all are right.
CaseResult runPipeline(const DeqpCase& c, const std::string& name, const std::string& vsSource,
                       const std::string& fsSource, compiler::Mode mode, vm::Backend backend, bool inputsAsA) {
  const Compiled vs = compileStage(vsSource, Stage::Vertex, mode, name + " (vertex)");
  const Compiled fs = compileStage(fsSource, Stage::Fragment, mode, name + " (fragment)");
  if (c.expect == DeqpCase::Expect::CompileFail) return checkCompileFailure(name, {&vs, &fs});
  if (!vs.program) return fail(name, "expected the vertex shader to compile: " + firstLine(vs.log));
  if (!fs.program) return fail(name, "expected the fragment shader to compile: " + firstLine(fs.log));
  const std::string link = linkError(vs.reflection, fs.reflection);
  if (c.expect == DeqpCase::Expect::LinkFail)
    return link.empty() ? fail(name, "expected linking to fail, but it passed") : CaseResult{name, Outcome::Pass, ""};
  if (!link.empty()) return fail(name, "expected the program to link: " + link);
  for (size_t i = 0; i < sampleCount(c); ++i) {
    std::vector<uint32_t> vsOut, fsOut;
    bool killed = false;
    std::string error;
    auto setVertex = [&](runtime::UniformValues& u, runtime::VertexInputs& in, std::string& e) {
      if (!in.set("dEQP_Position", {{0.0, 0.0, 0.0, 1.0}}, e)) return false;
      for (const auto& v : c.values) {
        if (v.storage != Storage::Input) continue;
        const std::string attribute = inputsAsA || !isFloatBased(v.type) ? "a_" + v.name : v.name;
        if (!in.set(attribute, {sample(v, i)}, e)) return false;
      }
      return setUniforms(c, i, vs.program->program(), u, e, false);
    };
    if (!runOnce(*vs.program, backend, setVertex, vsOut, killed, error)) return fail(name, "vertex shader: " + error);
    auto setFragment = [&](runtime::UniformValues& u, runtime::VertexInputs& in, std::string& e) {
      return feedVaryings(vs.program->program(), vsOut, fs.program->program(), in, e) &&
             setUniforms(c, i, fs.program->program(), u, e, true);
    };
    if (!runOnce(*fs.program, backend, setFragment, fsOut, killed, error)) return fail(name, "fragment shader: " + error);
    if (killed) return fail(name, "sample " + std::to_string(i) + ": the fragment was discarded");
    const vm::Binding* color = fs.program->program().findOutput(fragColor(c));
    if (!color) return fail(name, "the fragment shader writes no colour");
    // Read as dEQP reads its RGBA8 framebuffer: clamped to [0, 1], and white
    // when every colour channel rounds to 255.
    for (uint32_t k = 0; k < 3; ++k) {
      const float v = std::bit_cast<float>(fsOut[color->first + k]);
      if (!(std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) == 255.0f))
        return fail(name, "sample " + std::to_string(i) + ": the fragment shader's comparison failed (channel " +
                              std::to_string(k) + " is " + std::to_string(v) + ")");
    }
  }
  return {name, Outcome::Pass, ""};
}

// Requirements lanevm meets, or the reason a case does not apply.
std::optional<std::string> unmet(const std::string& requirement) {
  if (requirement == "full_glsl_es_100_support") return std::nullopt;
  if (requirement == "only_glsl_es_100_support") return "lanevm also supports GLSL ES 3.00";
  if (requirement == "exactly_one_draw_buffer") return "lanevm has 4 draw buffers";
  return "requirement '" + requirement + "' is not supported";
}

}  // namespace

std::vector<CaseResult> runCase(const DeqpCase& c, vm::Backend backend) {
  auto skip = [&](const std::string& why) -> std::vector<CaseResult> {
    if (c.both) return {{c.name + ".vertex", Outcome::Skip, why}, {c.name + ".fragment", Outcome::Skip, why}};
    return {{c.name, Outcome::Skip, why}};
  };
  if (!c.unsupported.empty()) return skip(c.unsupported);
  compiler::Mode mode = compiler::Mode::Auto;
  for (const auto& r : c.requirements) {
    if (auto why = unmet(r)) return skip(*why);
    mode = compiler::Mode::Relaxed;
  }
  if (!c.both) {
    auto [vs, fs] = programVariant(c);
    return {runPipeline(c, c.name, vs, fs, mode, backend, false)};
  }
  auto [vs, fs] = fragmentVariant(c);
  return {runVertexVariant(c, mode, backend), runPipeline(c, c.name + ".fragment", vs, fs, mode, backend, true)};
}

}  // namespace lanevm::conform
