#include "compiler/preprocess/Preprocessor.h"

#include <algorithm>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "compiler/preprocess/PpExpression.h"
#include "compiler/preprocess/PpLexer.h"

namespace lanevm::compiler {

namespace {

using pp::Lexer;
using pp::Token;
using pp::TokenKind;

struct PpError {
  uint32_t line, column;
  std::string message;
};

// Prosser's hide sets: the macros a token came out of, which it may not
// expand again. Sets are interned, so a token carries one number.
class HideSets {
 public:
  bool contains(uint32_t set, uint32_t symbol) const {
    return std::binary_search(sets_[set].begin(), sets_[set].end(), symbol);
  }
  uint32_t add(uint32_t set, uint32_t symbol) {
    auto [it, added] = singletons_.try_emplace(symbol, 0);
    if (added) it->second = intern({symbol});
    return unite(set, it->second);
  }
  uint32_t unite(uint32_t a, uint32_t b) { return combine(a, b, unions_, true); }
  uint32_t intersect(uint32_t a, uint32_t b) { return combine(a, b, intersections_, false); }

 private:
  uint32_t combine(uint32_t a, uint32_t b, std::unordered_map<uint64_t, uint32_t>& memo, bool unite) {
    if (a == b) return a;
    if (a > b) std::swap(a, b);
    if (a == 0) return unite ? b : 0;
    const uint64_t key = uint64_t(a) << 32 | b;
    if (auto it = memo.find(key); it != memo.end()) return it->second;
    std::vector<uint32_t> members;
    const auto &x = sets_[a], &y = sets_[b];
    if (unite) std::set_union(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(members));
    else std::set_intersection(x.begin(), x.end(), y.begin(), y.end(), std::back_inserter(members));
    return memo[key] = intern(std::move(members));
  }
  uint32_t intern(std::vector<uint32_t> members) {
    auto [it, added] = ids_.try_emplace(members, uint32_t(sets_.size()));
    if (added) sets_.push_back(std::move(members));
    return it->second;
  }

  std::vector<std::vector<uint32_t>> sets_{{}};
  std::map<std::vector<uint32_t>, uint32_t> ids_{{{}, 0}};
  std::unordered_map<uint64_t, uint32_t> unions_, intersections_;
  std::unordered_map<uint32_t, uint32_t> singletons_;  // symbol -> the set of it alone
};

enum class Builtin : uint8_t { None, Line, File, Version };

struct Macro {
  bool functionLike = false;
  bool predefined = false;
  Builtin builtin = Builtin::None;
  std::vector<uint32_t> params;  // symbols
  std::vector<Token> body;
  uint32_t line = 0;  // where it was defined
};

// Tokens for expansion: pushed-back tokens first, then a lexer (stopping
// before the next directive) or nothing.
class Stream {
 public:
  explicit Stream(Lexer* lexer) : lexer_(lexer) {}
  explicit Stream(const std::vector<Token>& tokens) : stack_(tokens.rbegin(), tokens.rend()) {}

  Token next() {
    if (!stack_.empty()) {
      Token t = stack_.back();
      stack_.pop_back();
      return t;
    }
    if (lexer_ == nullptr || atDirective(lexer_->peek())) return Token{};
    return lexer_->next();
  }
  void pushFront(const std::vector<Token>& tokens) { stack_.insert(stack_.end(), tokens.rbegin(), tokens.rend()); }
  void pushFront(const Token& t) { stack_.push_back(t); }
  static bool atDirective(const Token& t) { return t.kind == TokenKind::End || (t.startsLine && t.is("#")); }

 private:
  Lexer* lexer_ = nullptr;
  std::vector<Token> stack_;  // the next token last
};

// The output, line for line with the source (after a relocated #version,
// shifted by `shift`).
class Output {
 public:
  uint32_t shift = 0;
  std::string text;

  void token(std::string_view s, uint32_t sourceLine) {
    moveTo(sourceLine);
    if (!lineEmpty_) text += ' ';
    text += s;
    lineEmpty_ = false;
  }
  void directive(const std::string& s, uint32_t sourceLine) {
    moveTo(sourceLine);
    if (!lineEmpty_) newline();
    text += s;
    lineEmpty_ = false;
  }
  void finish(uint32_t sourceLines) {
    moveTo(sourceLines);
    text += '\n';
  }

