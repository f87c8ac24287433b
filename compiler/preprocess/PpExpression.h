// The expressions of #if, #elif and #line (GLSL ES 1.00 and 3.00 §3.4):
// 32-bit integers, the operators defined, + - ~ ! (unary), * / %, + -,
// << >>, < > <= >=, == !=, &, ^, |, && and || with C's precedence, and
// short-circuit evaluation, so that `#if 1 || UNDEFINED` is true while an
// undefined identifier that is evaluated is an error, as dEQP expects.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "compiler/preprocess/PpLexer.h"

namespace lanevm::compiler::pp {

class ExpressionParser {
 public:
  // `tokens` are macro-expanded except after `defined`; `isDefined` answers for those.
  ExpressionParser(const std::vector<Token>& tokens, std::function<bool(std::string_view)> isDefined)
      : tokens_(tokens), isDefined_(std::move(isDefined)) {}

  // One expression from where the last one ended. False with `error` set
  // for a malformed or unevaluable expression.
  bool parse(int32_t& value, std::string& error);
  bool atEnd() const { return pos_ >= tokens_.size(); }

 private:
  // Each returns the value; `evaluate` false parses a short-circuited
  // operand without reporting what only evaluating it would find.
  uint32_t binary(int level, bool evaluate);
  uint32_t unary(bool evaluate);
  uint32_t primary(bool evaluate);
  uint32_t number(const Token& t);
  const Token* peek() const { return pos_ < tokens_.size() ? &tokens_[pos_] : nullptr; }
  void fail(const std::string& why);

  const std::vector<Token>& tokens_;
  std::function<bool(std::string_view)> isDefined_;
  size_t pos_ = 0;
  std::string error_;
};

}  // namespace lanevm::compiler::pp
