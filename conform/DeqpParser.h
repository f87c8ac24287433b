// dEQP's shader-library format (.test files): groups of cases, each with
// value blocks (inputs, outputs, uniforms, one sample per `|`), sources
// (`both`, or `vertex` and `fragment`), an expectation and requirements.
// The parser knows the format, not the files: any case library of this
// format parses.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace lanevm::conform {

struct DeqpValue {
  enum class Storage { Input, Output, Uniform };
  Storage storage = Storage::Input;
  std::string type;  // GLSL ES type name: "float", "ivec3", "mat2", "bvec4", ...
  std::string name;
  // One list per sample: the value's components, matrices column after
  // column; bools are 0 or 1, ints exact.
  std::vector<std::vector<double>> samples;
};

struct DeqpCase {
  std::string name;  // group.subgroup.case
  std::string file;
  int line = 0;
  std::string description;
  // pass; compile_fail; link_fail; compile_or_link_fail; build_successful
  // (compiles and links, nothing runs); validation_fail (glValidateProgram).
  enum class Expect { Pass, CompileFail, LinkFail, CompileOrLinkFail, BuildSuccessful, ValidationFail };
  Expect expect = Expect::Pass;
  std::string version = "100";  // from `version` ("100", "300 es"), or else the sources' #version
  // Each `require`, as written: "full_glsl_es_100_support",
  // "extension { "GL_A" | "GL_B" } in { vertex }", "limit "GL_X" > 0".
  std::vector<std::string> requirements;
  std::string outputColor;  // `output_color vec4`: the fragment colour's format; empty: the default
  std::vector<DeqpValue> values;
  // Sources as dEQP normalises them: the first line if empty and the first
  // line's indentation removed from every line, escapes decoded. A stage
  // may have several (they link as one).
  std::optional<std::string> both;
  std::vector<std::string> vertex, fragment;
  std::string unsupported;  // set when the case uses what the runner cannot run: it is skipped
  std::string malformed;    // "FILE:LINE: why" when an item of the case does not parse: the case fails
};

// Parses a whole file; on a syntax error outside a case returns false with
// "FILE:LINE: why". A case whose items do not parse is kept, `malformed`
// set, and parsing goes on after its `end`. `import "FILE"` reads FILE
// relative to `fileName`'s folder through `readFile` (false: not there).
using FileReader = bool (*)(const std::string& path, std::string& text);
bool parseDeqp(const std::string& text, const std::string& fileName, std::vector<DeqpCase>& cases,
               std::string& error, FileReader readFile = nullptr);

// Components of a GLSL ES type (float 1, vec3 3, mat2 4), 0 if not a basic type.
int componentCount(const std::string& type);

}  // namespace lanevm::conform