 private:
  void moveTo(uint32_t sourceLine) {
    const uint32_t target = sourceLine > shift ? sourceLine - shift : 1;
    while (line_ < target) newline();
  }
  void newline() {
    text += '\n';
    ++line_;
    lineEmpty_ = true;
  }
  uint32_t line_ = 1;
  bool lineEmpty_ = true;
};

struct Condition {
  uint32_t line;      // of its #if
  bool parentActive;  // the enclosing group's text is kept
  bool active;        // this group's text is kept
  bool taken;         // a group of this #if has been kept (so no later one is)
  bool sawElse = false;
};

std::string joined(const std::vector<Token>& tokens, size_t from = 0) {
  std::string s;
  for (size_t i = from; i < tokens.size(); ++i) s += (s.empty() ? "" : " ") + std::string(tokens[i].text);
  return s;
}

std::string describe(const Token& t) {
  if (t.kind == TokenKind::End) return "the end of the line";
  const unsigned char c = static_cast<unsigned char>(t.text[0]);
  if (t.kind == TokenKind::Invalid && (c < 0x20 || c >= 0x7f)) {
    char hex[8];
    snprintf(hex, sizeof hex, "0x%02x", c);
    return std::string("byte ") + hex;
  }
  return "'" + std::string(t.text) + "'";
}

// The pragmas glslang acts on; it checks their syntax (`#pragma debug(1.23)`
// is an error). Any other pragma is the implementation's, and lanevm knows
// none: it is ignored, whatever bytes it holds (GLSL ES §3.4).
constexpr std::string_view kGlslangPragmas[] = {"STDGL", "optimize", "debug"};

class Preprocessor {
 public:
  Preprocessor(std::string_view source, const PreprocessOptions& options, Diagnostics& diagnostics)
      : source_(source), options_(options), diagnostics_(diagnostics) {}

  bool run(PreprocessedSource& out) {
    try {
      readVersion();
      lineContinuation_ = options_.lineContinuationAlways || !version_.es || version_.number >= 300;
      lexer_.emplace(source_, lineContinuation_);
      installPredefined();
      while (lexer_->peek().kind != TokenKind::End) {
        if (Stream::atDirective(lexer_->peek())) directive();
        else if (skipping()) lexer_->next();
        else text();
      }
      if (const uint32_t line = lexer_->unterminatedCommentLine()) fail(line, 0, "unterminated /* comment");
      if (!conditions_.empty())
        fail(conditions_.back().line, 0, "#if, #ifdef or #ifndef without a matching #endif");
      output_.finish(lexer_->lineCount());
    } catch (const PpError& e) {
      diagnostics_.push_back({Diagnostic::Severity::Error, options_.fileName, int(e.line), int(e.column), e.message});
      return false;
    }
    out.text = std::move(output_.text);
    out.version = version_;
    return true;
  }

 private:
  [[noreturn]] void fail(uint32_t physicalLine, uint32_t column, const std::string& message) {
    throw PpError{logical(physicalLine), column, message};
  }
  [[noreturn]] void fail(const Token& at, const std::string& message) { fail(at.line, at.column, message); }
  void warn(const Token& at, const std::string& message) {
    diagnostics_.push_back({Diagnostic::Severity::Warning, options_.fileName, int(logical(at.line)), int(at.column), message});
  }
  uint32_t logical(uint32_t physical) const { return uint32_t(int64_t(physical) + lineDelta_); }
  bool skipping() const { return !conditions_.empty() && !conditions_.back().active; }

  uint32_t symbol(std::string_view name) {
    if (auto it = symbols_.find(name); it != symbols_.end()) return it->second;
    return symbols_.emplace(std::string(name), uint32_t(symbols_.size() + 1)).first->second;
  }
  const Macro* find(std::string_view name) {
    auto it = macros_.find(symbol(name));
    return it == macros_.end() ? nullptr : &it->second;
  }
  std::string_view keep(std::string s) { return arena_.emplace_back(std::move(s)); }

  // The #version, which must come first, decides the dialect before anything
  // else is read: line continuation, the predefined macros, the #line rule.
  void readVersion() {
    Lexer probe(source_, false);
    if (!probe.peek().startsLine || !probe.next().is("#") || !probe.peek().is("version")) return;
    const uint32_t line = probe.next().line;
    const Token number = probe.next();
    if (number.line != line || number.kind != TokenKind::Number) return;  // glslang reports it
    int value = 0;
    for (char c : number.text) {
      if (c < '0' || c > '9' || value > 100000) return;
      value = value * 10 + (c - '0');
    }
    version_.number = value;
    if (probe.peek().line == line && probe.peek().kind == TokenKind::Identifier) version_.profile = probe.peek().text;
    version_.es = value == 100 || version_.profile == "es";
  }

