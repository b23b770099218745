// Stiff and extreme cases (issue P7): each either runs with bounded energy
// and no NaN, checked against a stated bound, or stops with the stability
// guard's named cause (or a load-time refusal naming the key): never a
// silent wrong answer, a hang or a crash. Each case takes seconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gouge/error.hpp"
#include "gouge/h5.hpp"
#include "gouge/run_loop.hpp"
#include "gouge/simulation.hpp"
#include "test_util.hpp"

namespace {
using namespace gouge;

const std::string kLayer = std::string(GOUGE_TEST_SOURCE_DIR) + "/scenes/shear_basic.yaml";
const std::string kHealing = std::string(GOUGE_TEST_SOURCE_DIR) + "/scenes/shear_healing.yaml";

struct Outcome {
  RunOutcome r;
  std::string file;
  std::vector<double> series(const std::string& name) const {
    h5::Id f = h5::open_file(file, false);
    return h5::read_array<double>(h5::open_group(f, "series"), name);
  }
  std::vector<double> contacts(const std::string& col) const {
    h5::Id f = h5::open_file(file, false);
    return h5::read_array<double>(h5::open_group(f, "snapshots/1/contacts"), col);
  }
};

Outcome run(const test::TempDir& dir, const std::string& scene, std::vector<std::string> sets, const char* name) {
  PluginManager pm;
  LoadOptions lo;
  lo.output = dir.file(std::string(name) + ".h5");
  lo.overrides = std::move(sets);
  Simulation sim(scene, lo, pm);
  Outcome o{run_simulation(sim, RunLoopOptions{}), lo.output};
  return o;
}

bool all_finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// The 2000-disk layer for a few hundred steps with one thing pushed to an
// extreme; the base scene's measurements, no CSV.
std::vector<std::string> layer(std::vector<std::string> extra, const char* steps = "300") {
  std::vector<std::string> s = {std::string("run.steps=") + steps, "output.every=50", "output.writers=[]",
                                "engines.wall.program=[{velocity: 0.1 um/s}]"};
  s.insert(s.end(), extra.begin(), extra.end());
  return s;
}

// Finished with finite friction and σn within a factor 2 of its target, or
// stopped by the guard naming its cause.
void expect_layer_ok_or_guarded(const Outcome& o, bool must_finish) {
  if (o.r.status == RunOutcome::Status::Failed) {
    EXPECT_FALSE(must_finish) << o.r.message;
    EXPECT_EQ(o.r.message.rfind("stability guard: ", 0), 0u) << o.r.message;
    return;
  }
  ASSERT_EQ(o.r.status, RunOutcome::Status::Finished) << o.r.message;
  auto mu = o.series("friction"), sn = o.series("normal_stress");
  EXPECT_TRUE(all_finite(std::vector<double>(mu.begin() + 1, mu.end())));
  for (std::size_t i = 1; i < sn.size(); ++i) {
    EXPECT_GT(sn[i], 0.5 * 40e6) << "sample " << i;
    EXPECT_LT(sn[i], 2.0 * 40e6) << "sample " << i;
  }
}

TEST(Extreme, StiffLayerKappa1e7RunsWithBoundedEnergy) {
  test::TempDir dir;
  // κ = kn/(σn t) = 1e7: dt shrinks with sqrt(kn) (dt_safety x dt_crit).
  // The packing was consolidated at κ = 2000, so its overlaps now carry
  // ~5000 x the load (σn ~ 1e10 Pa) and the layer rings as the servo backs
  // off. The bound checked: the run finishes, so the guard found kinetic +
  // elastic energy below 2 x (initial springs + work), with finite values.
  // (Holding 40 MPa at κ = 1e7 needs a packing consolidated at that κ.)
  Outcome o = run(dir, kLayer,
                  layer({"engines.cundall_strack.kn=4e14 N/m", "engines.wall.max_normal_velocity=1 mm/s"}, "1000"),
                  "stiff");
  ASSERT_EQ(o.r.status, RunOutcome::Status::Finished) << o.r.message;
  auto sn = o.series("normal_stress"), ke = o.series("kinetic_energy");
  EXPECT_GT(sn[1], 1e9);  // the overload is there
  EXPECT_TRUE(all_finite(ke));
  EXPECT_TRUE(all_finite(std::vector<double>(sn.begin() + 1, sn.end())));
}

TEST(Extreme, FrictionFrom0To10) {
  test::TempDir dir;
  for (const char* mu : {"0", "10"}) {
    Outcome o = run(dir, kLayer, layer({std::string("engines.cundall_strack.friction=") + mu}), mu);
    expect_layer_ok_or_guarded(o, true);
  }
}

TEST(Extreme, WallVelocitiesFrom1e12To10MetresPerSecond) {
  test::TempDir dir;
  Outcome slow = run(dir, kLayer, layer({"engines.wall.program=[{velocity: 1e-12 m/s}]"}), "slow");
  expect_layer_ok_or_guarded(slow, true);
  // 10 m/s is 1e8 x the design speed: the layer is a fluidised spray, the
  // grains are flung into each other. It may run or be stopped by the guard,
  // but with its cause named.
  Outcome fast = run(dir, kLayer,
                     layer({"engines.wall.program=[{velocity: 10 m/s}]", "engines.wall.max_normal_velocity=10 m/s"}),
                     "fast");
  if (fast.r.status == RunOutcome::Status::Failed)
    EXPECT_EQ(fast.r.message.rfind("stability guard: ", 0), 0u) << fast.r.message;
  else
    EXPECT_TRUE(all_finite(fast.series("kinetic_energy")));
}

TEST(Extreme, TenMillionSecondHoldWithHealingStaysOnTheLogLaw) {
  test::TempDir dir;
  // A 200 s hold with the healing clock 5e4 x simulated time: contact ages
  // reach 1e7 s. µ must stay finite and below µ0 + b ln(t_max/t0).
  Outcome o = run(dir, kHealing,
                  {"run.steps=2000", "output.every=100", "output.writers=[]",
                   "engines.wall.program=[{velocity: 0.1 um/s, duration: 100 s}, {velocity: 0 m/s, duration: 200 s}]",
                   "engines.contact_healing.clock_factor=5e4"},
                  "hold");
  ASSERT_EQ(o.r.status, RunOutcome::Status::Finished) << o.r.message;
  auto age = o.contacts("age"), mu = o.contacts("mu");
  ASSERT_FALSE(age.empty());
  const double amax = *std::max_element(age.begin(), age.end());
  EXPECT_GT(amax, 5e6);
  const double mu_max = 0.3 + 0.01 * std::log(amax);
  for (double m : mu) {
    EXPECT_TRUE(std::isfinite(m));
    EXPECT_GE(m, 0.3);
    EXPECT_LE(m, mu_max * (1 + 1e-12));
  }
}

// A scene of inline disks under the linear law (µ 0.3) and newton, with the
// kinetic energy sampled: `time` is the time section's body, `particles`
// the YAML after `particles:` (one "\n  - {...}" per source, or " []").
std::string disk_scene(const std::string& time, const std::string& particles, const std::string& kn, int steps,
                       int every) {
  return "plugins: [collider, cundall_strack, integrator, basic_measurements]\ntime: {" + time +
         "}\nparticles:" + particles +
         "\nengines:\n  - type: verlet_collider\n  - type: force_resetter\n"
         "  - {type: cundall_strack, kn: " + kn + ", friction: 0.3}\n  - type: newton\n"
         "run: {steps: " + std::to_string(steps) + "}\noutput: {every: " + std::to_string(every) +
         ", measure: [{type: kinetic_energy}]}\n";
}

// A disk source: "\n  - {type: inline, density: 2650 kg/m^3, <rest>}".
std::string disks(const std::string& rest) { return "\n  - {type: inline, density: 2650 kg/m^3, " + rest + "}"; }

// Two disks (radii r1, r2) meeting head-on at relative speed v, no damping:
// the kinetic energy after the collision equals the energy before to 1e-3
// (the leapfrog's onset and release errors are O(dt/t_contact)).
void collide(double r_small, double r_big, double kn, const char* name) {
  test::TempDir dir;
  char xyr[200];
  std::snprintf(xyr, sizeof xyr, "%.17g m", r_big + r_small + 0.01 * r_small);
  char kns[64];
  std::snprintf(kns, sizeof kns, "%.17g N/m", kn);
  const std::string big = std::to_string(r_big), small = std::to_string(r_small);
  std::string scene = dir.write(
      "c.yaml", disk_scene("dt_safety: 0.1",
                           disks("xyr: [[0 m, 0 m, " + big + " m]], velocity: [0 m/s, 0 m/s]") +
                               disks("xyr: [[" + std::string(xyr) + ", 0 m, " + small + " m]], velocity: [-1 m/s, 0 m/s]"),
                           kns, 20000, 100));
  Outcome o = run(dir, scene, {}, name);
  ASSERT_EQ(o.r.status, RunOutcome::Status::Finished) << o.r.message;
  auto k = o.series("kinetic_energy");
  ASSERT_GT(k.front(), 0);
  EXPECT_NEAR(k.back() / k.front(), 1.0, 1e-3) << name;
  for (double e : k) EXPECT_LE(e, k.front() * (1 + 1e-3)) << name;
}

TEST(Extreme, RadiusRatios1To10And1To20Collide) {
  collide(1e-3, 1e-2, 1e6, "ratio10");
  collide(1e-3, 2e-2, 1e6, "ratio20");
}

TEST(Extreme, VeryStiffContactKn1e12) { collide(1e-3, 1e-3, 1e12, "stiff_pair"); }

TEST(Extreme, HalfRadiusInitialOverlapIsReleasedWithoutExplosion) {
  test::TempDir dir;
  // Two disks overlapping by 50 % of their radius: the springs' ½ kn δ² is
  // released as kinetic energy, never more (+1e-2 for the leapfrog's release).
  std::string scene = dir.write("o.yaml", disk_scene("dt_safety: 0.1", disks("unit: mm, xyr: [[0, 0, 1], [1.5, 0, 1]]"), "1e5 N/m", 5000, 10));
  Outcome o = run(dir, scene, {}, "overlap");
  ASSERT_EQ(o.r.status, RunOutcome::Status::Finished) << o.r.message;
  const double stored = 0.5 * 1e5 * 0.5e-3 * 0.5e-3;
  auto k = o.series("kinetic_energy");
  for (double e : k) EXPECT_LE(e, 1.01 * stored);
  EXPECT_GT(k.back(), 0.9 * stored);  // released, not lost
}

TEST(Extreme, ASingleParticleKeepsItsEnergyExactly) {
  test::TempDir dir;
  std::string scene = dir.write("one.yaml", disk_scene("dt_safety: 0.5",
                                                 disks("unit: mm, xyr: [[0, 0, 1]], velocity: [3 m/s, -4 m/s], omega: 2 rad/s"),
                                                 "1e5 N/m", 2000, 100));
  Outcome o = run(dir, scene, {}, "one");
  ASSERT_EQ(o.r.status, RunOutcome::Status::Finished) << o.r.message;
  auto k = o.series("kinetic_energy");
  for (double e : k) EXPECT_EQ(e, k.front());
}

TEST(Extreme, AnEmptySceneIsRefusedAtLoadNamingTheKey) {
  test::TempDir dir;
  std::string scene = dir.write("empty.yaml", disk_scene("dt: 1 ms", " []", "1e5 N/m", 10, 10));
  try {
    run(dir, scene, {}, "empty");
    FAIL() << "an empty scene was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no particles"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("empty.yaml"), std::string::npos) << e.what();
  }
}

