// The collider's pair search against brute force on random packings, with
// periodic images, radius ratios up to 10 and tiny periodic cells, and on
// particles spread over a million cell widths and more (the sparse grid); its
// memory O(N) whatever the extent; and contact history carried across
// pair-list rebuilds.
#include <gtest/gtest.h>

#include <cmath>

#include "gouge/random.hpp"
#include "gouge/thread_team.hpp"
#include "pair_search.hpp"
#include "physics_util.hpp"

namespace {
using namespace gouge;
using collider::Pair;

Scene random_scene(std::uint64_t seed, std::size_t n, double Lx, double Ly, bool px, bool py, double rmin, double rmax) {
  Scene s;
  s.cell.period[0] = px ? Lx : 0.0;
  s.cell.period[1] = py ? Ly : 0.0;
  Random rng(seed);
  s.particles.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    // Positions anywhere, also outside the primary cell: they are never wrapped.
    s.particles.col(s.p.x)[i] = rng.uniform(-1.5 * Lx, 2.5 * Lx);
    s.particles.col(s.p.y)[i] = rng.uniform(-0.5 * Ly, 1.5 * Ly);
    s.particles.col(s.p.radius)[i] = rng.uniform(rmin, rmax);
  }
  return s;
}

// The pair search with the sparse grid, whatever the scene's extent.
std::vector<Pair> find_pairs_sparse(const Scene& s, double skin) {
  collider::PairSearchScratch ws;
  ws.dense_allowed = false;
  std::vector<Pair> pairs;
  collider::find_pairs(s, skin, ws, pairs);
  EXPECT_TRUE(ws.sparse);
  return pairs;
}

void expect_same(const Scene& s, double skin, const std::string& what, bool force_sparse = false) {
  std::vector<Pair> fast = force_sparse ? find_pairs_sparse(s, skin) : collider::find_pairs(s, skin);
  std::vector<Pair> brute = collider::find_pairs_brute_force(s, skin);
  ASSERT_EQ(fast.size(), brute.size()) << what;
  for (std::size_t k = 0; k < fast.size(); ++k) {
    ASSERT_EQ(fast[k], brute[k]) << what << " pair " << k << ": (" << fast[k].id1 << "," << fast[k].id2 << ","
                                 << fast[k].sx << "," << fast[k].sy << ") vs (" << brute[k].id1 << "," << brute[k].id2
                                 << "," << brute[k].sx << "," << brute[k].sy << ")";
  }
}

TEST(Collider, MatchesBruteForceOnRandomPackings) {
  struct Case {
    std::size_t n;
    double Lx, Ly;
    bool px, py;
    double rmin, rmax, skin;
  };
  const Case cases[] = {
      {400, 1.0, 1.0, false, false, 0.01, 0.03, 0.005},  // non-periodic
      {400, 1.0, 1.0, true, false, 0.01, 0.03, 0.005},   // periodic in x (a gouge layer)
      {400, 1.0, 0.7, true, true, 0.01, 0.03, 0.005},    // periodic in both
      {600, 1.0, 1.0, true, false, 0.005, 0.05, 0.002},  // radius ratio 10
      {50, 0.25, 0.25, true, true, 0.02, 0.05, 0.01},    // 2 cells per axis
      {30, 0.13, 0.13, true, true, 0.02, 0.05, 0.01},    // 1 cell per axis: every image is a pair
  };
  int c = 0;
  for (const Case& k : cases) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      Scene s = random_scene(seed * 100 + static_cast<std::uint64_t>(c), k.n, k.Lx, k.Ly, k.px, k.py, k.rmin, k.rmax);
      expect_same(s, k.skin, "case " + std::to_string(c) + " seed " + std::to_string(seed));
      // The sparse grid, which spread-out scenes use, on the same packings.
      expect_same(s, k.skin, "sparse grid, case " + std::to_string(c) + " seed " + std::to_string(seed), true);
      // The parallel search lists per thread; the sorted result must not change.
      gouge::team().resize(2);
      expect_same(s, k.skin, "2 threads, case " + std::to_string(c) + " seed " + std::to_string(seed));
      expect_same(s, k.skin, "2 threads, sparse grid, case " + std::to_string(c) + " seed " + std::to_string(seed), true);
      // After a spatial re-sort of the rows: the same pairs, oriented by uid.
      s.assign_uids();
      s.permute_particles(collider::spatial_order(s, k.skin));
      expect_same(s, k.skin, "re-sorted, case " + std::to_string(c) + " seed " + std::to_string(seed));
      gouge::team().resize(1);
    }
    ++c;
  }
}

