// Hostile shaders: every file of tests/hostile/ and the large inputs made
// below are compiled in a child process, so that a hang, a crash or a
// memory blowup fails the test loudly instead of taking the suite down. The
// child runs under a 1 GiB address-space limit (except under
// AddressSanitizer, whose shadow memory is reserved address space) and a
// CPU-time limit; the parent reads its diagnostics through a pipe and its
// resource use from wait4, and checks both.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "ShaderRun.h"

#if defined(__SANITIZE_ADDRESS__)
#define LANEVM_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define LANEVM_ASAN 1
#endif
#endif


namespace lanevm::test {
namespace {

constexpr rlim_t kMemoryBytes = rlim_t(1) << 30;
// What a hostile compile may take: 2 s in an optimised build, sanitized
// (make sanitize) or not; they take 0.01 to 0.5 s in a release build. An
// unoptimised build runs 10 to 30 times slower under a sanitizer, so it gets
// ten times as long; a hang still ends at the CPU rlimit.
#ifndef __OPTIMIZE__
constexpr double kCpuSeconds = 20.0;
constexpr rlim_t kCpuLimitSeconds = 120;
#else
constexpr double kCpuSeconds = 2.0;
constexpr rlim_t kCpuLimitSeconds = 30;
#endif
// The largest sources the compile budget lets through (just under
// maxInlinedWords or maxInlinedCalls) take up to 1 s
// in a release build, and AddressSanitizer makes glslang and SPIRV-Tools
// three times slower: they get three times as long under it.
#ifdef LANEVM_ASAN
constexpr double kAtTheBudgetCpuSeconds = 3 * kCpuSeconds;
#else
constexpr double kAtTheBudgetCpuSeconds = kCpuSeconds;
#endif

struct ChildCompile {
  bool completed = false;  // the child exited normally
  std::string signal;      // how it died otherwise
  bool ok = false;
  std::string diagnostics;
  double cpuSeconds = 0;
  long maxRssKiB = 0;
};

ChildCompile compileInChild(const std::string& source, Stage stage) {
  int out[2];
  if (pipe(out) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    close(out[0]);
#ifndef LANEVM_ASAN
    const rlimit memory{kMemoryBytes, kMemoryBytes};
    setrlimit(RLIMIT_AS, &memory);
#endif
    const rlimit cpu{kCpuLimitSeconds, kCpuLimitSeconds};  // a hang ends here, as SIGXCPU
    setrlimit(RLIMIT_CPU, &cpu);
    const compiler::CompiledShader shader = compile(source, stage);
    const std::string report = (shader.ok() ? "ok\n" : "failed\n") + compiler::format(shader.diagnostics);
    for (size_t sent = 0; sent < report.size();) {
      const ssize_t n = write(out[1], report.data() + sent, report.size() - sent);
      if (n <= 0) break;
      sent += size_t(n);
    }
    _exit(0);
  }
  close(out[1]);
  std::string report;
  char buffer[4096];
  for (ssize_t n; (n = read(out[0], buffer, sizeof buffer)) > 0;) report.append(buffer, size_t(n));
  close(out[0]);
  ChildCompile result;
  int status = 0;
  rusage usage{};
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid) return result;
  result.completed = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (WIFSIGNALED(status)) result.signal = strsignal(WTERMSIG(status));
  result.cpuSeconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                      double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
  result.maxRssKiB = usage.ru_maxrss;
  result.ok = report.rfind("ok\n", 0) == 0;
  result.diagnostics = report.substr(report.find('\n') + 1);
  return result;
}

// Compiles in a child and checks the outcome: `expectedError` empty means it must compile.
void expectBounded(const std::string& source, const std::string& expectedError, Stage stage = Stage::Vertex,
                   double cpuSeconds = kCpuSeconds) {
  const ChildCompile r = compileInChild(source, stage);
  ASSERT_TRUE(r.completed) << "the compile did not finish: " << (r.signal.empty() ? "no report" : r.signal);
  if (expectedError.empty()) EXPECT_TRUE(r.ok) << r.diagnostics;
  else EXPECT_NE(r.diagnostics.find(expectedError), std::string::npos) << "expected '" << expectedError << "', got:\n"
                                                                          << r.diagnostics;
  EXPECT_LT(r.cpuSeconds, cpuSeconds);
  EXPECT_LT(r.maxRssKiB, long(kMemoryBytes / 1024));
}

std::string repeat(const std::string& s, size_t n) {
  std::string out;
  for (size_t i = 0; i < n; ++i) out += s;
  return out;
}

TEST(Hostile, Corpus) {
  const std::filesystem::path dir = std::filesystem::path(LANEVM_SOURCE_DIR) / "tests" / "hostile";
  size_t cases = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".vert") continue;
    SCOPED_TRACE(entry.path().filename().string());
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string source = text.str();
    const std::string first = source.substr(0, source.find('\n'));
    const std::string errorTag = "// expect error: ";
    ASSERT_TRUE(first == "// expect ok" || first.rfind(errorTag, 0) == 0) << "first line: " << first;
    expectBounded(source, first == "// expect ok" ? "" : first.substr(errorTag.size()));
    ++cases;
  }
  EXPECT_GE(cases, 15u);
}

