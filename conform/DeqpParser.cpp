#include "conform/DeqpParser.h"

#include <cctype>
#include <cstdlib>
#include <map>

namespace lanevm::conform {

int componentCount(const std::string& t) {
  static const std::map<std::string, int> sizes = {
      {"float", 1}, {"vec2", 2}, {"vec3", 3}, {"vec4", 4},  {"int", 1},   {"ivec2", 2}, {"ivec3", 3},
      {"ivec4", 4}, {"bool", 1}, {"bvec2", 2}, {"bvec3", 3}, {"bvec4", 4}, {"uint", 1},  {"uvec2", 2},
      {"uvec3", 3}, {"uvec4", 4}, {"mat2", 4}, {"mat3", 9},  {"mat4", 16}, {"mat2x3", 6}, {"mat2x4", 8},
      {"mat3x2", 6}, {"mat3x4", 12}, {"mat4x2", 8}, {"mat4x3", 12}};
  auto it = sizes.find(t);
  return it == sizes.end() ? 0 : it->second;
}

namespace {

// Imports nest no deeper than this (a file that imports itself stops here).
constexpr int kMaxImportDepth = 16;

class Parser {
 public:

  Parser(const std::string& text, const std::string& file, FileReader readFile, std::vector<std::string> groups,
         int depth)
      : s_(text), file_(file), readFile_(readFile), groups_(std::move(groups)), depth_(depth) {}

  bool parse(std::vector<DeqpCase>& cases, std::string& error) {
    const size_t outerGroups = groups_.size();
    try {
      while (moreAfterSpace()) {
        const std::string word = identifier();
        if (word == "group") {
          groups_.push_back(identifier());
          stringLiteral();  // the group's description
        } else if (word == "case") {
          cases.push_back(parseCase());
        } else if (word == "import") {
          importFile(stringLiteral(), cases);
        } else if (word == "end") {
          if (groups_.size() == outerGroups) fail("'end' without a group");
          groups_.pop_back();
        } else {
          fail("expected group, case, import or end, found '" + word + "'");
        }
      }
      if (groups_.size() != outerGroups) fail("group '" + groups_.back() + "' has no end");
    } catch (const std::string& why) {
      error = why;
      return false;
    }
    return true;
  }