  void installPredefined() {
    for (auto [name, builtin] : {std::pair{"__LINE__", Builtin::Line}, {"__FILE__", Builtin::File},
                                 {"__VERSION__", Builtin::Version}}) {
      Macro& m = macros_[symbol(name)];
      m.predefined = true;
      m.builtin = builtin;
    }
    if (!options_.predefinedMacros) return;
    preamble_.emplace(options_.predefinedMacros(version_), false);
    while (preamble_->peek().kind != TokenKind::End) {
      preamble_->next();  // '#'
      const std::vector<Token> line = readLine(*preamble_);
      if (!line.empty() && line[0].is("define")) define(line, true);
    }
  }

  // The rest of a directive's line.
  static std::vector<Token> readLine(Lexer& lexer) {
    std::vector<Token> tokens;
    while (lexer.peek().kind != TokenKind::End && !lexer.peek().startsLine) tokens.push_back(lexer.next());
    return tokens;
  }

  // Text up to the next directive: expanded, checked, written out.
  void text() {
    seenContent_ = true;
    Stream in(&*lexer_);
    std::vector<Token> tokens;
    expand(in, tokens, 0);
    if (tokens.size() > options_.limits.maxPreprocessorTokens - written_)
      fail(tokens[options_.limits.maxPreprocessorTokens - written_],
           "the shader has more than maxPreprocessorTokens = " +
               std::to_string(options_.limits.maxPreprocessorTokens) + " tokens after preprocessing");
    written_ += tokens.size();
    seenCode_ = seenCode_ || !tokens.empty();
    for (const Token& t : tokens) {
      if (t.kind == TokenKind::Invalid && inCharacterSet(t))
        fail(t, "'\\' is not a token: a backslash only continues a line, and only at the line's end (GLSL ES 3.00 §3.1)");
      if (t.kind == TokenKind::Invalid) fail(t, describe(t) + " is not in GLSL's character set (GLSL ES §3.1)");
      if (t.is("#") || t.is("##")) fail(t, "'" + std::string(t.text) + "' may only begin a directive (GLSL ES §3.4)");
      output_.token(t.text, t.line);
    }
  }

  // ------------------------------------------------------------------
  // Macro expansion

  void expand(Stream& in, std::vector<Token>& out, uint32_t depth) {
    if (depth > options_.limits.maxNestingDepth)
      fail(lexer_->lastLine(), 0, "macro arguments are nested more than maxNestingDepth = " +
                                      std::to_string(options_.limits.maxNestingDepth) + " deep");
    for (Token t = in.next(); t.kind != TokenKind::End; t = in.next()) {
      if (t.kind != TokenKind::Identifier) {
        out.push_back(t);
        continue;
      }
      if (inCondition_ && t.text == "defined") {
        // defined's operand is a name, not to be expanded: `defined X`, `defined ( X )`.
        out.push_back(t);
        Token u = in.next();
        if (u.is("(")) {
          out.push_back(u);
          u = in.next();
        }
        if (u.kind == TokenKind::End) return;
        out.push_back(u);
        continue;
      }
      const uint32_t name = symbol(t.text);
      const auto it = macros_.find(name);
      if (it == macros_.end() || hideSets_.contains(t.hideSet, name)) {
        out.push_back(t);
        continue;
      }
      const Macro& m = it->second;
      if (m.builtin != Builtin::None) {
        out.push_back(builtinValue(m.builtin, t));
        continue;
      }
      if (!m.functionLike) {
        in.pushFront(substitute(m, {}, hideSets_.add(t.hideSet, name), t, depth));
        continue;
      }
      const Token open = in.next();
      if (!open.is("(")) {  // a function-like macro's name alone is just a name
        if (open.kind != TokenKind::End) in.pushFront(open);
        out.push_back(t);
        continue;
      }
      Token close;
      const std::vector<std::vector<Token>> args = arguments(in, t, close);
      const size_t given = m.params.empty() && args.size() == 1 && args[0].empty() ? 0 : args.size();
      if (given != m.params.size())
        fail(t, "macro '" + std::string(t.text) + "' takes " + std::to_string(m.params.size()) + " argument" +
                    (m.params.size() == 1 ? "" : "s") + ", given " + std::to_string(given));
      const uint32_t hideSet = hideSets_.add(hideSets_.intersect(t.hideSet, close.hideSet), name);
      in.pushFront(substitute(m, args, hideSet, t, depth));
    }
  }

