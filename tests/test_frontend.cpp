#include <gtest/gtest.h>
#include "compiler/Compiler.h"
using namespace lanevm;
TEST(FrontEnd, Smoke) {
  compiler::CompileOptions o;
  auto r = compiler::compileGlsl("attribute vec4 p; void main(){ gl_Position = p; }", o);
  EXPECT_TRUE(r.ok()) << compiler::format(r.diagnostics);
}
