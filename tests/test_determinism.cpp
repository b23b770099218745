// Same inputs give the same bits whatever the thread count: the sheared
// 2000-disk layer run with 1 and 2 threads, every series and the final
// snapshot compared bit for bit.
#include <gtest/gtest.h>

#include <cstring>

#include "gouge/h5.hpp"
#include "gouge/run_loop.hpp"
#include "gouge/simulation.hpp"
#include "test_util.hpp"

namespace {
using namespace gouge;

void run(const std::string& out, int threads) {
  PluginManager pm;
  LoadOptions lo;
  lo.output = out;
  lo.threads = threads;
  lo.overrides = {"run.steps=3000", "output.every=100", "output.writers=[]"};
  Simulation sim(std::string(GOUGE_TEST_SOURCE_DIR) + "/scenes/shear_basic.yaml", lo, pm);
  ASSERT_EQ(sim.scene.threads, threads);
  RunOutcome r = run_simulation(sim, {});
  ASSERT_EQ(r.status, RunOutcome::Status::Finished) << r.message;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(Determinism, OneAndTwoThreadsGiveTheSameBits) {
  test::TempDir dir;
  const std::string a = dir.file("t1.h5"), b = dir.file("t2.h5");
  run(a, 1);
  run(b, 2);
  h5::Id fa = h5::open_file(a, false), fb = h5::open_file(b, false);
  EXPECT_EQ(h5::read_attr_int(fa, "threads"), 1);
  EXPECT_EQ(h5::read_attr_int(fb, "threads"), 2);
  h5::Id sa = h5::open_group(fa, "series"), sb = h5::open_group(fb, "series");
  auto names = h5::list(sa);
  ASSERT_GT(names.size(), 20u);
  for (const auto& n : names) {
    auto va = h5::read_array<double>(sa, n), vb = h5::read_array<double>(sb, n);
    ASSERT_EQ(va.size(), 31u) << n;
    EXPECT_TRUE(same_bits(va, vb)) << "series " << n << " differs between 1 and 2 threads";
  }
  h5::Id pa = h5::open_group(fa, "snapshots/1/particles"), pb = h5::open_group(fb, "snapshots/1/particles");
  for (const char* c : {"x", "y", "vx", "vy", "omega", "theta"})
    EXPECT_TRUE(same_bits(h5::read_array<double>(pa, c), h5::read_array<double>(pb, c))) << c;
  h5::Id ca = h5::open_group(fa, "snapshots/1/contacts"), cb = h5::open_group(fb, "snapshots/1/contacts");
  for (const char* c : {"fn", "fs_x", "fs_y"})
    EXPECT_TRUE(same_bits(h5::read_array<double>(ca, c), h5::read_array<double>(cb, c))) << c;
}

}  // namespace
