// Pass: lanevm's own GLSL preprocessor, in front of glslang's (GLSL ES
// 1.00 and 3.00 §3.3-3.4). It expands every macro and resolves every
// conditional, so glslang is handed text with no macros left and cannot
// recurse on hostile ones: Debian's glslang 12 overflows its stack on
// mutually recursive macros whose arguments run past their expansion.
//
// Expansion follows Prosser's hide-set algorithm, the one C's rescanning
// rules describe, so every macro terminates; the work is bounded by
// Limits::maxPreprocessorTokens (tokens produced by substitution) and the
// depth of argument pre-expansion by Limits::maxNestingDepth.
//
// The output keeps the source's line numbering: each token stays on its
// line (a multi-line macro call stays on the lines it spans), directives
// become empty lines, and #version, #extension, #pragma and #line pass
// through for glslang. #version moves to the first line when comments or
// blank lines come before it, which GLSL ES 3.00 §3.3 allows and glslang
// rejects; a #line after it restores the numbering.
#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "compiler/Diagnostics.h"
#include "compiler/Limits.h"
#include "vm/Reflection.h"

namespace lanevm::compiler {

struct GlslVersion {
  int number = 100;  // no #version means GLSL ES 1.00
  bool es = true;
  std::string profile;  // as written after the number: "es", "core", "compatibility" or ""
};

struct PreprocessOptions {
  std::string fileName = "<source>";
  Limits limits;
  // The #define lines of the macros the implementation predefines for a
  // version (GL_ES, GL_FRAGMENT_PRECISION_HIGH, one per extension), asked
  // for once the #version is known. May be empty.
  std::function<std::string(const GlslVersion&)> predefinedMacros;
  // `\` joins lines in GLSL ES 3.00 and desktop GLSL; this takes it in ES
  // 1.00 too (the WebGL 1.0 profile).
  bool lineContinuationAlways = false;
};

struct PreprocessedSource {
  std::string text;  // for glslang
  GlslVersion version;
  std::string preamble;  // directives glslang reads before the text: the WebGL profile's extensions
};

// False, with errors in `diagnostics`, when the source breaks a preprocessor
// rule or the budget. Warnings (a macro name with "__") may be added either way.
bool preprocess(std::string_view source, const PreprocessOptions& options, PreprocessedSource& out,
                Diagnostics& diagnostics);

}  // namespace lanevm::compiler
