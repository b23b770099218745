// Contact memory: log-time healing µ = µ0 + b ln(t/t0) on a single held
// contact, its reset by sliding, the healing-clock factor, static/dynamic
// friction switching, and no extra contact columns without these plugins.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "physics_util.hpp"

namespace {
using namespace gouge;
using test::Sim;
using test::num;


// A disk of r = 1 mm resting on a flat floor under a normal force N = 10 N,
// placed at its equilibrium overlap N/kn so nothing moves. Its x velocity is
// imposed (x blocked): 0 holds the contact still, v > 0 drags it.
std::string held_contact(const std::string& friction_engine) {
  const double kn = 1e5, N = 10.0, r = 1e-3;
  return std::string("plugins: [integrator, collider, cundall_strack, body_force, contact_memory]\n") + R"(
domain:
  flat_walls: [{name: floor, point: [0 m, 0 m], normal: [0, 1]}]
time: {dt: 0.01 ms}
particles:
  - {type: inline, density: 1000 kg/m^3, xyr: [[0 m, )" + num(r - N / kn) + R"( m, 1 mm]], blocked_dofs: xZ}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    kn: 1e5 N/m
    friction: 0.3
)" + friction_engine + R"(
  - type: body_force
    force: [0 N, -10 N]
  - type: newton
run: {steps: 1}
)";
}

const char* kHealing = R"(
  - type: contact_healing
    mu0: 0.3
    b: 0.01
    t0: 0.1 ms
)";

TEST(ContactMemory, HeldContactHealsAsLogOfItsAge) {
  Sim s(held_contact(kHealing));
  const double dt = s.scene().dt, t0 = 1e-4, mu0 = 0.3, b = 0.01;
  // age <= t0: µ = µ0 exactly.
  s.step(5);
  EXPECT_EQ(s.creal("mu")[0], mu0);
  for (int n : {100, 1000, 100000}) {
    s.step(n - static_cast<int>(std::lround(s.creal("age")[0] / dt)));
    const double age = s.creal("age")[0];
    // The age is a sum of n timesteps: round-off n ε.
    EXPECT_NEAR(age, n * dt, 4 * n * 1.2e-16 * n * dt) << n;
    const double expected = mu0 + b * std::log(n * dt / t0);
    EXPECT_NEAR(s.creal("mu")[0], expected, 1e-12 * expected) << "after " << n << " steps";
  }
  EXPECT_EQ(s.cflag("sliding")[0], 0);
}

TEST(ContactMemory, SlidingResetsTheAgeAndHealingStartsAgain) {
  Sim s(held_contact(kHealing));
  s.step(2000);
  const double healed = s.creal("mu")[0];
  EXPECT_GT(healed, 0.3 + 0.01 * std::log(10.0));
  // Drag the disk: the shear spring reaches µN and the contact slides.
  s.vx(0) = 1e-3;
  int slid_at = -1;
  double mu_used = 0;  // the µ the law used in the step that slipped
  for (int k = 0; k < 10000 && slid_at < 0; ++k) {
    mu_used = s.creal("mu")[0];
    s.step();
    if (s.creal("slip")[0] > 0) slid_at = k;
  }
  ASSERT_GE(slid_at, 0) << "the dragged contact never slid";
  EXPECT_EQ(s.creal("age")[0], 0.0);
  EXPECT_EQ(s.creal("mu")[0], 0.3);
  // It slid when the shear force reached the strength µ(age) N it had healed
  // to (it kept healing while loaded and sticking) ...
  EXPECT_GT(mu_used, healed);
  EXPECT_NEAR(std::fabs(s.creal("fs_x")[0]), mu_used * 10.0, 1e-9);
  // ... and, the age reset, goes on sliding at µ0 N.
  s.step();
  EXPECT_NEAR(std::fabs(s.creal("fs_x")[0]), 0.3 * 10.0, 1e-9);
  // Hold again: healing restarts from zero age.
  s.vx(0) = 0.0;
  s.step(100);
  EXPECT_EQ(s.creal("slip")[0], 0.0);
  EXPECT_NEAR(s.creal("age")[0], 100 * s.scene().dt, 1e-15);
  EXPECT_GT(s.creal("mu")[0], 0.3);
}

TEST(ContactMemory, ClockFactorShiftsFrictionByBTimesLogFactorExactly) {
  Sim one(held_contact(kHealing));
  Sim ten(held_contact(std::string(kHealing) + "    clock_factor: 10\n"));
  one.step(5000);
  ten.step(5000);
  const double shift = ten.creal("mu")[0] - one.creal("mu")[0];
  EXPECT_NEAR(shift, 0.01 * std::log(10.0), 1e-12);
  EXPECT_NEAR(ten.creal("age")[0], 10 * one.creal("age")[0], 1e-12 * ten.creal("age")[0]);
}

