// The preprocessor's tokens (GLSL ES 1.00 and 3.00 §3): identifiers,
// numbers, punctuators, and any character GLSL does not allow, kept as an
// Invalid token so that only text the preprocessor keeps is an error.
// Comments become white space; line continuations (ES 3.00 and desktop GLSL)
// join lines before anything else, as the spec's phases say.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace lanevm::compiler::pp {

enum class TokenKind : uint8_t { Identifier, Number, Punctuator, Invalid, End };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string_view text;
  uint32_t line = 0;        // physical source line the token is on (1-based)
  uint32_t column = 0;      // 1-based
  bool startsLine = false;  // first token of its line: a '#' here begins a directive
  bool spaceBefore = false; // white space or a comment before it
  bool fromSource = true;   // false for a token of a macro's replacement list
  uint32_t hideSet = 0;     // the macros it may not expand again (see HideSets); 0 is none

  bool is(std::string_view s) const { return kind != TokenKind::End && text == s; }
};

class Lexer {
 public:
  // The lexer keeps its own copy of the text: it must outlive its tokens.
  Lexer(std::string_view text, bool lineContinuation);

  const Token& peek() const { return next_; }
  Token next();
  // The line of the token next() returned last: where a macro call ends.
  uint32_t lastLine() const { return lastLine_; }
  // Physical lines in the text: the last token's line or more.
  uint32_t lineCount() const { return lines_; }
  // An unterminated block comment ends the text; its line, or 0.
  uint32_t unterminatedCommentLine() const { return unterminatedComment_; }

 private:
  Token scan();
  void skipSpace(bool& sawSpace, bool& sawNewline);
  char at(size_t i) const { return i < text_.size() ? text_[i] : '\0'; }

  std::string text_;  // CR LF and lone CR made LF; continuations removed
  std::vector<size_t> continuations_;  // offsets in text_ where a continuation was removed
  size_t nextContinuation_ = 0;
  size_t pos_ = 0;
  uint32_t line_ = 1;
  size_t lineStart_ = 0;  // offset of the current line's first character
  uint32_t lastLine_ = 1;
  uint32_t lines_ = 1;
  uint32_t unterminatedComment_ = 0;
  bool atLineStart_ = true;
  Token next_;
};

}  // namespace lanevm::compiler::pp
