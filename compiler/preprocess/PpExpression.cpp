#include "compiler/preprocess/PpExpression.h"

#include <climits>

namespace lanevm::compiler::pp {

namespace {

// Binary operators by precedence level, lowest first.
struct Level { const char* ops[4]; };
constexpr Level kLevels[] = {
    {{"||"}}, {{"&&"}}, {{"|"}}, {{"^"}}, {{"&"}}, {{"==", "!="}}, {{"<", ">", "<=", ">="}},
    {{"<<", ">>"}}, {{"+", "-"}}, {{"*", "/", "%"}},
};
constexpr int kLevelCount = sizeof(kLevels) / sizeof(kLevels[0]);

const char* operatorAt(int level, const Token* t) {
  if (t == nullptr || t->kind != TokenKind::Punctuator) return nullptr;
  for (const char* op : kLevels[level].ops)
    if (op != nullptr && t->text == op) return op;
  return nullptr;
}

int32_t asInt(uint32_t v) { return static_cast<int32_t>(v); }

}  // namespace

void ExpressionParser::fail(const std::string& why) {
  if (error_.empty()) error_ = why;
}

bool ExpressionParser::parse(int32_t& value, std::string& error) {
  error_.clear();
  if (atEnd()) {
    error = "expected an expression";
    return false;
  }
  value = asInt(binary(0, true));
  if (!error_.empty()) {
    error = error_;
    return false;
  }
  return true;
}

uint32_t ExpressionParser::binary(int level, bool evaluate) {
  if (level == kLevelCount) return unary(evaluate);
  uint32_t left = binary(level + 1, evaluate);
  while (error_.empty()) {
    const std::string_view op = operatorAt(level, peek()) ? peek()->text : std::string_view();
    if (op.empty()) break;
    ++pos_;
    if (op == "||" || op == "&&") {
      // The right side is parsed but, when the left decides, not evaluated.
      const bool decided = (op == "||") == (left != 0);
      const uint32_t right = binary(level + 1, evaluate && !decided);
      left = decided ? (op == "||") : (right != 0);
      continue;
    }
    const uint32_t right = binary(level + 1, evaluate);
    if (op == "|") left |= right;
    else if (op == "^") left ^= right;
    else if (op == "&") left &= right;
    else if (op == "==") left = left == right;
    else if (op == "!=") left = left != right;
    else if (op == "<") left = asInt(left) < asInt(right);
    else if (op == ">") left = asInt(left) > asInt(right);
    else if (op == "<=") left = asInt(left) <= asInt(right);
    else if (op == ">=") left = asInt(left) >= asInt(right);
    else if (op == "+") left += right;  // unsigned: wraps as a 32-bit int does
    else if (op == "-") left -= right;
    else if (op == "*") left *= right;
    else if (op == "<<" || op == ">>") {
      if (asInt(right) < 0 || asInt(right) > 31) {
        if (evaluate) fail("shift by " + std::to_string(asInt(right)) + " in a preprocessor expression: the count must be 0 to 31");
        left = 0;
      } else {
        left = op == "<<" ? left << right : uint32_t(asInt(left) >> right);
      }
    } else {  // / and %
      if (right == 0) {
        if (evaluate) fail(std::string(op == "/" ? "division" : "remainder") + " by zero in a preprocessor expression");
        left = 0;
      } else if (asInt(left) == INT_MIN && asInt(right) == -1) {
        left = op == "/" ? left : 0;
      } else {
        left = uint32_t(op == "/" ? asInt(left) / asInt(right) : asInt(left) % asInt(right));
      }
    }
  }
  return left;
}

uint32_t ExpressionParser::unary(bool evaluate) {
  const Token* t = peek();
  if (t != nullptr && t->kind == TokenKind::Punctuator && (t->is("+") || t->is("-") || t->is("~") || t->is("!"))) {
    const char op = t->text[0];
    ++pos_;
    const uint32_t v = unary(evaluate);
    switch (op) {
      case '-': return 0u - v;
      case '~': return ~v;
      case '!': return v == 0;
      default: return v;
    }
  }
  return primary(evaluate);
}

uint32_t ExpressionParser::primary(bool evaluate) {
  const Token* t = peek();
  if (t == nullptr) {
    fail("the expression ends where an operand should be");
    return 0;
  }
  ++pos_;
  if (t->is("(")) {
    const uint32_t v = binary(0, evaluate);
    if (peek() == nullptr || !peek()->is(")")) {
      fail("missing ')' in a preprocessor expression");
      return 0;
    }
    ++pos_;
    return v;
  }
  if (t->kind == TokenKind::Number) return number(*t);
  if (t->kind == TokenKind::Identifier && t->text == "defined") {
    const bool parenthesised = peek() != nullptr && peek()->is("(");
    if (parenthesised) ++pos_;
    const Token* name = peek();
    if (name == nullptr || name->kind != TokenKind::Identifier) {
      fail("'defined' needs a macro name");
      return 0;
    }
    ++pos_;
    if (parenthesised) {
      if (peek() == nullptr || !peek()->is(")")) {
        fail("missing ')' after 'defined(" + std::string(name->text) + "'");
        return 0;
      }
      ++pos_;
    }
    return isDefined_(name->text) ? 1 : 0;
  }
  if (t->kind == TokenKind::Identifier) {
    // GLSL ES §3.4: unlike C, an undefined identifier is an error, not 0.
    if (evaluate) fail("'" + std::string(t->text) + "' is not a defined macro in a preprocessor expression");
    return 0;
  }
  fail("unexpected '" + std::string(t->text) + "' in a preprocessor expression");
  return 0;
}

// Decimal, octal (a leading 0) or hexadecimal (0x), with an optional u or U.
uint32_t ExpressionParser::number(const Token& t) {
  std::string_view s = t.text;
  if (!s.empty() && (s.back() == 'u' || s.back() == 'U')) s.remove_suffix(1);
  uint32_t base = 10;
  if (s.size() > 1 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    base = 16;
    s.remove_prefix(2);
  } else if (s.size() > 1 && s[0] == '0') {
    base = 8;
    s.remove_prefix(1);
  }
  uint64_t value = 0;
  bool ok = !s.empty();
  for (char c : s) {
    const uint32_t digit = c >= '0' && c <= '9' ? uint32_t(c - '0')
                           : c >= 'a' && c <= 'f' ? uint32_t(c - 'a' + 10)
                           : c >= 'A' && c <= 'F' ? uint32_t(c - 'A' + 10)
                                                  : 99;
    if (digit >= base) ok = false;
    value = value * base + digit;
    if (value > UINT32_MAX) ok = false;
    if (!ok) break;
  }
  if (!ok) {
    fail("'" + std::string(t.text) + "' is not a 32-bit integer: preprocessor expressions take integers only");
    return 0;
  }
  return uint32_t(value);
}

}  // namespace lanevm::compiler::pp