TEST(Hostile, ThousandsOfFunctions) {
  std::string s;
  for (int i = 0; i < 3000; ++i) s += "float g" + std::to_string(i) + "(float x) { return x + " + std::to_string(i) + ".0; }\n";
  s += "attribute float a;\nvoid main() {\n  float t = a;\n";
  for (int i = 0; i < 3000; i += 7) s += "  t = g" + std::to_string(i) + "(t);\n";
  expectBounded(s + "  gl_Position = vec4(t);\n}\n", "");
}

TEST(Hostile, ThousandsOfUniformsAndVaryings) {
  // 20,000 floats pack into 5,000 rows: over the 4,096 uniform vectors (and
  // 3,000 varyings into 750, over 32); summed in statements of 100 terms.
  std::string uniforms, varyings, sum = "vec4 s = vec4(0.0);\n", writes;
  for (int i = 0; i < 20000; ++i) {
    uniforms += "uniform float u" + std::to_string(i) + ";\n";
    sum += (i % 100 == 0 ? "s.x += 0.0" : "") + std::string(" + u") + std::to_string(i) + (i % 100 == 99 ? ";\n" : "");
  }
  for (int i = 0; i < 3000; ++i) {
    varyings += "varying float v" + std::to_string(i) + ";\n";
    writes += "v" + std::to_string(i) + " = 1.0; ";
  }
  expectBounded(uniforms + "void main() {\n" + sum + "gl_Position = s; }\n",
                "gl_MaxVertexUniformVectors exceeded: the shader uses 5000 uniform vectors, the maximum is 4096");
  expectBounded(varyings + "void main() { " + writes + "gl_Position = vec4(0.0); }\n",
                "gl_MaxVaryingVectors exceeded: the shader uses 750 varying vectors, the maximum is 32");
}

TEST(Hostile, ThousandsOfCalls) {
  const std::string g = "float g(float x) { return x * 1.5 + 1.0; }\nattribute float a;\nvoid main() {\n  float t = a;\n";
  expectBounded(g + repeat("  t = g(t);\n", 1000) + "  gl_Position = vec4(t);\n}\n", "", Stage::Vertex,
                kAtTheBudgetCpuSeconds);
  expectBounded(g + repeat("  t = g(t);\n", 1500) + "  gl_Position = vec4(t);\n}\n",
                "inlining every function call gives 1500 calls, over the limit maxInlinedCalls = 1024");
}

TEST(Hostile, DeepNestingAndLongStatements) {
  const std::string head = "attribute float a;\nvoid main() { gl_Position = vec4(";
  expectBounded(head + repeat("(", 250) + "a" + repeat(")", 250) + "); }\n", "");
  expectBounded(head + repeat("(", 300) + "a" + repeat(")", 300) + "); }\n", "over the limit maxNestingDepth = 256");
  expectBounded(head + "a" + repeat(" + a", 8000) + "); }\n", "");
  expectBounded(head + "a" + repeat(" + a", 10000) + "); }\n", "more operators than the limit maxStatementOperators");
  // Nesting a macro builds: the guard runs again on the expanded text.
  expectBounded("#define P(x) ((((((((x))))))))\n#define Q(x) P(P(P(P(x))))\n#define R(x) Q(Q(Q(Q(x))))\n" + head +
                    "R(R(R(a)))); }\n",
                "over the limit maxNestingDepth = 256");
}

