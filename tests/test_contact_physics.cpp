// Contact physics against analytic results: two-disk collisions, the Coulomb
// limit, a disk on an incline, rolling against blocked rotation, energy
// conservation, periodic crossing, and the critical-timestep check.
#include <gtest/gtest.h>

#include <cmath>

#include "gouge/contact/stiffness_view.hpp"
#include "gouge/error.hpp"
#include "gouge/random.hpp"
#include "physics_util.hpp"

namespace {
using namespace gouge;
using test::Sim;
using test::num;


// Two equal disks (r = 1 mm, ρ = 1000 kg/m³, disk mass model, t = 1 m)
// approaching head on at ±v.
std::string collision_scene(double dt, const std::string& law_extra = "") {
  return std::string(test::kPhysicsPlugins) + "time: {dt: " + num(dt) + " s}\n" + R"(
particles:
  - {type: inline, density: 1000 kg/m^3, unit: mm, xyr: [[0, 0, 1]], velocity: [0.1 m/s, 0 m/s]}
  - {type: inline, density: 1000 kg/m^3, unit: mm, xyr: [[2.01, 0, 1]], velocity: [-0.1 m/s, 0 m/s]}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e5 N/m
    friction: 0.3
)" + law_extra + R"(
  - type: newton
run: {steps: 1}
)";
}

TEST(ContactPhysics, HeadOnCollisionDurationAndElasticRestitution) {
  const double m = 1000 * M_PI * 1e-6, mstar = m / 2, kn = 1e5;
  const double tc = M_PI * std::sqrt(mstar / kn);
  const double dt = tc / 2000;
  Sim s(collision_scene(dt));
  std::int64_t in_contact = 0;
  for (int k = 0; k < 6000; ++k) {
    s.step();
    if (!s.cflag("real").empty() && s.cflag("real")[0] == 1) ++in_contact;
  }
  EXPECT_NEAR(in_contact * dt, tc, 0.005 * tc);
  // No damping: the disks separate with the speeds they came with.
  EXPECT_NEAR(s.vx(0), -0.1, 1e-3 * 0.1);
  EXPECT_NEAR(s.vx(1), 0.1, 1e-3 * 0.1);
  // Momentum is conserved to round-off.
  EXPECT_NEAR(s.mass(0) * s.vx(0) + s.mass(1) * s.vx(1), 0.0, 1e-15);
}

TEST(ContactPhysics, ViscousDampingReproducesTheRestitutionCoefficient) {
  for (double e : {0.9, 0.5, 0.2}) {
    const double m = 1000 * M_PI * 1e-6, kn = 1e5;
    const double dt = M_PI * std::sqrt(m / 2 / kn) / 2000;
    Sim s(collision_scene(dt, "    restitution: " + num(e) + "\n"));
    s.step(8000);
    const double e_measured = (s.vx(1) - s.vx(0)) / 0.2;
    EXPECT_NEAR(e_measured, e, 0.01 * e) << "e = " << e;
  }
}

// A disk pressed on a flat wall by a normal force N and pulled tangentially by
// T: it sticks (shear force = T) while T < µN and slides with |Fs| = µN above.
TEST(ContactPhysics, TangentialLoadingSticksBelowAndSlidesAtTheCoulombLimit) {
  for (double ratio : {0.5, 0.9, 1.1, 2.0}) {
    const double mu = 0.4, N = 10.0, T = ratio * mu * N;
    Sim s(std::string(test::kPhysicsPlugins) + R"(
domain:
  flat_walls: [{name: floor, point: [0 m, 0 m], normal: [0, 1]}]
time: {dt: 2 us}
particles:
  - {type: inline, density: 1000 kg/m^3, unit: mm, xyr: [[0, 0.999, 1]], blocked_dofs: Z}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e5 N/m
    friction: 0.4
  - type: body_force
    force: [)" + num(T) + " N, " + num(-N) + R"( N]
  - type: newton
    damping: 0.3
run: {steps: 1}
)");
    s.step(20000);
    const double fs = std::hypot(s.creal("fs_x")[0], s.creal("fs_y")[0]);
    const double fn = s.creal("fn")[0];
    EXPECT_NEAR(fn, N, 1e-6 * N) << "ratio " << ratio;
    if (ratio < 1) {
      EXPECT_NEAR(fs, T, 1e-6 * T) << "ratio " << ratio;
      EXPECT_EQ(s.cflag("sliding")[0], 0);
      EXPECT_LT(std::fabs(s.vx(0)), 1e-9);
    } else {
      EXPECT_NEAR(fs, mu * N, 1e-9 * N) << "ratio " << ratio;
      EXPECT_EQ(s.cflag("sliding")[0], 1);
      EXPECT_GT(s.vx(0), 0.0);
    }
  }
}