// Particles spread far apart: 10 clusters of 60 disks (each in a box of
// 0.3 m, about 5 cells, so that many touch) and 400 disks alone. Along a
// non-periodic axis they are scattered over `spread` metres, two clusters at
// its ends; along a periodic one (period > 0) over five periods, one cluster
// on the seam and one two periods away, each disk of a cluster moved by a
// random number of periods (positions are never wrapped: its pairs are
// between images).
// Radii 0.01..0.03 m: with a skin of 0.005 m a cell is 0.065 m wide.
Scene spread_scene(std::uint64_t seed, double spread_x, double spread_y, double period_x, double period_y) {
  Scene s;
  s.cell.period[0] = period_x;
  s.cell.period[1] = period_y;
  Random rng(seed);
  const std::size_t clusters = 10, per_cluster = 60, alone = 400;
  s.particles.resize(clusters * per_cluster + alone);
  auto& x = s.particles.col(s.p.x);
  auto& y = s.particles.col(s.p.y);
  auto& r = s.particles.col(s.p.radius);
  // Where cluster c (or, for c = -1, a lone disk) goes along one axis.
  auto coord = [&](int c, double spread, double period) {
    if (period > 0) return c == 0 ? 0.0 : (c == 1 ? -2.0 * period : rng.uniform(-2.0 * period, 3.0 * period));
    return c == 0 ? 0.0 : (c == 1 ? spread : rng.uniform(0.0, spread));
  };
  auto periods = [&](double period) { return period * std::floor(rng.uniform(-2.0, 3.0)); };
  std::size_t i = 0;
  for (int c = 0; c < static_cast<int>(clusters); ++c) {
    const double cx = coord(c, spread_x, period_x), cy = coord(c, spread_y, period_y);
    for (std::size_t k = 0; k < per_cluster; ++k, ++i) {
      x[i] = cx + rng.uniform(-0.15, 0.15) + periods(period_x);
      y[i] = cy + rng.uniform(-0.15, 0.15) + periods(period_y);
      r[i] = rng.uniform(0.01, 0.03);
    }
  }
  for (; i < s.particles.size(); ++i) {
    x[i] = coord(-1, spread_x, period_x);
    y[i] = coord(-1, spread_y, period_y);
    r[i] = rng.uniform(0.01, 0.03);
  }
  return s;
}

struct SpreadCase {
  const char* what;
  double spread_x, spread_y, period_x, period_y;
};
constexpr double kCell = 0.065;  // 2 r_max + skin
const SpreadCase kSpreadCases[] = {
    {"1e6 cells each way, not periodic", 1e6 * kCell, 1e6 * kCell, 0, 0},
    {"1e6 cells along x only (a line)", 1e6 * kCell, 0.3, 0, 0},
    {"periodic x of 15 cells, y over 1e6 cells", 0, 1e6 * kCell, 1.0, 0},
    {"periodic x of 1e6 cells, y over 1e6 cells", 0, 1e6 * kCell, 1e6 * kCell, 0},
    {"periodic both, 1e6 cells each", 0, 0, 1e6 * kCell, 1e6 * kCell},
    {"1e12 cells each way (beyond 32-bit cell indices)", 1e12 * kCell, 1e12 * kCell, 0, 0},
};

TEST(Collider, MatchesBruteForceWhenSpreadOverAMillionCells) {
  const double skin = 0.005;
  std::uint64_t seed = 7;
  for (const SpreadCase& k : kSpreadCases) {
    Scene s = spread_scene(seed++, k.spread_x, k.spread_y, k.period_x, k.period_y);
    const std::vector<Pair> brute = collider::find_pairs_brute_force(s, skin);
    // Clusters of 60 disks in 5x5 cells: a few hundred pairs, across periodic
    // images where an axis is periodic.
    EXPECT_GT(brute.size(), 300u) << k.what;
    std::size_t images = 0;
    for (const Pair& p : brute) images += p.sx != 0 || p.sy != 0;
    if (k.period_x > 0 || k.period_y > 0) {
      EXPECT_GT(images, 300u) << k.what;
    }
    expect_same(s, skin, k.what);
    gouge::team().resize(2);
    expect_same(s, skin, std::string("2 threads, ") + k.what);
    s.assign_uids();
    s.permute_particles(collider::spatial_order(s, skin));
    expect_same(s, skin, std::string("re-sorted, ") + k.what);
    gouge::team().resize(1);
  }
}

