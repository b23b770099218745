// newton's damping_frame: Cundall local damping opposes a particle's
// velocity (YADE) or, with shear_flow, its velocity relative to the mean
// shear flow between two wall groups. A particle moving with the flow and
// pushed against it is damped the opposite way in the two frames, by exactly
// a (1 ± λ) in the first step.
#include <gtest/gtest.h>

#include "gouge/h5.hpp"
#include "gouge/run_loop.hpp"
#include "gouge/simulation.hpp"
#include "test_util.hpp"

namespace {
using namespace gouge;

// Walls are single blocked disks: the base at y = 0 at rest, the moving wall
// at y = 10 mm at 1 m/s. The free disk at y = 5 mm moves with the flow,
// 0.5 m/s, and a force pulls it back (a = -F/m). No contacts.
double first_step_velocity(const std::string& frame) {
  test::TempDir dir;
  std::string scene = dir.write("s.yaml", R"(plugins: [integrator, body_force, basic_measurements]
time: {dt: 1 ms}
particles:
  - {type: inline, group: bottom_wall, density: 1000 kg/m^3, unit: mm, xyr: [[0, 0, 1]], blocked_dofs: xyZ}
  - {type: inline, group: top_wall, density: 1000 kg/m^3, unit: mm, xyr: [[0, 10, 1]], velocity: [1 m/s, 0 m/s], blocked_dofs: xyZ}
  - {type: inline, group: gouge, density: 1000 kg/m^3, unit: mm, xyr: [[0, 5, 1]], velocity: [0.5 m/s, 0 m/s]}
engines:
  - type: force_resetter
  - {type: body_force, group: gouge, acceleration: [-2 m/s^2, 0 m/s^2]}
  - {type: newton, damping: 0.3}
run: {steps: 1}
output: {every: 1, measure: [{type: probe, particle: 2}]}
)");
  PluginManager pm;
  LoadOptions lo;
  lo.output = dir.file("o.h5");
  lo.overrides = {"engines.newton.damping_frame=" + frame};
  Simulation sim(scene, lo, pm);
  RunOutcome r = run_simulation(sim, {});
  EXPECT_EQ(r.status, RunOutcome::Status::Finished) << r.message;
  h5::Id f = h5::open_file(dir.file("o.h5"), false);
  return h5::read_array<double>(h5::open_group(f, "series"), "p2_vx").back();
}

TEST(DampingFrame, AbsoluteAmplifiesADeceleratingForceAndShearFlowDampsIt) {
  const double dt = 1e-3, a = -2.0, lambda = 0.3;
  // Absolute: a (v + dt a / 2) < 0, so a (1 + λ).
  EXPECT_DOUBLE_EQ(first_step_velocity("absolute"), 0.5 + dt * a * (1 + lambda));
  // Shear flow: v - v_flow = 0, a (0 + dt a / 2) > 0, so a (1 - λ).
  EXPECT_DOUBLE_EQ(first_step_velocity("shear_flow"), 0.5 + dt * a * (1 - lambda));
}

}  // namespace
