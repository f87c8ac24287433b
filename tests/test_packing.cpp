// The GLSL ES 1.00 Appendix A.7 packing algorithm, on hand-made variable lists
// whose packed size can be worked out on paper.
#include <gtest/gtest.h>

#include "compiler/frontend/Packing.h"

namespace lanevm::compiler {
namespace {

Variable var(ScalarKind kind, uint8_t rows, uint8_t columns = 1, uint32_t array = 0) {
  Variable v;
  v.name = "v";
  v.type.kind = kind;
  v.type.rows = rows;
  v.type.columns = columns;
  v.arraySize = array;
  v.staticallyUsed = true;
  return v;
}
Variable vec(uint8_t n, uint32_t array = 0) { return var(ScalarKind::Float, n, 1, array); }
Variable mat(uint8_t n, uint32_t array = 0) { return var(ScalarKind::Float, n, n, array); }

TEST(Packing, EmptyTakesNoRows) { EXPECT_EQ(packedRows({}), 0u); }

TEST(Packing, FourColumnTypesTakeWholeRows) {
  EXPECT_EQ(packedRows({mat(4)}), 4u);
  EXPECT_EQ(packedRows({mat(4, 2), vec(4)}), 9u);
  // mat2 is treated as a 4-column variable of two rows.
  EXPECT_EQ(packedRows({mat(2)}), 2u);
}

TEST(Packing, ThreeColumnRowsLeaveTheFourthColumnForScalars) {
  // mat3 + vec3 take 4 rows of columns 0-2; four floats fit in column 3.
  EXPECT_EQ(packedRows({mat(3), vec(3), vec(1), vec(1), vec(1), vec(1)}), 4u);
  EXPECT_EQ(packedRows({mat(3), vec(3), vec(1, 5)}), 5u);
}

TEST(Packing, TwoColumnVariablesFillColumnsZeroOneThenTwoThree) {
  EXPECT_EQ(packedRows({vec(2), vec(2)}), 1u);
  EXPECT_EQ(packedRows({vec(2, 3), vec(2, 3)}), 3u);
  // An array is never split: 3 rows then 2 rows need 3 rows.
  EXPECT_EQ(packedRows({vec(2, 3), vec(2, 2)}), 3u);
}

TEST(Packing, ScalarsTakeTheBestFittingColumn) {
  EXPECT_EQ(packedRows({vec(1), vec(1), vec(1), vec(1)}), 1u);
  EXPECT_EQ(packedRows({vec(1, 8)}), 8u);
  EXPECT_EQ(packedRows({vec(4), vec(3), vec(1)}), 2u);
}

TEST(Packing, BoolsAndIntsPackLikeFloats) {
  EXPECT_EQ(packedRows({var(ScalarKind::Bool, 1), var(ScalarKind::Int, 3)}), 1u);
}

TEST(Packing, LimitIsExact) {
  const std::vector<Variable> vars = {vec(4, 127), vec(2), vec(2)};
  EXPECT_EQ(packedRows(vars), 128u);
  EXPECT_TRUE(packsInto(vars, 128));
  EXPECT_FALSE(packsInto(vars, 127));
}

TEST(Packing, HugeArraysAreCountedWithoutBuildingAGrid) {
  EXPECT_EQ(packedRows({vec(4, 100000000)}), 100000000u);
}

}  // namespace
}  // namespace lanevm::compiler
