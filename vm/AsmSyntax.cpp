#include "vm/AsmSyntax.h"

#include <bit>
#include <charconv>
#include <cstdio>
#include <cstdlib>

#include "vm/StageCode.h"

namespace lanevm::vm::asmtext {

namespace {

bool readNumber(std::string_view text, uint32_t& value, int base = 10) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, base);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

std::string_view trim(std::string_view s) {
  const size_t start = s.find_first_not_of(" \t\r");
  if (start == std::string_view::npos) return {};
  return s.substr(start, s.find_last_not_of(" \t\r") - start + 1);
}

bool readLines(std::string_view text, const std::function<bool(std::string_view, std::string&)>& readLine,
               std::string& error) {
  std::string why;
  for (uint32_t number = 1; !text.empty(); ++number) {
    const size_t end = text.find('\n');
    if (!readLine(text.substr(0, end), why)) {
      error = "line " + std::to_string(number) + ": " + why;
      return false;
    }
    text = end == std::string_view::npos ? std::string_view() : text.substr(end + 1);
  }
  return true;
}

std::string immediate(char letter, uint32_t value) {
  switch (letter) {
    case 'n': return "n=" + std::to_string(value);
    case 'k': return "stride=" + std::to_string(value);
    case 'p': return "slot " + std::to_string(value);
    case 't': return "@" + std::to_string(value);
  }
  return std::to_string(value);
}

bool readImmediate(char letter, std::string_view text, uint32_t& value) {
  auto after = [&](std::string_view prefix) {
    return text.substr(0, prefix.size()) == prefix && readNumber(text.substr(prefix.size()), value);
  };
  switch (letter) {
    case 'n': return after("n=");
    case 'k': return after("stride=");
    case 'p': return after("slot ");
    case 't':
      if (text != "@") return after("@");
      value = 0;  // linked later
      return true;
  }
  return false;
}

void splitInstruction(std::string_view line, std::string_view& mnemonic, std::vector<std::string_view>& operands) {
  line = trim(line);
  const size_t space = line.find(' ');
  mnemonic = line.substr(0, space);
  operands.clear();
  if (space == std::string_view::npos) return;
  std::string_view rest = trim(line.substr(space));
  if (rest.substr(0, 9) == "(uniform)") rest = trim(rest.substr(9));
  while (!rest.empty()) {
    const size_t comma = rest.find(',');
    operands.push_back(trim(rest.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
}

std::optional<Op> opcodeNamed(std::string_view mnemonic) {
  for (uint32_t op = 0; op < kOpCount; ++op)
    if (mnemonic == kOpInfo[op].mnemonic) return static_cast<Op>(op);
  return std::nullopt;
}

bool splitRegister(std::string_view text, std::string_view& prefix, uint32_t& number) {
  const size_t digits = text.find_first_of("0123456789");
  if (digits == std::string_view::npos) return false;
  prefix = text.substr(0, digits);
  return readNumber(text.substr(digits), number);
}

std::string constantText(uint32_t bits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.9g", std::bit_cast<float>(bits));
  std::string text = buf;
  if (bits == kTrue) return text + " | true";
  if (bits < 0x10000) return text + " | " + std::to_string(bits);
  if (std::bit_cast<uint32_t>(std::strtof(buf, nullptr)) != bits) {
    std::snprintf(buf, sizeof buf, " | 0x%08x", bits);
    text += buf;
  }
  return text;
}

bool readConstant(std::string_view text, uint32_t& bits) {
  const size_t bar = text.find('|');
  if (bar != std::string_view::npos) {
    const std::string_view exact = trim(text.substr(bar + 1));
    if (exact == "true") {
      bits = kTrue;
      return true;
    }
    if (exact.substr(0, 2) == "0x") return readNumber(exact.substr(2), bits, 16);
    return readNumber(exact, bits);
  }
  const std::string number(trim(text));
  char* end = nullptr;
  const float f = std::strtof(number.c_str(), &end);
  if (number.empty() || end != number.c_str() + number.size()) return false;
  bits = std::bit_cast<uint32_t>(f);
  return true;
}

bool readBasicType(std::string_view name, BasicType& type) {
  for (ScalarKind kind : {ScalarKind::Float, ScalarKind::Int, ScalarKind::UInt, ScalarKind::Bool})
    for (uint8_t columns = 1; columns <= 4; ++columns)
      for (uint8_t rows = 1; rows <= 4; ++rows) {
        if (columns > 1 && (kind != ScalarKind::Float || rows == 1)) continue;
        const BasicType t{kind, rows, columns, SamplerDim::None};
        if (glslName(t) == name) {
          type = t;
          return true;
        }
      }
  for (SamplerDim dim : {SamplerDim::Tex2D, SamplerDim::Cube, SamplerDim::Tex3D, SamplerDim::Tex2DShadow,
                         SamplerDim::Tex2DArray, SamplerDim::CubeShadow, SamplerDim::Tex2DArrayShadow})
    for (ScalarKind sampled : {ScalarKind::Float, ScalarKind::Int, ScalarKind::UInt}) {
      const BasicType t{ScalarKind::Sampler, 1, 1, dim, sampled};
      if (glslName(t) == name) {
        type = t;
        return true;
      }
    }
  return false;
}

}  // namespace lanevm::vm::asmtext
