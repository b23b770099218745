// HDF5 output round trip, and checkpoint/resume: a run cut in two by a
// checkpoint gives the same bits as the run done in one go.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <tuple>

#include <hdf5.h>

#include "gouge/checkpoint.hpp"
#include "gouge/error.hpp"
#include "gouge/h5.hpp"
#include "gouge/run_loop.hpp"
#include "gouge/simulation.hpp"
#include "test_util.hpp"

namespace {
using namespace gouge;

const char* kScene = R"(title: damped disks under gravity
plugins: [integrator, body_force, basic_measurements]
time: {dt: 0.5 ms}
particles:
  - type: inline
    group: gouge
    density: 2650 kg/m^3
    unit: mm
    xyr: [[0, 0, 1], [3, 0, 0.5], [6, 1, 2]]
    velocity: [1 m/s, 2 m/s]
  - type: inline
    group: wall
    density: 2650 kg/m^3
    xyr: [[0 m, -1 cm, 1 mm]]
    blocked_dofs: xyZ
    velocity: [0.1 m/s, 0 m/s]
engines:
  - type: force_resetter
  - type: body_force
    acceleration: [0 m/s^2, -9.81 m/s^2]
    group: gouge
  - type: newton
    damping: 0.2
run: {steps: 400}
output:
  every: 10
  snapshot_every: 100
  measure:
    - type: kinetic_energy
      group: gouge
    - type: quantity
      names: [body_force.work]
)";

RunOutcome run(const std::string& scene, const std::string& out, std::vector<std::string> sets,
               const std::string& resume = "") {
  PluginManager pm;
  LoadOptions lo;
  lo.output = out;
  lo.overrides = std::move(sets);
  Simulation sim(scene, lo, pm);
  RunLoopOptions ro;
  ro.resume = resume;
  return run_simulation(sim, ro);
}

std::vector<double> series(const std::string& file, const std::string& name) {
  h5::Id f = h5::open_file(file, false);
  h5::Id g = h5::open_group(f, "series");
  return h5::read_array<double>(g, name);
}

TEST(Output, RoundTripOfSeriesSnapshotsAndAttributes) {
  test::TempDir dir;
  std::string scene = dir.write("scene.yaml", kScene);
  std::string out = dir.file("out.h5");
  RunOutcome r = run(scene, out, {});
  ASSERT_EQ(r.status, RunOutcome::Status::Finished) << r.message;

  h5::Id f = h5::open_file(out, false);
  EXPECT_EQ(h5::read_attr_string(f, "format"), "gouge-output");
  EXPECT_EQ(h5::read_attr_string(f, "status"), "finished");
  EXPECT_EQ(h5::read_attr_string(f, "scene_text"), std::string(kScene));
  EXPECT_EQ(h5::read_attr_int(f, "threads"), 1);
  EXPECT_GE(h5::read_attr_double(f, "wall_seconds"), 0.0);

  // Series: equal lengths, samples at steps 0, 10, ..., 400.
  auto step = series(out, "step");
  auto time = series(out, "time");
  ASSERT_EQ(step.size(), 41u);
  for (const char* n : {"kinetic_energy", "rotational_energy", "momentum_x", "momentum_y", "body_force.work"})
    EXPECT_EQ(series(out, n).size(), step.size()) << n;
  for (std::size_t k = 0; k < step.size(); ++k) {
    EXPECT_EQ(step[k], 10.0 * static_cast<double>(k));
    EXPECT_NEAR(time[k], 5e-3 * static_cast<double>(k), 1e-15);
  }
  // Initial kinetic energy of the gouge group, from the scene's numbers.
  const double rho = 2650, pi = M_PI;
  double m = 0;
  for (double rr : {1e-3, 0.5e-3, 2e-3}) m += rho * pi * rr * rr;
  EXPECT_NEAR(series(out, "kinetic_energy")[0], 0.5 * m * (1 + 4), 1e-12 * m);

  // Parameters are stored in SI with their unit.
  h5::Id time_g = h5::open_group(f, "parameters/scene/time");
  EXPECT_DOUBLE_EQ(h5::read_attr_double(time_g, "dt"), 5e-4);
  EXPECT_EQ(h5::read_attr_string(time_g, "dt.unit"), "s");
  h5::Id newton = h5::open_group(f, "parameters/engines/newton");
  EXPECT_DOUBLE_EQ(h5::read_attr_double(newton, "damping"), 0.2);
  EXPECT_EQ(h5::read_attr_string(newton, "plugin"), "integrator");

  // Snapshots at steps 0, 100, ..., 400; snapshot 0 holds the initial state.
  h5::Id snaps = h5::open_group(f, "snapshots");
  EXPECT_EQ(h5::list(snaps).size(), 5u);
  h5::Id s0 = h5::open_group(snaps, "0/particles");
  auto x0 = h5::read_array<double>(s0, "x");
  ASSERT_EQ(x0.size(), 4u);
  EXPECT_DOUBLE_EQ(x0[1], 3e-3);
  auto groups = h5::read_strings(f, "groups");
  EXPECT_EQ(groups, (std::vector<std::string>{"gouge", "wall"}));
  h5::Id s4 = h5::open_group(snaps, "4");
  EXPECT_EQ(h5::read_attr_int(s4, "step"), 400);
  // The wall (blocked x, y) kept its imposed velocity: x = 0.1 m/s * 0.2 s.
  h5::Id s4p = h5::open_group(s4, "particles");
  EXPECT_NEAR(h5::read_array<double>(s4p, "x")[3], 0.02, 1e-15);
  EXPECT_DOUBLE_EQ(h5::read_array<double>(s4p, "y")[3], -0.01);
}

