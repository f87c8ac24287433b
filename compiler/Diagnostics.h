// A compile error or warning with its place in the source, printed the way
// compilers print them: FILE:LINE:COL: error: MESSAGE.
#pragma once

#include <string>
#include <vector>

namespace lanevm::compiler {

struct Diagnostic {
  enum class Severity { Error, Warning };
  Severity severity = Severity::Error;
  std::string file;
  int line = 0;    // 1-based; 0 when the error has no place (a link error)
  int column = 0;  // 1-based; 0 when unknown
  std::string message;

  std::string str() const;
};

using Diagnostics = std::vector<Diagnostic>;

bool hasErrors(const Diagnostics& diagnostics);
std::string format(const Diagnostics& diagnostics);

}  // namespace lanevm::compiler
