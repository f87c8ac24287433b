#include "compiler/frontend/SourceGuard.h"

#include <cctype>
#include <cstring>
#include <string>
#include <unordered_map>
#include <vector>

#include "compiler/preprocess/PpLexer.h"
#include "vm/CheckedMath.h"

namespace lanevm::compiler {

namespace {

Diagnostic errorAt(const std::string& file, int line, int column, std::string message) {
  return Diagnostic{Diagnostic::Severity::Error, file, line, column, std::move(message)};
}

bool isTextByte(unsigned char c) {
  return c >= 0x20 ? c != 0x7f : (c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f');
}

}  // namespace

bool checkSource(std::string_view source, const Limits& limits, const std::string& file,
                 Diagnostics& diagnostics) {
  if (source.size() > limits.maxSourceBytes) {
    diagnostics.push_back(errorAt(file, 0, 0,
        "source is " + std::to_string(source.size()) + " bytes, over the limit maxSourceBytes = " +
        std::to_string(limits.maxSourceBytes)));
    return false;
  }
  return checkText(source, limits, file, diagnostics);
}

bool checkText(std::string_view source, const Limits& limits, const std::string& file, Diagnostics& diagnostics) {
  int line = 1, column = 1;
  uint32_t depth = 0;
  uint32_t operators = 0;  // in the current statement: bounds the depth of its expression tree
  int commentLine = 0, commentColumn = 0;
  enum { Code, LineComment, BlockComment } state = Code;
  for (size_t i = 0; i < source.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(source[i]);
    const char next = i + 1 < source.size() ? source[i + 1] : '\0';
    if (!isTextByte(c)) {
      char hex[8];
      snprintf(hex, sizeof hex, "0x%02x", c);
      diagnostics.push_back(errorAt(file, line, column,
          std::string("source is not text: byte ") + hex + " is not allowed in GLSL"));
      return false;
    }
    switch (state) {
      case Code:
        if (c == '/' && next == '/') {
          state = LineComment;
        } else if (c == '/' && next == '*') {
          state = BlockComment;
          commentLine = line;
          commentColumn = column;
          ++i;
          ++column;
        } else if (c == ';' || c == '{' || c == '}') {
          operators = 0;
        } else if (std::strchr("+-*/%<>=!&|^?:~,", c) != nullptr ||
                   (c == '.' && !std::isdigit(static_cast<unsigned char>(next)) &&
                    !(i > 0 && std::isdigit(static_cast<unsigned char>(source[i - 1]))))) {
          if (++operators > limits.maxStatementOperators) {
            diagnostics.push_back(errorAt(file, line, column,
                "statement has more operators than the limit maxStatementOperators = " +
                std::to_string(limits.maxStatementOperators)));
            return false;
          }
        }
        if (c == '(' || c == '[' || c == '{') {
          if (++depth > limits.maxNestingDepth) {
            diagnostics.push_back(errorAt(file, line, column,
                "nesting of brackets, parentheses and braces is over the limit maxNestingDepth = " +
                std::to_string(limits.maxNestingDepth)));
            return false;
          }
        } else if ((c == ')' || c == ']' || c == '}') && depth > 0) {
          --depth;
        }
        break;
      case LineComment:
        if (c == '\n') state = Code;
        break;
      case BlockComment:
        if (c == '*' && next == '/') {
          state = Code;
          ++i;
          ++column;
        }
        break;
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  if (state == BlockComment) {
    diagnostics.push_back(errorAt(file, commentLine, commentColumn, "unterminated /* comment"));
    return false;
  }
  return true;
}

namespace {

// Members of each struct declared in the text, nested ones counted.
class StructCounter {
 public:
  StructCounter(std::string_view text, uint32_t limit) : lexer_(text, false), limit_(limit) {
    while (lexer_.peek().kind != pp::TokenKind::End) tokens_.push_back(lexer_.next());
  }

  // The first struct over the limit, or null.
  const pp::Token* run() {
    for (pos_ = 0; pos_ < tokens_.size() && over_ == nullptr;)
      if (tokens_[pos_++].is("struct")) members();
    return over_;
  }
  uint64_t count() const { return overCount_; }
  const std::string& name() const { return overName_; }

 private:
  // After `struct`: its members, each nested struct's counted in.
  uint64_t members() {
    const pp::Token& keyword = tokens_[pos_ - 1];
    std::string name;
    if (pos_ < tokens_.size() && tokens_[pos_].kind == pp::TokenKind::Identifier) name = tokens_[pos_++].text;
    if (pos_ >= tokens_.size() || !tokens_[pos_].is("{")) return known(name);
    ++pos_;
    uint64_t total = 0;
    while (pos_ < tokens_.size() && !tokens_[pos_].is("}") && over_ == nullptr) {
      // One member declaration: its type's members, once per declarator.
      uint64_t each = 0, declarators = 1;
      int brackets = 0;
      bool typed = false;
      while (pos_ < tokens_.size() && !tokens_[pos_].is(";") && !tokens_[pos_].is("}") && over_ == nullptr) {
        const pp::Token& t = tokens_[pos_++];
        if (t.is("struct")) {
          each = members();
          typed = true;
        } else if (!typed && t.kind == pp::TokenKind::Identifier && counts_.count(std::string(t.text))) {
          each = counts_[std::string(t.text)];
          typed = true;
        } else if (t.is("[")) ++brackets;
        else if (t.is("]")) --brackets;
        else if (t.is(",") && brackets == 0) ++declarators;
      }
      total = saturatingAdd(total, saturatingMul(declarators, saturatingAdd(each, uint64_t(1))));
      if (pos_ < tokens_.size() && tokens_[pos_].is(";")) ++pos_;
    }
    if (pos_ < tokens_.size()) ++pos_;  // '}'
    if (total > limit_ && over_ == nullptr) {
      over_ = &keyword;
      overCount_ = total;
      overName_ = name;
    }
    if (!name.empty()) counts_[name] = total;
    return total;
  }
  uint64_t known(const std::string& name) const {
    auto it = counts_.find(name);
    return it == counts_.end() ? 0 : it->second;
  }

  pp::Lexer lexer_;  // holds the text the tokens point into
  uint32_t limit_;
  std::vector<pp::Token> tokens_;
  std::unordered_map<std::string, uint64_t> counts_;
  size_t pos_ = 0;
  const pp::Token* over_ = nullptr;
  uint64_t overCount_ = 0;
  std::string overName_;
};

}  // namespace

bool checkStructs(std::string_view text, const Limits& limits, const std::string& file, Diagnostics& diagnostics) {
  StructCounter counter(text, limits.maxStructMembers);
  const pp::Token* over = counter.run();
  if (over == nullptr) return true;
  diagnostics.push_back(errorAt(file, int(over->line), int(over->column),
      "struct " + (counter.name().empty() ? std::string() : "'" + counter.name() + "' ") + "has " +
      std::to_string(counter.count()) +
      " members, those of its nested structs counted, over the limit maxStructMembers = " +
      std::to_string(limits.maxStructMembers)));
  return false;
}

}  // namespace lanevm::compiler