// A snapshot is written when it is taken (a flush with the tables written
// column by column), not held in memory until the next timed flush: after
// every step the file already has every snapshot taken so far, though the
// flush interval (60 s) never comes round in this run.
TEST(Output, ASnapshotIsInTheFileAsSoonAsItIsTaken) {
  test::TempDir dir;
  std::string scene = dir.write("scene.yaml", kScene);
  std::string out = dir.file("out.h5");
  PluginManager pm;
  LoadOptions lo;
  lo.output = out;
  Simulation sim(scene, lo, pm);
  RunLoopOptions ro;
  ro.progress_interval = 0.0;  // after every step
  int checked = 0;
  ro.on_progress = [&](const Progress& p) {
    if (p.final) return;
    h5::Id f = h5::open_file(out, false);
    h5::Id snaps = h5::open_group(f, "snapshots");
    EXPECT_EQ(h5::list(snaps).size(), static_cast<std::size_t>(1 + p.step / 100)) << "after step " << p.step;
    ++checked;
  };
  RunOutcome r = run_simulation(sim, ro);
  ASSERT_EQ(r.status, RunOutcome::Status::Finished) << r.message;
  EXPECT_GE(checked, 390);
}

TEST(Output, CheckpointAndResumeReproduceTheContinuousRunBitForBit) {
  test::TempDir dir;
  std::string scene = dir.write("scene.yaml", kScene);
  std::string whole = dir.file("whole.h5"), split = dir.file("split.h5");
  ASSERT_EQ(run(scene, whole, {}).status, RunOutcome::Status::Finished);
  // First half: stop at step 175 (not a sample step, not a snapshot step).
  ASSERT_EQ(run(scene, split, {"run.steps=175"}).status, RunOutcome::Status::Finished);
  std::string ckpt = dir.file("split.ckpt.h5");
  ASSERT_TRUE(std::filesystem::exists(ckpt));
  EXPECT_FALSE(std::filesystem::exists(ckpt + ".tmp"));
  // The first half wrote a final sample at 175 and a final snapshot; the
  // checkpoint remembers the file as it was, so resuming continues from it.
  RunOutcome r = run(scene, split, {}, ckpt);
  ASSERT_EQ(r.status, RunOutcome::Status::Finished) << r.message;
  EXPECT_EQ(r.steps_done, 225);

  for (const char* n : {"time", "step", "kinetic_energy", "momentum_x", "body_force.work"}) {
    auto a = series(whole, n), b = series(split, n);
    // The split run has one extra sample (its first half ended at step 175).
    std::vector<double> b_no175;
    auto steps = series(split, "step");
    for (std::size_t k = 0; k < b.size(); ++k)
      if (steps[k] != 175.0) b_no175.push_back(b[k]);
    ASSERT_EQ(a.size(), b_no175.size()) << n;
    for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k], b_no175[k]) << n << " sample " << k;  // bitwise
  }
  h5::Id fa = h5::open_file(whole, false), fb = h5::open_file(split, false);
  h5::Id pa = h5::open_group(fa, "snapshots/4/particles");
  auto snaps_b = h5::list(h5::open_group(fb, "snapshots"));
  h5::Id pb = h5::open_group(fb, ("snapshots/" + std::to_string(snaps_b.size() - 1) + "/particles").c_str());
  for (const char* c : {"x", "y", "vx", "vy", "omega", "theta"})
    EXPECT_EQ(h5::read_array<double>(pa, c), h5::read_array<double>(pb, c)) << c;
  EXPECT_EQ(h5::read_attr_string(fb, "status"), "finished");
}