// The largest sources the budget lets through, spent on operators: the
// compile is bounded by maxPreprocessorTokens before glslang and by
// maxInlinedWords before SPIRV-Tools.
TEST(Hostile, SourcesAtTheBudget) {
  const std::string head = "attribute float a;\nvoid main() {\n  float x = a;\n";
  const std::string tail = "  gl_Position = vec4(x);\n}\n";
  const std::string statement = "  x = x" + repeat(" + a", 1000) + ";\n";
  // 14,000 additions: 126,000 SPIR-V words, just under maxInlinedWords.
  expectBounded(head + repeat(statement, 14) + tail, "", Stage::Vertex, kAtTheBudgetCpuSeconds);
  // 16,000: over it.
  expectBounded(head + repeat(statement, 16) + tail, "over the limit maxInlinedWords = 131072", Stage::Vertex,
                kAtTheBudgetCpuSeconds);
  // A megabyte of additions: 510,000 tokens, over maxPreprocessorTokens.
  expectBounded(head + repeat(statement, 255) + tail,
                "the shader has more than maxPreprocessorTokens = 131072 tokens after preprocessing", Stage::Vertex,
                kAtTheBudgetCpuSeconds);
}

TEST(Hostile, LongIdentifiersAndLargeSources) {
  const std::string name(100000, 'x');
  expectBounded("attribute float a;\nvoid main() { float " + name + " = a; gl_Position = vec4(" + name + "); }\n",
                "name too long");
  const std::string name1k(1000, 'y');
  expectBounded("attribute float a;\nvoid main() { float " + name1k + " = a; gl_Position = vec4(" + name1k + "); }\n", "");
  expectBounded("void main() { gl_Position = vec4(0.0); }\n" + repeat("//" + std::string(1022, '.') + "\n", 1024),
                "over the limit maxSourceBytes = 1048576");
}

TEST(Hostile, HugeConstantArrays) {
  std::string values;
  // A constant array indexed dynamically is copied to temporaries (so far).
  for (int i = 0; i < 3000; ++i) values += (i ? ", " : "") + std::to_string(i) + ".0";
  expectBounded("#version 300 es\nin float a;\nconst float c[3000] = float[3000](" + values +
                    ");\nvoid main() { gl_Position = vec4(c[int(a)]); }\n",
                "");
  for (int i = 3000; i < 20000; ++i) values += ", " + std::to_string(i) + ".0";
  expectBounded("#version 300 es\nin float a;\nconst float c[20000] = float[20000](" + values +
                    ");\nvoid main() { gl_Position = vec4(c[int(a)]); }\n",
                "more operators than the limit maxStatementOperators");
}

// The arrays the overflow used to merge: each element is its own register.
TEST(Hostile, LocalArraysKeepTheirElementsApart) {
  ShaderRun run(
      "attribute float idxf;\nvoid main() {\n  int idx = int(idxf);\n  float a[4000];\n  a[idx] = 1.0;\n"
      "  gl_Position = vec4(a[idx], a[idx + 1], a[idx - 1], 0.0);\n}\n",
      3);
  run.input("idxf", std::vector<std::vector<double>>{{5}, {0}, {3999}});
  ASSERT_TRUE(run.run());
  for (size_t v = 0; v < 3; ++v) {
    EXPECT_EQ(run.f("gl_Position", v, 0), 1.0f);
    EXPECT_EQ(run.f("gl_Position", v, 1), v == 2 ? 1.0f : 0.0f);  // a[4000] clamps to a[3999]
    EXPECT_EQ(run.f("gl_Position", v, 2), v == 1 ? 1.0f : 0.0f);  // a[-1] clamps to a[0]
  }
  const auto over = compile("attribute float idxf;\nvoid main() { int idx = int(idxf); float a[5000]; a[idx] = 1.0; "
                            "gl_Position = vec4(a[idx + 1]); }\n");
  EXPECT_NE(compiler::format(over.diagnostics).find("needs 5000 temporary registers, over the limit "
                                                    "maxTemporaryRegisters = 4096"),
            std::string::npos)
      << compiler::format(over.diagnostics);
}

// The nest that used to unroll to 262,144 copies stays loops, and computes
// what the same loops compute in C++.
TEST(Hostile, NestedLoopsTooLargeToUnrollStillRun) {
  std::ifstream in(std::string(LANEVM_SOURCE_DIR) + "/tests/hostile/nested_unroll.vert");
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<glm::vec4> p = {{1, 2, 3, 4}, {-0.5, 0.25, 0, 1}};
  ShaderRun run(text.str(), p.size());
  run.input("p", p);
  ASSERT_TRUE(run.run());
  for (size_t v = 0; v < p.size(); ++v) {
    glm::vec4 acc(0.0f);  // the same float operations in the same order
    for (int i = 0; i < 64; ++i)
      for (int j = 0; j < 64; ++j)
        for (int k = 0; k < 64; ++k) acc += p[v] * float(i + j * k);
    EXPECT_EQ(run.vec4("gl_Position", v), acc);
  }
}

}  // namespace
}  // namespace lanevm::test
