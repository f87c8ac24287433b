#include "compiler/preprocess/PreprocessedTokens.h"

#include <charconv>

#include "compiler/frontend/DiagnosticLocator.h"

namespace lanevm::compiler {

using pp::Token;
using pp::TokenKind;

std::vector<LocatedToken> locatedTokens(const std::string& text) {
  std::vector<size_t> lineStarts = {0};
  for (size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') lineStarts.push_back(i + 1);
  pp::Lexer lexer(text, false);
  std::vector<LocatedToken> out;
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

int sourceColumn(std::string_view source, const std::vector<LocatedToken>& t, size_t index) {
  int occurrence = 0;
  for (size_t k = index; k-- > 0 && t[k].line == t[index].line;) occurrence += t[k].token.text == t[index].token.text;
  const int column = locateWord(source, t[index].line, t[index].token.text, occurrence);
  return column ? column : int(t[index].token.column);
}

}  // namespace lanevm::compiler