// A disk that cannot rotate, on an incline of angle θ (gravity tilted, flat
// floor): it stays put for tan θ < µ and slides with a = g (sin θ − µ cos θ)
// above.
TEST(ContactPhysics, DiskOnAnInclineSticksBelowTanThetaEqualsMuAndSlidesAbove) {
  const double mu = 0.5, g = 9.81;
  for (double theta_deg : {20.0, 25.0, 30.0, 40.0}) {
    const double th = theta_deg * M_PI / 180;
    Sim s(std::string(test::kPhysicsPlugins) + R"(
domain:
  flat_walls: [{name: slope, point: [0 m, 0 m], normal: [0, 1]}]
time: {dt: 5 us}
particles:
  - {type: inline, density: 2650 kg/m^3, unit: mm, xyr: [[0, 1, 1]], blocked_dofs: Z}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e6 N/m
    friction: 0.5
  - type: body_force
    acceleration: [)" + num(g * std::sin(th)) + " m/s^2, " + num(-g * std::cos(th)) + R"( m/s^2]
  - type: newton
run: {steps: 1}
)");
    s.step(200000);  // 1 s: the normal overlap builds up, transients pass
    const double x1 = s.x(0), v1 = s.vx(0);
    s.step(100000);  // 0.5 s more
    const double a = (s.vx(0) - v1) / 0.5;
    if (std::tan(th) < mu) {
      // Stuck: only the undamped oscillation on the shear spring (~1e-8 m)
      // remains; sliding would move it ~0.1 m in this time.
      EXPECT_LT(std::fabs(s.x(0) - x1), 1e-7) << theta_deg << " deg";
      EXPECT_EQ(s.cflag("sliding")[0], 0) << theta_deg << " deg";
    } else {
      const double expected = g * (std::sin(th) - mu * std::cos(th));
      EXPECT_NEAR(a, expected, 0.01 * expected) << theta_deg << " deg";
    }
  }
}

// A disk thrown along a rough floor without spin: with rotation free it ends
// rolling at v0 / (1 + I/(m r²)) = 2 v0 / 3; with rotation blocked it slides
// to rest at deceleration µ g.
TEST(ContactPhysics, FreeDiskEndsRollingBlockedDiskSlidesToRest) {
  const double v0 = 0.1, mu = 0.3, g = 9.81;
  auto scene = [&](const std::string& dofs) {
    return std::string(test::kPhysicsPlugins) + R"(
domain:
  flat_walls: [{name: floor, point: [0 m, 0 m], normal: [0, 1]}]
time: {dt: 2 us}
particles:
  - {type: inline, density: 2650 kg/m^3, unit: mm, xyr: [[0, 0.9999, 1]], velocity: [)" +
           num(v0) + " m/s, 0 m/s], blocked_dofs: \"" + dofs + R"("}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e6 N/m
    friction: 0.3
  - type: body_force
    acceleration: [0 m/s^2, -9.81 m/s^2]
  - type: newton
run: {steps: 1}
)";
  };
  Sim rolling(scene(""));
  rolling.step(100000);  // 0.2 s: sliding phase lasts v0/(3 µ g) = 0.011 s
  EXPECT_NEAR(rolling.vx(0), 2.0 * v0 / 3.0, 0.005 * v0);
  EXPECT_NEAR(rolling.omega(0) * rolling.radius(0), -rolling.vx(0), 0.005 * v0);  // rolls without slip
  Sim sliding(scene("Z"));
  sliding.step(2500);  // 5 ms
  const double v5 = sliding.vx(0);
  EXPECT_NEAR((v0 - v5) / 5e-3, mu * g, 0.01 * mu * g);
  sliding.step(50000);  // 0.1 s: stopped after v0/(µ g) = 0.034 s
  const double x_stop = sliding.x(0);
  sliding.step(50000);
  EXPECT_LT(std::fabs(sliding.x(0) - x_stop), 1e-7);  // at rest, bar the shear-spring oscillation
  EXPECT_NEAR(x_stop, v0 * v0 / (2 * mu * g), 0.01 * v0 * v0 / (2 * mu * g));  // stopping distance
}

