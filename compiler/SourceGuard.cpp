#include "compiler/SourceGuard.h"

#include <cctype>
#include <cstring>
#include <string>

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
          ++i, ++column;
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
          ++i, ++column;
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

GlslVersion sniffVersion(std::string_view s) {
  size_t i = 0;
  // #version may only follow white space and comments.
  while (i < s.size()) {
    if (std::isspace(static_cast<unsigned char>(s[i]))) {
      ++i;
    } else if (s.compare(i, 2, "//") == 0) {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (s.compare(i, 2, "/*") == 0) {
      size_t end = s.find("*/", i + 2);
      i = end == std::string_view::npos ? s.size() : end + 2;
    } else {
      break;
    }
  }
  GlslVersion v;
  if (s.compare(i, 1, "#") != 0) return v;
  ++i;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  if (s.compare(i, 7, "version") != 0) return v;
  i += 7;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  int number = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])) && number < 100000)
    number = number * 10 + (s[i++] - '0');
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  v.number = number;
  v.es = number == 100 || s.compare(i, 2, "es") == 0;
  return v;
}

}  // namespace lanevm::compiler