TEST(Output, ResumeRefusesACheckpointOfAnotherScene) {
  test::TempDir dir;
  std::string scene = dir.write("scene.yaml", kScene);
  std::string out = dir.file("a.h5");
  ASSERT_EQ(run(scene, out, {"run.steps=20"}).status, RunOutcome::Status::Finished);
  try {
    run(scene, out, {"engines.newton.damping=0.3"}, dir.file("a.ckpt.h5"));
    FAIL() << "resumed a checkpoint under a different scene";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, dir.file("a.ckpt.h5"));
    EXPECT_NE(std::string(e.what()).find("different scene"), std::string::npos) << e.what();
  }
}

// A checkpoint from a gouge that predates a parameter (its scene_state has
// no line for it) resumes with the parameter at its default, and a scene
// that sets it otherwise is refused with the parameter named as missing
// from the checkpoint, not with whatever line follows it.
TEST(Output, ResumeNamesAParameterTheCheckpointPredates) {
  test::TempDir dir;
  std::string scene = dir.write("scene.yaml", kScene);
  std::string out = dir.file("a.h5");
  ASSERT_EQ(run(scene, out, {"run.steps=20"}).status, RunOutcome::Status::Finished);
  {
    h5::Id f = h5::open_file(dir.file("a.ckpt.h5"), true);
    std::string state = h5::read_attr_string(f, "scene_state");
    const std::string line = "rolling_group=\n";
    const auto at = state.find(line);
    ASSERT_NE(at, std::string::npos) << state;
    state.erase(at, line.size());
    h5::attr(f, "scene_state", state);
  }
  try {
    run(scene, out, {"run.steps=30", "engines.newton.rolling_group=gouge"}, dir.file("a.ckpt.h5"));
    FAIL() << "resumed an old checkpoint with a parameter it predates set off its default";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'rolling_group=gouge', a parameter the checkpoint does not have"), std::string::npos) << m;
  }
  EXPECT_EQ(run(scene, out, {"run.steps=30"}, dir.file("a.ckpt.h5")).status, RunOutcome::Status::Finished);
}

TEST(Output, UnreadableCheckpointIsAClearErrorNamingTheFile) {
  test::TempDir dir;
  std::string scene = dir.write("scene.yaml", kScene);
  std::string junk = dir.write("junk.ckpt.h5", "not hdf5 at all");
  try {
    run(scene, dir.file("b.h5"), {}, junk);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, junk);
    EXPECT_NE(std::string(e.what()).find("not an HDF5 file"), std::string::npos) << e.what();
  }
  // An HDF5 file that is not a checkpoint (the output itself).
  ASSERT_EQ(run(scene, dir.file("c.h5"), {"run.steps=10"}).status, RunOutcome::Status::Finished);
  try {
    run(scene, dir.file("d.h5"), {}, dir.file("c.h5"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a gouge checkpoint"), std::string::npos) << e.what();
  }
}

TEST(Output, BlowUpIsCaughtByTheGuardAndTheOutputSurvives) {
  test::TempDir dir;
  // An absurd force: x_n = (F/m) n²/2 overflows near step 105.
  std::string scene = dir.write("s.yaml", R"(plugins: [integrator, body_force]
time: {dt: 1 s}
particles:
  - {type: inline, density: 1 kg/m^3, xyr: [[0 m, 0 m, 1 m]]}
engines:
  - type: force_resetter
  - type: body_force
    force: [1e305 N, 0 N]
  - type: newton
run: {steps: 1000}
output: {every: 1}
)");
  // The energy check would stop it at step 10 (the kinetic energy overflows);
  // off, the non-finite check must catch it.
  RunOutcome r = run(scene, dir.file("o.h5"), {"run.guard_every=1", "run.energy_guard=0"});
  ASSERT_EQ(r.status, RunOutcome::Status::Failed);
  EXPECT_NE(r.message.find("non-finite"), std::string::npos) << r.message;
  h5::Id f = h5::open_file(dir.file("o.h5"), false);
  EXPECT_EQ(h5::read_attr_string(f, "status").rfind("failed", 0), 0u);
  // Every sample before the blow-up is kept.
  auto steps = h5::read_array<double>(h5::open_group(f, "series"), "step");
  EXPECT_GT(steps.size(), 90u);
  EXPECT_LT(steps.size(), 120u);
}

// A second writer must not destroy the file of a run that holds it: HDF5
// truncates before it locks, so create_file probes the lock first.
TEST(Output, AFileAnotherWriterHoldsIsRefusedAndLeftIntact) {
  test::TempDir dir;
  const std::string path = dir.file("held.h5");
  {
    h5::Id held = h5::create_file(path);
    h5::attr(held, "mark", std::string("first run"));
    H5Fflush(held, H5F_SCOPE_GLOBAL);
    try {
      h5::Id second = h5::create_file(path);
      FAIL() << "a file another writer holds was opened for overwriting";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("open in another process"), std::string::npos) << e.what();
    }
    h5::attr(held, "after", std::string("still writable"));
  }
  {
    h5::Id f = h5::open_file(path, false);
    EXPECT_EQ(h5::read_attr_string(f, "mark"), "first run");
    EXPECT_EQ(h5::read_attr_string(f, "after"), "still writable");
  }
  // Once nobody holds it, the file may be replaced.
  h5::Id again = h5::create_file(path);
}

