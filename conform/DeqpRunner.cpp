#include "conform/DeqpRunner.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <map>
#include <optional>

#include <nlohmann/json.hpp>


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

// The source with its ${NAME} templates filled in, as dEQP's string
// templates are: ${NAME:single-line} gets the text with its newlines as
// spaces. A name the case has no text for stays as written.
std::string apply(const std::string& source, const Specialized& s, const std::string& prefix, const std::string& position) {
  const std::map<std::string, std::string> texts = {{prefix + "DECLARATIONS", s.declarations},
                                                    {prefix + "SETUP", s.setup},
                                                    {prefix + "OUTPUT", s.output},
                                                    {"FRAG_COLOR", position},
                                                    {"POSITION_FRAG_COLOR", position}};
  std::string out;
  size_t at = 0;
  for (size_t open; (open = source.find("${", at)) != std::string::npos;) {
    const size_t close = source.find('}', open);
    if (close == std::string::npos) break;
    std::string name = source.substr(open + 2, close - open - 2);
    const size_t colon = name.find(':');
    const std::string modifier = colon == std::string::npos ? "" : name.substr(colon + 1);
    name = name.substr(0, colon);
    const auto text = texts.find(name);
    out += source.substr(at, open - at);
    if (text == texts.end()) {
      out += source.substr(open, close + 1 - open);
    } else if (modifier == "single-line") {
      std::string line = text->second;
      std::replace(line.begin(), line.end(), '\n', ' ');
      out += line;
    } else {
      out += text->second;
    }
    at = close + 1;
  }
  return out + source.substr(at);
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
  return {apply(c.vertex.front(), vs, "VERTEX_", fragColor(c)), apply(c.fragment.front(), fs, "FRAGMENT_", fragColor(c))};
}

// How a case's programs are made: the mode its requirements ask for, and the caller's flags.
struct Compile {
  lvm_mode mode = LVM_MODE_AUTO;
  uint32_t flags = 0;
};

// A program, or why it could not be made: which stage failed to compile, or the link.
struct Built {
  std::optional<Program> program;
  lvm_status status = LVM_OK;
  std::string log;
};

Built build(Context& context, const std::string& vertex, const std::string* fragment, const Compile& how,
            const std::string& name, const ProgramObserver& observe) {
  Built b;
  try {
    b.program.emplace(context, Shader::glsl(vertex, name + (fragment ? " (vertex)" : "")),
                      fragment ? Shader::glsl(*fragment, name + " (fragment)") : Shader(), how.mode, how.flags);
    if (observe) observe(name, *b.program);
  } catch (const Error& e) {
    b.status = e.status();
    b.log = e.what();
  }
  return b;
}

std::string firstLine(const std::string& log) { return log.substr(0, log.find('\n')); }

// What one draw was given, as `lanevm run`'s DATA.json, for a DrawObserver;
// null when nobody observes.
using Record = nlohmann::json*;

// Sets the case's uniforms the program has (GL sets them per program; an
// inactive or undeclared one takes no value), and the ref_ values.
void setUniforms(const DeqpCase& c, size_t i, const Program& p, State& state, bool refs, Record record) {
  auto set = [&](const std::string& name, const std::vector<double>& values) {
    state.set(name.c_str(), values.data(), values.size());
    if (record && p.uniformLocation(name.c_str()) >= 0) (*record)["uniforms"][name] = values;
  };
  for (const auto& v : c.values) {
    if (v.storage == Storage::Uniform) set(v.name, sample(v, i));
    if (refs && v.storage == Storage::Output) set("ref_" + v.name, sample(v, i));
  }
}

// Points a vertex input at one vertex of floats (dEQP's attributes are all
// float vectors); the data must live until the draw.
// Components a column of a type: a matrix's rows ("mat2x3": 3), a vector's size.
int32_t columnSize(const std::string& type) {
  return isMatrix(type) ? type.back() - '0' : componentCount(type);
}

