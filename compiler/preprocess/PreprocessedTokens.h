// The preprocessed text as tokens, for the rules checked on it before
// glslang parses (Es100Rules, WebGl1Profile): each token with its offset in
// the text and its line as the source numbers it (the preprocessor writes
// `#line` where lines moved). Directives are left out.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/preprocess/PpLexer.h"

namespace lanevm::compiler {

struct LocatedToken {
  struct Text {
    std::string text;  // its own copy: the lexer's is gone when the tokens are used
    pp::TokenKind kind;
    uint32_t column;
    bool is(std::string_view s) const { return text == s; }
  } token;
  size_t offset;
  int line;
};

std::vector<LocatedToken> locatedTokens(const std::string& text);

// A name's column in the source, where t[index].token.column is its column
// in the preprocessed text (which spaces tokens anew): the same occurrence
// of the name on its line.
int sourceColumn(std::string_view source, const std::vector<LocatedToken>& t, size_t index);

}  // namespace lanevm::compiler