TEST(Extreme, ParticlesEscapingToAMillionDiametersStepInBoundedTime) {
  test::TempDir dir;
  // Two disks flying apart at 36 m/s each: after 10000 steps of 3 ms they are
  // 1e6 diameters apart. The collider must stay O(N) (this used to take
  // minutes); the energy stays exactly what it was. dt is 2.9 x the
  // critical estimate (its floor of four contacts), as in the report that
  // found the slow-down; the disks never touch, so nothing is unstable.
  std::string scene = dir.write("escape.yaml", disk_scene("dt: 3 ms, allow_supercritical_dt: true",
                                                    disks("unit: mm, xyr: [[0, 0, 1]], velocity: [-36 m/s, 0 m/s]") +
                                                        disks("unit: mm, xyr: [[3, 0, 1]], velocity: [36 m/s, 0 m/s]"),
                                                    "1e3 N/m", 10000, 1000));
  Outcome o = run(dir, scene, {}, "escape");
  ASSERT_EQ(o.r.status, RunOutcome::Status::Finished) << o.r.message;
  EXPECT_LT(o.r.wall_seconds, 20.0) << "the collider is not O(N) for spread-out particles";
  auto k = o.series("kinetic_energy");
  for (double e : k) EXPECT_EQ(e, k.front());
}