// The grid's cells and the scratch's memory are O(N) however far apart the
// particles are: a grid over these 1000 disks' extent would have up to 1e12
// cells (1e24 in the last case). The scratch holds about 130 bytes per disk.
// A disk at every cell of a jittered grid, nx by ny cells of the order's
// width (2 r_max + skin), the x axis periodic: what spatial_order sorts.
Scene grid_layer(std::uint64_t seed, std::size_t nx, std::size_t ny) {
  const double r = 0.01, skin = 0.005, h = 2 * r + skin;
  Scene s = random_scene(seed, nx * ny, nx * h, ny * h, true, false, r, r);
  Random rng(seed);
  for (std::size_t i = 0; i < nx * ny; ++i) {
    s.particles.col(s.p.x)[i] = (static_cast<double>(i % nx) + rng.uniform(0.25, 0.75)) * h;
    s.particles.col(s.p.y)[i] = (static_cast<double>(i / nx) + rng.uniform(0.25, 0.75)) * h;
  }
  return s;
}

// Rows apart of the pairs within `skin` after the particles are put in
// spatial_order: the largest, and how many exceed `far`.
std::pair<std::int64_t, std::size_t> row_distances(Scene& s, double skin, std::int64_t far) {
  s.assign_uids();
  s.permute_particles(collider::spatial_order(s, skin));
  std::int64_t largest = 0;
  std::size_t beyond = 0;
  for (const Pair& p : collider::find_pairs(s, skin)) {
    const std::int64_t d = std::abs(static_cast<std::int64_t>(p.id1) - p.id2);
    if (p.sx != 0) continue;  // across the periodic seam: the strips at the two ends
    largest = std::max(largest, d);
    beyond += d > far;
  }
  return {largest, beyond};
}

// The order's strips: in a layer (the long axis x, 40 cells across) every
// pair's rows are within three strips of cells (3 x 40 rows: Morton order
// put pairs up to half the rows apart); in a domain 600 cells across, cut
// into bands of 256 cells, within three strips of a band (3 x 256) but for
// the pairs across a band's edge, one cell row in 256.
TEST(Collider, SpatialOrderKeepsNeighboursWithinThreeStrips) {
  const double skin = 0.005;
  {
    Scene s = grid_layer(7, 500, 40);  // 20000 disks, x long
    const auto [largest, beyond] = row_distances(s, skin, 3 * 40);
    EXPECT_LE(largest, 3 * 40);
    EXPECT_EQ(beyond, 0u);
  }
  {
    Scene s = grid_layer(8, 40, 500);  // the same layer standing: y long, strips along y
    const auto [largest, beyond] = row_distances(s, skin, 3 * 40);
    EXPECT_LE(largest, 3 * 40);
    EXPECT_EQ(beyond, 0u);
  }
  {
    Scene s = grid_layer(9, 700, 600);  // 420000 disks: bands of 256 cells across y
    const std::size_t pairs = collider::find_pairs(s, skin).size();
    const auto [largest, beyond] = row_distances(s, skin, 3 * 256);
    EXPECT_GT(largest, 3 * 256);                  // the pairs across the two band edges
    EXPECT_GT(beyond, 0u);
    EXPECT_LT(beyond, pairs * 3 / 256);           // about 1 in 256 of the pairs, with its diagonals
  }
}

TEST(Collider, SpreadOutSearchIsOrderN) {
  const double skin = 0.005;
  for (const SpreadCase& k : kSpreadCases) {
    Scene s = spread_scene(3, k.spread_x, k.spread_y, k.period_x, k.period_y);
    const std::size_t n = s.size();
    collider::PairSearchScratch ws;
    std::vector<Pair> pairs;
    collider::find_pairs(s, skin, ws, pairs);
    EXPECT_EQ(pairs, collider::find_pairs_brute_force(s, skin)) << k.what;
    EXPECT_TRUE(ws.sparse) << k.what;
    EXPECT_LE(ws.cells, 8 * n + 1024) << k.what;
    EXPECT_LE(ws.bytes(), 400 * n) << k.what << ": " << ws.bytes() << " bytes of scratch";
  }
}

// The sheared layer of scenes/ keeps the dense grid (fewer cells than disks)
// and its half stencil: the path the collider's performance was tuned on.
TEST(Collider, CompactLayerUsesTheDenseGrid) {
  PluginManager pm;
  LoadOptions lo;
  test::TempDir dir;
  lo.output = dir.file("out.h5");
  Simulation sim(std::string(GOUGE_TEST_SOURCE_DIR) + "/scenes/shear_basic.yaml", lo, pm);
  collider::PairSearchScratch ws;
  std::vector<Pair> pairs;
  collider::find_pairs(sim.scene, 3.5e-5, ws, pairs);
  EXPECT_FALSE(ws.sparse);
  EXPECT_LE(ws.cells, sim.scene.size());
  EXPECT_EQ(pairs, collider::find_pairs_brute_force(sim.scene, 3.5e-5));
}