void setInput(const Program& program, State& state, const std::string& name, std::vector<float>& data, Record record) {
  const int32_t index = program.inputLocation(LVM_STAGE_VERTEX, name.c_str());
  if (index < 0) return;  // declared but unused
  if (record) (*record)["attributes"][name] = nlohmann::json::array({data});
  const std::string type = lvm_type_name(program.inputs(LVM_STAGE_VERTEX)[size_t(index)].type);
  check(lvm_input_pointer(state.get(), LVM_STAGE_VERTEX, uint32_t(index), columnSize(type), LVM_COMPONENT_FLOAT, 0, 0,
                          data.data(), data.size() * 4, 0));
}

// Runs one invocation of a stage with every output into a buffer of its own.
std::vector<std::vector<uint32_t>> runOnce(const Program& program, State& state, lvm_stage stage, bool& discarded) {
  const auto outputs = program.outputs(stage);
  std::vector<std::vector<uint32_t>> words(outputs.size());
  for (size_t o = 0; o < outputs.size(); ++o) {
    words[o].resize(64);  // more than any output's components
    check(lvm_output_buffer(state.get(), stage, uint32_t(o), words[o].data(), 0, words[o].size() * 4));
  }
  uint8_t discard = 0;
  if (stage == LVM_STAGE_FRAGMENT) state.discards(&discard, 1);
  state.draw(stage, 0, 1);
  discarded = discard != 0;
  return words;
}