// Without damping or friction the leapfrog conserves energy: a compressed
// hexagonal crystal in a periodic cell, every contact kept closed, shaken by
// random velocities. E = Σ ½ m v(n-½)·v(n+½) + Σ ½ fn²/kn stays constant
// (exactly, for the leapfrog on springs, up to round-off and the small
// geometric nonlinearity). The error is measured against the kinetic energy
// put in, not against E: E is dominated by the static prestress of the
// compressed crystal, so an integrator that damped all motion away would
// look conserving against it. A weak local damping must fail the same bound.
// Velocities are read by particle (uid): the collider re-sorts the rows.
double max_energy_error_over_kinetic(const std::string& damping, std::size_t* contacts0_out,
                                     std::size_t* contacts_out, std::size_t* n_out) {
  // 6 x 6 hexagonal lattice of r = 1 mm disks at 0.995 of the touching spacing.
  const int nx = 6, ny = 6;
  const double r = 1e-3, a = 2 * r * 0.995, h = a * std::sqrt(3.0) / 2;
  std::string rows;
  Random rng(7);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      rows += (rows.empty() ? "" : ", ") + std::string("[") + num((i + 0.5 * (j % 2)) * a) + " m, " + num(j * h) + " m, 1 mm]";
    }
  Sim s(std::string(test::kPhysicsPlugins) + "domain: {period_x: " + num(nx * a) + " m, period_y: " +
            num(ny * h) + " m}\n" + R"(
time: {dt: 2 us}
particles:
  - {type: inline, density: 1000 kg/m^3, xyr: [)" + rows + R"(]}
engines:
  - type: force_resetter
  - type: verlet_collider
    sort_every: 1
  - type: cundall_strack
    kn: 1e5 N/m
    ks_ratio: 0
    friction: 0
  - type: newton
    damping: )" + damping + R"(
run: {steps: 1}
)");
  const std::size_t n = s.scene().size();
  double ke0 = 0;
  for (std::size_t u = 0; u < n; ++u) {
    s.vx(u) = 2e-4 * (rng.uniform() - 0.5);
    s.vy(u) = 2e-4 * (rng.uniform() - 0.5);
    ke0 += 0.5 * s.mass(u) * (s.vx(u) * s.vx(u) + s.vy(u) * s.vy(u));
  }
  std::vector<double> vx_old(n), vy_old(n);
  auto energy = [&] {
    double e = 0;
    for (std::size_t u = 0; u < n; ++u) e += 0.5 * s.mass(u) * (vx_old[u] * s.vx(u) + vy_old[u] * s.vy(u));
    const auto& fn = s.creal("fn");
    const contact::StiffnessView stiff(s.scene(), contact::StiffnessColumns::find(s.scene()));
    const auto& real = s.cflag("real");
    for (std::size_t k = 0; k < fn.size(); ++k)
      if (real[k] == 1) e += 0.5 * fn[k] * fn[k] / stiff.kn(k);
    return e;
  };
  double e0 = 0, emax_dev = 0;
  std::size_t contacts0 = 0;
  for (int k = 0; k < 100000; ++k) {
    for (std::size_t u = 0; u < n; ++u) {
      vx_old[u] = s.vx(u);
      vy_old[u] = s.vy(u);
    }
    s.step();
    const double e = energy();
    if (k == 0) {
      e0 = e;
      for (auto re : s.cflag("real")) contacts0 += re == 1;
    }
    emax_dev = std::max(emax_dev, std::fabs(e - e0) / ke0);
  }
  std::size_t contacts = 0;
  for (auto re : s.cflag("real")) contacts += re == 1;
  *contacts0_out = contacts0;
  *contacts_out = contacts;
  *n_out = n;
  return emax_dev;
}

TEST(ContactPhysics, EnergyIsConservedWithoutDampingOrFriction) {
  std::size_t c0 = 0, c1 = 0, n = 0;
  const double err = max_energy_error_over_kinetic("0", &c0, &c1, &n);
  EXPECT_EQ(c1, c0) << "a contact opened: the test no longer checks a smooth system";
  EXPECT_EQ(c0, 3u * n);  // hexagonal: 6 neighbours each
  EXPECT_LT(err, 1e-6) << "largest |E - E0| over the kinetic energy put in";  // measured 3.3e-8
  // A local damping of 0.001 takes a few per cent of the kinetic energy over
  // the run: the bound catches it.
  const double damped = max_energy_error_over_kinetic("0.001", &c0, &c1, &n);
  EXPECT_GT(damped, 1e-2) << "the test cannot tell a damped integrator from a conserving one";
  std::printf("largest |E - E0| / kinetic energy in: %.2e undamped, %.2e with local damping 0.001\n", err, damped);
}

