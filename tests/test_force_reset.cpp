// The deferred force reset (Scene::force_reset_pending, engine.hpp's
// settle_force_reset): force_resetter only marks the reset; a contact law
// that starts the sums (Engine::starts_force_sums: cundall_strack,
// rate_state_contacts) puts them in place of the zeros, any other engine
// that touches the forces finds them zeroed first, and so does whatever
// reads them after the step.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "physics_util.hpp"

namespace {
using namespace gouge;
using test::Sim;

// Two disks 10 mm apart (no pair in the list), and the engines given.
std::string apart(const std::string& engines) {
  return std::string(test::kPhysicsPlugins) + R"(time: {dt: 1e-6 s}
particles:
  - {type: inline, density: 1000 kg/m^3, unit: mm, xyr: [[0, 0, 1], [10, 0, 1]]}
engines:
)" + engines + "run: {steps: 10}\n";
}

TEST(ForceReset, AnEngineThatAddsFindsTheForcesZeroed) {
  // body_force does not start the sums: the core zeroes the forces before
  // it, so each step's force is the body force alone, not the steps' total.
  Sim s(apart("  - type: force_resetter\n  - type: body_force\n    acceleration: [0 m/s^2, -9.81 m/s^2]\n"
              "  - type: newton\n"));
  const auto& e = s.sim->engines;
  ASSERT_EQ(e.size(), 3u);
  EXPECT_FALSE(e[0].touches_force);  // a reset only
  EXPECT_TRUE(e[1].touches_force);
  EXPECT_FALSE(e[1].starts_force_sums);
  for (int k = 0; k < 3; ++k) {
    s.step();
    EXPECT_FALSE(s.scene().force_reset_pending) << "between steps";
    for (std::size_t u = 0; u < 2; ++u) {
      EXPECT_EQ(s.scene().particles.col(s.scene().p.fy)[s.row(u)], s.mass(u) * -9.81) << "step " << k;
      EXPECT_EQ(s.scene().particles.col(s.scene().p.fx)[s.row(u)], 0.0);
    }
  }
}

TEST(ForceReset, ALawWithoutContactsLeavesItToTheEndOfTheStep) {
  // cundall_strack starts the sums, but with no pair in the list it has none
  // to put, and no engine after it touches the forces: the step's end zeroes
  // them.
  Sim s(apart("  - type: force_resetter\n  - type: verlet_collider\n  - type: cundall_strack\n"
              "    kn: 1e5 N/m\n    friction: 0.3\n"));
  ASSERT_TRUE(s.sim->engines[2].starts_force_sums);
  for (int k = 0; k < 2; ++k) {
    for (auto id : {s.scene().p.fx, s.scene().p.fy, s.scene().p.torque})
      for (double& f : s.scene().particles.col(id)) f = 1.5;  // last step's, say
    s.step();
    EXPECT_EQ(s.scene().contacts.size(), 0u);
    EXPECT_FALSE(s.scene().force_reset_pending);
    for (auto id : {s.scene().p.fx, s.scene().p.fy, s.scene().p.torque})
      for (double f : s.scene().particles.col(id)) EXPECT_EQ(f, 0.0) << "step " << k;
  }
}

// The contact laws whose reductions put their sums (Engine::starts_force_sums).
const std::string kCundallStrack = "  - type: cundall_strack\n    kn: 8e10 N/m\n    friction: 0.3\n";
const std::string kRateState =
    "  - type: rate_state_contacts\n    kn: 8e10 N/m\n    mu0: 0.3\n    a: 0.01\n    b: 0.015\n"
    "    v0: 0.1 um/s\n    dc: 1 nm\n";

// The sheared 2000-disk layer with `law`, its engines with `between` after
// the collider.
std::string layer(const std::string& law, const std::string& between) {
  return "include: " GOUGE_TEST_SOURCE_DIR "/scenes/base/layer_2000.yaml\n"
         "plugins: [integrator, collider, cundall_strack, rate_state, walls, packing, layer_measurements, "
         "basic_measurements, csv_writer, body_force]\n"
         "engines:\n"
         "  - type: force_resetter\n"
         "  - type: verlet_collider\n" +
         between + law +
         "  - type: wall_controller\n"
         "    label: wall\n"
         "    normal_stress: 40 MPa\n"
         "    max_normal_velocity: 1 um/s\n"
         "    thickness: 1 m\n"
         "    program:\n"
         "      - {velocity: 1 mm/s, strain: 1.0}\n"
         "  - type: newton\n"
         "    damping: 0.02\n"
         "    rolling: 1\n";
}

bool same_bits(const Column<double>& a, const Column<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(ForceReset, TheLawsPutSumsHaveTheBitsOfSumsAddedToZeros) {
  // Right after the reset the law puts its sums in place; with a body force
  // of zero between them the core zeroes the forces first and the law adds
  // to them. The same bits, step after step (sheared fast: contacts form,
  // open and slide).
  for (const std::string* law : {&kCundallStrack, &kRateState}) {
    Sim put(layer(*law, "")), added(layer(*law, "  - type: body_force\n"));
    const std::string name = put.sim->engines[2].type;
    ASSERT_FALSE(put.sim->engines[1].touches_force);  // the collider
    ASSERT_TRUE(put.sim->engines[2].starts_force_sums) << name;
    ASSERT_TRUE(added.sim->engines[2].touches_force);  // the body force
    for (int k = 0; k < 300; ++k) {
      put.step();
      added.step();
    }
    ASSERT_GT(put.scene().contacts.size(), 1000u);
    const Scene &a = put.scene(), &b = added.scene();
    for (auto id : {a.p.x, a.p.y, a.p.vx, a.p.vy, a.p.omega, a.p.fx, a.p.fy, a.p.torque})
      EXPECT_TRUE(same_bits(a.particles.col(id), b.particles.col(id))) << name << ": " << a.particles.spec(id.index).name;
  }
}

}  // namespace
