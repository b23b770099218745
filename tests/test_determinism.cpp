// Same inputs give the same bits whatever the thread count: the sheared
// 2000-disk layer run with 1 to 4 threads, every series and the final
// snapshot compared bit for bit. And the collider's spatial sort of the
// particle rows changes nothing but round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <tuple>

#include "gouge/h5.hpp"
#include "gouge/run_loop.hpp"
#include "gouge/simulation.hpp"
#include "test_util.hpp"

namespace {
using namespace gouge;

// Runs the layer (resumed from `resume` when given; `extra` may set
// run.steps again); returns whether the rows ended in another order than
// the uids (the collider sorted them).
bool run(const std::string& out, int threads, std::vector<std::string> extra = {}, const std::string& resume = "") {
  PluginManager pm;
  LoadOptions lo;
  lo.output = out;
  lo.threads = threads;
  // Every loop parallel, however small (the 2000-disk layer is below the
  // default run.parallel_min_items).
  lo.overrides = {"run.steps=3000", "output.every=100", "output.writers=[]", "run.parallel_min_items=0"};
  lo.overrides.insert(lo.overrides.end(), extra.begin(), extra.end());
  Simulation sim(std::string(GOUGE_TEST_SOURCE_DIR) + "/scenes/shear_basic.yaml", lo, pm);
  EXPECT_EQ(sim.scene.threads, threads);
  RunLoopOptions ro;
  ro.resume = resume;
  RunOutcome r = run_simulation(sim, ro);
  EXPECT_EQ(r.status, RunOutcome::Status::Finished) << r.message;
  return !sim.scene.rows_by_uid().empty();
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

// Every series and the final snapshot's state of two runs, bit for bit
// (`snapshot_b`: b's final snapshot, where b was resumed and holds more).
void expect_same_bits(const std::string& a, const std::string& b, const std::string& what,
                      const std::string& snapshot_b = "snapshots/1") {
  h5::Id fa = h5::open_file(a, false), fb = h5::open_file(b, false);
  h5::Id sa = h5::open_group(fa, "series"), sb = h5::open_group(fb, "series");
  auto names = h5::list(sa);
  ASSERT_GT(names.size(), 20u);
  for (const auto& n : names) {
    auto va = h5::read_array<double>(sa, n), vb = h5::read_array<double>(sb, n);
    ASSERT_EQ(va.size(), 31u) << n;
    EXPECT_TRUE(same_bits(va, vb)) << "series " << n << " differs between " << what;
  }
  h5::Id pa = h5::open_group(fa, "snapshots/1/particles"), pb = h5::open_group(fb, snapshot_b + "/particles");
  for (const char* c : {"x", "y", "vx", "vy", "omega", "theta"})
    EXPECT_TRUE(same_bits(h5::read_array<double>(pa, c), h5::read_array<double>(pb, c))) << c;
  h5::Id ca = h5::open_group(fa, "snapshots/1/contacts"), cb = h5::open_group(fb, snapshot_b + "/contacts");
  for (const char* c : {"fn", "fs_x", "fs_y"})
    EXPECT_TRUE(same_bits(h5::read_array<double>(ca, c), h5::read_array<double>(cb, c))) << c << ": " << what;
}

// 1 to 4 threads: with two or more the engines run as one thread team
// (gouge/team.hpp), whose static split of the fixed blocks changes with the
// count; the bits must not. (3 and 4 oversubscribe a 2-core machine: slow,
// still the same bits.)
TEST(Determinism, OneToFourThreadsGiveTheSameBits) {
  test::TempDir dir;
  const std::string one = dir.file("t1.h5");
  run(one, 1);
  for (int t : {2, 3, 4}) {
    const std::string other = dir.file("t" + std::to_string(t) + ".h5");
    run(other, t);
    {
      h5::Id fa = h5::open_file(one, false), fb = h5::open_file(other, false);
      EXPECT_EQ(h5::read_attr_int(fa, "threads"), 1);
      EXPECT_EQ(h5::read_attr_int(fb, "threads"), t);
    }
    expect_same_bits(one, other, "1 and " + std::to_string(t) + " threads");
  }
}

// The contact law's two forms of the force reduction (its rows' forces
// gathered through the particle-2 index, or also stored in that order:
// split_reduction_rows) are a speed setting: the same bits, also with two
// threads. The layer's ~5000 rows take the split form from 1 row on.
TEST(Determinism, TheLawsTwoReductionFormsGiveTheSameBits) {
  test::TempDir dir;
  const std::string a = dir.file("gathered.h5"), b = dir.file("split.h5"), c = dir.file("split2.h5");
  run(a, 1, {"engines.cundall_strack.split_reduction_rows=0"});
  run(b, 1, {"engines.cundall_strack.split_reduction_rows=1"});
  run(c, 2, {"engines.cundall_strack.split_reduction_rows=1"});
  expect_same_bits(a, b, "the gathered and the split reduction");
  expect_same_bits(a, c, "the gathered reduction and the split one on 2 threads");
}

// The force records' ring (one thread: the reduction reads each record a
// few hundred rows after the law wrote it, the periodic seam's rows kept
// aside) is a speed setting: a ring of 512 rows on the layer's ~4900 (2 of
// its 17 particle blocks read from the ring, 15 from the rows kept aside)
// gives the bits of no ring and of two threads (every record kept).
TEST(Determinism, TheRecordRingGivesTheSameBits) {
  test::TempDir dir;
  const std::string a = dir.file("no_ring.h5"), b = dir.file("ring.h5"), c = dir.file("two.h5");
  run(a, 1, {"engines.cundall_strack.record_ring_rows=0"});
  run(b, 1, {"engines.cundall_strack.record_ring_rows=512"});
  run(c, 2, {"engines.cundall_strack.record_ring_rows=512"});
  expect_same_bits(a, b, "no ring and a ring of 512 rows");
  expect_same_bits(a, c, "no ring and two threads");
}

// A speed setting (ParamDecl::speed_only) is not part of the state: a run
// checkpointed with no ring resumes with one, and ends with the bits of
// the run that went straight through. A checkpoint whose scene_state still
// lists the speed settings, as gouge wrote it before they were marked,
// resumes too.
TEST(Determinism, ASpeedSettingMayChangeOnResume) {
  test::TempDir dir;
  const std::string straight = dir.file("straight.h5"), resumed = dir.file("resumed.h5");
  run(straight, 1, {"engines.cundall_strack.record_ring_rows=0"});
  run(resumed, 1, {"run.steps=1500", "engines.cundall_strack.record_ring_rows=0"});
  ASSERT_FALSE(HasFailure());
  const std::string ckpt = dir.file("resumed.ckpt.h5");
  {  // the lines an older gouge wrote for the law's speed settings
    h5::Id f = h5::open_file(ckpt, true);
    std::string state = h5::read_attr_string(f, "scene_state");
    const auto at = state.find("\nfriction=");
    ASSERT_NE(at, std::string::npos) << state;
    state.insert(at + 1, "one_at_a_time=false\nsplit_reduction_rows=-1\n");
    h5::attr(f, "scene_state", state);
  }
  run(resumed, 1, {"engines.cundall_strack.record_ring_rows=512"}, ckpt);
  ASSERT_FALSE(HasFailure());
  {  // the resumed file's snapshots: the start, the first leg's end, the run's
    h5::Id f = h5::open_file(resumed, false);
    ASSERT_EQ(h5::list(h5::open_group(f, "snapshots")).size(), 3u);
  }
  expect_same_bits(straight, resumed, "a run straight through and one resumed with the ring", "snapshots/2");
}

// The collider's spatial sort moves rows, not physics: a run that never
// sorts and one that sorts at every rebuild differ only by the summation
// order of the per-particle forces, i.e. by round-off (the layer is chaotic,
// so it grows, but over 500 steps stays far below a radius), and both
// write their snapshots in uid order.
TEST(Determinism, SpatialSortChangesOnlyRoundOff) {
  test::TempDir dir;
  const std::string a = dir.file("sorted.h5"), b = dir.file("unsorted.h5");
  // 500 steps: the round-off difference grows ~10x per 100 steps while the
  // loaded layer starts to move (1e-15 m at step 500, 1e-7 m at step 3000,
  // smoothly: no jump at a re-sort, which a lost contact history would give).
  EXPECT_TRUE(run(a, 1, {"run.steps=500"}));
  EXPECT_FALSE(run(b, 1, {"run.steps=500", "engines.verlet_collider.sort_every=0"}));
  h5::Id fa = h5::open_file(a, false), fb = h5::open_file(b, false);
  h5::Id pa = h5::open_group(fa, "snapshots/1/particles"), pb = h5::open_group(fb, "snapshots/1/particles");
  auto uid = h5::read_array<std::int32_t>(pa, "uid");
  for (std::size_t i = 0; i < uid.size(); ++i) ASSERT_EQ(uid[i], static_cast<std::int32_t>(i)) << "snapshot not in uid order";
  auto xa = h5::read_array<double>(pa, "x"), xb = h5::read_array<double>(pb, "x");
  auto ya = h5::read_array<double>(pa, "y"), yb = h5::read_array<double>(pb, "y");
  ASSERT_EQ(xa.size(), xb.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < xa.size(); ++i) worst = std::max({worst, std::abs(xa[i] - xb[i]), std::abs(ya[i] - yb[i])});
  EXPECT_LT(worst, 1e-12) << "sorting changed more than round-off (radii ~1e-4 m)";
  EXPECT_FALSE(same_bits(xa, xb)) << "the sort did not change the summation order: the test checks nothing";
  // The normal forces of the final contacts, matched by (uid1, uid2, image).
  h5::Id ca = h5::open_group(fa, "snapshots/1/contacts"), cb = h5::open_group(fb, "snapshots/1/contacts");
  auto key = [](hid_t g) {
    auto i1 = h5::read_array<std::int32_t>(g, "id1"), i2 = h5::read_array<std::int32_t>(g, "id2");
    auto sx = h5::read_array<std::int32_t>(g, "shift_x");
    auto fn = h5::read_array<double>(g, "fn");
    std::map<std::tuple<int, int, int>, double> m;
    for (std::size_t k = 0; k < i1.size(); ++k) m[{i1[k], i2[k], sx[k]}] = fn[k];
    return m;
  };
  auto ka = key(ca), kb = key(cb);
  ASSERT_EQ(ka.size(), kb.size());
  double fmax = 0, dmax = 0;
  for (const auto& [k, v] : ka) {
    ASSERT_TRUE(kb.count(k)) << "contact " << std::get<0>(k) << "-" << std::get<1>(k) << " only in the sorted run";
    fmax = std::max(fmax, std::abs(v));
    dmax = std::max(dmax, std::abs(v - kb.at(k)));
  }
  EXPECT_LT(dmax, 1e-6 * fmax);
}

}  // namespace