// Two disks colliding across the periodic boundary behave as a head-on pair.
TEST(ContactPhysics, CollisionAcrossThePeriodicBoundary) {
  const double m = 1000 * M_PI * 1e-6, kn = 1e5, tc = M_PI * std::sqrt(m / 2 / kn), dt = tc / 2000;
  Sim s(std::string(test::kPhysicsPlugins) + "domain: {period_x: 10 mm}\ntime: {dt: " + num(dt) + " s}\n" +
        R"(
particles:
  - {type: inline, density: 1000 kg/m^3, unit: mm, xyr: [[9.3, 0, 1]], velocity: [0.1 m/s, 0 m/s]}
  - {type: inline, density: 1000 kg/m^3, unit: mm, xyr: [[1.3, 0, 1]], velocity: [-0.1 m/s, 0 m/s]}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e5 N/m
    friction: 0.3
  - type: newton
run: {steps: 1}
)");
  s.step(6000);
  EXPECT_NEAR(s.vx(0), -0.1, 1e-3 * 0.1);
  EXPECT_NEAR(s.vx(1), 0.1, 1e-3 * 0.1);
  // Positions are never wrapped; the contact used the image across x = 10 mm.
  EXPECT_GT(s.x(0), 0.0093 - 1e-4);
  ASSERT_FALSE(s.cint("shift_x").empty());
  EXPECT_EQ(s.cint("shift_x")[0], 1);
}

// A flat wall moving at a constant velocity squeezes a disk against a fixed
// floor: the work it publishes equals the elastic energy stored (plus the
// disk's kinetic energy), and the fixed floor does none. (Undamped: the
// dashpot's dissipation, taken with the start-of-step velocity, closes such
// a balance only to ~1 %.)
TEST(ContactPhysics, MovingFlatWallWorkEqualsStoredEnergy) {
  Sim s(std::string(test::kPhysicsPlugins) + R"(
domain:
  flat_walls: [{name: piston, point: [0 m, 2 mm], normal: [0, -1], velocity: [0 m/s, -0.01 m/s]},
               {name: floor, point: [0 m, 0 m], normal: [0, 1]}]
time: {dt: 1 us}
particles:
  - {type: inline, density: 1000 kg/m^3, unit: mm, xyr: [[0, 0.9, 0.9]]}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e5 N/m
    friction: 0.3
  - type: newton
run: {steps: 1}
)");
  s.step(40000);  // the piston has pushed 0.2 mm into the disk
  const auto& q = s.scene().quantities;
  const double work = q[s.scene().find_quantity("piston.work")].value;
  const double floor_work = q[s.scene().find_quantity("floor.work")].value;
  double elastic = 0;
  const auto& fn = s.creal("fn");
  const contact::StiffnessView stiff(s.scene(), contact::StiffnessColumns::find(s.scene()));
  for (std::size_t k = 0; k < fn.size(); ++k)
    if (s.cflag("real")[k] == 1) elastic += 0.5 * fn[k] * fn[k] / stiff.kn(k);
  const double ke = 0.5 * s.mass(0) * (s.vx(0) * s.vx(0) + s.vy(0) * s.vy(0));
  const double viscous = q[s.scene().find_quantity("cundall_strack.viscous_dissipation")].value;
  EXPECT_GT(elastic, 1e-4);
  EXPECT_EQ(floor_work, 0.0);
  EXPECT_NEAR(work, elastic + ke + viscous, 2e-3 * work);
  // The disk (undamped, oscillating slightly) pushes both walls apart about equally.
  EXPECT_NEAR(q[s.scene().find_quantity("piston.force_y")].value, -q[s.scene().find_quantity("floor.force_y")].value,
              0.02 * std::fabs(q[s.scene().find_quantity("floor.force_y")].value));
}

TEST(ContactPhysics, TimestepAboveCriticalIsRefusedUnlessAllowed) {
  const std::string scene = collision_scene(1e-3);  // dt_crit ~ sqrt(m/K) ~ 1e-4 s
  try {
    Sim s(scene);
    FAIL() << "a supercritical dt was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "dt");
    EXPECT_NE(std::string(e.what()).find("above the critical timestep"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(Sim(scene, {"time.allow_supercritical_dt=true"}));
  // Without dt, the scene gets dt_safety x dt_crit.
  Sim auto_dt(scene, {"time.dt=null", "time.dt_safety=0.25"});
  EXPECT_NEAR(auto_dt.scene().dt / auto_dt.sim->critical_timestep(), 0.25, 1e-12);
}

}  // namespace
