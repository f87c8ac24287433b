// glslang reports a line but no column. The locator finds the column on that
// line from what the message names: the quoted token, the keyword of an
// Appendix A loop rule, the loop index that is modified, or the index
// expression of a non-constant array access.
#pragma once

#include <string_view>

namespace lanevm::compiler {

// 1-based column on 1-based `line` of `source`; the first non-blank column
// when nothing better is found.
int locateColumn(std::string_view source, int line, std::string_view token,
                 std::string_view message);

// The 1-based column of the `occurrence`-th (from 0) whole word `word` on
// `line`, or 0 when the line has fewer.
int locateWord(std::string_view source, int line, std::string_view word, int occurrence);

// Where a global variable is declared: the first line that names it together
// with a storage qualifier. glslang keeps no place for its interface
// variables. Returns false when no such line exists.
bool locateDeclaration(std::string_view source, std::string_view name, int& line, int& column);

}  // namespace lanevm::compiler
