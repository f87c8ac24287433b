#include "compiler/Packing.h"

#include <algorithm>

namespace lanevm::compiler {

namespace {

// One variable as Appendix A.7 sees it: how many columns each of its rows
// fills, and how many rows it takes in all.
struct Block {
  int order;      // the spec's sort order: mat4, mat2, vec4, mat3, vec3, vec2, scalar
  uint32_t columns;
  uint32_t rows;
};

Block toBlock(const Variable& v) {
  const BasicType& t = v.type;
  Block b{};
  if (t.isMatrix()) {
    // mat2 is treated as a 4-column variable of 2 rows.
    b.columns = t.columns == 2 ? 4 : t.rows;
    b.order = t.columns == 4 ? 0 : t.columns == 2 ? 1 : 3;
    b.rows = t.columns;
  } else {
    b.columns = t.kind == ScalarKind::Sampler ? 1 : t.rows;
    b.order = b.columns == 4 ? 2 : b.columns == 3 ? 4 : b.columns == 2 ? 5 : 6;
    b.rows = 1;
  }
  b.rows *= v.elements();
  return b;
}

class Grid {
 public:
  explicit Grid(uint32_t rows) : used_(rows, 0) {}

  void fill(uint32_t top, uint32_t count, uint32_t column, uint32_t width) {
    const uint8_t bits = static_cast<uint8_t>(((1u << width) - 1) << column);
    for (uint32_t r = top; r < top + count; ++r) used_[r] |= bits;
  }

  // The smallest run of free rows in `column` that holds `count` rows:
  // returns its top and size, or false.
  bool bestFit(uint32_t column, uint32_t count, uint32_t& top, uint32_t& size) const {
    bool found = false;
    uint32_t r = 0;
    const uint32_t n = static_cast<uint32_t>(used_.size());
    while (r < n) {
      if (used_[r] & (1u << column)) { ++r; continue; }
      uint32_t start = r;
      while (r < n && !(used_[r] & (1u << column))) ++r;
      uint32_t run = r - start;
      if (run >= count && (!found || run < size)) {
        found = true;
        top = start;
        size = run;
      }
    }
    return found;
  }

 private:
  std::vector<uint8_t> used_;
};

}  // namespace

bool packsInto(const std::vector<Variable>& variables, uint32_t maxRows) {
  std::vector<Block> blocks;
  for (const auto& v : variables) blocks.push_back(toBlock(v));
  // By type order, then larger arrays first.
  std::stable_sort(blocks.begin(), blocks.end(), [](const Block& a, const Block& b) {
    return a.order != b.order ? a.order < b.order : a.rows > b.rows;
  });

  Grid grid(maxRows);
  size_t i = 0;
  // 4-column variables take whole rows from the top.
  uint32_t top = 0;
  for (; i < blocks.size() && blocks[i].columns == 4; ++i) top += blocks[i].rows;
  if (top > maxRows) return false;
  grid.fill(0, top, 0, 4);

  // 3-column variables take columns 0-2 of the rows below.
  uint32_t rows3 = 0;
  for (; i < blocks.size() && blocks[i].columns == 3; ++i) rows3 += blocks[i].rows;
  if (top + rows3 > maxRows) return false;
  grid.fill(top, rows3, 0, 3);

  // 2-column variables go into columns 0-1 from the top of the remaining
  // rows, then into columns 2-3 from the bottom.
  const uint32_t top2 = top + rows3;
  const uint32_t available = maxRows - top2;
  uint32_t used01 = 0, used23 = 0;
  for (; i < blocks.size() && blocks[i].columns == 2; ++i) {
    if (used01 + blocks[i].rows <= available) used01 += blocks[i].rows;
    else if (used23 + blocks[i].rows <= available) used23 += blocks[i].rows;
    else return false;
  }
  grid.fill(top2, used01, 0, 2);
  grid.fill(maxRows - used23, used23, 2, 2);

  // Scalars go where the smallest free run of one column holds them.
  for (; i < blocks.size(); ++i) {
    bool found = false;
    uint32_t bestTop = 0, bestSize = 0, bestColumn = 0;
    for (uint32_t c = 0; c < 4; ++c) {
      uint32_t t = 0, s = 0;
      if (grid.bestFit(c, blocks[i].rows, t, s) && (!found || s < bestSize)) {
        found = true;
        bestTop = t, bestSize = s, bestColumn = c;
      }
    }
    if (!found) return false;
    grid.fill(bestTop, blocks[i].rows, bestColumn, 1);
  }
  return true;
}

uint32_t packedRows(const std::vector<Variable>& variables) {
  uint64_t upper = 0;
  for (const auto& v : variables) upper += toBlock(v).rows;
  // One row per variable row always suffices. Past a million rows the count
  // is over any limit anyway, and a grid that size is not worth building.
  constexpr uint64_t kLargestGrid = 1u << 20;
  if (upper > kLargestGrid) return static_cast<uint32_t>(std::min<uint64_t>(upper, UINT32_MAX));
  // More rows never make packing fail, so the fewest rows is a binary search.
  uint32_t low = 0, high = static_cast<uint32_t>(upper);
  while (low < high) {
    const uint32_t mid = low + (high - low) / 2;
    if (packsInto(variables, mid)) high = mid;
    else low = mid + 1;
  }
  return low;
}

}  // namespace lanevm::compiler
