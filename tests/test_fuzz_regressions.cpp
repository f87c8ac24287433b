// Every input saved under tests/fuzz/TARGET/ (crashes the fuzzers found,
// and hostile inputs written by hand) replayed through the fuzz targets'
// bodies: under ASan and UBSan in CI, each must run without a report.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz/FuzzTargets.h"

namespace lanevm::test {
namespace {

void replay(const std::string& target, void (*run)(const uint8_t*, size_t)) {
  const std::filesystem::path dir = std::filesystem::path(LANEVM_SOURCE_DIR) / "tests" / "fuzz" / target;
  size_t replayed = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    SCOPED_TRACE(entry.path().string());
    std::ifstream in(entry.path(), std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    run(bytes.data(), bytes.size());
    ++replayed;
  }
  EXPECT_GT(replayed, 0u) << "no saved inputs in " << dir;
}

TEST(FuzzRegressions, Compile) { replay("compile", fuzz::compileSource); }
TEST(FuzzRegressions, Preprocess) { replay("preprocess", fuzz::preprocessSource); }
TEST(FuzzRegressions, Bytecode) { replay("bytecode", fuzz::runBytecode); }
TEST(FuzzRegressions, RunData) { replay("rundata", fuzz::setRunData); }
TEST(FuzzRegressions, Api) { replay("api", fuzz::callApi); }

}  // namespace
}  // namespace lanevm::test