TEST(ContactMemory, SmoothFormAndNeverResetVariants) {
  Sim s(held_contact(std::string(kHealing) + "    form: log1p\n    reset: never\n"));
  s.step(1);
  const double dt = s.scene().dt;
  EXPECT_NEAR(s.creal("mu")[0], 0.3 + 0.01 * std::log1p(dt / 1e-4), 1e-15);
  s.vx(0) = 1e-3;  // sliding does not reset the age with reset: never
  s.step(6000);
  EXPECT_EQ(s.cflag("sliding")[0], 1);
  EXPECT_NEAR(s.creal("age")[0], 6001 * dt, 1e-12);
}

// Static/dynamic: dragged at constant velocity, the shear force rises to µs N,
// drops to µd N at the onset of slip and stays there while sliding; held
// still, the contact sticks, and dragged again it must climb back to µs N.
TEST(ContactMemory, StaticDynamicSwitchesAtTheOnsetOfSlipAndWhenSticking) {
  Sim s(held_contact(R"(
  - type: static_dynamic_friction
    mu_static: 0.5
    mu_dynamic: 0.3
)"));
  const double N = 10.0, ks = 1e5, v = 1e-3, dt = s.scene().dt;
  s.step(10);
  s.vx(0) = v;
  double peak = 0;
  int onset = -1;
  for (int k = 0; k < 8000; ++k) {
    s.step();
    const double fs = std::fabs(s.creal("fs_x")[0]);
    if (onset < 0 && s.cflag("sliding")[0]) onset = k;
    if (onset < 0) peak = std::max(peak, fs);
  }
  ASSERT_GE(onset, 0);
  // Sticking up to µs N (within one elastic increment), then µd N.
  EXPECT_NEAR(peak, 0.5 * N, ks * v * dt * 1.001);
  EXPECT_GT(peak, 0.5 * N - ks * v * dt * 1.001);
  EXPECT_NEAR(std::fabs(s.creal("fs_x")[0]), 0.3 * N, 1e-9);
  EXPECT_EQ(s.cflag("sliding")[0], 1);
  // Stop: the contact sticks at µd N ...
  s.vx(0) = 0.0;
  s.step(10);
  EXPECT_EQ(s.cflag("sliding")[0], 0);
  EXPECT_NEAR(std::fabs(s.creal("fs_x")[0]), 0.3 * N, 1e-9);
  // ... and dragged again it sticks until the shear force is back at µs N.
  s.vx(0) = v;
  int resumed = -1;
  for (int k = 0; k < 8000 && resumed < 0; ++k) {
    s.step();
    if (s.cflag("sliding")[0]) resumed = k;
  }
  ASSERT_GE(resumed, 0);
  EXPECT_NEAR(resumed * ks * v * dt, 0.2 * N, 2 * ks * v * dt);
}

std::vector<std::string> contact_columns(const Scene& s) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < s.contacts.column_count(); ++i) names.push_back(s.contacts.spec(i).name);
  std::sort(names.begin(), names.end());
  return names;
}

TEST(ContactMemory, ScenesWithoutMemoryCarryNoMemoryColumns) {
  Sim plain(held_contact(""));
  auto cols = contact_columns(plain.scene());
  for (const char* c : {"age", "mu", "mu_slide", "cohesion", "theta", "slip_since_reset"})
    EXPECT_EQ(std::count(cols.begin(), cols.end(), c), 0) << c;
  // (a constant kn: no kn, ks columns, Scene::uniform_stiffness)
  const std::vector<std::string> expected = {"fn",   "fs_x",    "fs_y",    "id1",     "id2", "nx",
                                             "ny",   "real",    "shift_x", "shift_y", "sliding", "slip"};
  EXPECT_EQ(cols, expected);
  Sim healing(held_contact(kHealing));
  auto hcols = contact_columns(healing.scene());
  EXPECT_EQ(std::count(hcols.begin(), hcols.end(), "age"), 1);
  EXPECT_EQ(std::count(hcols.begin(), hcols.end(), "mu"), 1);
  EXPECT_EQ(hcols.size(), expected.size() + 2);
}

TEST(ContactMemory, HealingBeforeTheLawIsRefused) {
  const std::string bad = held_contact("");
  std::string scene = bad;
  scene.replace(scene.find("  - type: cundall_strack"), 0, kHealing + 1);  // healing first
  try {
    Sim s(scene);
    FAIL() << "healing before the law was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("contact.slip"), std::string::npos) << e.what();
  }
}

}  // namespace
