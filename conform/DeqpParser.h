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
  enum class Expect { Pass, CompileFail, LinkFail };
  Expect expect = Expect::Pass;
  std::string version = "100";  // from `version`: "100", "300 es"
  std::vector<std::string> requirements;
  std::vector<DeqpValue> values;
  std::optional<std::string> both, vertex, fragment;
  std::string unsupported;  // set when the case uses what the runner cannot run: it is skipped
};

// Parses a whole file; on a syntax error returns false with "FILE:LINE: why".
bool parseDeqp(const std::string& text, const std::string& fileName, std::vector<DeqpCase>& cases,
               std::string& error);

// Components of a GLSL ES type (float 1, vec3 3, mat2 4), 0 if not a basic type.
int componentCount(const std::string& type);

}  // namespace lanevm::conform