// Five disks flying apart at 36 m/s along both axes with a supercritical dt
// (every step a rebuild): after 2000 steps they are 430 m apart, 3e10 cells
// of a grid over their extent (which the collider once allocated). Free
// flight, no pairs.
TEST(Collider, DisksFlyingApartKeepTheGridSmall) {
  test::Sim s(std::string(test::kPhysicsPlugins) + R"(
time: {dt: 3 ms, allow_supercritical_dt: true}
particles:
  - {type: inline, density: 2650 kg/m^3, unit: mm, xyr: [[-4, -4, 1]], velocity: [-36 m/s, -36 m/s]}
  - {type: inline, density: 2650 kg/m^3, unit: mm, xyr: [[4, -4, 1]], velocity: [36 m/s, -36 m/s]}
  - {type: inline, density: 2650 kg/m^3, unit: mm, xyr: [[0, 0, 1]]}
  - {type: inline, density: 2650 kg/m^3, unit: mm, xyr: [[-4, 4, 1]], velocity: [-36 m/s, 36 m/s]}
  - {type: inline, density: 2650 kg/m^3, unit: mm, xyr: [[4, 4, 1]], velocity: [36 m/s, 36 m/s]}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e5 N/m
    friction: 0.4
  - type: newton
    damping: 0
run: {steps: 1}
)");
  s.step(2000);
  EXPECT_EQ(s.scene().contacts.size(), 0u);
  EXPECT_NEAR(s.x(4), 0.004 + 36 * 0.003 * 2000, 1e-6);
  EXPECT_NEAR(s.y(0), -0.004 - 36 * 0.003 * 2000, 1e-6);
  EXPECT_EQ(s.scene().quantities[s.scene().find_quantity("verlet_collider.rebuilds")].value, 2000.0);
}

TEST(Collider, FindsFlatWallPairs) {
  Scene s = random_scene(3, 200, 1.0, 1.0, true, false, 0.01, 0.03);
  s.flat_walls.push_back(FlatWall{"floor", {0, 0}, {0, 1}, {0, 0}, {0, 0}});
  s.flat_walls.push_back(FlatWall{"tilted", {0, 1}, {0.6, -0.8}, {0, 0}, {0, 0}});
  expect_same(s, 0.01, "flat walls");
  expect_same(s, 0.01, "flat walls, sparse grid", true);
  std::size_t wall_pairs = 0;
  for (const auto& p : collider::find_pairs(s, 0.01)) wall_pairs += p.id2 < 0;
  EXPECT_GT(wall_pairs, 0u);
}

TEST(Collider, RefusesAPeriodShorterThanADiameter) {
  Scene s = random_scene(1, 10, 0.05, 1.0, true, false, 0.02, 0.03);
  EXPECT_THROW(collider::find_pairs(s, 0.01), Error);
}

// A stuck contact keeps its shear force when the pair list is rebuilt around
// it (the other disks move far, forcing rebuilds).
TEST(Collider, ContactHistorySurvivesRebuilds) {
  test::Sim s(std::string(test::kPhysicsPlugins) + R"(
domain:
  flat_walls: [{name: floor, point: [0 m, 0 m], normal: [0, 1]}]
time: {dt: 2 us}
particles:
  - {type: inline, density: 1000 kg/m^3, unit: mm, xyr: [[0, 0.999, 1]], blocked_dofs: Z}
  - {type: inline, density: 1000 kg/m^3, unit: mm, xyr: [[10, 5, 1], [20, 5, 1]], velocity: [5 m/s, 0 m/s]}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e5 N/m
    friction: 0.4
  - type: body_force
    force: [1 N, -10 N]
    group: default
  - type: newton
    damping: 0.3
run: {steps: 1}
)");
  s.step(20000);
  const double before = s.creal("fs_x")[0];
  EXPECT_NEAR(before, 1.0, 1e-6);  // the shear spring holds the tangential load
  const double rebuilds0 = s.scene().quantities[s.scene().find_quantity("verlet_collider.rebuilds")].value;
  s.step(2000);
  const double rebuilds = s.scene().quantities[s.scene().find_quantity("verlet_collider.rebuilds")].value;
  EXPECT_GT(rebuilds, rebuilds0 + 10) << "the fast disks should force rebuilds";
  std::size_t k = 0;
  while (s.cint("id2")[k] != -1) ++k;  // the disk-floor contact
  EXPECT_NEAR(s.creal("fs_x")[k], before, 1e-9);
}

}  // namespace
