#include "compiler/frontend/DiagnosticLocator.h"

#include <cctype>
#include <regex>
#include <string>
#include <vector>

namespace lanevm::compiler {

namespace {

std::string_view lineText(std::string_view source, int line) {
  size_t start = 0;
  for (int l = 1; l < line; ++l) {
    start = source.find('\n', start);
    if (start == std::string_view::npos) return {};
    ++start;
  }
  size_t end = source.find('\n', start);
  return source.substr(start, end == std::string_view::npos ? source.size() - start : end - start);
}

bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// Position of `word` as a whole identifier in `text`, or npos.
size_t findWord(std::string_view text, std::string_view word, size_t from = 0) {
  if (word.empty()) return std::string_view::npos;
  for (size_t p = text.find(word, from); p != std::string_view::npos; p = text.find(word, p + 1)) {
    bool startOk = p == 0 || !isIdentChar(text[p - 1]);
    bool endOk = p + word.size() >= text.size() || !isIdentChar(text[p + word.size()]);
    if (startOk && endOk) return p;
  }
  return std::string_view::npos;
}

// Names declared as for-loop indices anywhere in the source.
std::vector<std::string> loopIndexNames(std::string_view source) {
  static const std::regex forInit(R"(\bfor\s*\(\s*(?:(?:highp|mediump|lowp)\s+)?(?:int|float)\s+([A-Za-z_]\w*))");
  std::vector<std::string> names;
  std::string text(source);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), forInit); it != std::sregex_iterator(); ++it)
    names.push_back((*it)[1].str());
  return names;
}

size_t modifiedLoopIndex(std::string_view source, std::string_view text) {
  size_t best = std::string_view::npos;
  for (const auto& name : loopIndexNames(source)) {
    const std::regex write("\\b" + name + R"(\s*(?:[-+*/%]?=(?!=)|\+\+|--))");
    const std::regex preWrite(R"((?:\+\+|--)\s*)" + name + "\\b");
    std::string line(text);
    std::smatch m;
    if (std::regex_search(line, m, write) || std::regex_search(line, m, preWrite))
      best = std::min(best, static_cast<size_t>(m.position(0)));
    else if (size_t p = findWord(text, name); p != std::string_view::npos)
      best = std::min(best, p);  // passed as an out or inout argument
  }
  return best;
}

// The first index expression on the line that is not an integer literal.
size_t nonConstantIndex(std::string_view text) {
  for (size_t p = text.find('['); p != std::string_view::npos; p = text.find('[', p + 1)) {
    size_t q = p + 1;
    while (q < text.size() && text[q] == ' ') ++q;
    size_t digits = q;
    while (digits < text.size() && std::isdigit(static_cast<unsigned char>(text[digits]))) ++digits;
    while (digits < text.size() && text[digits] == ' ') ++digits;
    if (digits == q || digits >= text.size() || text[digits] != ']') return q;
  }
  return std::string_view::npos;
}

// glslang's bison token names for punctuation, as its syntax errors name them.
size_t unexpectedToken(std::string_view text, std::string_view message) {
  static const struct { const char* name; const char* spelling; } tokens[] = {
      {"SEMICOLON", ";"}, {"COMMA", ","}, {"DOT", "."}, {"COLON", ":"}, {"EQUAL", "="},
      {"LEFT_PAREN", "("}, {"RIGHT_PAREN", ")"}, {"LEFT_BRACKET", "["}, {"RIGHT_BRACKET", "]"},
      {"LEFT_BRACE", "{"}, {"RIGHT_BRACE", "}"}, {"PLUS", "+"}, {"DASH", "-"}, {"STAR", "*"},
      {"SLASH", "/"}, {"QUESTION", "?"}, {"BANG", "!"}, {"LEFT_ANGLE", "<"}, {"RIGHT_ANGLE", ">"},
  };
  const size_t at = message.find("unexpected ");
  if (at == std::string_view::npos) return std::string_view::npos;
  std::string_view name = message.substr(at + 11);
  name = name.substr(0, name.find_first_of(" ,"));
  for (const auto& t : tokens)
    if (name == t.name) return text.find(t.spelling);
  return std::string_view::npos;
}

}  // namespace

int locateColumn(std::string_view source, int line, std::string_view token, std::string_view message) {
  const std::string_view text = lineText(source, line);
  size_t pos = std::string_view::npos;
  if (message.find("do-while loops") != std::string_view::npos) {
    pos = findWord(text, "do");
    if (pos == std::string_view::npos) pos = findWord(text, "while");
  } else if (message.find("while loops") != std::string_view::npos) {
    pos = findWord(text, "while");
  } else if (message.find("inductive loop index modified") != std::string_view::npos) {
    pos = modifiedLoopIndex(source, text);
  } else if (message.find("inductive-loop") != std::string_view::npos) {
    pos = findWord(text, "for");
  } else if (message.find("Non-constant-index-expression") != std::string_view::npos) {
    pos = nonConstantIndex(text);
  } else if (message.find("syntax error") != std::string_view::npos) {
    pos = unexpectedToken(text, message);
  } else if (!token.empty()) {
    pos = isIdentChar(token.front()) ? findWord(text, token) : text.find(token);
  }
  if (pos == std::string_view::npos) {
    pos = 0;
    while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t')) ++pos;
    if (pos == text.size()) pos = 0;
  }
  return static_cast<int>(pos) + 1;
}

int locateWord(std::string_view source, int line, std::string_view word, int occurrence) {
  const std::string_view text = lineText(source, line);
  size_t pos = findWord(text, word);
  for (int k = 0; k < occurrence && pos != std::string_view::npos; ++k) pos = findWord(text, word, pos + 1);
  return pos == std::string_view::npos ? 0 : int(pos) + 1;
}

bool locateDeclaration(std::string_view source, std::string_view name, int& line, int& column) {
  static const char* qualifiers[] = {"uniform", "attribute", "varying", "in", "out", "inout"};
  int l = 1;
  for (size_t start = 0; start <= source.size(); ++l) {
    size_t end = source.find('\n', start);
    if (end == std::string_view::npos) end = source.size();
    const std::string_view text = source.substr(start, end - start);
    if (size_t p = findWord(text, name); p != std::string_view::npos) {
      for (const char* q : qualifiers) {
        if (findWord(text, q) != std::string_view::npos) {
          line = l;
          column = static_cast<int>(p) + 1;
          return true;
        }
      }
    }
    start = end + 1;
  }
  return false;
}

}  // namespace lanevm::compiler
