#include "compiler/Diagnostics.h"

namespace lanevm::compiler {

std::string Diagnostic::str() const {
  std::string out = file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    out += ":" + std::to_string(column > 0 ? column : 1);
  }
  out += severity == Severity::Error ? ": error: " : ": warning: ";
  return out + message;
}

bool hasErrors(const Diagnostics& diagnostics) {
  for (const auto& d : diagnostics)
    if (d.severity == Diagnostic::Severity::Error) return true;
  return false;
}

std::string format(const Diagnostics& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) out += d.str() + "\n";
  return out;
}

}  // namespace lanevm::compiler
