// Bad input never crashes and never hangs: each case ends in an error that
// says what is wrong.
#include "TestUtil.h"

#include <random>

namespace lanevm::test {
namespace {

std::string errors(const compiler::CompiledShader& shader) { return compiler::format(shader.diagnostics); }

TEST(BadInput, EmptySourceHasNoMain) {
  for (const char* source : {"", "   \n\t\n", "// only a comment\n"}) {
    const auto shader = compile(source);
    EXPECT_FALSE(shader.ok());
    EXPECT_NE(errors(shader).find("Missing entry point"), std::string::npos) << errors(shader);
  }
}

TEST(BadInput, MissingMain) {
  const auto shader = compile("void helper() {}\n");
  EXPECT_FALSE(shader.ok());
  EXPECT_NE(errors(shader).find("Missing entry point"), std::string::npos) << errors(shader);
}

TEST(BadInput, BinaryGarbageIsRejectedWhereItStarts) {
  std::mt19937 random(42);
  for (int round = 0; round < 20; ++round) {
    std::string garbage(4096, '\0');
    for (char& c : garbage) c = static_cast<char>(random());
    const auto shader = compile(garbage);
    EXPECT_FALSE(shader.ok());
  }
  EXPECT_TRUE(failsAt(compile("void main() {\n  gl_Position = vec4(0.0);\x01\n}\n"), 2, 27,
                      "byte 0x01 is not allowed"));
}

TEST(BadInput, RandomPrintableTextGivesErrors) {
  std::mt19937 random(7);
  const std::string alphabet = "abcxyz019_ +-*/(){}[];,.=<>!&|?:\n#";
  for (int round = 0; round < 200; ++round) {
    std::string text(512, ' ');
    for (char& c : text) c = alphabet[random() % alphabet.size()];
    EXPECT_FALSE(compile(text).ok());
  }
}

TEST(BadInput, TenMegabyteSourceIsOverTheSizeLimit) {
  std::string big = "void main() { gl_Position = vec4(0.0); }\n";
  big.resize(10u << 20, ' ');
  const auto shader = compile(big);
  EXPECT_FALSE(shader.ok());
  EXPECT_NE(errors(shader).find("10485760 bytes, over the limit maxSourceBytes = 1048576"), std::string::npos)
      << errors(shader);
}

TEST(BadInput, DeepNestingIsOverTheNestingLimit) {
  const std::string source = "void main() { gl_Position = vec4(" + std::string(1000, '(') + "1.0" +
                             std::string(1000, ')') + "); }\n";
  const auto shader = compile(source);
  EXPECT_FALSE(shader.ok());
  EXPECT_NE(errors(shader).find("maxNestingDepth = 256"), std::string::npos) << errors(shader);
}

// `a+a+...+a` with n operators: a left-deep tree n levels deep.
std::string operatorChain(int n) {
  std::string chain = "uniform float a;\nvoid main() { float x = a";
  for (int i = 0; i < n; ++i) chain += "+a";
  return chain + "; gl_Position = vec4(x); }\n";
}

TEST(BadInput, LongOperatorChainIsOverTheStatementLimit) {
  const auto shader = compile(operatorChain(100000));
  EXPECT_FALSE(shader.ok());
  EXPECT_NE(errors(shader).find("maxStatementOperators = 8192"), std::string::npos) << errors(shader);
}

TEST(BadInput, ChainJustUnderTheLimitCompiles) {
  // The deepest tree the source guard lets through: glslang recurses over it
  // on the compiler's own stack.
  EXPECT_TRUE(compiles(compile(operatorChain(8000))));
}

TEST(BadInput, UnterminatedComment) {
  EXPECT_TRUE(failsAt(compile("void main() {\n  /* never closed\n  gl_Position = vec4(0.0);\n}\n"), 2, 3,
                      "unterminated /* comment"));
}

TEST(BadInput, StrayPreprocessorAndVersionErrors) {
  EXPECT_FALSE(compile("#version 999\nvoid main() {}\n").ok());
  EXPECT_FALSE(compile("void main() { gl_Position = vec4(0.0); }\n#version 100\n").ok());
  EXPECT_FALSE(compile("#if 1\nvoid main() { gl_Position = vec4(0.0); }\n").ok());
}

}  // namespace
}  // namespace lanevm::test