// Resuming a run that had finished changes nothing: no duplicate last row,
// no status flip. A longer run.steps resumes it.
TEST(Output, ResumingAFinishedRunLeavesItsOutputAsItWas) {
  test::TempDir dir;
  std::string scene = dir.write("scene.yaml", kScene);
  std::string out = dir.file("done.h5"), ckpt = dir.file("done.ckpt.h5");
  ASSERT_EQ(run(scene, out, {}).status, RunOutcome::Status::Finished);
  auto bytes = [](const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  const std::string before = bytes(out), ckpt_before = bytes(ckpt);
  RunOutcome r = run(scene, out, {}, ckpt);
  EXPECT_TRUE(r.nothing_to_do);
  EXPECT_NE(r.message.find("already finished at step 400"), std::string::npos) << r.message;
  EXPECT_EQ(r.steps_done, 0);
  EXPECT_TRUE(bytes(out) == before) << "the finished run's output changed";
  EXPECT_TRUE(bytes(ckpt) == ckpt_before) << "the finished run's checkpoint changed";
  RunOutcome more = run(scene, out, {"run.steps=500"}, ckpt);
  EXPECT_FALSE(more.nothing_to_do);
  EXPECT_EQ(more.steps_done, 100);
  EXPECT_EQ(series(out, "step").back(), 500.0);
}

// An output that is an input, or another output, is refused before any file
// is opened for writing.
TEST(Output, AnOutputThatIsAnInputOrAnotherOutputIsRefused) {
  test::TempDir dir;
  std::string scene = dir.write("scene.yaml", kScene);
  const std::string text = kScene;
  for (auto [out, sets, expect] :
       {std::tuple<std::string, std::vector<std::string>, std::string>{scene, {}, "is a scene file"},
        {dir.file("a.h5"), {"output.checkpoint=" + dir.file("a.h5")}, "are the same file"},
        {dir.file("b.h5"), {"output.checkpoint=" + scene}, "output.checkpoint"}}) {
    try {
      run(scene, out, sets);
      FAIL() << "output " << out << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    }
    std::ifstream f(scene);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(f), {}), text) << "the scene file was touched";
    EXPECT_FALSE(std::filesystem::exists(dir.file("a.h5")));
  }
}

// The checkpoint's directory is made at the start, and one that cannot be
// made stops the run before it begins (not at its first checkpoint).
TEST(Output, TheCheckpointDirectoryIsMadeOrRefusedUpFront) {
  test::TempDir dir;
  std::string scene = dir.write("scene.yaml", kScene);
  ASSERT_EQ(run(scene, dir.file("a.h5"), {"output.checkpoint=" + dir.file("new/sub/a.ckpt.h5")}).status,
            RunOutcome::Status::Finished);
  EXPECT_TRUE(std::filesystem::exists(dir.file("new/sub/a.ckpt.h5")));
  dir.write("plain", "not a directory");
  try {
    run(scene, dir.file("b.h5"), {"output.checkpoint=" + dir.file("plain/b.ckpt.h5")});
    FAIL() << "a checkpoint under a regular file was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create the directory of output.checkpoint"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("b.h5")));
}

}  // namespace
