// Branching (`gouge run --from`): a run starts from another run's saved state
// with everything physical carried over bit for bit, under a scene that may
// change only what happens next (velocity program, healing law, outputs).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <type_traits>

#include <hdf5.h>

#include "gouge/checkpoint.hpp"
#include "gouge/error.hpp"
#include "gouge/h5.hpp"
#include "gouge/run_loop.hpp"
#include "gouge/simulation.hpp"
#include "test_util.hpp"

namespace {
using namespace gouge;

const std::string kLayer = std::string(GOUGE_TEST_SOURCE_DIR) + "/scenes/shear_healing.yaml";

RunOutcome run(const std::string& out, std::vector<std::string> sets, const std::string& from = "") {
  PluginManager pm;
  LoadOptions lo;
  lo.output = out;
  lo.overrides = {"output.every=100", "output.writers=[]",
                  "engines.wall.program=[{velocity: 0.1 um/s}]"};  // one segment, forever
  lo.overrides.insert(lo.overrides.end(), sets.begin(), sets.end());
  Simulation sim(kLayer, lo, pm);
  RunLoopOptions ro;
  ro.from = from;
  RunOutcome r = run_simulation(sim, ro);
  EXPECT_EQ(r.status, RunOutcome::Status::Finished) << r.message;
  return r;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

std::string ckpt(const std::string& h5) { return h5.substr(0, h5.size() - 3) + ".ckpt.h5"; }

// Loads `checkpoint` into the layer built with `overrides`: the refusal's
// message, or "" when the checkpoint was accepted.
std::string refusal(const std::string& checkpoint, const std::vector<std::string>& overrides, LoadMode mode,
                    const std::string& output) {
  PluginManager pm;
  LoadOptions lo;
  lo.output = output;
  lo.overrides = overrides;
  Simulation sim(kLayer, lo, pm);
  try {
    read_checkpoint(checkpoint, sim, mode);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The base run to step 600, and the same layer run straight to 1200.
struct Runs {
  test::TempDir dir;
  std::string base = dir.file("base.h5"), straight = dir.file("straight.h5");
  Runs() {
    run(base, {"run.steps=600"});
    run(straight, {"run.steps=1200"});
  }
};

TEST(Branch, AnUnchangedBranchContinuesTheRunBitForBit) {
  Runs r;
  const std::string b = r.dir.file("branch.h5");
  run(b, {"run.steps=1200"}, ckpt(r.base));
  h5::Id fb = h5::open_file(b, false), fs = h5::open_file(r.straight, false);
  EXPECT_EQ(h5::read_attr_int(fb, "branched_at_step"), 600);
  EXPECT_NE(h5::read_attr_string(fb, "branched_from").find("base.ckpt.h5"), std::string::npos);
  // The branch's samples are the straight run's from step 600 on.
  h5::Id sb = h5::open_group(fb, "series"), ss = h5::open_group(fs, "series");
  auto names = h5::list(sb);
  ASSERT_GT(names.size(), 20u);
  for (const auto& n : names) {
    auto vb = h5::read_array<double>(sb, n), vs = h5::read_array<double>(ss, n);
    ASSERT_EQ(vb.size(), 7u) << n;  // steps 600, 700, ..., 1200
    ASSERT_EQ(vs.size(), 13u) << n;
    EXPECT_TRUE(same_bits(vb, std::vector<double>(vs.begin() + 6, vs.end()))) << "series " << n;
  }
  for (const char* table : {"particles", "contacts"}) {
    h5::Id pb = h5::open_group(fb, std::string("snapshots/1/") + table);
    h5::Id ps = h5::open_group(fs, std::string("snapshots/1/") + table);
    for (const auto& c : h5::list(pb)) {
      if (c == "id1" || c == "id2" || c == "uid" || c == "group" || c == "dofs" || c == "real" || c == "sliding" ||
          c == "shift_x" || c == "shift_y")
        continue;  // integer columns
      EXPECT_TRUE(same_bits(h5::read_array<double>(pb, c), h5::read_array<double>(ps, c))) << table << "/" << c;
    }
  }
}

TEST(Branch, AHoldStopsTheWallAtOnceAndKeepsTheContactAges) {
  Runs r;
  const std::string h = r.dir.file("hold.h5");
  // Hold with a stronger healing law: both may change in a branch.
  run(h, {"engines.wall.program=[{velocity: 0 m/s, duration: 200 s}]", "engines.contact_healing.b=0.03"}, ckpt(r.base));
  h5::Id fh = h5::open_file(h, false), fb = h5::open_file(r.base, false);
  h5::Id sh = h5::open_group(fh, "series");
  auto disp = h5::read_array<double>(sh, "wall.displacement");
  ASSERT_GT(disp.size(), 2u);
  for (double d : disp) EXPECT_EQ(d, disp[0]);  // not one step more of sliding
  // The contact ages at the branch point are the base run's last ones.
  h5::Id cb = h5::open_group(fb, "snapshots/1/contacts"), ch = h5::open_group(fh, "snapshots/0/contacts");
  auto ab = h5::read_array<double>(cb, "age"), ah = h5::read_array<double>(ch, "age");
  ASSERT_GT(ab.size(), 1000u);
  EXPECT_TRUE(same_bits(ab, ah));
  double max_age = 0;
  for (double a : ab) max_age = std::max(max_age, a);
  EXPECT_GT(max_age, 0.0);
}

TEST(Branch, ChangingTheStateIsRefusedNamingTheParameter) {
  Runs r;
  const std::string m = refusal(ckpt(r.base), {"engines.cundall_strack.kn=9e10 N/m", "engines.wall.program=[{velocity: 0.1 um/s}]"},
                                LoadMode::Branch, r.dir.file("bad.h5"));
  ASSERT_FALSE(m.empty()) << "a branch with another stiffness was accepted";
  EXPECT_NE(m.find("engine cundall_strack cundall_strack"), std::string::npos) << m;
  EXPECT_NE(m.find("kn=90000000000"), std::string::npos) << m;
  EXPECT_NE(m.find("kn=80000000000"), std::string::npos) << m;
  // The same scene resumes only what it wrote: a changed program is refused
  // there, with the way to branch instead.
  const std::string m2 = refusal(ckpt(r.base), {"engines.wall.program=[{velocity: 0 m/s, duration: 1 s}]"},
                                 LoadMode::Resume, r.dir.file("bad2.h5"));
  ASSERT_FALSE(m2.empty()) << "a resume with another program was accepted";
  EXPECT_NE(m2.find("--from"), std::string::npos) << m2;
}

// Checkpoints written before cundall_strack with a constant kn stopped
// storing kn and ks per contact carry them as contact columns: read, checked
// against the law's constants (0 for a pair not in contact), and dropped;
// other values are refused, naming the column.
TEST(Branch, AnOlderCheckpointsConstantStiffnessColumnsAreCheckedAndDropped) {
  Runs r;
  const double kn = 8e10;  // scenes/shear_healing.yaml: kn 8e10 N/m, ks_ratio 1
  auto with_columns = [&](const std::string& name, double wrong) {
    const std::string copy = r.dir.file(name);
    std::filesystem::copy_file(ckpt(r.base), copy);
    h5::Id f = h5::open_file(copy, true);
    h5::Id g = h5::open_group(f, "contacts");
    const std::vector<std::int8_t> real = h5::read_array<std::int8_t>(g, "real");
    std::vector<double> k(real.size());
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = real[i] > 0 ? kn : 0.0;
    EXPECT_GT(std::count(real.begin(), real.end(), 1), 100);
    h5::write_array(g, "kn", k);
    if (wrong != 0.0) k[static_cast<std::size_t>(std::find(real.begin(), real.end(), 1) - real.begin())] = wrong;
    h5::write_array(g, "ks", k);
    return copy;
  };
  const std::vector<std::string> same = {"engines.wall.program=[{velocity: 0.1 um/s}]"};
  EXPECT_EQ(refusal(with_columns("old.ckpt.h5", 0.0), same, LoadMode::Branch, r.dir.file("a.h5")), "");
  const std::string m = refusal(with_columns("odd.ckpt.h5", 7e10), same, LoadMode::Branch, r.dir.file("b.h5"));
  EXPECT_NE(m.find("contacts/ks"), std::string::npos) << m;
  EXPECT_NE(m.find("constant"), std::string::npos) << m;
}

// A ramped stop (the holds of docs/reproduction.md): the branch's first
// segment goes linearly from the velocity the wall had to 0, the velocity
// of each step evaluated at the step's start, so the displacement over the
// ramp is v0 T / 2 to within one step (v0 dt).
TEST(Branch, ARampedFirstSegmentStartsFromTheWallsVelocity) {
  Runs r;
  const std::string h = r.dir.file("ramp.h5");
  const double T = 40.0, v0 = 1e-7;
  run(h, {"engines.wall.program=[{velocity: 0 m/s, duration: 40 s, ramp: 40 s}, {velocity: 0 m/s, duration: 20 s}]",
          "output.every=1", "output.progress=",
          "output.measure=[{type: quantity, names: [wall.displacement, wall.shear_velocity]}]"},
      ckpt(r.base));
  h5::Id f = h5::open_file(h, false);
  h5::Id s = h5::open_group(f, "series");
  auto t = h5::read_array<double>(s, "time"), d = h5::read_array<double>(s, "wall.displacement"),
       v = h5::read_array<double>(s, "wall.shear_velocity");
  ASSERT_GT(t.size(), 20u);
  const double dt = t[2] - t[1];
  for (std::size_t k = 1; k < t.size(); ++k) {
    // Sample k is after step k: the velocity of step k started at t[k] - dt.
    const double elapsed = t[k] - dt - t[0];
    const double expect = elapsed < T ? v0 * (1 - elapsed / T) : 0.0;
    EXPECT_NEAR(v[k], expect, 1e-9 * v0) << "step " << k;
  }
  EXPECT_NEAR(d.back() - d.front(), 0.5 * v0 * T, v0 * dt);  // first order: + v0 dt / 2 and the last step
  EXPECT_EQ(d.back(), d[d.size() - 2]);  // at rest after the ramp
  // A ramp longer than its segment is refused at load.
  PluginManager pm;
  LoadOptions lo;
  lo.output = r.dir.file("bad.h5");
  lo.overrides = {"engines.wall.program=[{velocity: 0 m/s, duration: 10 s, ramp: 20 s}]"};
  try {
    Simulation sim(kLayer, lo, pm);
    FAIL() << "a ramp longer than its segment was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ramp"), std::string::npos) << e.what();
  }
}

// A checkpoint written before a parameter existed (its state text lacks the
// parameter's line) is the same state when the scene leaves that parameter
// at its default, and another state when the scene sets it.
TEST(Branch, ACheckpointFromBeforeAParameterExistedTakesItsDefault) {
  Runs r;
  const std::string old = r.dir.file("old.ckpt.h5");
  std::filesystem::copy_file(ckpt(r.base), old);
  for (const char* key : {"scene_state", "scene_state_branch"}) {
    h5::Id f = h5::open_file(old, true);
    std::string state = h5::read_attr_string(f, key);
    const std::string line = "damping_frame=absolute\n";
    const auto at = state.find(line);
    ASSERT_NE(at, std::string::npos) << state;
    state.erase(at, line.size());
    ASSERT_GE(H5Adelete(f, key), 0);
    h5::attr(f, key, state);
  }
  const std::string b = r.dir.file("from_old.h5");
  run(b, {"run.steps=700"}, old);  // accepted, with a note naming the line
  const std::string m = refusal(old, {"engines.newton.damping_frame=shear_flow", "engines.wall.program=[{velocity: 0.1 um/s}]"},
                                LoadMode::Branch, r.dir.file("bad.h5"));
  ASSERT_FALSE(m.empty()) << "a parameter the checkpoint predates, set away from its default, was accepted";
  EXPECT_NE(m.find("damping_frame=shear_flow"), std::string::npos) << m;
}

// A damaged checkpoint is refused, naming what is wrong, before anything
// uses it: an index out of range used to crash an engine, a NaN position to
// be stepped silently.
template <typename T>
void poke(const std::string& file, const std::string& dataset, std::size_t row, T value) {
  h5::Id f = h5::open_file(file, true);
  h5::Id d(H5Dopen2(f, dataset.c_str(), H5P_DEFAULT), H5Dclose);
  ASSERT_GE(d.get(), 0) << dataset;
  h5::Id space(H5Dget_space(d), H5Sclose);
  hsize_t start = row, one = 1;
  H5Sselect_hyperslab(space, H5S_SELECT_SET, &start, nullptr, &one, nullptr);
  h5::Id mem(H5Screate_simple(1, &one, nullptr), H5Sclose);
  const hid_t type = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT32;
  ASSERT_GE(H5Dwrite(d, type, mem, space, H5P_DEFAULT, &value), 0);
}

TEST(Branch, ADamagedCheckpointIsRefusedNamingTheDamage) {
  Runs r;
  struct Damage {
    std::string dataset;
    bool real;
    double value;
    std::string expect;
  };
  const Damage cases[] = {{"particles/uid", false, 99999, "out of range"},
                          {"particles/uid", false, 1, "a duplicate"},
                          {"particles/group", false, 85, "group index 85"},
                          {"particles/x", true, std::nan(""), "x = nan"},
                          {"particles/mass", true, -1.0, "must be finite and positive"},
                          {"contacts/id1", false, -3, "joins particle -3"},
                          // id2 < 0 names a flat wall, -(index + 1): this layer has none.
                          {"contacts/id2", false, -3, "flat wall 2, with 2081 particles and 0 flat walls"}};
  int k = 0;
  for (const auto& c : cases) {
    const std::string bad = r.dir.file("bad" + std::to_string(k++) + ".ckpt.h5");
    std::filesystem::copy_file(ckpt(r.base), bad);
    if (c.real)
      poke<double>(bad, c.dataset, 3, c.value);
    else
      poke<std::int32_t>(bad, c.dataset, 3, static_cast<std::int32_t>(c.value));
    for (LoadMode mode : {LoadMode::Resume, LoadMode::Branch}) {
      const std::string m = refusal(bad, {"engines.wall.program=[{velocity: 0.1 um/s}]"}, mode, r.dir.file("x.h5"));
      ASSERT_FALSE(m.empty()) << c.dataset << " = " << c.value << " was accepted";
      EXPECT_NE(m.find(c.expect), std::string::npos) << m;
    }
  }
}

}  // namespace