 private:
  [[noreturn]] void fail(const std::string& why) const { throw file_ + ":" + std::to_string(line_) + ": " + why; }
  bool atEnd() const { return at_ >= s_.size(); }
  char peek() const { return atEnd() ? '\0' : s_[at_]; }
  void advance() {
    if (s_[at_++] == '\n') ++line_;
  }
  // The next character, consumed: an escape decoded.
  char take() {
    if (peek() == '\\') return escaped();
    const char c = peek();
    advance();
    return c;
  }
  // Whether anything but space and comments is left, skipping them.
  bool moreAfterSpace() {
    skipSpace();
    return !atEnd();
  }
  void skipSpace() {
    for (;;) {
      while (!atEnd() && std::isspace(static_cast<unsigned char>(peek()))) advance();
      if (peek() != '#') return;
      while (!atEnd() && peek() != '\n') advance();
    }
  }
  bool lookingAt(const std::string& t) {
    skipSpace();
    return s_.compare(at_, t.size(), t) == 0;
  }
  void expect(const std::string& t) {
    if (!lookingAt(t)) fail("expected '" + t + "'");
    for (size_t i = 0; i < t.size(); ++i) advance();
  }
  std::string identifier() {
    skipSpace();
    std::string id;
    while (!atEnd() && (std::isalnum(static_cast<unsigned char>(peek())) || peek() == '_' || peek() == '.')) {
      id += s_[at_];
      advance();
    }
    if (id.empty()) fail(std::string("expected a name, found '") + peek() + "'");
    return id;
  }
  // An escape in a string or a source: \n, \t, or the character itself.
  char escaped() {
    advance();  // the backslash
    if (atEnd()) fail("a string ends in a backslash");
    const char c = peek();
    advance();
    return c == 'n' ? '\n' : c == 't' ? '\t' : c;
  }
  // "text" or 'text' on one line, with escapes.
  std::string stringLiteral() {
    skipSpace();
    const char close = peek();
    if (close != '"' && close != '\'') fail("expected a string");
    advance();
    std::string text;
    while (!atEnd() && peek() != close && peek() != '\n') text += take();
    if (peek() != close) fail("a string is never closed");
    advance();
    return text;
  }
  // ""source"", normalised as dEQP does: spaces and one newline after the
  // opening quotes go, escapes are decoded, and the first line's
  // indentation (a tab counting 4) comes off every line.
  std::string sourceBlock() {
    if (!lookingAt("\"\"")) fail("expected a \"\" source");
    expect("\"\"");
    while (peek() == ' ') advance();
    if (peek() == '\r') advance();
    if (peek() == '\n') advance();
    std::string raw;
    while (!(peek() == '"' && at_ + 1 < s_.size() && s_[at_ + 1] == '"')) {
      if (atEnd()) fail("a \"\" source is never closed");
      raw += take();
    }
    expect("\"\"");
    int indent = 0;
    for (size_t i = 0; i < raw.size() && std::isspace(static_cast<unsigned char>(raw[i])); ++i) indent += raw[i] == '\t' ? 4 : 1;
    std::string out;
    bool lineStart = true;
    int omitted = 0;
    for (size_t i = 0; i < raw.size(); ++i) {
      const char c = raw[i];
      if (lineStart && omitted < indent && (c == ' ' || c == '\t')) {
        omitted += c == '\t' ? 4 : 1;
      } else if (c == '\r' || c == '\n') {
        if (c == '\r' && i + 1 < raw.size() && raw[i + 1] == '\n') ++i;
        out += '\n';
        lineStart = true;
        omitted = 0;
      } else {
        out += c;
        lineStart = false;
      }
    }
    return out;
  }
  // Past the `end` of the case being read, after an item that did not parse:
  // strings, sources and braces skipped whole, nested pipeline_program blocks counted.
  void skipToCaseEnd() {
    int open = 1;
    while (moreAfterSpace()) {
      if (lookingAt("\"\"")) {
        try {
          sourceBlock();
        } catch (const std::string&) {
          return;  // an unclosed source runs to the end of the file
        }
      } else if (peek() == '"' || peek() == '\'') {
        const char close = peek();
        advance();
        while (!atEnd() && peek() != close && peek() != '\n') advance();
        if (!atEnd()) advance();
      } else if (std::isalpha(static_cast<unsigned char>(peek()))) {
        const std::string word = identifier();
        if (word == "pipeline_program") ++open;
        if (word == "end" && --open == 0) return;
      } else {
        advance();
      }
    }
  }
  void importFile(const std::string& name, std::vector<DeqpCase>& cases) {
    const size_t slash = file_.find_last_of('/');
    const std::string path = (slash == std::string::npos ? "" : file_.substr(0, slash + 1)) + name;
    std::string text;
    if (!readFile_ || !readFile_(path, text)) fail("cannot import '" + path + "'");
    if (depth_ >= kMaxImportDepth) fail("imports nest deeper than " + std::to_string(kMaxImportDepth));
    std::string error;
    if (!Parser(text, path, readFile_, groups_, depth_ + 1).parse(cases, error)) throw error;
  }
  std::string restOfLine() {
    while (!atEnd() && (peek() == ' ' || peek() == '\t')) advance();
    std::string text;
    while (!atEnd() && peek() != '\n' && peek() != '#') {
      text += s_[at_];
      advance();
    }
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    return text;
  }

  double number() {
    skipSpace();
    const char* begin = s_.c_str() + at_;
    char* end = nullptr;
    const double v = std::strtod(begin, &end);
    if (end == begin) fail("expected a number");
    for (const char* p = begin; p < end; ++p) advance();
    return v;
  }