TEST(Extreme, TimestepAtPoint9And1Point1TimesCritical) {
  test::TempDir dir;
  auto row = [](const char* dt) {
    return disk_scene(std::string("dt: ") + dt,
                      disks("unit: mm, xyr: [[1.99, 0, 1], [3.98, 0, 1], [5.97, 0, 1]]") +
                          disks("group: ends, unit: mm, blocked_dofs: xyZ, xyr: [[0, 0, 1], [7.96, 0, 1]]"),
                      "1040 N/m", 3000, 10);
  };
  // dt_crit = 1.0003 ms for these disks and kn (sqrt(m / (4 kn (1 + ks/kn)))).
  Outcome ok = run(dir, dir.write("a.yaml", row("0.9 ms")), {}, "a");
  ASSERT_EQ(ok.r.status, RunOutcome::Status::Finished) << ok.r.message;
  const double stored = 4 * 0.5 * 1040 * 1e-5 * 1e-5;
  for (double e : ok.series("kinetic_energy")) EXPECT_LE(e, stored);
  try {
    run(dir, dir.write("b.yaml", row("1.1 ms")), {}, "b");
    FAIL() << "dt = 1.1 dt_crit was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("above the critical timestep"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("b.yaml:2"), std::string::npos) << e.what();
  }
}

}  // namespace
