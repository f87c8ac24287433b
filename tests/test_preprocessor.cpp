// lanevm's preprocessor (compiler/Preprocessor.h), against GLSL ES 1.00 and
// 3.00 §3 and the readings of them that dEQP's preprocessor cases check:
// the text it hands glslang, line for line, and the errors it reports.
#include <gtest/gtest.h>

#include "ShaderRun.h"
#include "TestUtil.h"
#include "compiler/frontend/GlslFrontEnd.h"
#include "compiler/preprocess/Preprocessor.h"

namespace lanevm::test {
namespace {

struct Result {
  bool ok = false;
  std::vector<std::string> lines;  // of the output, each trimmed
  std::string log;
  compiler::GlslVersion version;
};

Result preprocess(const std::string& source, Stage stage = Stage::Vertex, uint32_t maxTokens = 1u << 20) {
  compiler::PreprocessOptions options;
  options.fileName = "pp";
  options.limits.maxPreprocessorTokens = maxTokens;
  options.predefinedMacros = [stage](const compiler::GlslVersion& v) { return compiler::predefinedMacros(v, stage); };
  compiler::PreprocessedSource out;
  compiler::Diagnostics diagnostics;
  Result r;
  r.ok = compiler::preprocess(source, options, out, diagnostics);
  r.log = compiler::format(diagnostics);
  r.version = out.version;
  for (size_t start = 0; r.ok && start < out.text.size();) {
    size_t end = out.text.find('\n', start);
    if (end == std::string::npos) end = out.text.size();
    std::string line = out.text.substr(start, end - start);
    line.erase(0, line.find_first_not_of(' '));
    r.lines.push_back(line);
    start = end + 1;
  }
  return r;
}

// The output lines joined by " | ", without the empty ones.
std::string text(const Result& r) {
  std::string s;
  for (const auto& l : r.lines)
    if (!l.empty()) s += (s.empty() ? "" : " | ") + l;
  return s;
}

::testing::AssertionResult failsWith(const Result& r, const std::string& message) {
  if (r.ok) return ::testing::AssertionFailure() << "preprocessed, expected an error: " << text(r);
  if (r.log.find(message) == std::string::npos)
    return ::testing::AssertionFailure() << "expected '" << message << "', got: " << r.log;
  return ::testing::AssertionSuccess();
}

TEST(Preprocessor, KeepsEveryLineWhereItWas) {
  const Result r = preprocess("a\n#define X 1\n/* one\n two */ b X\n\nc /* */ d\n");
  ASSERT_TRUE(r.ok) << r.log;
  ASSERT_GE(r.lines.size(), 6u);
  EXPECT_EQ(r.lines[0], "a");
  EXPECT_EQ(r.lines[1], "");
  EXPECT_EQ(r.lines[3], "b 1");
  EXPECT_EQ(r.lines[5], "c d");
}

TEST(Preprocessor, ObjectAndFunctionMacros) {
  EXPECT_EQ(text(preprocess("#define V (1.5 + 2.5)\n#define F(a, b) a + b\nF(V, ((0.2) + 1.8))\n")),
            "( 1.5 + 2.5 ) + ( ( 0.2 ) + 1.8 )");
  // Operators as arguments, empty bodies and empty argument lists.
  EXPECT_EQ(text(preprocess("#define FOO(a, b) (1 a 9) b 2\nFOO(+, *)\n")), "( 1 + 9 ) * 2");
  EXPECT_EQ(text(preprocess("#define E\n#define G(a)\n#define H() h\nE G(2.0) H() - 1.0\n")), "h - 1.0");
  // A function-like macro's name without '(' is just a name, also across lines.
  EXPECT_EQ(text(preprocess("#define F(a) <a>\nF + F\n(x)\n")), "F + < | x >");
  // Arguments are expanded first, the result is rescanned.
  EXPECT_EQ(text(preprocess("#define FUNC(A) A\n#define A 2.0\nFUNC(A - 1.0)\n")), "2.0 - 1.0");
  EXPECT_EQ(text(preprocess("#define AAA(a,b) a*(BBB(a,b))\n#define BBB(a,b) a-b\nAAA(8.0, 2.0)\n")),
            "8.0 * ( 8.0 - 2.0 )");
  // A parameter named like a macro is the parameter.
  EXPECT_EQ(text(preprocess("#define VALUE 1.0\n#define F(VALUE, B) (VALUE-B)\nF(3.0, 2.0)\n")),
            "( 3.0 - 2.0 )");
}

TEST(Preprocessor, SelfReferenceStopsAfterOneExpansion) {
  EXPECT_EQ(text(preprocess("#define AAA AAA\nAAA\n")), "AAA");
  EXPECT_EQ(text(preprocess("#define AAA (1.0+BBB)\n#define BBB (2.0+AAA)\nAAA\n")), "( 1.0 + ( 2.0 + AAA ) )");
  EXPECT_EQ(text(preprocess("#define AAA(a, b) AAA(b, a)\nAAA(1.0, 2.0)\n")), "AAA ( 2.0 , 1.0 )");
  // The macros Debian's glslang 12 recursed on without end: a call whose
  // arguments run past the expansion that began it.
  EXPECT_EQ(text(preprocess("#define m(a) a\n#define a m((a)\na)\n")), "( a )");
}

TEST(Preprocessor, NumbersAreWholeTokens) {
  // "1e" is one (invalid) number: the macro e does not split it.
  EXPECT_EQ(text(preprocess("#define e +1\nint n = 1e;\n")), "int n = 1e ;");
  EXPECT_EQ(text(preprocess("#define E 1\n1.0e+5 0x1E .5e-3 1u E\n")), "1.0e+5 0x1E .5e-3 1u 1");
  EXPECT_FALSE(compile("#define e +1\nvoid main() { int n = 1e; gl_Position = vec4(0.0); }\n").ok());
}

TEST(Preprocessor, RedefinitionMustBeTheSame) {
  EXPECT_TRUE(preprocess("#define A 1\n#define A 1\n#define F(a,b)\t\t(a  +b)\n#define F( a, b )(a\t+b)\n").ok);
  EXPECT_TRUE(preprocess("#define F(a,b) (a  +b)\n#define F(a,b)(a /* comment\n */ +b)\n").ok);
  EXPECT_TRUE(failsWith(preprocess("#define V (A - 1.0)\n#define V (A- 1.0)\n"), "redefined differently"));
  EXPECT_TRUE(failsWith(preprocess("#define V (A - 1.0)\n#define V (A - 1.1)\n"), "redefined differently"));
  EXPECT_TRUE(failsWith(preprocess("#define F(a,b) a+b\n#define F(A,b) A+b\n"), "redefined differently"));
  EXPECT_TRUE(failsWith(preprocess("#define F(a,b) a+b\n#define F(a,b,c) a+b+c\n"), "redefined differently"));
  EXPECT_TRUE(preprocess("#define F(a,b) a+b\n#undef F\n#define F(a,b) a-b\n").ok);
}

TEST(Preprocessor, ReservedAndPredefinedNames) {
  for (const char* name : {"__LINE__", "__FILE__", "__VERSION__", "GL_ES"})
    EXPECT_TRUE(failsWith(preprocess(std::string("#undef ") + name + "\n"), "predefined macro"));
  EXPECT_TRUE(failsWith(preprocess("#define GL_VALUE 1.0\n"), "names beginning with GL_ are reserved"));
  EXPECT_TRUE(failsWith(preprocess("#define defined 1\n"), "'defined' cannot be a macro name"));
  // Names with "__" are reserved but not errors, in ES 1.00 and 3.00 alike.
  const Result r = preprocess("#define __VALUE__ 1\n__VALUE__\n");
  ASSERT_TRUE(r.ok);
  EXPECT_NE(r.log.find("warning: macro names containing '__' are reserved"), std::string::npos);
  EXPECT_TRUE(preprocess("#define define 1\ndefine\n").ok);
}

TEST(Preprocessor, MalformedDefinitions) {
  EXPECT_TRUE(failsWith(preprocess("#define\n"), "#define needs a macro name"));
  EXPECT_TRUE(failsWith(preprocess("#define 123 321\n"), "#define needs a macro name, not '123'"));
  EXPECT_TRUE(failsWith(preprocess("#undef 123\n"), "#undef needs a macro name"));
  EXPECT_TRUE(failsWith(preprocess("#define A 1\n#undef A B\n"), "unexpected 'B' after #undef A"));
  EXPECT_TRUE(failsWith(preprocess("#define F(a,a) a\n"), "two parameters named 'a'"));
  EXPECT_TRUE(failsWith(preprocess("#define F(a b) a\n"), "missing ')' or ','"));
  EXPECT_TRUE(failsWith(preprocess("#define F(,a) a\n"), "expected a parameter name, found ','"));
  EXPECT_TRUE(failsWith(preprocess("#define F(\n"), "expected a parameter name"));
  EXPECT_TRUE(failsWith(preprocess("#define F(a) #a\n"), "'#' is not an operator of GLSL ES"));
  EXPECT_TRUE(failsWith(preprocess("#define F(a) a ## b\n"), "'##' is not an operator of GLSL ES"));
}

TEST(Preprocessor, CallsWithTheWrongArguments) {
  const std::string f = "#define FUNC(a,b) a+b\n";
  EXPECT_TRUE(failsWith(preprocess(f + "FUNC()\n"), "macro 'FUNC' takes 2 arguments, given 1"));
  EXPECT_TRUE(failsWith(preprocess(f + "FUNC(1.0)\n"), "takes 2 arguments, given 1"));
  EXPECT_TRUE(failsWith(preprocess(f + "FUNC(1.0, 2.0, 3.0)\n"), "takes 2 arguments, given 3"));
  EXPECT_TRUE(failsWith(preprocess(f + "FUNC((();\n"), "unterminated call of macro 'FUNC'"));
  // A call may not run into a directive.
  EXPECT_TRUE(failsWith(preprocess(f + "FUNC(1.0,\n#define X\n2.0)\n"), "unterminated call"));
  // But it may span lines, and stays on them.
  const Result r = preprocess(f + "x = FUNC(1.0,\n  2.0);\n");
  ASSERT_TRUE(r.ok) << r.log;
  EXPECT_EQ(r.lines[1], "x = 1.0 +");
  EXPECT_EQ(r.lines[2], "2.0 ;");
}

TEST(Preprocessor, LineFileAndVersion) {
  // Arguments are expanded where they are; a replacement list is expanded
  // on the line where the call ends (dEQP's predefined_macros.line_2).
  const Result r = preprocess("a\nb\n#define BBB __LINE__, /*\n */ __LINE__\n#define AAA(a,b) BBB, a, b\n\nc\nd\n"
                              "out0 = vec4(AAA(__LINE__,\n __LINE__\n ));\n");
  ASSERT_TRUE(r.ok) << r.log;
  EXPECT_NE(text(r).find("vec4 ( 11 , 11 , 9 , | 10 | ) ;"), std::string::npos) << text(r);
  EXPECT_EQ(text(preprocess("x __LINE__\n#line 234 10\n__LINE__ __FILE__\n")), "x 1 | #line 234 10 | 234 10");
  EXPECT_EQ(text(preprocess("#define A 4\n#line A\n__LINE__\n#line (233 +10) (+10)\n__LINE__ __FILE__\n")),
            "#line 4 0 | 4 | #line 243 10 | 243 10");
  // Desktop GLSL before 3.30 numbers the directive's own line.
  EXPECT_EQ(text(preprocess("#version 110\n#line 20\n__LINE__ __VERSION__\n")), "#version 110 | #line 20 0 | 21 110");
  EXPECT_TRUE(failsWith(preprocess("#line\n"), "#line: expected an expression"));
  EXPECT_TRUE(failsWith(preprocess("#line 22 1.234\n"), "is not a 32-bit integer"));
  EXPECT_TRUE(failsWith(preprocess("#line 233 10 2\n"), "#line takes a line number and an optional"));
  EXPECT_TRUE(failsWith(preprocess("#line foobar\n"), "'foobar' is not a defined macro"));
  EXPECT_EQ(text(preprocess("__VERSION__ GL_ES\n")), "100 1");
  EXPECT_EQ(text(preprocess("#version 300 es\n__VERSION__ GL_ES GL_FRAGMENT_PRECISION_HIGH\n")),
            "#version 300 es | 300 1 1");
}

TEST(Preprocessor, VersionComesFirst) {
  // Comments and blank lines may come before it (GLSL ES 3.00 §3.3); it is
  // moved to the first line, and #line keeps the numbering.
  const Result r = preprocess("// a comment\n\n/* another */\n#version 300 es\nx __LINE__\n");
  ASSERT_TRUE(r.ok) << r.log;
  EXPECT_EQ(r.lines[0], "#version 300 es");
  EXPECT_EQ(r.lines[1], "#line 5");
  EXPECT_EQ(r.lines[2], "x 5");
  EXPECT_EQ(r.version.number, 300);
  EXPECT_TRUE(r.version.es);
  EXPECT_TRUE(compile("// a comment\n\n#version 300 es\nvoid main() { gl_Position = vec4(0.0); }\n").ok());
  const auto late = compile("// a comment\n\n#version 300 es\nvoid main() { gl_Position = vec4(undeclared); }\n");
  EXPECT_TRUE(failsAt(late, 4, 34, "undeclared"));
  EXPECT_TRUE(failsWith(preprocess("precision mediump float;\n#version 100\n"), "#version must come before anything"));
  EXPECT_TRUE(failsWith(preprocess("#define FOO BAR\n#version 100\n"), "#version must come before anything"));
  EXPECT_FALSE(compile("#version 99\nvoid main() { gl_Position = vec4(0.0); }\n").ok());
}

TEST(Preprocessor, Conditionals) {
  EXPECT_EQ(text(preprocess("#if 0\na\n#elif 0\nb\n#elif 1\nc\n#else\nd\n#endif\n")), "c");
  EXPECT_EQ(text(preprocess("#if 1\n# if 0\na\n# else\n#  if 0\nb\n#  elif 1\nc\n#  endif\n# endif\n#endif\n")), "c");
  EXPECT_EQ(text(preprocess("#define AAA\n#ifdef AAA\na\n#endif\n#ifndef AAA\nb\n#endif\n#if defined ( AAA)\nc\n#endif\n")),
            "a | c");
  // Skipped groups hold anything: unknown directives, bad characters, unbalanced #elif syntax.
  EXPECT_EQ(text(preprocess("#if 0\n#unknown $ @\n#if garbage (((\n#else foo\n#endif\n#else\nok\n#endif\n")), "ok");
  // `defined` may come from a macro.
  EXPECT_EQ(text(preprocess("#define AAA defined(BBB)\n#if !AAA\nyes\n#endif\n")), "yes");
  // The directive after #pragma is not expanded; neither is #extension.
  EXPECT_EQ(text(preprocess("#define off INVALID\n#pragma debug(off)\n#define warn enable\n#extension all : warn\n")),
            "#pragma debug ( off ) | #extension all : warn");
}

TEST(Preprocessor, ExpressionsLikeC) {
  const std::pair<const char*, bool> cases[] = {
      {"(4 << 2) == 16", true}, {"(5 >> 1) == 2", true}, {"(6 | 5) == 7", true}, {"(6 & 5) == 4", true},
      {"(6 ^ 5) == 3", true}, {"(12 % 5) == 2", true}, {"-4 + 5 == 1", true}, {"2 - 2 / 2 == 1", true},
      {"( 8 % ~ 4 ) == 3", true}, {"( 8 / ~ 2 ) == -2", true}, {"( 8 >> 3 + 2 ) == 0", true},
      {"( 8 != 3 >= 2 ) == 1", true}, {"( 8 & 3 != 2 ) == 0", true}, {"( 8 ^ 3 & 2 ) == 10", true},
      {"( 0 && 3 | 2 )", false}, {"( 0 || 4 && 0 )", false}, {"!((~2 >> 1) & 1)", true},
      {"!((~(- - - - - 1 + + + + + +1) >> 1) & 1)", false}, {"((  (4   ) )  ) >= 4", true},
      {"1 || UNDEFINED", true}, {"0 && UNDEFINED", false}, {"0 && (1 / 0)", false}, {"010 == 8", true},
      {"0xFFFFFFFF == -1", true}, {"(-2147483647 - 1) / -1 < 0", true},
  };
  for (const auto& [expression, value] : cases) {
    SCOPED_TRACE(expression);
    const Result r = preprocess(std::string("#if ") + expression + "\nyes\n#else\nno\n#endif\n");
    ASSERT_TRUE(r.ok) << r.log;
    EXPECT_EQ(text(r), value ? "yes" : "no");
  }
}

TEST(Preprocessor, BadExpressions) {
  const std::pair<const char*, const char*> cases[] = {
      {"", "expected an expression"}, {"!", "the expression ends where an operand should be"},
      {"3+4+", "the expression ends where"}, {"4 4", "unexpected tokens after the expression"},
      {"4 * * 4", "unexpected '*'"}, {"(4)(4)", "unexpected tokens after"}, {"4)", "unexpected tokens after"},
      {"((4 + 7)", "missing ')'"}, {"1.231", "'1.231' is not a 32-bit integer"}, {"1 foobar", "unexpected tokens"},
      {"+ ++1", "unexpected '++'"}, {"1 - CCC + (-AAA || BBB)", "'CCC' is not a defined macro"},
      {"defined", "'defined' needs a macro name"}, {"defined()", "'defined' needs a macro name"},
      {"defined(AAA", "missing ')' after 'defined(AAA'"}, {"defined((AAA))", "'defined' needs a macro name"},
      {"1 / 0", "division by zero"}, {"1 % 0", "remainder by zero"}, {"1 << 32", "shift by 32"},
      {"4294967296", "is not a 32-bit integer"}, {"09", "is not a 32-bit integer"},
  };
  for (const auto& [expression, message] : cases) {
    SCOPED_TRACE(expression);
    EXPECT_TRUE(failsWith(preprocess(std::string("#if ") + expression + "\n#endif\n"), message));
  }
}

TEST(Preprocessor, ConditionalStructure) {
  EXPECT_TRUE(failsWith(preprocess("#if 1\nx\n"), "1:1: error: #if, #ifdef or #ifndef without a matching #endif"));
  EXPECT_TRUE(failsWith(preprocess("#if 1\n#if 1\n#endif\n"), "1:1: error: #if, #ifdef or #ifndef without"));
  EXPECT_TRUE(failsWith(preprocess("#else\n#endif\n"), "#else without #if"));
  EXPECT_TRUE(failsWith(preprocess("#elif 1\n#endif\n"), "#elif without #if"));
  EXPECT_TRUE(failsWith(preprocess("#endif\n"), "#endif without #if"));
  EXPECT_TRUE(failsWith(preprocess("#if 0\n#else\n#elif 1\n#endif\n"), "#elif after #else"));
  EXPECT_TRUE(failsWith(preprocess("#if 0\n#else\n#else\n#endif\n"), "#else after #else"));
  EXPECT_TRUE(failsWith(preprocess("#if 1\n#else foobar\n#endif\n"), "unexpected 'foobar' after #else"));
  EXPECT_TRUE(failsWith(preprocess("#if 1\n#endif foobar\n"), "unexpected 'foobar' after #endif"));
  EXPECT_TRUE(failsWith(preprocess("#ifdef FOO foobar\n#endif\n"), "unexpected 'foobar' after #ifdef FOO"));
  EXPECT_TRUE(failsWith(preprocess("#ifdef 1\n#endif\n"), "#ifdef needs a macro name"));
  EXPECT_TRUE(failsWith(preprocess("#ifndef\n#endif\n"), "#ifndef needs a macro name"));
  EXPECT_TRUE(failsWith(preprocess(std::string(300, '\n') + [] {
                          std::string s;
                          for (int i = 0; i < 300; ++i) s += "#if 1\n";
                          return s;
                        }()),
                        "#if nesting is deeper than maxNestingDepth = 256"));
}

TEST(Preprocessor, DirectivesAndCharacters) {
  EXPECT_TRUE(preprocess("#\n  # // comment\n/*x*/ # /* */\n").ok);  // null directives
  EXPECT_TRUE(failsWith(preprocess("#defin AAA\n"), "unknown preprocessor directive #defin"));
  EXPECT_TRUE(failsWith(preprocess("#error 1 * AAA /* comment */\n"), "#error 1 * AAA"));
  EXPECT_TRUE(failsWith(preprocess("#error\n"), "1:2: error: #error"));
  EXPECT_TRUE(failsWith(preprocess("float $x;\n"), "'$' is not in GLSL's character set"));
  EXPECT_TRUE(failsWith(preprocess("a # b\n"), "'#' may only begin a directive"));
  // Characters GLSL lacks are fine in comments and skipped groups.
  EXPECT_TRUE(preprocess("// $ \xc2\xa4\n/* @ ` */\n#if 0\n$\n#endif\n").ok);
  // Line continuation is GLSL ES 3.00's (and desktop GLSL's), not ES 1.00's.
  EXPECT_EQ(text(preprocess("#version 300 es\n#define A 1 \\\n + 2\nA\n")), "#version 300 es | 1 + 2");
  EXPECT_TRUE(failsWith(preprocess("#define A 1 \\\n + 2\n"), "'\\' is not in GLSL's character set"));
}

// A pragma's tokens are the implementation's (§3.4): the character set does
// not apply to them, they are not expanded, and those lanevm does not know
// are dropped. glslang sees the pragmas it checks (STDGL, optimize, debug).
TEST(Preprocessor, PragmasBelongToTheImplementation) {
  const Result libretro = preprocess(
      "#pragma parameter CRTgamma \"CRTGeom Target Gamma\" 2.4 0.1 5.0 0.1\n"
      "#pragma parameter BLUR \"Flou \xc3\xa0 l\xe2\x80\x99\xc3\xa9" "cran \xe2\x80\x94 \xc2\xa4\" 1.0 0.0 2.0 0.1 $ @ `\n"
      "a\n");
  ASSERT_TRUE(libretro.ok) << libretro.log;
  EXPECT_EQ(text(libretro), "a");
  EXPECT_EQ(libretro.lines.size(), 4u) << "each line stays where it was";
  EXPECT_EQ(text(preprocess("#pragma\n#pragma STDGL invariant(all)\n#pragma debug(off)\n#pragma optimize(on)\n")),
            "#pragma STDGL invariant ( all ) | #pragma debug ( off ) | #pragma optimize ( on )");
  // Not expanded (dEQP's pragma_macro_exp).
  EXPECT_EQ(text(preprocess("#define off INVALID\n#pragma debug(off)\n")), "#pragma debug ( off )");
  // A pragma still names its pragma (dEQP's invalid_pragma_invalid_token).
  EXPECT_TRUE(failsWith(preprocess("#pragma \xc2\xa4\xc2\xa4\xc2\xbd\n"), "1:9: error: #pragma needs a pragma's name, not byte 0xc2"));
  EXPECT_TRUE(failsWith(preprocess("#pragma \"x\"\n"), "#pragma needs a pragma's name, not '\"'"));
  // The standard pragmas have their syntax (dEQP's invalid_pragma_invalid_debug).
  EXPECT_TRUE(failsWith(preprocess("#pragma debug(1.23)\n"), "1:9: error: #pragma debug takes (on) or (off)"));
  EXPECT_TRUE(failsWith(preprocess("#pragma optimize on\n"), "#pragma optimize takes (on) or (off)"));
  // Outside a pragma the character set holds, and a skipped pragma is not read.
  EXPECT_TRUE(failsWith(preprocess("#pragma x\nfloat \"x\";\n"), "2:7: error: '\"' is not in GLSL's character set"));
  EXPECT_TRUE(preprocess("#if 0\n#pragma \xc2\xa4\n#endif\n").ok);
}

// RetroArch's libretro shaders declare their parameters in pragmas, with
// quoted descriptions in any language; the shader reads each as a macro or,
// with PARAMETER_UNIFORM, as a uniform.
TEST(Preprocessor, ALibretroShaderWithParametersCompilesAndRuns) {
  const std::string shader =
      "#pragma parameter CRTgamma \"CRTGeom Target Gamma\" 2.4 0.1 5.0 0.1\n"
      "#pragma parameter BLUR \"Flou \xc3\xa0 l\xe2\x80\x99\xc3\xa9" "cran \xe2\x80\x94 net\" 1.0 0.0 2.0 0.1\n"
      "#ifdef PARAMETER_UNIFORM\nuniform float CRTgamma;\nuniform float BLUR;\n#else\n"
      "#define CRTgamma 2.4\n#define BLUR 1.0\n#endif\n"
      "attribute vec4 VertexCoord;\nvarying vec2 v;\n"
      "void main() { v = vec2(CRTgamma * 2.0, BLUR + 0.5); gl_Position = VertexCoord; }\n";
  for (const bool uniforms : {false, true}) {
    ShaderRun run((uniforms ? "#define PARAMETER_UNIFORM\n" : "") + shader, 1);
    run.input("VertexCoord", std::vector<glm::vec4>{glm::vec4(1.0f)});
    if (uniforms) {
      run.uniform("CRTgamma", 3.0f);
      run.uniform("BLUR", 0.25f);
    }
    ASSERT_TRUE(run.run()) << run.error();
    EXPECT_EQ(run.f("v", 0, 0), uniforms ? 6.0f : 2.4f * 2.0f);
    EXPECT_EQ(run.f("v", 0, 1), uniforms ? 0.75f : 1.5f);
  }
}

// GLSL ES 1.00 and 3.00 §3.4: #extension comes before the first token that
// is not a directive's (desktop GLSL has no such rule).
TEST(Preprocessor, ExtensionsComeBeforeTheCode) {
  EXPECT_TRUE(preprocess("#extension all : warn\n#define A 1\n#extension all : disable\nfloat x;\n").ok);
  for (const char* version : {"#version 100\n", "#version 300 es\n", ""})
    EXPECT_TRUE(failsWith(preprocess(std::string(version) + "precision mediump float;\n#extension all : warn\n"),
                          "#extension must come before the shader's first token that is not a directive"))
        << version;
  EXPECT_TRUE(failsWith(preprocess("void main()\n{\n#extension all : disable\n}\n"), "3:2: error: #extension must come"));
  EXPECT_TRUE(preprocess("#version 450\nfloat x;\n#extension all : warn\n").ok);
}

// The backslash is in GLSL ES 3.00's character set (§3.1), for line
// continuation: one in a directive is no error by itself (dEQP's
// line_continuation.middle_of_line), one in the code is not a token.
TEST(Preprocessor, BackslashesInGlslEs300) {
  EXPECT_EQ(text(preprocess("#version 300 es\n#define A a \\ b\n#define B 1.0\nB\n")), "#version 300 es | 1.0");
  EXPECT_TRUE(failsWith(preprocess("#version 300 es\n#define A a \\ b\nA\n"), "3:1: error: '\\' is not a token"));
  EXPECT_TRUE(failsWith(preprocess("#version 300 es\nfloat x = 1.0 \\ 2.0;\n"), "2:15: error: '\\' is not a token"));
  EXPECT_TRUE(failsWith(preprocess("#define A a \\ b\n"), "'\\' is not in GLSL's character set"));
}

// ES 3.00 lets `defined` be a macro (dEQP's GLES3 define_defined and
// define_defined_outside_if): in #if it is still the operator, even where a
// macro expands to it, and outside one it expands. ES 1.00 refuses it.
TEST(Preprocessor, DefinedAsAMacroInGlslEs300) {
  const std::string head = "#version 300 es\n#define CCC 1\n#define defined BBB\n#define AAA defined\n";
  EXPECT_EQ(text(preprocess(head + "#if AAA CCC\nyes\n#else\nno\n#endif\n#if defined DDD\nno\n#endif\n")),
            "#version 300 es | yes");
  EXPECT_EQ(text(preprocess("#version 300 es\n#define defined 5\n#define AAA defined\nint x = AAA + defined;\n")),
            "#version 300 es | int x = 5 + 5 ;");
  EXPECT_TRUE(failsWith(preprocess("#version 100\n#define defined 1\n"), "'defined' cannot be a macro name"));
}

TEST(Preprocessor, TokenPastingInDesktopGlsl) {
  EXPECT_EQ(text(preprocess("#version 450\n#define CAT(a, b) a ## b\n#define N 3\nCAT(x, N) CAT(1, 2)\n")),
            "#version 450 | xN 12");
  EXPECT_TRUE(failsWith(preprocess("#version 450\n#define CAT(a, b) a ## b\nCAT(+, /)\n"), "does not give one token"));
}

TEST(Preprocessor, ExpansionIsBounded) {
  // 2^12 copies, made by 2^13 + 2^12 - 2 substituted tokens in all.
  std::string bomb = "#define A0 x\n";
  for (int i = 1; i <= 12; ++i) bomb += "#define A" + std::to_string(i) + " A" + std::to_string(i - 1) + " A" +
                                        std::to_string(i - 1) + "\n";
  const Result within = preprocess(bomb + "A12\n", Stage::Vertex, 1u << 14);
  ASSERT_TRUE(within.ok) << within.log;
  EXPECT_EQ(within.lines[13].size(), 4096 * 2 - 1);  // "x x ... x"
  EXPECT_TRUE(failsWith(preprocess(bomb + "A12\n", Stage::Vertex, 1u << 12),
                        "14:1: error: macro expansion produces more than maxPreprocessorTokens = 4096 tokens"));
}

TEST(Preprocessor, PredefinedMacrosFollowGlslang) {
  // Extension macros come from glslang's own list, for the version and stage.
  EXPECT_EQ(text(preprocess("GL_OES_standard_derivatives\n", Stage::Fragment)), "1");
  EXPECT_EQ(text(preprocess("#version 450\nGL_core_profile GL_ES\n")), "#version 450 | 1 GL_ES");
}

}  // namespace
}  // namespace lanevm::test
