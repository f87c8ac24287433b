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

class Parser {
 public:
  Parser(const std::string& text, const std::string& file) : s_(text), file_(file) {}

  bool parse(std::vector<DeqpCase>& cases, std::string& error) {
    try {
      while (skipSpace(), !atEnd()) {
        const std::string word = identifier();
        if (word == "group") {
          groups_.push_back(identifier());
          quoted();  // the group's description
        } else if (word == "case") {
          cases.push_back(parseCase());
        } else if (word == "end") {
          if (groups_.empty()) fail("'end' without a group");
          groups_.pop_back();
        } else {
          fail("expected group, case or end, found '" + word + "'");
        }
      }
      if (!groups_.empty()) fail("group '" + groups_.back() + "' has no end");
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
    while (!atEnd() && (std::isalnum(static_cast<unsigned char>(peek())) || peek() == '_' || peek() == '.')) id += s_[at_], advance();
    if (id.empty()) fail(std::string("expected a name, found '") + peek() + "'");
    return id;
  }
  // "text" on one line, or ""text"" over many.
  std::string quoted() {
    skipSpace();
    if (lookingAt("\"\"")) {
      expect("\"\"");
      const size_t close = s_.find("\"\"", at_);
      if (close == std::string::npos) fail("a \"\" string is never closed");
      std::string text = s_.substr(at_, close - at_);
      while (at_ < close) advance();
      expect("\"\"");
      return text;
    }
    expect("\"");
    std::string text;
    while (!atEnd() && peek() != '"' && peek() != '\n') text += s_[at_], advance();
    expect("\"");
    return text;
  }
  std::string restOfLine() {
    while (!atEnd() && (peek() == ' ' || peek() == '\t')) advance();
    std::string text;
    while (!atEnd() && peek() != '\n' && peek() != '#') text += s_[at_], advance();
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
    v.name = identifier();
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

  DeqpCase parseCase() {
    DeqpCase c;
    c.line = line_;
    c.file = file_;
    std::string name;
    for (const auto& g : groups_) name += g + ".";
    c.name = name + identifier();
    for (;;) {
      const std::string word = identifier();
      if (word == "end") break;
      if (word == "desc") {
        c.description = quoted();
      } else if (word == "expect") {
        const std::string e = identifier();
        if (e == "compile_fail") c.expect = DeqpCase::Expect::CompileFail;
        else if (e == "link_fail") c.expect = DeqpCase::Expect::LinkFail;
        else if (e == "pass") c.expect = DeqpCase::Expect::Pass;
        else fail("unknown expectation '" + e + "'");
      } else if (word == "version") {
        c.version = restOfLine();
        if (c.version.empty()) fail("version without a number");
      } else if (word == "require") {
        c.requirements.push_back(restOfLine());
      } else if (word == "values") {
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
        c.both = quoted();
      } else if (word == "vertex") {
        c.vertex = quoted();
      } else if (word == "fragment") {
        c.fragment = quoted();
      } else {
        fail("unknown case item '" + word + "'");
      }
    }
    if (!c.both && !(c.vertex && c.fragment)) fail("case " + c.name + " has no both source, nor vertex and fragment");
    size_t samples = 0;
    for (const auto& v : c.values) {
      if (v.samples.size() > 1 && samples > 1 && v.samples.size() != samples)
        fail("case " + c.name + ": values have different sample counts");
      samples = std::max(samples, v.samples.size());
    }
    return c;
  }

  const std::string& s_;
  const std::string& file_;
  size_t at_ = 0;
  int line_ = 1;
  std::vector<std::string> groups_;
};

}  // namespace

bool parseDeqp(const std::string& text, const std::string& fileName, std::vector<DeqpCase>& cases,
               std::string& error) {
  return Parser(text, fileName).parse(cases, error);
}

}  // namespace lanevm::conform
