#include "compiler/frontend/GlslFrontEnd.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdint>
#include <mutex>
#include <string>

#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>

#include "compiler/frontend/DiagnosticLocator.h"

namespace lanevm::compiler {

namespace {

// glslang's resource struct for `limits`. `strict` turns on glslang's GLSL
// ES 1.00 Appendix A checks (as glslang's own Test/100.conf does for the
// loop and sampler/attribute rules).
TBuiltInResource toGlslangResources(const Limits& limits, bool strict) {
  TBuiltInResource r = *GetDefaultResources();
  r.maxVertexAttribs = limits.maxVertexAttribs;
  r.maxVertexUniformVectors = limits.maxVertexUniformVectors;
  r.maxVaryingVectors = limits.maxVaryingVectors;
  r.maxVertexTextureImageUnits = limits.maxVertexTextureImageUnits;
  r.maxCombinedTextureImageUnits = limits.maxCombinedTextureImageUnits;
  r.maxTextureImageUnits = limits.maxTextureImageUnits;
  r.maxFragmentUniformVectors = limits.maxFragmentUniformVectors;
  r.maxDrawBuffers = limits.maxDrawBuffers;
  // Desktop and ES 3.00 spellings of the same limits.
  r.maxVertexUniformComponents = limits.maxVertexUniformVectors * 4;
  r.maxFragmentUniformComponents = limits.maxFragmentUniformVectors * 4;
  r.maxVaryingFloats = limits.maxVaryingVectors * 4;
  r.maxVaryingComponents = limits.maxVaryingVectors * 4;
  r.maxVertexOutputVectors = limits.maxVaryingVectors + 1;
  r.maxFragmentInputVectors = limits.maxVaryingVectors;
  r.maxTextureUnits = limits.maxTextureImageUnits;
  r.maxTextureCoords = limits.maxVaryingVectors;

  // Appendix A. Uniforms may always be indexed dynamically in a vertex
  // shader (glslang applies generalUniformIndexing to other stages only).
  // Beyond the Appendix A minimum, lanevm also indexes temporaries, varyings
  // and constant vectors and matrices dynamically, so those stay allowed.
  r.limits.nonInductiveForLoops = !strict;
  r.limits.whileLoops = !strict;
  r.limits.doWhileLoops = !strict;
  r.limits.generalUniformIndexing = !strict;
  r.limits.generalAttributeMatrixVectorIndexing = !strict;
  r.limits.generalSamplerIndexing = !strict;
  r.limits.generalVaryingIndexing = true;
  r.limits.generalVariableIndexing = true;
  r.limits.generalConstantMatrixVectorIndexing = true;
  return r;
}


void initializeGlslangOnce() {
  static std::once_flag once;
  std::call_once(once, [] { glslang::InitializeProcess(); });
}

EShLanguage toGlslang(Stage stage) {
  return stage == Stage::Vertex ? EShLangVertex : EShLangFragment;
}

// glslang's words for an Appendix A rule, and the hint lanevm adds.
std::string describeLimitation(const std::string& message) {
  std::string out = "GLSL ES 1.00 Appendix A: " + message;
  if (message.find("while loops") != std::string::npos)
    out += " in strict mode (--relaxed accepts them)";
  return out;
}

// One line of glslang's info log, "ERROR: <string>:<line>: '<token>' :
// <message>", "ERROR: <string>:<line>: <message>" or "ERROR: <message>"
// (WARNING alike), taken apart by hand:
// building the std::regexes that did this cost a process's first compile
// 1.8 M instructions (callgrind).
struct LogLine {
  Diagnostic::Severity severity = Diagnostic::Severity::Error;
  bool located = false;
  int line = 0;
  std::string_view token, message;
};

bool parseLogLine(std::string_view text, LogLine& out) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  if (text.substr(0, 7) == "ERROR: ") {
    out.severity = Diagnostic::Severity::Error;
    text.remove_prefix(7);
  } else if (text.substr(0, 9) == "WARNING: ") {
    out.severity = Diagnostic::Severity::Warning;
    text.remove_prefix(9);
  } else return false;
  out.message = text;
  const size_t colon = text.find(':');
  if (colon == std::string_view::npos) return true;
  size_t at = colon + 1;
  int64_t line = 0;
  for (; at < text.size() && std::isdigit(static_cast<unsigned char>(text[at])); ++at)
    line = std::min<int64_t>(line * 10 + (text[at] - '0'), INT32_MAX);
  if (at == colon + 1 || text.substr(at, 2) != ": ") return true;
  out.located = true;
  out.line = int(line);
  out.message = text.substr(at + 2);
  const size_t tokenEnd = text.find('\'', at + 3);
  if (text.substr(at, 3) != ": '" || tokenEnd == std::string_view::npos || text.substr(tokenEnd, 4) != "' : ")
    return true;
  out.token = text.substr(at + 3, tokenEnd - at - 3);
  out.message = text.substr(tokenEnd + 4);
  while (!out.message.empty() && out.message.front() == ' ') out.message.remove_prefix(1);
  return true;
}

// glslang's summary lines say nothing the errors before them do not.
bool isSummary(std::string_view line) {
  if (line.find("compilation terminated") != std::string_view::npos) return true;
  if (line.substr(0, 7) != "ERROR: ") return false;
  size_t at = 7;
  while (at < line.size() && std::isdigit(static_cast<unsigned char>(line[at]))) ++at;
  return at > 7 && line.substr(at, 19) == " compilation errors";
}

// glslang's info log as diagnostics with FILE:LINE:COL places.
Diagnostics translateInfoLog(std::string_view infoLog, std::string_view source,
                             const std::string& fileName) {
  Diagnostics out;
  while (!infoLog.empty()) {
    const size_t end = std::min(infoLog.find('\n'), infoLog.size());
    const std::string_view text = infoLog.substr(0, end);
    infoLog.remove_prefix(std::min(end + 1, infoLog.size()));
    LogLine parsed;
    if (isSummary(text) || !parseLogLine(text, parsed)) continue;
    Diagnostic d;
    d.file = fileName;
    d.severity = parsed.severity;
    const std::string message(parsed.message);
    if (parsed.located) {
      const std::string token(parsed.token);
      d.line = parsed.line;
      d.column = locateColumn(source, d.line, token, message);
      if (token == "limitation" || token == "limitations")
        d.message = describeLimitation(message);
      else if (token.empty())
        d.message = message;
      else
        d.message = "'" + token + "' : " + message;
    } else {
      d.message = message;
    }
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace

glslang::TIntermediate* ParsedShader::intermediate() const {
  return program->getIntermediate(shader->getStage());
}

bool isStrict(const CompileOptions& options, const GlslVersion& version) {
  return options.profile == Profile::WebGl1 || options.mode == Mode::Strict ||
         (options.mode == Mode::Auto && version.number == 100);
}

bool parseGlsl(const PreprocessedSource& preprocessed, std::string_view source, const CompileOptions& options,
               ParsedShader& parsed, Diagnostics& diagnostics) {
  initializeGlslangOnce();
  parsed.version = preprocessed.version;
  parsed.strict = isStrict(options, parsed.version);
  const TBuiltInResource resources = toGlslangResources(options.limits, parsed.strict);

  parsed.shader = std::make_unique<glslang::TShader>(toGlslang(options.stage));
  const char* text = preprocessed.text.data();
  const int length = static_cast<int>(preprocessed.text.size());
  parsed.shader->setStringsWithLengths(&text, &length, 1);
  if (!preprocessed.preamble.empty()) parsed.shader->setPreamble(preprocessed.preamble.c_str());
  // No client and no target at parse time: glslang refuses #version 100 with
  // a SPIR-V target. The SPIR-V version is given to the AST after linking.
  const auto messages = EShMsgDefault;
  const bool parsedOk = parsed.shader->parse(&resources, 100, ENoProfile, false, false, messages);
  Diagnostics log = translateInfoLog(parsed.shader->getInfoLog(), source, options.fileName);
  diagnostics.insert(diagnostics.end(), log.begin(), log.end());
  if (!parsedOk) {
    if (!hasErrors(diagnostics))
      diagnostics.push_back({Diagnostic::Severity::Error, options.fileName, 0, 0, "compilation failed"});
    return false;
  }

  parsed.program = std::make_unique<glslang::TProgram>();
  parsed.program->addShader(parsed.shader.get());
  const bool linkedOk = parsed.program->link(messages);
  log = translateInfoLog(parsed.program->getInfoLog(), source, options.fileName);
  diagnostics.insert(diagnostics.end(), log.begin(), log.end());
  if (!linkedOk || parsed.intermediate() == nullptr) {
    if (!hasErrors(diagnostics))
      diagnostics.push_back({Diagnostic::Severity::Error, options.fileName, 0, 0, "link failed"});
    return false;
  }
  return true;
}

}  // namespace lanevm::compiler
