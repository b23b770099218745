// The stability guard (core/include/gouge/stability_guard.hpp): a run that
// goes unstable stops with a named cause within guard_every steps, keeps its
// output and writes its failed state apart from the last good checkpoint;
// a stable run is never stopped.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "gouge/h5.hpp"
#include "gouge/run_loop.hpp"
#include "gouge/simulation.hpp"
#include "test_util.hpp"

namespace {
using namespace gouge;

// Five free disks compressed (overlap 0.01 mm) between two fixed ones: the
// row is balanced, so an unstable integrator blows up from round-off.
// dt/dt_crit = 3.0 with kn = 1040 N/m; `kn` and `dt` are overridden below.
const char* kRow = R"(plugins: [collider, cundall_strack, integrator, basic_measurements]
time:
  dt: 3 ms
  allow_supercritical_dt: true
particles:
  - type: inline
    density: 2650 kg/m^3
    unit: mm
    xyr: [[1.99, 0, 1], [3.98, 0, 1], [5.97, 0, 1], [7.96, 0, 1], [9.95, 0, 1]]
  - type: inline
    group: ends
    density: 2650 kg/m^3
    unit: mm
    blocked_dofs: xyZ
    xyr: [[0, 0, 1], [11.94, 0, 1]]
engines:
  - type: verlet_collider
  - type: force_resetter
  - type: cundall_strack
    kn: 1040 N/m
    friction: 0.3
  - type: newton
run: {steps: 4000}
output:
  every: 10
  measure: [{type: kinetic_energy}]
)";

struct Result {
  RunOutcome outcome;
  std::vector<double> step, kinetic;
  double dt_over_crit = 0;
};

Result run(const std::string& scene, const std::string& out, std::vector<std::string> sets) {
  PluginManager pm;
  LoadOptions lo;
  lo.output = out;
  lo.overrides = std::move(sets);
  Simulation sim(scene, lo, pm);
  Result r;
  for (const auto& d : sim.derived().items)
    if (d.name == "dt/dt_crit") r.dt_over_crit = d.value;
  r.outcome = run_simulation(sim, RunLoopOptions{});
  h5::Id f = h5::open_file(out, false);
  h5::Id g = h5::open_group(f, "series");
  r.step = h5::read_array<double>(g, "step");
  r.kinetic = h5::read_array<double>(g, "kinetic_energy");
  return r;
}

// The springs' energy at the start: 6 contacts, ½ kn δ² each.
constexpr double kStored = 6 * 0.5 * 1040 * 1e-5 * 1e-5;

TEST(StabilityGuard, StopsASupercriticalRowWithin100StepsOfTheBlowUpAndNamesTheCause) {
  test::TempDir dir;
  std::string scene = dir.write("row.yaml", kRow);
  // Unguarded, the row blows up: the kinetic energy reaches 1e5 x the energy
  // the springs held. The blow-up starts where it first exceeds that energy.
  Result free = run(scene, dir.file("free.h5"), {"run.energy_guard=0", "run.max_overlap=0"});
  ASSERT_NEAR(free.dt_over_crit, 3.0, 0.01);
  ASSERT_EQ(free.outcome.status, RunOutcome::Status::Finished) << free.outcome.message;
  double kmax = 0, onset = -1;
  for (std::size_t i = 0; i < free.step.size(); ++i) {
    kmax = std::max(kmax, free.kinetic[i]);
    if (onset < 0 && free.kinetic[i] > kStored) onset = free.step[i];
  }
  ASSERT_GT(kmax, 1e4 * kStored);
  ASSERT_GT(onset, 0);

  Result g = run(scene, dir.file("guarded.h5"), {});
  ASSERT_EQ(g.outcome.status, RunOutcome::Status::Failed);
  const std::string& m = g.outcome.message;
  EXPECT_NE(m.find("energy runaway"), std::string::npos) << m;
  EXPECT_NE(m.find("dt/dt_crit = 2.99"), std::string::npos) << m;
  EXPECT_NE(m.find("the timestep is too large"), std::string::npos) << m;
  const double stopped = g.step.back();
  EXPECT_LE(stopped, onset + 100) << m;
  // The output keeps every sample up to the stop, and the failed state is
  // written apart from the (not yet written) good checkpoint.
  EXPECT_EQ(g.step.size(), static_cast<std::size_t>(stopped / 10) + 1);
  EXPECT_EQ(g.outcome.failed_checkpoint, dir.file("guarded.failed.ckpt.h5"));
  EXPECT_TRUE(std::filesystem::exists(g.outcome.failed_checkpoint));
  h5::Id f = h5::open_file(dir.file("guarded.h5"), false);
  EXPECT_EQ(h5::read_attr_string(f, "status").rfind("failed: stability guard: energy runaway", 0), 0u);
}

TEST(StabilityGuard, LeavesTheSameRowAloneBelowTheCriticalTimestep) {
  test::TempDir dir;
  std::string scene = dir.write("row.yaml", kRow);
  // dt 0.9 dt_crit: bounded, never stopped; the energy stays the springs'.
  Result r = run(scene, dir.file("o.h5"), {"time.dt=0.9 ms", "run.guard_every=1"});
  ASSERT_NEAR(r.dt_over_crit, 0.9, 0.01);
  ASSERT_EQ(r.outcome.status, RunOutcome::Status::Finished) << r.outcome.message;
  for (double k : r.kinetic) EXPECT_LE(k, 1.01 * kStored);
}

TEST(StabilityGuard, StopsAnOverlapBeyondTheLimitNamingBothParticles) {
  test::TempDir dir;
  // Two disks driven into each other at 10 m/s against soft springs: the
  // overlap passes 60 % of the radius (the energy is conserved, so only the
  // overlap check can see it).
  std::string scene = dir.write("crash.yaml", R"(plugins: [collider, cundall_strack, integrator, basic_measurements]
time: {dt: 1 us}
particles:
  - {type: inline, density: 2650 kg/m^3, unit: mm, xyr: [[0, 0, 1]], velocity: [10 m/s, 0 m/s]}
  - {type: inline, density: 2650 kg/m^3, unit: mm, xyr: [[2.5, 0, 1]], velocity: [-10 m/s, 0 m/s]}
engines:
  - type: verlet_collider
  - type: force_resetter
  - type: cundall_strack
    kn: 1000 N/m
    friction: 0.3
  - type: newton
run: {steps: 1000}
output:
  every: 10
  measure: [{type: kinetic_energy}]
)");
  Result r = run(scene, dir.file("o.h5"), {"run.guard_every=1"});
  ASSERT_EQ(r.outcome.status, RunOutcome::Status::Failed);
  const std::string& m = r.outcome.message;
  EXPECT_NE(m.find("particle 0 overlaps particle 1 by 6"), std::string::npos) << m;
  EXPECT_NE(m.find("of the smaller radius"), std::string::npos) << m;
  // With the check off the same run finishes (the disks pass through).
  Result off = run(scene, dir.file("off.h5"), {"run.max_overlap=0"});
  EXPECT_EQ(off.outcome.status, RunOutcome::Status::Finished) << off.outcome.message;
}

}  // namespace