  // The arguments of a call whose '(' has been read, up to its ')'.
  std::vector<std::vector<Token>> arguments(Stream& in, const Token& call, Token& close) {
    std::vector<std::vector<Token>> args(1);
    uint32_t depth = 0;
    for (Token a = in.next();; a = in.next()) {
      if (a.kind == TokenKind::End) fail(call, "unterminated call of macro '" + std::string(call.text) + "': no ')'");
      if (a.is(")") && depth == 0) {
        close = a;
        return args;
      }
      if (a.is(",") && depth == 0) {
        args.emplace_back();
        continue;
      }
      if (a.is("(")) ++depth;
      if (a.is(")")) --depth;
      args.back().push_back(a);
    }
  }

  // The replacement list with the arguments in place (each expanded first,
  // unless next to ##), every token given `hideSet`.
  std::vector<Token> substitute(const Macro& m, const std::vector<std::vector<Token>>& args, uint32_t hideSet,
                                const Token& call, uint32_t depth) {
    std::vector<Token> result;
    std::vector<std::optional<std::vector<Token>>> expanded(args.size());
    for (size_t j = 0; j < m.body.size(); ++j) {
      const Token& b = m.body[j];
      if (b.is("##")) continue;
      const bool pastePrevious = j > 0 && m.body[j - 1].is("##");
      const bool pasteNext = j + 1 < m.body.size() && m.body[j + 1].is("##");
      const auto param = b.kind == TokenKind::Identifier && !m.params.empty()
                             ? std::find(m.params.begin(), m.params.end(), symbol(b.text))
                             : m.params.end();
      if (param == m.params.end()) {  // the body's own token, straight into the result
        Token copy = b;
        copy.fromSource = false;
        copy.line = call.line;
        copy.column = call.column;
        if (pastePrevious && !result.empty()) result.back() = paste(result.back(), copy);
        else result.push_back(copy);
        continue;
      }
      const size_t k = size_t(param - m.params.begin());
      std::vector<Token> piece;
      if (pastePrevious || pasteNext) {
        piece = args[k];
      } else {
        if (!expanded[k]) {
          Stream s(args[k]);
          expand(s, expanded[k].emplace(), depth + 1);
        }
        piece = *expanded[k];
      }
      if (!piece.empty()) piece[0].spaceBefore = b.spaceBefore;
      if (pastePrevious && !result.empty() && !piece.empty()) {
        result.back() = paste(result.back(), piece[0]);
        piece.erase(piece.begin());
      }
      result.insert(result.end(), piece.begin(), piece.end());
    }
    // Runs of tokens share a hide set: unite once a run.
    uint32_t runSet = UINT32_MAX, united = 0;
    for (Token& t : result) {
      if (t.hideSet != runSet) {
        runSet = t.hideSet;
        united = hideSets_.unite(runSet, hideSet);
      }
      t.hideSet = united;
    }
    if (!result.empty()) result[0].spaceBefore = call.spaceBefore;
    produced_ += result.size();
    if (produced_ > options_.limits.maxPreprocessorTokens)
      fail(call, "macro expansion produces more than maxPreprocessorTokens = " +
                     std::to_string(options_.limits.maxPreprocessorTokens) + " tokens");
    return result;
  }

  // a ## b (desktop GLSL): one token, or an error.
  Token paste(const Token& a, const Token& b) {
    Lexer lexer(std::string(a.text) + std::string(b.text), false);
    Token t = lexer.next();
    if (lexer.peek().kind != TokenKind::End || t.spaceBefore)
      fail(a, "pasting " + describe(a) + " and " + describe(b) + " does not give one token");
    t.text = keep(std::string(t.text));
    t.line = a.line;
    t.column = a.column;
    t.spaceBefore = a.spaceBefore;
    t.fromSource = false;
    t.startsLine = false;
    t.hideSet = a.hideSet;
    return t;
  }

  Token builtinValue(Builtin builtin, const Token& at) {
    Token t = at;
    t.kind = TokenKind::Number;
    // A name from a replacement list is on the line where the call ends.
    const uint32_t line = logical(at.fromSource ? at.line : lexer_->lastLine());
    const int64_t value = builtin == Builtin::Line ? line : builtin == Builtin::File ? fileNumber_ : version_.number;
    t.text = keep(std::to_string(value));
    return t;
  }

