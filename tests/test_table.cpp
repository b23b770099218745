// Table's row operations against a plain copy: remap() rewrites the columns
// in place when the rows it keeps stay in order (what the collider's merge
// gives), through a spare column otherwise; both must give what a fresh
// table built row by row gives. And the workspace's size and release, and
// that every column's and the workspace's storage starts on a cache line
// (the kernels' four-lane loads and stores: gouge/column.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "gouge/table.hpp"
#include "gouge/workspace.hpp"

namespace {

using gouge::ColumnId;
using gouge::ColumnSpec;
using gouge::ColumnType;
using gouge::Table;

struct Cols {
  ColumnId<double> d;
  ColumnId<std::int32_t> i;
};

Cols make(Table& t, std::size_t n) {
  Cols c;
  c.d = t.add<double>({"d", ColumnType::Real, "", "", true, 2.5});
  c.i = t.add<std::int32_t>({"i", ColumnType::Int32, "", "", true, -7});
  t.resize(n);
  for (std::size_t r = 0; r < n; ++r) {
    t.col(c.d)[r] = 0.5 + static_cast<double>(r);
    t.col(c.i)[r] = static_cast<std::int32_t>(1000 + r);
  }
  return c;
}

// What new row j must hold: old row from[j]'s values, or the initial ones.
void expect_remapped(const Table& t, const Cols& c, const std::vector<std::int32_t>& from) {
  ASSERT_EQ(t.size(), from.size());
  ASSERT_EQ(t.col(c.d).size(), from.size());
  for (std::size_t j = 0; j < from.size(); ++j) {
    const double d = from[j] >= 0 ? 0.5 + from[j] : 2.5;
    const std::int32_t i = from[j] >= 0 ? 1000 + from[j] : -7;
    ASSERT_EQ(t.col(c.d)[j], d) << "row " << j << " from " << from[j];
    ASSERT_EQ(t.col(c.i)[j], i) << "row " << j << " from " << from[j];
  }
}

// A merge of an old sorted list of n rows with a new one: each old row kept
// with probability `keep`, new rows inserted between them with probability
// `insert` per place.
std::vector<std::int32_t> merge_map(std::size_t n, double keep, double insert, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::int32_t> from;
  for (std::size_t r = 0; r <= n; ++r) {
    while (u(rng) < insert) from.push_back(-1);
    if (r < n && u(rng) < keep) from.push_back(static_cast<std::int32_t>(r));
  }
  return from;
}

TEST(Table, RemapOfRowsKeptInOrderGivesTheCopiesResult) {
  std::mt19937 rng(12345);
  // Shrinking, growing past the capacity, balanced; rows moving down, up and
  // both in one map.
  const double cases[][2] = {{0.5, 0.0}, {1.0, 0.6}, {0.95, 0.05}, {0.3, 0.7}, {1.0, 0.0}, {0.0, 0.2}};
  for (const auto& k : cases)
    for (std::size_t n : {0u, 1u, 7u, 300u, 5000u}) {
      Table t("contacts");
      const Cols c = make(t, n);
      const std::vector<std::int32_t> from = merge_map(n, k[0], k[1], rng);
      t.remap(from);
      expect_remapped(t, c, from);
    }
}

TEST(Table, RemapOutOfOrderGivesTheCopiesResult) {
  std::mt19937 rng(7);
  for (std::size_t n : {2u, 50u, 3000u}) {
    Table t("contacts");
    const Cols c = make(t, n);
    std::vector<std::int32_t> from = merge_map(n, 0.9, 0.1, rng);
    std::shuffle(from.begin(), from.end(), rng);  // kept rows out of order
    from.push_back(0);                            // and a row taken twice
    if (from.size() > 1) from.push_back(from.front() >= 0 ? from.front() : 1);
    t.remap(from);
    expect_remapped(t, c, from);
  }
}

// The workspace grows to what is asked and a little room, never by doubling
// (at 1e6 disks one doubling of the force records is 77 B per disk), and
// release() gives the memory back.
TEST(Workspace, GrowsToTheSizeAskedAndReleases) {
  gouge::Workspace w;
  EXPECT_EQ(w.bytes(), 0u);
  std::size_t most = 0;
  for (std::size_t n : {1000u, 1010u, 1100u, 40000u, 40001u, 5u}) {
    double* p = w.doubles(n);
    ASSERT_NE(p, nullptr);
    for (std::size_t k = 0; k < n; ++k) p[k] = static_cast<double>(k);  // all writable (ASan)
    most = std::max(most, n);
    EXPECT_GE(w.bytes(), n * sizeof(double));
    EXPECT_LE(w.bytes(), (most + most / 256 + 64) * sizeof(double)) << "after asking for " << n;
  }
  w.doubles(1100);
  w.release();
  EXPECT_EQ(w.bytes(), 0u);
  w.doubles(1100);
  EXPECT_LE(w.bytes(), (1100u + 1100u / 256 + 64) * sizeof(double));
}

bool on_cache_line(const void* p) { return reinterpret_cast<std::uintptr_t>(p) % gouge::kCacheLine == 0; }

TEST(Table, ColumnsStartOnACacheLineThroughEveryRowOperation) {
  Table t("t");
  const Cols c = make(t, 3);
  ColumnId<std::int8_t> f = t.add<std::int8_t>({"f", ColumnType::Int8, "", "", true, 0});
  auto check = [&](const char* after) {
    EXPECT_TRUE(on_cache_line(t.col(c.d).data())) << after;
    EXPECT_TRUE(on_cache_line(t.col(c.i).data())) << after;
    EXPECT_TRUE(on_cache_line(t.col(f).data())) << after;
  };
  check("make");
  // Sizes that std::allocator places off a cache line (16 B into an mmap'd
  // chunk from 128 KB, anywhere on the heap below it).
  for (std::size_t n : {1u, 7u, 1000u, 20001u, 300001u}) {
    t.resize(n);
    check("resize");
  }
  std::vector<std::int32_t> order(t.size());
  for (std::size_t r = 0; r < order.size(); ++r) order[r] = static_cast<std::int32_t>(order.size() - 1 - r);
  t.permute(order);
  check("permute");
  std::mt19937 rng(3);
  t.remap(merge_map(t.size(), 0.9, 0.2, rng));
  check("remap in order");
  std::vector<std::int32_t> shuffled(t.size());
  for (std::size_t r = 0; r < shuffled.size(); ++r) shuffled[r] = static_cast<std::int32_t>(r);
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  t.remap(shuffled);
  check("remap out of order");
  gouge::Workspace w;
  for (std::size_t n : {3u, 1000u, 300001u}) EXPECT_TRUE(on_cache_line(w.doubles(n))) << "workspace of " << n;
  // A block of 2 MB or more starts on a huge page (column.hpp), so that
  // madvise covers its whole 2 MB pages: the column of ~3e5 rows (over
  // 2 MB) and the workspace of 300001 doubles.
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(t.col(c.d).data()) % gouge::kHugePage, 0u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(w.doubles(300001)) % gouge::kHugePage, 0u);
}

}  // namespace
