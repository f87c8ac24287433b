#include "compiler/preprocess/PpLexer.h"

#include <cstring>

namespace lanevm::compiler::pp {

namespace {

bool isIdentifierStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdentifierChar(char c) { return isIdentifierStart(c) || isDigit(c); }

// Longest first, so that the first match is the longest.
constexpr const char* kPunctuators[] = {
    "<<=", ">>=", "++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||", "^^", "+=", "-=", "*=",
    "/=", "%=", "&=", "|=", "^=", "##", "+", "-", "*", "/", "%", "<", ">", "=", "!", "~", "&", "|",
    "^", "(", ")", "[", "]", "{", "}", ".", ",", ";", ":", "?", "#",
};

}  // namespace

Lexer::Lexer(std::string_view text, bool lineContinuation) {
  text_.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\r') {
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
      text_ += '\n';
    } else if (c == '\\' && lineContinuation && i + 1 < text.size() && (text[i + 1] == '\n' || text[i + 1] == '\r')) {
      // GLSL ES 3.00 §3.2: a backslash before a newline joins the lines.
      i += (text[i + 1] == '\r' && i + 2 < text.size() && text[i + 2] == '\n') ? 2 : 1;
      continuations_.push_back(text_.size());
    } else {
      text_ += c;
    }
  }
  next_ = scan();
}

Token Lexer::next() {
  Token t = next_;
  if (t.kind != TokenKind::End) lastLine_ = t.line;
  next_ = scan();
  return t;
}

void Lexer::skipSpace(bool& sawSpace, bool& sawNewline) {
  while (pos_ < text_.size()) {
    while (nextContinuation_ < continuations_.size() && continuations_[nextContinuation_] <= pos_) {
      lineStart_ = continuations_[nextContinuation_++];
      ++line_;
    }
    const char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      ++pos_;
      lineStart_ = pos_;
      sawNewline = true;
    } else if (c == ' ' || c == '\t' || c == '\v' || c == '\f') {
      ++pos_;
      sawSpace = true;
    } else if (c == '/' && at(pos_ + 1) == '/') {
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      sawSpace = true;
    } else if (c == '/' && at(pos_ + 1) == '*') {
      // A block comment is one space, even across lines: a directive goes on after it.
      const uint32_t start = line_;
      pos_ += 2;
      while (pos_ < text_.size() && !(text_[pos_] == '*' && at(pos_ + 1) == '/')) {
        if (text_[pos_] == '\n') {
          ++line_;
          lineStart_ = pos_ + 1;
        }
        ++pos_;
      }
      if (pos_ >= text_.size()) {
        unterminatedComment_ = start;
        return;
      }
      pos_ += 2;
      sawSpace = true;
    } else {
      return;
    }
  }
}

Token Lexer::scan() {
  bool space = false, newline = false;
  skipSpace(space, newline);
  if (newline) atLineStart_ = true;
  lines_ = std::max(lines_, line_);
  Token t;
  t.line = line_;
  t.column = uint32_t(pos_ - lineStart_ + 1);
  t.spaceBefore = space || newline;
  t.startsLine = atLineStart_;
  if (pos_ >= text_.size()) return t;  // End
  atLineStart_ = false;

  const size_t start = pos_;
  const char c = text_[pos_];
  if (isIdentifierStart(c)) {
    while (isIdentifierChar(at(pos_))) ++pos_;
    t.kind = TokenKind::Identifier;
  } else if (isDigit(c) || (c == '.' && isDigit(at(pos_ + 1)))) {
    // A preprocessing number takes every letter, digit and dot that follows,
    // and a sign after an exponent's e: "1e" stays one (invalid) number and
    // is never split into 1 and a macro e. Hex numbers have no exponent.
    const bool hex = c == '0' && (at(pos_ + 1) == 'x' || at(pos_ + 1) == 'X');
    ++pos_;
    while (true) {
      const char d = at(pos_);
      if (!hex && (d == 'e' || d == 'E') && (at(pos_ + 1) == '+' || at(pos_ + 1) == '-')) pos_ += 2;
      else if (isIdentifierChar(d) || d == '.') ++pos_;
      else break;
    }
    t.kind = TokenKind::Number;
  } else {
    t.kind = TokenKind::Invalid;
    pos_ = start + 1;
    for (const char* p : kPunctuators)
      if (text_.compare(start, std::strlen(p), p) == 0) {
        t.kind = TokenKind::Punctuator;
        pos_ = start + std::strlen(p);
        break;
      }
  }
  t.text = std::string_view(text_).substr(start, pos_ - start);
  return t;
}

}  // namespace lanevm::compiler::pp
