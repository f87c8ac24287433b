#include "compiler/frontend/WebGl1Profile.h"

#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>
#include <array>

#include "compiler/preprocess/PpLexer.h"
#include "compiler/preprocess/PreprocessedTokens.h"

namespace lanevm::compiler {

namespace {

constexpr size_t kMaxIdentifier = 256;
constexpr int kMaxStructNesting = 4;
constexpr std::array<std::string_view, 4> kExtensions = {"GL_OES_standard_derivatives", "GL_EXT_frag_depth",
                                                         "GL_EXT_shader_texture_lod", "GL_EXT_draw_buffers"};

// 1 for a struct of basic members, one more for each level of struct inside.
int structDepth(const glslang::TType& type) {
  if (!type.isStruct()) return 0;
  int deepest = 0;
  for (const glslang::TTypeLoc& member : *type.getStruct()) deepest = std::max(deepest, structDepth(*member.type));
  return deepest + 1;
}

class DeepStructs : public glslang::TIntermTraverser {
 public:
  // The first use in the source (the linker objects, which have no line,
  // are passed over).
  void visitSymbol(glslang::TIntermSymbol* symbol) override {
    if (structDepth(symbol->getType()) <= kMaxStructNesting || symbol->getLoc().line <= 0) return;
    if (!found || symbol->getLoc().line < found->getLoc().line) found = symbol;
  }
  glslang::TIntermSymbol* found = nullptr;
};

bool isWebGlExtension(std::string_view name) {
  return name == "all" || std::find(kExtensions.begin(), kExtensions.end(), name) != kExtensions.end();
}

}  // namespace

bool checkWebGl1Source(std::string_view source, const std::string& file, Diagnostics& diagnostics) {
  pp::Lexer lexer(source, true);
  bool ok = true;
  auto report = [&](const pp::Token& at, std::string message, bool isError = true) {
    ok = ok && !isError;
    diagnostics.push_back({isError ? Diagnostic::Severity::Error : Diagnostic::Severity::Warning, file, int(at.line),
                           int(at.column), "WebGL 1.0: " + std::move(message)});
  };
  for (pp::Token t = lexer.next(); t.kind != pp::TokenKind::End; t = lexer.next()) {
    if (t.startsLine && t.is("#")) {
      const pp::Token directive = lexer.next();
      if (directive.is("version")) {
        const pp::Token number = lexer.next();
        if (!number.is("100")) report(number, "only GLSL ES 1.00 is accepted (\"Supported GLSL Constructs\")");
      } else if (directive.is("extension")) {
        const pp::Token name = lexer.next();
        lexer.next();  // ':'
        const pp::Token behaviour = lexer.next();
        if (!isWebGlExtension(name.text) && name.kind == pp::TokenKind::Identifier)
          report(name, "'" + std::string(name.text) + "' is not a WebGL extension", behaviour.is("require"));
      }
      continue;  // the rest of the directive's line is read as tokens below: a #define's name is checked too
    }
    if (t.kind != pp::TokenKind::Identifier) continue;
    if (t.text.size() > kMaxIdentifier)
      report(t, "an identifier of " + std::to_string(t.text.size()) + " characters; at most " +
                    std::to_string(kMaxIdentifier) + " (\"Maximum GLSL Token Size\")");
    else if (t.text.rfind("webgl_", 0) == 0 || t.text.rfind("_webgl_", 0) == 0)
      report(t, "'" + std::string(t.text) + "': identifiers starting with webgl_ or _webgl_ are reserved (\"Reserved Identifiers\")");
  }
  return ok;
}

bool checkWebGl1Text(std::string& text, std::string_view source, const std::string& file, Diagnostics& diagnostics,
                     std::string& preamble) {
  // An extension WebGL lacks was warned about (or refused, if required) in
  // the source; glslang must not turn it on.
  for (size_t at = text.find("#extension"); at != std::string::npos; at = text.find("#extension", at + 1)) {
    pp::Lexer directive(std::string_view(text).substr(at + 10, text.find('\n', at) - at - 10), false);
    if (!isWebGlExtension(directive.next().text))
      for (size_t c = at; c < text.size() && text[c] != '\n'; ++c) text[c] = ' ';
  }
  preamble = "#extension GL_EXT_shader_non_constant_global_initializers : warn\n";
  const std::vector<LocatedToken> t = locatedTokens(text);
  const bool underscores = std::any_of(t.begin(), t.end(), [](const LocatedToken& l) {
    return l.token.kind == pp::TokenKind::Identifier && l.token.text.find("__") != std::string::npos;
  });
  if (!underscores) return true;
  preamble += "#extension GL_EXT_spirv_intrinsics : enable\n";
  // glslang's keywords under GL_EXT_spirv_intrinsics.
  static const char* const kSpirvKeywords[] = {
      "spirv_instruction",  "spirv_execution_mode", "spirv_execution_mode_id", "spirv_decorate",
      "spirv_decorate_id",  "spirv_decorate_string", "spirv_type",             "spirv_storage_class",
      "spirv_by_reference", "spirv_literal"};
  for (size_t i = 0; i < t.size(); ++i) {
    const LocatedToken::Text& tok = t[i].token;
    if (tok.kind != pp::TokenKind::Identifier) continue;
    const auto report = [&](const std::string& message) {
      diagnostics.push_back({Diagnostic::Severity::Error, file, t[i].line, sourceColumn(source, t, i), "WebGL 1.0: " + message});
      return false;
    };
    if (std::find(std::begin(kSpirvKeywords), std::end(kSpirvKeywords), tok.text) != std::end(kSpirvKeywords))
      return report("'" + tok.text + "' is reserved in a shader whose identifiers contain '__' (lanevm accepts those "
                    "through glslang's GL_EXT_spirv_intrinsics, which makes it a keyword)");
    // A declared name follows its type (or `struct`); a used one follows an
    // operator or punctuation, or one of these words.
    const bool declared = i > 0 && t[i - 1].token.kind == pp::TokenKind::Identifier && !t[i - 1].token.is("return") &&
                          !t[i - 1].token.is("else") && !t[i - 1].token.is("invariant");
    if (declared && tok.text.rfind("gl_", 0) == 0)
      return report("'" + tok.text + "': names beginning with gl_ are reserved (GLSL ES 1.00 §3.8)");
  }
  return true;
}

void explainWebGl1Warnings(Diagnostics& diagnostics) {
  for (Diagnostic& d : diagnostics)
    if (d.severity == Diagnostic::Severity::Warning &&
        d.message.find("GL_EXT_shader_non_constant_global_initializers is being used") != std::string::npos)
      d.message = "WebGL 1.0: a global initialised by a non-constant expression; GLSL ES 1.00 §4.3 asks for a "
                  "constant one, and WebGL implementations accept it with a warning";
}

bool checkWebGl1Ast(glslang::TIntermediate& ast, const std::string& file, Diagnostics& diagnostics) {
  if (!ast.getTreeRoot()) return true;
  DeepStructs deep;
  ast.getTreeRoot()->traverse(&deep);
  if (!deep.found) return true;
  const glslang::TSourceLoc& at = deep.found->getLoc();
  // glslang's column of a symbol in an access chain is not the name's, so the line alone.
  diagnostics.push_back({Diagnostic::Severity::Error, file, at.line, 0,
                         "WebGL 1.0: '" + std::string(deep.found->getName().c_str()) + "' has structs nested " +
                             std::to_string(structDepth(deep.found->getType())) + " deep; at most " +
                             std::to_string(kMaxStructNesting) + " (\"Maximum Nesting of Structures\")"});
  return false;
}

}  // namespace lanevm::compiler
