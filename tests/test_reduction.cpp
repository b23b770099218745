// The per-particle force reduction (core/include/gouge/contact/reduction.hpp)
// against a plain sum in its documented order: each particle adds its
// contacts as first particle in row order, then subtracts those where it is
// second (their torque on particle 2 added), in row order. Every form, the
// gather through the id2 index from the force columns (apply) or from row
// records (apply_rows) and the in-order copy the law fills for large tables
// (split_apply_rows), must give that sum's bits, on a table sorted by id1
// (from the collider) and on one that is not, for one to three threads; the
// flat walls get minus their rows' forces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "gouge/balance.hpp"
#include "gouge/contact/blocks.hpp"
#include "gouge/contact/columns.hpp"
#include "gouge/contact/reduction.hpp"
#include "gouge/random.hpp"
#include "gouge/thread_team.hpp"

namespace {
using namespace gouge;

struct Layer {
  Scene s;
  contact::Columns c;
  std::vector<double> fx0, fy0, tq0;  // the particles' forces before the reduction
};

// n particles, each first particle of 0..7 pairs with random others (so the
// runs have every length a group of lanes can meet), some with flat walls,
// random forces and torques; rows sorted by (id1, id2) or shuffled.
Layer make_layer(std::uint64_t seed, std::size_t n, bool sorted) {
  Layer L;
  Scene& s = L.s;
  Random rng(seed);
  s.particles.resize(n);
  s.flat_walls.resize(2);
  L.c.add(s.contacts);
  struct Row {
    std::int32_t i, j;
  };
  std::vector<Row> rows;
  for (std::size_t p = 0; p < n; ++p) {
    const int k = static_cast<int>(rng.uniform(0.0, 8.0));
    for (int e = 0; e < k; ++e) {
      std::int32_t q = static_cast<std::int32_t>(rng.uniform(0.0, static_cast<double>(n)));
      if (q == static_cast<std::int32_t>(p)) q = (q + 1) % static_cast<std::int32_t>(n);
      rows.push_back({static_cast<std::int32_t>(p), q});
    }
    if (rng.uniform(0.0, 1.0) < 0.05) rows.push_back({static_cast<std::int32_t>(p), -1 - static_cast<std::int32_t>(p % 2)});
  }
  if (sorted)
    std::sort(rows.begin(), rows.end(), [](Row a, Row b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  else
    for (std::size_t k = rows.size(); k > 1; --k)
      std::swap(rows[k - 1], rows[static_cast<std::size_t>(rng.uniform(0.0, static_cast<double>(k)))]);
  s.contacts.resize(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    s.contacts.col(s.c.id1)[k] = rows[k].i;
    s.contacts.col(s.c.id2)[k] = rows[k].j;
    for (auto col : {L.c.fx, L.c.fy, L.c.t1, L.c.t2}) s.contacts.col(col)[k] = rng.uniform(-1.0, 1.0) * 1e3;
  }
  for (auto* v : {&L.fx0, &L.fy0, &L.tq0}) {
    v->resize(n);
    for (double& x : *v) x = rng.uniform(-1.0, 1.0);
  }
  return L;
}

void reset_forces(Layer& L) {
  L.s.particles.col(L.s.p.fx).assign(L.fx0.begin(), L.fx0.end());
  L.s.particles.col(L.s.p.fy).assign(L.fy0.begin(), L.fy0.end());
  L.s.particles.col(L.s.p.torque).assign(L.tq0.begin(), L.tq0.end());
}

// The documented order, one particle and one row at a time.
struct Expected {
  std::vector<double> fx, fy, tq;
  double wall[2][2] = {{0, 0}, {0, 0}};
};
Expected plain_sum(const Layer& L) {
  const Scene& s = L.s;
  const auto& id1 = s.contacts.col(s.c.id1);
  const auto& id2 = s.contacts.col(s.c.id2);
  const auto &cfx = s.contacts.col(L.c.fx), &cfy = s.contacts.col(L.c.fy);
  const auto &ct1 = s.contacts.col(L.c.t1), &ct2 = s.contacts.col(L.c.t2);
  Expected out{L.fx0, L.fy0, L.tq0};
  // Each particle's running sum: its rows as particle 1 in row order (one
  // pass), then those as particle 2 in row order (a second pass), so one
  // pass over the rows each and not one per particle (the large table).
  const std::size_t n = s.size();
  std::vector<double> sx(n, 0.0), sy(n, 0.0), st(n, 0.0);
  for (std::size_t k = 0; k < id1.size(); ++k) {
    const auto p = static_cast<std::size_t>(id1[k]);
    sx[p] += cfx[k], sy[p] += cfy[k], st[p] += ct1[k];
  }
  for (std::size_t k = 0; k < id2.size(); ++k)
    if (id2[k] >= 0) {
      const auto p = static_cast<std::size_t>(id2[k]);
      sx[p] -= cfx[k], sy[p] -= cfy[k], st[p] += ct2[k];
    }
  for (std::size_t p = 0; p < n; ++p) out.fx[p] += sx[p], out.fy[p] += sy[p], out.tq[p] += st[p];
  for (std::size_t k = 0; k < id2.size(); ++k)
    if (id2[k] < 0) {
      out.wall[-id2[k] - 1][0] -= cfx[k];
      out.wall[-id2[k] - 1][1] -= cfy[k];
    }
  return out;
}

template <class A, class B>
bool same_bits(const A& a, const B& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

void expect_sums(const Layer& L, const Expected& e, const char* form) {
  const Scene& s = L.s;
  EXPECT_TRUE(same_bits(s.particles.col(s.p.fx), e.fx)) << form << ": fx";
  EXPECT_TRUE(same_bits(s.particles.col(s.p.fy), e.fy)) << form << ": fy";
  EXPECT_TRUE(same_bits(s.particles.col(s.p.torque), e.tq)) << form << ": torque";
  for (int w = 0; w < 2; ++w)
    for (int a = 0; a < 2; ++a) EXPECT_EQ(s.flat_walls[w].force[a], e.wall[w][a]) << form << ": wall " << w;
}

// The force columns as cundall_strack's row records, (fx, fy, t1, t2) per row.
std::vector<double> row_records(const contact::ColumnPointers& c, std::size_t m) {
  std::vector<double> rows(4 * m);
  for (std::size_t k = 0; k < m; ++k) {
    rows[4 * k] = c.fx[k], rows[4 * k + 1] = c.fy[k];
    rows[4 * k + 2] = c.t1[k], rows[4 * k + 3] = c.t2[k];
  }
  return rows;
}

// Every form on one layer, switching between them on the same table.
void check_layer(Layer& L) {
  const Expected e = plain_sum(L);
  contact::ForceReduction red;
  const contact::ColumnPointers c(L.s, L.c);
  const std::vector<double> rows = row_records(c, L.s.contacts.size());
  for (int threads : {1, 2, 3}) {
    gouge::team().resize(threads);
    reset_forces(L);
    red.refresh(L.s, false);
    red.apply(L.s, c.fx, c.fy, c.t1, c.t2);
    expect_sums(L, e, (std::string("apply, ") + std::to_string(threads) + " thread(s)").c_str());

    reset_forces(L);
    red.apply_rows(L.s, rows.data());
    expect_sums(L, e, (std::string("apply_rows, ") + std::to_string(threads) + " thread(s)").c_str());

    // What the law does in the split form: each disk row's force and
    // particle 2's torque also at pos2()[k] (a wall row's slot is a spare).
    reset_forces(L);
    red.refresh(L.s, true);
    for (std::size_t k = 0; k < L.s.contacts.size(); ++k) {
      const std::int32_t e2 = red.pos2()[k];
      red.id2_force_x()[e2] = c.fx[k];
      red.id2_force_y()[e2] = c.fy[k];
      red.id2_torque()[e2] = c.t2[k];
    }
    red.split_apply_rows(L.s, rows.data());
    expect_sums(L, e, (std::string("split_apply_rows, ") + std::to_string(threads) + " thread(s)").c_str());
  }
}

TEST(ForceReduction, BothFormsGiveTheDocumentedSumOnASortedTable) {
  // 3001 particles: not a whole number of lane groups, so the tail runs too.
  Layer L = make_layer(7, 3001, true);
  ASSERT_GT(L.s.contacts.size(), 8192u);  // as large as the law's split form needs
  check_layer(L);
}

// A table as large as where apply_rows prefetches the id2 part's rows
// (half a million rows and more: 1e6-disk layers), sorted as the collider
// keeps it: the prefetches change no bits.
TEST(ForceReduction, BothFormsGiveTheDocumentedSumOnATableLargeEnoughToPrefetch) {
  Layer L = make_layer(13, 160001, true);
  ASSERT_GE(L.s.contacts.size(), std::size_t{1} << 19);
  check_layer(L);
}

TEST(ForceReduction, BothFormsGiveTheDocumentedSumOnAnUnsortedTable) {
  Layer L = make_layer(11, 1500, false);
  check_layer(L);
}

// n particles, each first particle of 0..7 pairs with particles at most
// `reach` rows away, across the periodic seam at the ends (as the
// collider's strips order a layer), some with flat walls.
Layer make_local_layer(std::uint64_t seed, std::size_t n, int reach) {
  Layer L = make_layer(seed, n, true);
  Random rng(seed + 1);
  auto& id2 = L.s.contacts.col(L.s.c.id2);
  const auto& id1 = L.s.contacts.col(L.s.c.id1);
  const auto ni = static_cast<std::int32_t>(n);
  for (std::size_t k = 0; k < id2.size(); ++k) {
    if (id2[k] < 0) continue;
    std::int32_t d = static_cast<std::int32_t>(rng.uniform(-reach, reach + 1.0));
    if (d == 0) d = 1;
    id2[k] = ((id1[k] + d) % ni + ni) % ni;
  }
  return L;
}

// apply_rows_after as cundall_strack calls it: the law's blocks of
// kContactBlock rows write their records where record_layout() says, on
// one thread a ring the reduction reads as the blocks are written (and the
// far blocks' rows and the walls' copied aside), on more every row at its
// place. Both must give the documented sum's bits.
TEST(ForceReduction, TheInterleavedRingGivesTheDocumentedSum) {
  Layer L = make_local_layer(17, 4001, 20);
  const Expected e = plain_sum(L);
  const contact::ColumnPointers c(L.s, L.c);
  const std::size_t m = L.s.contacts.size();
  ASSERT_GT(m, 4u * 2048u);
  for (int threads : {1, 2}) {
    gouge::team().resize(threads);
    contact::ForceReduction red;
    red.set_ring_rows(2048);
    red.refresh(L.s, false);
    const auto layout = red.record_layout(L.s);
    if (threads == 1) {
      EXPECT_EQ(layout.rows, 2048u);
      // The seam's blocks and the flat walls' rows.
      EXPECT_GT(red.rows_kept_aside(), 0u);
      EXPECT_LT(red.rows_kept_aside(), m / 4);
    } else {
      EXPECT_EQ(layout.rows, m);
    }
    std::vector<double> rows(4 * layout.rows, std::nan(""));
    reset_forces(L);
    BalancedSplit split;
    const std::size_t blocks = (m + contact::kContactBlock - 1) / contact::kContactBlock;
    red.apply_rows_after(L.s, rows.data(), split, blocks, [&](std::size_t b) {
      for (std::size_t k = b * contact::kContactBlock; k < std::min(m, (b + 1) * contact::kContactBlock); ++k) {
        double* r = rows.data() + 4 * (k & layout.mask);
        r[0] = c.fx[k], r[1] = c.fy[k], r[2] = c.t1[k], r[3] = c.t2[k];
      }
    });
    expect_sums(L, e, (std::string("apply_rows_after, ") + std::to_string(threads) + " thread(s)").c_str());
  }
  gouge::team().resize(1);
  contact::ForceReduction red;
  EXPECT_THROW(red.set_ring_rows(500), Error);
  EXPECT_THROW(red.set_ring_rows(256), Error);
}

// No contacts: the rows forms take the empty record array's data() (null)
// and add nothing, and the flat walls' forces are zero.
TEST(ForceReduction, TheRowsFormsTakeAnEmptyTable) {
  Layer L = make_layer(5, 50, true);
  L.s.contacts.resize(0);
  L.s.flat_walls[0].force[0] = 7.0;
  contact::ForceReduction red;
  for (bool split : {false, true}) {
    reset_forces(L);
    red.refresh(L.s, split);
    if (split)
      red.split_apply_rows(L.s, nullptr);
    else
      red.apply_rows(L.s, nullptr);
    EXPECT_TRUE(same_bits(L.s.particles.col(L.s.p.fx), L.fx0)) << (split ? "split" : "gathered");
    EXPECT_EQ(L.s.flat_walls[0].force[0], 0.0);
  }
}

// A law that calls the form its refresh did not build is refused, not left
// to read arrays that were never filled.
TEST(ForceReduction, AFormItsRefreshDidNotBuildIsRefused) {
  Layer L = make_layer(3, 200, true);
  contact::ForceReduction red;
  const contact::ColumnPointers c(L.s, L.c);
  const std::vector<double> rows = row_records(c, L.s.contacts.size());
  red.refresh(L.s, false);
  EXPECT_THROW(red.split_apply_rows(L.s, rows.data()), Error);
  red.refresh(L.s, true);
  EXPECT_THROW(red.apply(L.s, c.fx, c.fy, c.t1, c.t2), Error);
  EXPECT_THROW(red.apply_rows(L.s, rows.data()), Error);
}

}  // namespace