// dEQP's comparison of a value that came back through a float varying.
bool closeEnough(const DeqpValue& v, const std::vector<double>& expected, const uint32_t* bits) {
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

CaseResult fail(const std::string& name, const std::string& why) { return {name, Outcome::Fail, why}; }

// A build that failed: a pass where the case expects that failure.
std::optional<CaseResult> expectedFailure(const DeqpCase& c, const std::string& name, const Built& b) {
  using E = DeqpCase::Expect;
  if (c.expect == E::CompileFail)
    return b.status == LVM_ERROR_COMPILE ? CaseResult{name, Outcome::Pass, ""}
                                         : fail(name, b.program ? "expected compilation to fail, but the shaders compiled"
                                                                : "expected compilation to fail: " + firstLine(b.log));
  if (c.expect == E::LinkFail)
    return b.status == LVM_ERROR_LINK ? CaseResult{name, Outcome::Pass, ""}
                                      : fail(name, b.program ? "expected linking to fail, but it passed"
                                                             : "expected linking to fail: " + firstLine(b.log));
  if (c.expect == E::CompileOrLinkFail)
    return b.status == LVM_ERROR_COMPILE || b.status == LVM_ERROR_LINK
               ? CaseResult{name, Outcome::Pass, ""}
               : fail(name, b.program ? "expected compiling or linking to fail, but both passed"
                                      : "expected compiling or linking to fail: " + firstLine(b.log));
  if (!b.program)
    return fail(name, std::string(b.status == LVM_ERROR_LINK ? "expected the program to link: "
                                                             : "expected the shaders to compile: ") +
                          firstLine(b.log));
  // Built, and nothing to run.
  if (c.expect == E::BuildSuccessful) return CaseResult{name, Outcome::Pass, ""};
  return std::nullopt;
}

// Sample i's inputs and dEQP's position. An input is the attribute of its
// own name, or a_NAME when `allPrefixed` or when its type is not float-based
// (the generated shader converts those); `data` keeps the values until the draw.
void setInputs(const DeqpCase& c, size_t i, const Program& p, State& state, bool allPrefixed,
               std::vector<std::vector<float>>& data, Record record) {
  data.reserve(c.values.size() + 1);
  setInput(p, state, "dEQP_Position", data.emplace_back(std::vector<float>{0, 0, 0, 1}), record);
  for (const auto& v : c.values)
    if (v.storage == Storage::Input)
      setInput(p, state, allPrefixed || !isFloatBased(v.type) ? "a_" + v.name : v.name,
               data.emplace_back(sample(v, i).begin(), sample(v, i).end()), record);
}

// A draw's record begun (count 1), or null when nobody observes; and handed over.
nlohmann::json beginRecord() { return {{"count", 1}}; }
void endRecord(const CaseObservers& observe, const std::string& variant, lvm_stage stage, size_t sample,
               const nlohmann::json& record) {
  if (observe.draw) observe.draw(variant, stage, sample, record.dump());
}

CaseResult runVertexVariant(const DeqpCase& c, Context& context, const Compile& how, const CaseObservers& observe) {
  const std::string name = c.name + ".vertex";
  const Built b = build(context, vertexVariant(c), nullptr, how, name, observe.program);
  if (auto r = expectedFailure(c, name, b)) return *r;
  const Program& p = *b.program;
  for (size_t i = 0; i < sampleCount(c); ++i) {
    try {
      State state(p);
      std::vector<std::vector<float>> data;
      nlohmann::json record = beginRecord();
      const Record recording = observe.draw ? &record : nullptr;
      setInputs(c, i, p, state, false, data, recording);
      setUniforms(c, i, p, state, false, recording);
      endRecord(observe, name, LVM_STAGE_VERTEX, i, record);
      bool discarded = false;
      const auto out = runOnce(p, state, LVM_STAGE_VERTEX, discarded);
      for (const auto& v : c.values) {
        if (v.storage != Storage::Output) continue;
        const int32_t o = p.outputLocation(LVM_STAGE_VERTEX, (isFloatBased(v.type) ? v.name : "v_" + v.name).c_str());
        if (o < 0) return fail(name, "output " + v.name + " is not written");
        if (!closeEnough(v, sample(v, i), out[size_t(o)].data())) {
          std::vector<double> shown;
          for (size_t k = 0; k < sample(v, i).size(); ++k) shown.push_back(std::bit_cast<float>(out[size_t(o)][k]));
          return fail(name, "sample " + std::to_string(i) + ": " + v.name + " is " + describe(shown) + ", expected " +
                                describe(sample(v, i)));
        }
      }
    } catch (const Error& e) {
      return fail(name, e.what());
    }
  }
  return {name, Outcome::Pass, ""};
}

// Feeds the vertex shader's outputs to the fragment shader's inputs of the
// same name, as a rasterizer would at a vertex; the data must live until the draw.
void feedVaryings(const Program& p, const std::vector<std::vector<uint32_t>>& vsOut, State& state,
                  std::vector<std::vector<uint32_t>>& data, Record record) {
  const auto inputs = p.inputs(LVM_STAGE_FRAGMENT);
  for (uint32_t k = 0; k < inputs.size(); ++k) {
    const std::string in = inputs[k].name;
    if (in == "gl_FrontFacing") {
      check(lvm_input_value4f(state.get(), LVM_STAGE_FRAGMENT, k, 1, 1, 1, 1));
      if (record) (*record)["inputs"][in] = nlohmann::json::array({true});
      continue;
    }
    const int32_t o = p.outputLocation(LVM_STAGE_VERTEX, in.c_str());
    if (o < 0) continue;
    const bool isInt = inputs[k].type == LVM_INT || (inputs[k].type >= LVM_INT_VEC2 && inputs[k].type <= LVM_INT_VEC4);
    const bool isUInt = inputs[k].type == LVM_UNSIGNED_INT ||
                        (inputs[k].type >= LVM_UNSIGNED_INT_VEC2 && inputs[k].type <= LVM_UNSIGNED_INT_VEC4);
    const std::string type = lvm_type_name(inputs[k].type);
    const uint32_t elements = inputs[k].array_size ? inputs[k].array_size : 1;
    std::vector<uint32_t>& words =
        data.emplace_back(vsOut[size_t(o)].begin(), vsOut[size_t(o)].begin() + componentCount(type) * elements);
    if (record) {
      nlohmann::json& numbers = (*record)["inputs"][in] = nlohmann::json::array({nlohmann::json::array()});
      for (uint32_t w : words)
        numbers[0].push_back(isInt ? nlohmann::json(int32_t(w)) : isUInt ? nlohmann::json(w) : nlohmann::json(std::bit_cast<float>(w)));
    }
    check(lvm_input_pointer(state.get(), LVM_STAGE_FRAGMENT, k, columnSize(type),
                            isInt ? LVM_COMPONENT_INT : isUInt ? LVM_COMPONENT_UNSIGNED_INT : LVM_COMPONENT_FLOAT, 0, 0,
                            words.data(), words.size() * 4, 0));
  }
}

// A vertex and a fragment shader run as a pipeline: the fragment shader
// checks the outputs and writes white when all are right.
CaseResult runPipeline(const DeqpCase& c, const std::string& name, const std::string& vsSource,
                       const std::string& fsSource, Context& context, const Compile& how, bool inputsAsA,
                       const CaseObservers& observe) {
  const Built b = build(context, vsSource, &fsSource, how, name, observe.program);
  if (auto r = expectedFailure(c, name, b)) return *r;
  const Program& p = *b.program;
  for (size_t i = 0; i < sampleCount(c); ++i) {
    try {
      State state(p);
      std::vector<std::vector<float>> data;
      nlohmann::json vertexRecord = beginRecord(), fragmentRecord = beginRecord();
      const bool recording = bool(observe.draw);
      setInputs(c, i, p, state, inputsAsA, data, recording ? &vertexRecord : nullptr);
      setUniforms(c, i, p, state, true, recording ? &vertexRecord : nullptr);
      endRecord(observe, name, LVM_STAGE_VERTEX, i, vertexRecord);
      bool discarded = false;
      const auto vsOut = runOnce(p, state, LVM_STAGE_VERTEX, discarded);
      std::vector<std::vector<uint32_t>> varyings;
      varyings.reserve(p.inputs(LVM_STAGE_FRAGMENT).size());
      feedVaryings(p, vsOut, state, varyings, recording ? &fragmentRecord : nullptr);
      if (recording) fragmentRecord["uniforms"] = vertexRecord.value("uniforms", nlohmann::json::object());
      endRecord(observe, name, LVM_STAGE_FRAGMENT, i, fragmentRecord);
      const auto fsOut = runOnce(p, state, LVM_STAGE_FRAGMENT, discarded);
      if (discarded) return fail(name, "sample " + std::to_string(i) + ": the fragment was discarded");
      const int32_t color = p.outputLocation(LVM_STAGE_FRAGMENT, fragColor(c).c_str());
      if (color < 0) return fail(name, "the fragment shader writes no colour");
      // Read as dEQP reads its RGBA8 framebuffer: clamped to [0, 1], and white
      // when every colour channel rounds to 255.
      for (uint32_t k = 0; k < 3; ++k) {
        const float v = std::bit_cast<float>(fsOut[size_t(color)][k]);
        if (!(std::round(std::clamp(v, 0.0f, 1.0f) * 255.0f) == 255.0f))
          return fail(name, "sample " + std::to_string(i) + ": the fragment shader's comparison failed (channel " +
                                std::to_string(k) + " is " + std::to_string(v) + ")");
      }
    } catch (const Error& e) {
      return fail(name, e.what());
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

std::vector<CaseResult> runCase(const DeqpCase& c, Context& context, const CaseObservers& observe,
                                uint32_t programFlags) {
  auto skip = [&](const std::string& why) -> std::vector<CaseResult> {
    if (c.both) return {{c.name + ".vertex", Outcome::Skip, why}, {c.name + ".fragment", Outcome::Skip, why}};
    return {{c.name, Outcome::Skip, why}};
  };
  if (!c.malformed.empty()) return {{c.name, Outcome::Fail, c.malformed}};
  if (!c.unsupported.empty()) return skip(c.unsupported);
  if (c.expect == DeqpCase::Expect::ValidationFail)
    return skip("validation_fail: glValidateProgram's checks of program pipelines and texture units are not modelled");
  if (!c.outputColor.empty())
    return skip("output_color cases read the colour back in a framebuffer format; not supported");
  if (c.vertex.size() > 1 || c.fragment.size() > 1)
    return skip("several shader objects for one stage are not supported (each stage is one source)");
  Compile how{LVM_MODE_AUTO, programFlags};
  for (const auto& r : c.requirements) {
    if (auto why = unmet(r)) return skip(*why);
    how.mode = LVM_MODE_RELAXED;
  }
  if (!c.both) {
    auto [vs, fs] = programVariant(c);
    return {runPipeline(c, c.name, vs, fs, context, how, false, observe)};
  }
  auto [vs, fs] = fragmentVariant(c);
  return {runVertexVariant(c, context, how, observe),
          runPipeline(c, c.name + ".fragment", vs, fs, context, how, true, observe)};
}

}  // namespace lanevm::conform