  // ------------------------------------------------------------------
  // Directives

  void directive() {
    const Token hash = lexer_->next();
    const std::vector<Token> line = readLine(*lexer_);
    const uint32_t lastLine = line.empty() ? hash.line : line.back().line;
    if (line.empty()) {  // the null directive
      seenContent_ = true;
      return;
    }
    const Token& name = line[0];
    const std::string_view n = name.kind == TokenKind::Identifier ? name.text : std::string_view();
    if (n != "version") seenContent_ = true;
    if (n == "if" || n == "ifdef" || n == "ifndef") return beginIf(line);
    if (n == "elif" || n == "else") return alternative(line);
    if (n == "endif") return endIf(line);
    if (skipping()) return;
    if (n == "pragma") return pragma(line, lastLine);
    for (const Token& t : line)
      if (t.kind == TokenKind::Invalid && !inCharacterSet(t))
        fail(t, describe(t) + " is not in GLSL's character set (GLSL ES §3.1)");
    if (n == "version") return versionDirective(line, hash, lastLine);
    if (n == "define") return define(line, false);
    if (n == "undef") return undefine(line);
    if (n == "line") return lineDirective(line, lastLine);
    if (n == "error") fail(name, "#error" + (line.size() > 1 ? " " + joined(line, 1) : std::string()));
    if (n == "extension") {
      if (version_.es && seenCode_)
        fail(name, "#extension must come before the shader's first token that is not a directive (GLSL ES §3.4)");
      // Passed to glslang, which knows the extensions, unexpanded as §3.4
      // says; kept on the directive's last line for glslang's numbering.
      return output_.directive("#" + joined(line), lastLine);
    }
    fail(name, "unknown preprocessor directive #" + std::string(name.text));
  }

  // A backslash is in the character set of GLSL ES 3.00 and desktop GLSL,
  // as the line continuation; one that does not end a line can still stand
  // in a directive, such as a macro's body that is never expanded.
  bool inCharacterSet(const Token& t) const { return t.kind != TokenKind::Invalid || (lineContinuation_ && t.is("\\")); }

  // A pragma's tokens are the implementation's, not the shader's: the
  // character set does not apply to them, and they are not expanded (§3.4).
  // It must still name its pragma (dEQP's `#pragma ¤¤½` is an error); an
  // empty one is allowed.
  void pragma(const std::vector<Token>& line, uint32_t lastLine) {
    if (line.size() < 2) return;
    const Token& name = line[1];
    if (name.kind != TokenKind::Identifier) fail(name, "#pragma needs a pragma's name, not " + describe(name));
    const bool switched = line.size() == 5 && line[2].is("(") && (line[3].is("on") || line[3].is("off")) && line[4].is(")");
    if ((name.is("debug") || name.is("optimize")) && !switched)
      fail(name, "#pragma " + std::string(name.text) + " takes (on) or (off) (GLSL ES §3.4)");
    for (std::string_view known : kGlslangPragmas)
      if (name.text == known) return output_.directive("#" + joined(line), lastLine);
  }

  void versionDirective(const std::vector<Token>& line, const Token& hash, uint32_t lastLine) {
    if (seenContent_)
      fail(hash, "#version must come before anything else but comments and white space (GLSL ES §3.3)");
    seenContent_ = true;
    if (lastLine == 1) return output_.directive("#" + joined(line), 1);
    output_.directive("#" + joined(line), 1);
    // glslang's #line sets the next line's number for ES and GLSL 3.30 on,
    // the directive's own before that.
    output_.directive("#line " + std::to_string(lastLine + (nextLineRule() ? 1 : 0)), 2);
    output_.shift = lastLine - 2;
  }

  bool nextLineRule() const { return version_.es || version_.number >= 330; }

