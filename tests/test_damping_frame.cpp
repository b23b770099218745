// newton's damping_frame and rolling restriction. damping_frame: Cundall local damping opposes a particle's
// velocity (YADE) or, with shear_flow, its velocity relative to the mean
// shear flow between two wall groups. A particle moving with the flow and
// pushed against it is damped the opposite way in the two frames, by exactly
// a (1 ± λ) in the first step.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "gouge/h5.hpp"
#include "gouge/run_loop.hpp"
#include "gouge/simulation.hpp"
#include "test_util.hpp"

namespace {
using namespace gouge;

// Runs the scene with the --set overrides to its end; its output, open.
h5::Id run_to_end(test::TempDir& dir, const std::string& scene, const std::vector<std::string>& sets) {
  PluginManager pm;
  LoadOptions lo;
  lo.output = dir.file("o.h5");
  lo.overrides = sets;
  Simulation sim(scene, lo, pm);
  RunOutcome r = run_simulation(sim, {});
  EXPECT_EQ(r.status, RunOutcome::Status::Finished) << r.message;
  return h5::open_file(dir.file("o.h5"), false);
}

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
  h5::Id f = run_to_end(dir, scene, {"engines.newton.damping_frame=" + frame});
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

// newton's rolling restriction (Morgan's % rolling, Figure 1), step by step
// against its definition, with the torque the contact law really gave. A
// disk free to rotate only (x, y blocked) touches a kinematic disk sliding
// over it, whose shear force spins it up; per step, with a = T/J:
//   damping: ω' = ω + Δt a (1 - λ sgn(a (ω + Δt a / 2))), λ = 1 - rolling;
//   scaling: ω' = rolling (ω + Δt a), without rotational damping;
//   rolling 0: ω' = 0;
// and a disk outside rolling_group rotates freely, ω' = ω + Δt a.
namespace {
struct Spin {
  std::vector<double> omega, torque;
  double inertia = 0;
};

Spin spin_up(const std::vector<std::string>& sets) {
  test::TempDir dir;
  std::string scene = dir.write("s.yaml", R"(plugins: [integrator, collider, cundall_strack]
time: {dt: 1 us}
particles:
  - {type: inline, group: gouge, density: 1000 kg/m^3, unit: mm, xyr: [[0, 0, 1]], blocked_dofs: xy}
  - {type: inline, group: top_wall, density: 1000 kg/m^3, unit: mm, xyr: [[0, 1.99, 1]], velocity: [0.1 m/s, 0 m/s], blocked_dofs: xyZ}
engines:
  - type: force_resetter
  - type: verlet_collider
  - {type: cundall_strack, kn: 1e5 N/m, friction: 0.5}
  - {type: newton, rolling_group: gouge}
run: {steps: 40}
output: {every: 1, snapshot_every: 1, snapshot_contacts: false}
)");
  Spin s;
  h5::Id f = run_to_end(dir, scene, sets);
  for (int k = 0; k <= 40; ++k) {
    h5::Id g = h5::open_group(h5::open_group(h5::open_group(f, "snapshots"), std::to_string(k)), "particles");
    s.omega.push_back(h5::read_array<double>(g, "omega")[0]);
    s.torque.push_back(h5::read_array<double>(g, "torque")[0]);
    s.inertia = h5::read_array<double>(g, "inertia")[0];
  }
  return s;
}

double sgn(double x) { return (x > 0) - (x < 0); }
}  // namespace

TEST(Rolling, EachMethodUpdatesTheSpinByItsDefinition) {
  const double dt = 1e-6;
  const Spin d = spin_up({"engines.newton.rolling=0.4"});  // rolling_method damping
  const Spin c = spin_up({"engines.newton.rolling=0.4", "engines.newton.rolling_method=scaling"});
  const Spin z = spin_up({"engines.newton.rolling=0"});
  const Spin o = spin_up({"engines.newton.rolling=0.4", "engines.newton.rolling_group=top_wall"});
  ASSERT_NE(d.torque[40], 0.0);  // the contact does spin it up
  for (int k = 1; k <= 40; ++k) {
    const double ad = d.torque[k] / d.inertia;
    const double lambda = 1.0 - 0.4;
    EXPECT_NEAR(d.omega[k], d.omega[k - 1] + dt * ad * (1 - lambda * sgn(ad * (d.omega[k - 1] + 0.5 * dt * ad))),
                1e-12 * std::fabs(d.omega[40])) << "damping, step " << k;
    const double ac = c.torque[k] / c.inertia;
    EXPECT_NEAR(c.omega[k], 0.4 * (c.omega[k - 1] + dt * ac), 1e-12 * std::fabs(c.omega[40])) << "scaling, step " << k;
    EXPECT_EQ(z.omega[k], 0.0) << "rolling 0, step " << k;
    const double ao = o.torque[k] / o.inertia;
    EXPECT_NEAR(o.omega[k], o.omega[k - 1] + dt * ao, 1e-12 * std::fabs(o.omega[40])) << "outside the group, step " << k;
  }
  // The three restrictions give three different spins.
  EXPECT_GT(std::fabs(o.omega[40]), std::fabs(d.omega[40]));
  EXPECT_GT(std::fabs(d.omega[40]), 0.0);
  EXPECT_GT(std::fabs(c.omega[40]), 0.0);
}
