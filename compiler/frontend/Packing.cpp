#include "compiler/frontend/Packing.h"

#include <algorithm>

#include "vm/CheckedMath.h"

namespace lanevm::compiler {

namespace {

// One variable as Appendix A.7 sees it: how many columns each of its rows
// fills, and how many rows it takes in all.
struct Block {
  int order;      // the spec's sort order: mat4, mat2, vec4, mat3, vec3, vec2, scalar
  uint32_t columns;
  uint64_t rows;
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
  b.rows = saturatingMul(b.rows, uint64_t(v.elements()));
  return b;
}

// The free rows of each of the four columns, as runs of rows. Placing a
// scalar takes the top of a run, so a column keeps a few runs however many
// rows there are: packing costs per variable, not per row.
class Columns {
 public:
  explicit Columns(uint64_t rows) {
    for (auto& runs : free_) runs = {{0, rows}};
  }

  // Rows [top, top + count) of columns [column, column + width) are taken.
  void fill(uint64_t top, uint64_t count, uint32_t column, uint32_t width) {
    if (count == 0) return;
    for (uint32_t c = column; c < column + width; ++c) {
      std::vector<Run> left;
      for (const Run& r : free_[c]) {
        if (r.top < top) left.push_back({r.top, std::min(r.size, top - r.top)});
        if (r.top + r.size > top + count) {
          const uint64_t start = std::max(r.top, top + count);
          left.push_back({start, r.top + r.size - start});
        }
      }
      free_[c] = std::move(left);
    }
  }

  // The smallest run of free rows in `column` that holds `count` rows (the
  // topmost of equal ones): its top and size, or false.
  bool bestFit(uint32_t column, uint64_t count, uint64_t& top, uint64_t& size) const {
    bool found = false;
    for (const Run& r : free_[column]) {
      if (r.size >= count && (!found || r.size < size)) {
        found = true;
        top = r.top;
        size = r.size;
      }
    }
    return found;
  }

 private:
  struct Run {
    uint64_t top, size;
  };
  std::vector<Run> free_[4];  // by top
};

}  // namespace

bool packsInto(const std::vector<Variable>& variables, uint32_t maxRows) {
  std::vector<Block> blocks;
  for (const auto& v : variables) blocks.push_back(toBlock(v));
  // By type order, then larger arrays first.
  std::stable_sort(blocks.begin(), blocks.end(), [](const Block& a, const Block& b) {
    return a.order != b.order ? a.order < b.order : a.rows > b.rows;
  });

  Columns grid(maxRows);
  size_t i = 0;
  // 4-column variables take whole rows from the top.
  uint64_t top = 0;
  for (; i < blocks.size() && blocks[i].columns == 4; ++i) top = saturatingAdd(top, blocks[i].rows);
  if (top > maxRows) return false;
  grid.fill(0, top, 0, 4);

  // 3-column variables take columns 0-2 of the rows below.
  uint64_t rows3 = 0;
  for (; i < blocks.size() && blocks[i].columns == 3; ++i) rows3 = saturatingAdd(rows3, blocks[i].rows);
  if (saturatingAdd(top, rows3) > maxRows) return false;
  grid.fill(top, rows3, 0, 3);

  // 2-column variables go into columns 0-1 from the top of the remaining
  // rows, then into columns 2-3 from the bottom.
  const uint64_t top2 = top + rows3;
  const uint64_t available = maxRows - top2;
  uint64_t used01 = 0, used23 = 0;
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
    uint64_t bestTop = 0, bestSize = 0;
    uint32_t bestColumn = 0;
    for (uint32_t c = 0; c < 4; ++c) {
      uint64_t t = 0, s = 0;
      if (grid.bestFit(c, blocks[i].rows, t, s) && (!found || s < bestSize)) {
        found = true;
        bestTop = t;
        bestSize = s;
        bestColumn = c;
      }
    }
    if (!found) return false;
    grid.fill(bestTop, blocks[i].rows, bestColumn, 1);
  }
  return true;
}

uint32_t packedRows(const std::vector<Variable>& variables) {
  // One row per variable row always suffices, and more rows never make
  // packing fail, so the fewest rows is a binary search below that.
  uint64_t upper = 0;
  for (const auto& v : variables) upper = saturatingAdd(upper, toBlock(v).rows);
  uint32_t low = 0, high = uint32_t(std::min<uint64_t>(upper, UINT32_MAX));
  while (low < high) {
    const uint32_t mid = low + (high - low) / 2;
    if (packsInto(variables, mid)) high = mid;
    else low = mid + 1;
  }
  return low;
}

}  // namespace lanevm::compiler
