#include "compiler/Es100Rules.h"

#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>
#include <charconv>
#include <vector>

#include "compiler/PpLexer.h"

namespace lanevm::compiler {

namespace {

using pp::Token;
using pp::TokenKind;

// The preprocessed text's tokens with their offsets and their lines as the
// source numbers them (the preprocessor writes `#line` where lines moved).
// Each keeps its own text: the lexer's copy is gone when they are used.
struct Located {
  struct Text {
    std::string text;
    TokenKind kind;
    uint32_t column;
    bool is(std::string_view s) const { return text == s; }
  } token;
  size_t offset;
  int line;
};

std::vector<Located> tokens(const std::string& text) {
  std::vector<size_t> lineStarts = {0};
  for (size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') lineStarts.push_back(i + 1);
  pp::Lexer lexer(text, false);
  std::vector<Located> out;
  int shift = 0;  // source line minus text line, from the last #line
  for (Token t = lexer.next(); t.kind != TokenKind::End; t = lexer.next()) {
    if (t.startsLine && t.is("#")) {
      Token name = lexer.next();
      if (name.is("line")) {
        const Token number = lexer.next();
        int value = 0;
        if (number.kind == TokenKind::Number &&
            std::from_chars(number.text.data(), number.text.data() + number.text.size(), value).ec == std::errc())
          shift = value - int(t.line) - 1;
      }
      while (lexer.peek().kind != TokenKind::End && !lexer.peek().startsLine) lexer.next();
      continue;
    }
    out.push_back({{std::string(t.text), t.kind, t.column}, lineStarts[t.line - 1] + t.column - 1, int(t.line) + shift});
  }
  return out;
}

// `for ( init ; condition ; ++i )`: the update's prefix form, rewritten in place.
void rewritePrefixUpdates(const std::vector<Located>& t, std::string& text) {
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    if (!t[i].token.is("for") || !t[i + 1].token.is("(")) continue;
    int depth = 0, semicolons = 0;
    for (size_t k = i + 1; k < t.size(); ++k) {
      const Located::Text& tok = t[k].token;
      if (tok.is("(")) ++depth;
      else if (tok.is(")") && --depth == 0) break;
      else if (tok.is(";") && depth == 1) ++semicolons;
      else if (semicolons == 2 && depth == 1 && (tok.is("++") || tok.is("--")) && k + 2 < t.size() &&
               t[k + 1].token.kind == TokenKind::Identifier && t[k + 2].token.is(")") && t[k - 1].token.is(";")) {
        const std::string op(tok.text), name(t[k + 1].token.text);
        const size_t from = t[k].offset, to = t[k + 1].offset + name.size();
        text.replace(from, to - from, name + std::string(to - from - name.size() - 2, ' ') + op);
        break;
      }
    }
  }
}

bool isTypeKeyword(const std::string& t) {
  static const char* const kTypes[] = {"float", "int", "bool", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4",
                                       "bvec2", "bvec3", "bvec4", "mat2", "mat3", "mat4"};
  for (const char* k : kTypes)
    if (t == k) return true;
  return false;
}

// ES 1.00 §4.3.3: an operator on constant expressions is one, the sequence
// operator included (ES 3.00 took it out, and glslang applies that rule to
// ES 1.00 too). In a const initializer, `(a, b)` whose left operands are
// built of literals, constructors and const names is rewritten `b`, the
// left blanked to spaces: they have no effect, and columns stay.
void rewriteConstantSequences(const std::vector<Located>& t, std::string& text) {
  std::vector<std::string> constNames;
  // What a constant operand may be built of: anything but assignments and
  // names other than constructors and consts.
  static const char* const kWrites[] = {"=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^=", "++", "--"};
  auto known = [&](const Located::Text& tok) {
    if (tok.kind != TokenKind::Identifier)
      return std::none_of(std::begin(kWrites), std::end(kWrites), [&](const char* w) { return tok.is(w); });
    return isTypeKeyword(tok.text) || tok.is("true") || tok.is("false") || tok.text.rfind("gl_Max", 0) == 0 ||
           std::find(constNames.begin(), constNames.end(), tok.text) != constNames.end();
  };
  size_t blankedTo = 0;
  for (size_t i = 0; i + 2 < t.size(); ++i) {
    if (!t[i].token.is("const") || !isTypeKeyword(t[i + 1].token.text)) continue;
    // The declarators up to the ';': each NAME [= initializer].
    int depth = 0;
    size_t k = i + 2;
    bool inInitializer = false;
    for (; k < t.size() && !(depth == 0 && t[k].token.is(";")); ++k) {
      const Located::Text& tok = t[k].token;
      if (depth == 0 && tok.kind == TokenKind::Identifier && !inInitializer) constNames.push_back(tok.text);
      if (depth == 0 && tok.is("=")) inInitializer = true;
      if (depth == 0 && tok.is(",")) inInitializer = false;
      if (tok.is("(")) {
        if (inInitializer && t[k - 1].token.kind != TokenKind::Identifier && t[k].offset >= blankedTo) {
          // A parenthesised expression, not a call: its top-level commas.
          int inner = 0;
          size_t lastComma = 0, close = k;
          for (size_t j = k; j < t.size(); ++j) {
            if (t[j].token.is("(")) ++inner;
            else if (t[j].token.is(")") && --inner == 0) {
              close = j;
              break;
            } else if (inner == 1 && t[j].token.is(",")) lastComma = j;
          }
          bool constant = lastComma != 0;
          for (size_t j = k + 1; constant && j < lastComma; ++j) constant = known(t[j].token);
          if (constant && close > lastComma) {
            const size_t from = t[k + 1].offset, to = t[lastComma].offset + 1;
            for (size_t c = from; c < to; ++c)
              if (text[c] != '\n') text[c] = ' ';
            blankedTo = to;
          }
        }
        ++depth;
      } else if (tok.is(")")) {
        --depth;
      }
    }
    i = k;
  }
}

// A struct declared in a function's parameter list has that function's
// scope (ES 1.00 §4.2.2: parameters and body are one scope); glslang puts
// it in the global one. Its first use after the function, or nothing.
const Located* structEscapingItsFunction(const std::vector<Located>& t) {
  int braces = 0, parens = 0;
  for (size_t i = 0; i + 2 < t.size(); ++i) {
    const Located::Text& tok = t[i].token;
    if (tok.is("{")) ++braces;
    else if (tok.is("}")) --braces;
    else if (tok.is("(")) ++parens;
    else if (tok.is(")")) --parens;
    if (!(braces == 0 && parens > 0 && tok.is("struct") && t[i + 1].token.kind == TokenKind::Identifier)) continue;
    // The function ends at its prototype's ';' or its body's closing brace.
    size_t end = i + 2;
    int depth = 0;
    for (; end < t.size(); ++end) {
      if (t[end].token.is("{")) ++depth;
      else if (t[end].token.is("}") && --depth == 0 && parens == 0) break;
      else if (t[end].token.is(")")) --parens;
      else if (t[end].token.is("(")) ++parens;
      else if (t[end].token.is(";") && depth == 0 && parens == 0) break;
    }
    for (size_t k = end + 1; k < t.size(); ++k) {
      if (t[k].token.text != t[i + 1].token.text) continue;
      if (t[k - 1].token.is("struct")) break;  // declared anew, in a scope of its own
      return &t[k];
    }
    i = end;
    braces = 0, parens = 0;
  }
  return nullptr;
}

class ArraySelections : public glslang::TIntermTraverser {
 public:
  bool visitSelection(glslang::TVisit, glslang::TIntermSelection* node) override {
    if (node->getType().isArray() && !found) found = node;
    return true;
  }
  glslang::TIntermSelection* found = nullptr;
};

}  // namespace

bool applyEs100TextRules(PreprocessedSource& source, Stage stage, bool strict, const std::string& file,
                         Diagnostics& diagnostics) {
  if (source.version.number != 100) return true;
  const std::vector<Located> t = tokens(source.text);
  if (stage == Stage::Fragment)
    for (size_t i = 0; i + 1 < t.size(); ++i)
      if (t[i].token.is("invariant") && t[i + 1].token.is("gl_FrontFacing")) {
        diagnostics.push_back({Diagnostic::Severity::Error, file, t[i].line, int(t[i].token.column),
                               "'gl_FrontFacing' cannot be declared invariant (GLSL ES 1.00 §4.6.4: its invariance "
                               "is that of gl_Position)"});
        return false;
      }
  if (const Located* use = structEscapingItsFunction(t)) {
    diagnostics.push_back({Diagnostic::Severity::Error, file, use->line, int(use->token.column),
                           "'" + std::string(use->token.text) + "': undeclared here; a struct declared in a function's "
                           "parameter list belongs to that function's scope (GLSL ES 1.00 §4.2.2)"});
    return false;
  }
  if (strict) rewritePrefixUpdates(t, source.text);
  rewriteConstantSequences(t, source.text);
  return true;
}

bool checkEs100Ast(glslang::TIntermediate& ast, const std::string& file, Diagnostics& diagnostics) {
  if (ast.getVersion() != 100 || !ast.getTreeRoot()) return true;
  ArraySelections selections;
  ast.getTreeRoot()->traverse(&selections);
  if (!selections.found) return true;
  const glslang::TSourceLoc& at = selections.found->getLoc();
  // glslang counts columns from 0; a diagnostic's are from 1.
  diagnostics.push_back({Diagnostic::Severity::Error, file, at.line, at.column + 1,
                         "'?:' cannot select arrays in GLSL ES 1.00 (§5.7)"});
  return false;
}

}  // namespace lanevm::compiler