  // One value: a number, true/false, or type(args) with a single argument
  // broadcast to every component (and onto a matrix's diagonal).
  std::vector<double> valueOf(const std::string& type) {
    const int n = componentCount(type);
    skipSpace();
    if (lookingAt("true") || lookingAt("false")) {
      const bool b = lookingAt("true");
      identifier();
      return std::vector<double>(size_t(n), b ? 1.0 : 0.0);
    }
    if (std::isalpha(static_cast<unsigned char>(peek()))) {
      const std::string ctor = identifier();
      if (componentCount(ctor) != n) fail("a " + ctor + " value for a " + type);
      expect("(");
      std::vector<double> args;
      while (!lookingAt(")")) {
        if (!args.empty()) expect(",");
        if (lookingAt("true") || lookingAt("false")) args.push_back(identifier() == "true" ? 1.0 : 0.0);
        else args.push_back(number());
      }
      expect(")");
      if (args.size() == size_t(n)) return args;
      if (args.size() != 1) fail(std::to_string(args.size()) + " components for a " + type);
      if (type.rfind("mat", 0) != 0) return std::vector<double>(size_t(n), args[0]);
      const int columns = type[3] - '0', rows = type.size() > 4 ? type[5] - '0' : columns;
      std::vector<double> m(size_t(n), 0.0);
      for (int c = 0; c < columns && c < rows; ++c) m[size_t(c * rows + c)] = args[0];
      return m;
    }
    const double v = number();
    if (n != 1) fail("a single number for a " + type);
    return {v};
  }

  // Skips the rest of a value the runner cannot use, up to its ';'.
  void skipValue() {
    while (!atEnd() && peek() != ';') advance();
    expect(";");
  }

  // A value, or nothing with `unsupported` set (the case is then skipped).
  std::optional<DeqpValue> parseValue(DeqpValue::Storage storage, std::string& unsupported) {
    DeqpValue v;
    v.storage = storage;
    v.type = identifier();
    if (!componentCount(v.type)) {
      unsupported = "values of type '" + v.type + "' are not supported by this runner";
      skipValue();
      return std::nullopt;
    }
    v.name = valueName();
    if (lookingAt("[")) {
      unsupported = "array values ('" + v.name + "[...]') are not supported by this runner";
      skipValue();
      return std::nullopt;
    }
    expect("=");
    if (lookingAt("[")) {
      expect("[");
      for (;;) {
        v.samples.push_back(valueOf(v.type));
        if (lookingAt("]")) break;
        expect("|");
      }
      expect("]");
    } else {
      v.samples.push_back(valueOf(v.type));
    }
    expect(";");
    return v;
  }

  // A value's name: an identifier, or a string ("s.member", "a[1]").
  std::string valueName() {
    skipSpace();
    return peek() == '"' || peek() == '\'' ? stringLiteral() : identifier();
  }

  void parseItem(DeqpCase& c, const std::string& word, bool& valuesSeen) {
    using E = DeqpCase::Expect;
    if (word == "desc") {
      c.description = stringLiteral();
    } else if (word == "expect") {
      static const std::map<std::string, E> kExpectations = {
          {"pass", E::Pass}, {"compile_fail", E::CompileFail}, {"link_fail", E::LinkFail},
          {"compile_or_link_fail", E::CompileOrLinkFail}, {"build_successful", E::BuildSuccessful},
          {"validation_fail", E::ValidationFail}};
      const std::string e = identifier();
      const auto it = kExpectations.find(e);
      if (it == kExpectations.end()) fail("unknown expectation '" + e + "'");
      c.expect = it->second;
    } else if (word == "output_color") {
      c.outputColor = identifier();
      if (!componentCount(c.outputColor)) fail("output_color of type '" + c.outputColor + "'");
    } else if (word == "version") {
      c.version = restOfLine();
      if (c.version.empty()) fail("version without a number");
    } else if (word == "require") {
      c.requirements.push_back(restOfLine());
    } else if (word == "values") {
      if (valuesSeen) fail("a second values block");
      valuesSeen = true;
      expect("{");
      while (!lookingAt("}")) {
        const std::string storage = identifier();
        std::optional<DeqpValue> v;
        if (storage == "input") v = parseValue(DeqpValue::Storage::Input, c.unsupported);
        else if (storage == "output") v = parseValue(DeqpValue::Storage::Output, c.unsupported);
        else if (storage == "uniform") v = parseValue(DeqpValue::Storage::Uniform, c.unsupported);
        else fail("expected input, output or uniform, found '" + storage + "'");
        if (v) c.values.push_back(std::move(*v));
      }
      expect("}");
    } else if (word == "both") {
      if (c.both) fail("a second both source");
      c.both = sourceBlock();
    } else if (word == "vertex") {
      c.vertex.push_back(sourceBlock());
    } else if (word == "fragment") {
      c.fragment.push_back(sourceBlock());
    } else if (word == "tessellation_control" || word == "tessellation_evaluation" || word == "geometry") {
      sourceBlock();
      c.unsupported = word + " shaders are not supported (lanevm runs vertex and fragment shaders)";
    } else if (word == "pipeline_program") {
      skipToCaseEnd();  // to the pipeline's own end
      c.unsupported = "separable program pipelines (pipeline_program) are not supported";
    } else {
      fail("unknown case item '" + word + "'");
    }
  }