  void lineDirective(const std::vector<Token>& line, uint32_t lastLine) {
    std::vector<Token> args(line.begin() + 1, line.end());
    std::vector<Token> expanded;
    Stream s(args);
    expand(s, expanded, 0);
    pp::ExpressionParser parser(expanded, [](std::string_view) { return false; });
    int32_t numbers[2] = {0, int32_t(fileNumber_)};
    std::string error;
    for (int k = 0; k < 2 && (k == 0 || !parser.atEnd()); ++k) {
      if (!parser.parse(numbers[k], error)) fail(line[0], "#line: " + error);
      if (numbers[k] < 0) fail(line[0], "#line: " + std::string(k ? "a source string number" : "a line number") +
                                            " must not be negative");
    }
    if (!parser.atEnd()) fail(line[0], "#line takes a line number and an optional source string number");
    lineDelta_ = int64_t(numbers[0]) - lastLine - (nextLineRule() ? 1 : 0);
    fileNumber_ = uint32_t(numbers[1]);
    output_.directive("#line " + std::to_string(numbers[0]) + " " + std::to_string(numbers[1]), lastLine);
  }

  // Whether `name` may be defined or undefined; warns for reserved names.
  const Token& checkName(const std::vector<Token>& line, const char* directive) {
    if (line.size() < 2 || line[1].kind != TokenKind::Identifier)
      fail(line.size() < 2 ? line[0] : line[1],
           std::string("#") + directive + " needs a macro name" + (line.size() < 2 ? "" : ", not " + describe(line[1])));
    const Token& name = line[1];
    if (const Macro* m = find(name.text); m != nullptr && m->predefined)
      fail(name, std::string("#") + directive + " of the predefined macro " + std::string(name.text));
    if (name.text.substr(0, 3) == "GL_")
      fail(name, std::string("#") + directive + " of " + std::string(name.text) +
                     ": names beginning with GL_ are reserved (GLSL ES §3.4)");
    // ES 3.00 lets `defined` be a macro (dEQP's GLES3 cases define it):
    // outside #if it expands, and inside one it is still the operator.
    if (name.text == "defined" && !(version_.es && version_.number >= 300))
      fail(name, "'defined' cannot be a macro name");
    if (name.text.find("__") != std::string_view::npos)
      warn(name, "macro names containing '__' are reserved (GLSL ES §3.4)");
    return name;
  }

  void define(const std::vector<Token>& line, bool predefined) {
    const Token& name = predefined ? line.at(1) : checkName(line, "define");
    Macro m;
    m.predefined = predefined;
    m.line = name.line;
    size_t i = 2;
    if (i < line.size() && line[i].is("(") && !line[i].spaceBefore) {
      m.functionLike = true;
      ++i;
      for (bool first = true;; first = false) {
        if (i < line.size() && line[i].is(")") && first) break;
        if (i >= line.size() || line[i].kind != TokenKind::Identifier)
          fail(i < line.size() ? line[i] : name,
               "macro '" + std::string(name.text) + "': expected a parameter name, found " +
                   (i < line.size() ? describe(line[i]) : std::string("the end of the line")));
        const uint32_t param = symbol(line[i].text);
        if (std::find(m.params.begin(), m.params.end(), param) != m.params.end())
          fail(line[i], "macro '" + std::string(name.text) + "' has two parameters named '" +
                            std::string(line[i].text) + "'");
        m.params.push_back(param);
        ++i;
        if (i < line.size() && line[i].is(")")) break;
        if (i >= line.size() || !line[i].is(","))
          fail(i < line.size() ? line[i] : name, "macro '" + std::string(name.text) + "': missing ')' or ','");
        ++i;
      }
      ++i;
    }
    m.body.assign(line.begin() + std::min(i, line.size()), line.end());
    if (!m.body.empty()) m.body[0].spaceBefore = false;
    for (const Token& t : m.body)
      if (t.is("#") || (t.is("##") && version_.es))
        fail(t, "'" + std::string(t.text) + "' is not an operator of GLSL ES (§3.4)");
      else if (t.is("##") && (&t == &m.body.front() || &t == &m.body.back()))
        fail(t, "'##' needs a token on each side");
    const uint32_t id = symbol(name.text);
    if (auto it = macros_.find(id); it != macros_.end() && !sameDefinition(it->second, m))
      fail(name, "macro '" + std::string(name.text) + "' is redefined differently (it was defined on line " +
                     std::to_string(logical(it->second.line)) + ")");
    macros_[id] = std::move(m);
  }

  static bool sameDefinition(const Macro& a, const Macro& b) {
    if (a.functionLike != b.functionLike || a.params != b.params || a.body.size() != b.body.size()) return false;
    for (size_t i = 0; i < a.body.size(); ++i)
      if (a.body[i].text != b.body[i].text || (i > 0 && a.body[i].spaceBefore != b.body[i].spaceBefore))
        return false;
    return true;
  }

