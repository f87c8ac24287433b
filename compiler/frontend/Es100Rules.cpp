#include "compiler/frontend/Es100Rules.h"

#include <glslang/MachineIndependent/localintermediate.h>

#include <algorithm>
#include <vector>

#include "compiler/preprocess/PreprocessedTokens.h"

namespace lanevm::compiler {

namespace {

using pp::Token;
using pp::TokenKind;

// `for ( init ; condition ; ++i )`: the update's prefix form, rewritten in place.
void rewritePrefixUpdates(const std::vector<LocatedToken>& t, std::string& text) {
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    if (!t[i].token.is("for") || !t[i + 1].token.is("(")) continue;
    int depth = 0, semicolons = 0;
    for (size_t k = i + 1; k < t.size(); ++k) {
      const LocatedToken::Text& tok = t[k].token;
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

// What a constant operand of `,` may be built of: anything but
// assignments, and no names but constructors, literals, built-in constants
// and the shader's const names.
class ConstantOperands {
 public:
  void addConst(const std::string& name) { names_.push_back(name); }
  bool accepts(const LocatedToken::Text& tok) const {
    static const char* const kWrites[] = {"=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "|=", "^=", "++", "--"};
    if (tok.kind != TokenKind::Identifier)
      return std::none_of(std::begin(kWrites), std::end(kWrites), [&](const char* w) { return tok.is(w); });
    return isTypeKeyword(tok.text) || tok.is("true") || tok.is("false") || tok.text.rfind("gl_Max", 0) == 0 ||
           std::find(names_.begin(), names_.end(), tok.text) != names_.end();
  }

 private:
  std::vector<std::string> names_;
};

// `( a, b, c )` opening at t[open]: when every left operand is constant,
// they are blanked to spaces, so `c` is left and columns stay.
void blankConstantLeftOperands(const std::vector<LocatedToken>& t, size_t open, const ConstantOperands& constants,
                               std::string& text, size_t& blankedTo) {
  if (t[open].offset < blankedTo) return;
  int inner = 0;
  size_t lastComma = 0, close = open;
  for (size_t j = open; j < t.size(); ++j) {
    if (t[j].token.is("(")) ++inner;
    else if (t[j].token.is(")") && --inner == 0) {
      close = j;
      break;
    } else if (inner == 1 && t[j].token.is(",")) lastComma = j;
  }
  bool constant = lastComma != 0;
  for (size_t j = open + 1; constant && j < lastComma; ++j) constant = constants.accepts(t[j].token);
  if (!constant || close <= lastComma) return;
  const size_t from = t[open + 1].offset, to = t[lastComma].offset + 1;
  for (size_t c = from; c < to; ++c)
    if (text[c] != '\n') text[c] = ' ';
  blankedTo = to;
}

// ES 1.00 §4.3.3: an operator on constant expressions is one, the sequence
// operator included (ES 3.00 took it out, and glslang applies that rule to
// ES 1.00 too). So a parenthesised `(a, b)` whose left operands are
// constant is rewritten `b` where glslang wants a constant expression: in a
// const initializer, and as an array's size (`float a[(2, 3)]`).
void rewriteConstantSequences(const std::vector<LocatedToken>& t, std::string& text) {
  ConstantOperands constants;
  size_t blankedTo = 0;
  for (size_t i = 0; i + 2 < t.size(); ++i) {
    if (t[i].token.is("[") && t[i + 1].token.is("(")) {
      blankConstantLeftOperands(t, i + 1, constants, text, blankedTo);
      continue;
    }
    if (!t[i].token.is("const") || !isTypeKeyword(t[i + 1].token.text)) continue;
    // The declarators up to the ';': each NAME [= initializer].
    int depth = 0;
    size_t k = i + 2;
    bool inInitializer = false;
    for (; k < t.size() && !(depth == 0 && t[k].token.is(";")); ++k) {
      const LocatedToken::Text& tok = t[k].token;
      if (depth == 0 && tok.kind == TokenKind::Identifier && !inInitializer) constants.addConst(tok.text);
      if (depth == 0 && tok.is("=")) inInitializer = true;
      if (depth == 0 && tok.is(",")) inInitializer = false;
      if (tok.is("(")) {
        // A parenthesised expression, not a call: its top-level commas.
        if (inInitializer && t[k - 1].token.kind != TokenKind::Identifier)
          blankConstantLeftOperands(t, k, constants, text, blankedTo);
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
const LocatedToken* structEscapingItsFunction(const std::vector<LocatedToken>& t) {
  int braces = 0, parens = 0;
  for (size_t i = 0; i + 2 < t.size(); ++i) {
    const LocatedToken::Text& tok = t[i].token;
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
    braces = 0;
    parens = 0;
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

bool applyEs100TextRules(PreprocessedSource& preprocessed, std::string_view source, Stage stage, bool strict,
                         const std::string& file, Diagnostics& diagnostics) {
  if (preprocessed.version.number != 100) return true;
  const std::vector<LocatedToken> t = locatedTokens(preprocessed.text);
  const auto column = [&](const LocatedToken* token) { return sourceColumn(source, t, size_t(token - t.data())); };
  if (stage == Stage::Fragment)
    for (size_t i = 0; i + 1 < t.size(); ++i)
      if (t[i].token.is("invariant") && t[i + 1].token.is("gl_FrontFacing")) {
        diagnostics.push_back({Diagnostic::Severity::Error, file, t[i].line, column(&t[i]),
                               "'gl_FrontFacing' cannot be declared invariant (GLSL ES 1.00 §4.6.4: its invariance "
                               "is that of gl_Position)"});
        return false;
      }
  if (const LocatedToken* use = structEscapingItsFunction(t)) {
    diagnostics.push_back({Diagnostic::Severity::Error, file, use->line, column(use),
                           "'" + std::string(use->token.text) + "': undeclared here; a struct declared in a function's "
                           "parameter list belongs to that function's scope (GLSL ES 1.00 §4.2.2)"});
    return false;
  }
  if (strict) rewritePrefixUpdates(t, preprocessed.text);
  rewriteConstantSequences(t, preprocessed.text);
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
