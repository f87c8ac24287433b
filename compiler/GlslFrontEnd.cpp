#include "compiler/GlslFrontEnd.h"

#include <mutex>
#include <regex>
#include <string>

#include <glslang/MachineIndependent/localintermediate.h>

#include "compiler/DiagnosticLocator.h"

namespace lanevm::compiler {

namespace {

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

// glslang's info log as diagnostics with FILE:LINE:COL places.
Diagnostics translateInfoLog(std::string_view infoLog, std::string_view source,
                             const std::string& fileName) {
  // ERROR: <string>:<line>: '<token>' : <message>
  static const std::regex located(R"(^(ERROR|WARNING): [^:]*:(\d+): '([^']*)' : (.*?)\s*$)");
  static const std::regex unlocated(R"(^(ERROR|WARNING): (.*?)\s*$)");
  static const std::regex summary(R"(^ERROR: \d+ compilation errors)");
  Diagnostics out;
  std::string log(infoLog);
  size_t start = 0;
  while (start < log.size()) {
    size_t end = log.find('\n', start);
    if (end == std::string::npos) end = log.size();
    std::string line = log.substr(start, end - start);
    start = end + 1;
    std::smatch m;
    // glslang's summary lines say nothing the errors before them do not.
    if (std::regex_search(line, summary) || line.find("compilation terminated") != std::string::npos)
      continue;
    Diagnostic d;
    d.file = fileName;
    if (std::regex_match(line, m, located)) {
      d.line = std::stoi(m[2]);
      const std::string token = m[3];
      std::string message = m[4];
      message.erase(0, message.find_first_not_of(' '));
      d.column = locateColumn(source, d.line, token, message);
      if (token == "limitation" || token == "limitations")
        d.message = describeLimitation(message);
      else if (token.empty())
        d.message = message;
      else
        d.message = "'" + token + "' : " + message;
    } else if (std::regex_match(line, m, unlocated)) {
      d.message = m[2];
    } else {
      continue;
    }
    d.severity = m[1] == "ERROR" ? Diagnostic::Severity::Error : Diagnostic::Severity::Warning;
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace

glslang::TIntermediate* ParsedShader::intermediate() const {
  return program->getIntermediate(shader->getStage());
}

bool parseGlsl(const PreprocessedSource& preprocessed, std::string_view source, const CompileOptions& options,
               ParsedShader& parsed, Diagnostics& diagnostics) {
  initializeGlslangOnce();
  parsed.version = preprocessed.version;
  parsed.strict = options.mode == Mode::Strict ||
                  (options.mode == Mode::Auto && parsed.version.number == 100);
  const TBuiltInResource resources = toGlslangResources(options.limits, parsed.strict);

  parsed.shader = std::make_unique<glslang::TShader>(toGlslang(options.stage));
  const char* text = preprocessed.text.data();
  const int length = static_cast<int>(preprocessed.text.size());
  parsed.shader->setStringsWithLengths(&text, &length, 1);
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