  // A case without a `version` line is in the version its first source's
  // #version names, as dEQP reads it; 100 without one.
  static std::string sourceVersion(const DeqpCase& c) {
    const std::string* source = c.both ? &*c.both : !c.vertex.empty() ? &c.vertex[0] : !c.fragment.empty() ? &c.fragment[0] : nullptr;
    if (!source) return c.version;
    size_t at = source->find_first_not_of(" \t\r\n");
    if (at == std::string::npos || (*source)[at] != '#') return c.version;
    at = source->find_first_not_of(" \t", at + 1);
    if (at == std::string::npos || source->compare(at, 7, "version") != 0) return c.version;
    const size_t from = source->find_first_not_of(" \t", at + 7), to = source->find_first_of("\r\n", at);
    if (from == std::string::npos || from >= to) return c.version;
    std::string version = source->substr(from, to == std::string::npos ? std::string::npos : to - from);
    version.erase(version.find_last_not_of(" \t") + 1);
    return version;
  }

  DeqpCase parseCase() {
    DeqpCase c;
    c.line = line_;
    c.file = file_;
    std::string name;
    for (const auto& g : groups_) name += g + ".";
    c.name = name + identifier();
    bool valuesSeen = false, versionSeen = false;
    try {
      for (;;) {
        const std::string word = identifier();
        if (word == "end") break;
        versionSeen = versionSeen || word == "version";
        parseItem(c, word, valuesSeen);
      }
    } catch (const std::string& why) {
      c.malformed = why;
      skipToCaseEnd();
      return c;
    }
    const std::string at = file_ + ":" + std::to_string(c.line) + ": case " + c.name;
    size_t samples = 0;
    for (const auto& v : c.values) {
      if (v.samples.size() > 1 && samples > 1 && v.samples.size() != samples)
        c.malformed = at + ": values have different sample counts";
      samples = std::max(samples, v.samples.size());
    }
    if (!versionSeen) c.version = sourceVersion(c);
    if (c.both && (!c.vertex.empty() || !c.fragment.empty())) c.malformed = at + ": 'both' cannot be mixed with other stages";
    if (!c.both && (c.vertex.empty() || c.fragment.empty()) && c.unsupported.empty())
      c.malformed = at + " has no both source, nor vertex and fragment";
    return c;
  }

  const std::string& s_;
  const std::string& file_;
  const FileReader readFile_;
  std::vector<std::string> groups_;
  const int depth_;
  size_t at_ = 0;
  int line_ = 1;
};

}  // namespace

bool parseDeqp(const std::string& text, const std::string& fileName, std::vector<DeqpCase>& cases,
               std::string& error, FileReader readFile) {
  return Parser(text, fileName, readFile, {}, 0).parse(cases, error);
}

}  // namespace lanevm::conform
