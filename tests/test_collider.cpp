// The collider's pair search against brute force on random packings, with
// periodic images, radius ratios up to 10 and tiny periodic cells; and contact
// history carried across pair-list rebuilds.
#include <gtest/gtest.h>
#include <omp.h>

#include "gouge/random.hpp"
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

void expect_same(const Scene& s, double skin, const std::string& what) {
  std::vector<Pair> fast = collider::find_pairs(s, skin);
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
      // The parallel search lists per thread; the sorted result must not change.
      omp_set_num_threads(2);
      expect_same(s, k.skin, "2 threads, case " + std::to_string(c) + " seed " + std::to_string(seed));
      // After a spatial re-sort of the rows: the same pairs, oriented by uid.
      s.assign_uids();
      s.permute_particles(collider::spatial_order(s, k.skin));
      expect_same(s, k.skin, "re-sorted, case " + std::to_string(c) + " seed " + std::to_string(seed));
      omp_set_num_threads(1);
    }
    ++c;
  }
}

TEST(Collider, FindsFlatWallPairs) {
  Scene s = random_scene(3, 200, 1.0, 1.0, true, false, 0.01, 0.03);
  s.flat_walls.push_back(FlatWall{"floor", {0, 0}, {0, 1}, {0, 0}, {0, 0}});
  s.flat_walls.push_back(FlatWall{"tilted", {0, 1}, {0.6, -0.8}, {0, 0}, {0, 0}});
  expect_same(s, 0.01, "flat walls");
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