  void undefine(const std::vector<Token>& line) {
    const Token& name = checkName(line, "undef");
    if (line.size() > 2) fail(line[2], "unexpected " + describe(line[2]) + " after #undef " + std::string(name.text));
    macros_.erase(symbol(name.text));
  }

  void beginIf(const std::vector<Token>& line) {
    if (conditions_.size() >= options_.limits.maxNestingDepth)
      fail(line[0], "#if nesting is deeper than maxNestingDepth = " + std::to_string(options_.limits.maxNestingDepth));
    Condition c{line[0].line, !skipping(), false, true};
    if (c.parentActive) {
      c.active = c.taken = line[0].is("if") ? evaluate(line) : definedTest(line);
    }
    conditions_.push_back(c);
  }

  bool definedTest(const std::vector<Token>& line) {
    if (line.size() < 2 || line[1].kind != TokenKind::Identifier)
      fail(line.size() < 2 ? line[0] : line[1], "#" + std::string(line[0].text) + " needs a macro name");
    if (line.size() > 2)
      fail(line[2], "unexpected " + describe(line[2]) + " after #" + std::string(line[0].text) + " " +
                        std::string(line[1].text));
    return (find(line[1].text) != nullptr) == line[0].is("ifdef");
  }

  bool evaluate(const std::vector<Token>& line) {
    std::vector<Token> args(line.begin() + 1, line.end()), expanded;
    inCondition_ = true;
    Stream s(args);
    expand(s, expanded, 0);
    inCondition_ = false;
    pp::ExpressionParser parser(expanded, [this](std::string_view name) { return find(name) != nullptr; });
    int32_t value = 0;
    std::string error;
    if (!parser.parse(value, error)) fail(line[0], "#" + std::string(line[0].text) + ": " + error);
    if (!parser.atEnd()) fail(line[0], "#" + std::string(line[0].text) + ": unexpected tokens after the expression");
    return value != 0;
  }

  void alternative(const std::vector<Token>& line) {
    const bool isElse = line[0].is("else");
    if (conditions_.empty()) fail(line[0], "#" + std::string(line[0].text) + " without #if");
    Condition& c = conditions_.back();
    if (!c.parentActive) return;
    if (c.sawElse) fail(line[0], "#" + std::string(line[0].text) + " after #else");
    if (isElse) {
      if (line.size() > 1) fail(line[1], "unexpected " + describe(line[1]) + " after #else");
      c.sawElse = true;
      c.active = !c.taken;
    } else {
      c.active = !c.taken && evaluate(line);
    }
    c.taken = c.taken || c.active;
  }

  void endIf(const std::vector<Token>& line) {
    if (conditions_.empty()) fail(line[0], "#endif without #if");
    if (conditions_.back().parentActive && line.size() > 1)
      fail(line[1], "unexpected " + describe(line[1]) + " after #endif");
    conditions_.pop_back();
  }

  std::string_view source_;
  const PreprocessOptions& options_;
  Diagnostics& diagnostics_;
  GlslVersion version_;
  std::optional<Lexer> lexer_, preamble_;
  // Looked up by string_view (a transparent hash), so that a lookup allocates nothing.
  struct NameHash {
    using is_transparent = void;
    size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_map<std::string, uint32_t, NameHash, std::equal_to<>> symbols_;
  std::unordered_map<uint32_t, Macro> macros_;
  HideSets hideSets_;
  std::deque<std::string> arena_;  // text of tokens made here (numbers, pasted tokens)
  std::vector<Condition> conditions_;
  Output output_;
  size_t produced_ = 0;  // tokens macro substitution made, all expansions together
  size_t written_ = 0;   // tokens written out for the parser
  int64_t lineDelta_ = 0;  // logical line minus physical line, set by #line
  uint32_t fileNumber_ = 0;
  bool seenContent_ = false;  // anything but comments and white space so far
  bool seenCode_ = false;     // a token that is not a directive's, so far
  bool lineContinuation_ = false;  // the dialect's: GLSL ES 3.00, desktop GLSL, WebGL
  bool inCondition_ = false;  // expanding a #if or #elif: `defined` takes its operand unexpanded
};

}  // namespace

bool preprocess(std::string_view source, const PreprocessOptions& options, PreprocessedSource& out,
                Diagnostics& diagnostics) {
  return Preprocessor(source, options, diagnostics).run(out);
}

}  // namespace lanevm::compiler
