// The batched Cundall-Strack law (plugins/cundall_strack/cundall_strack.cpp,
// the build's SIMD width at a time, branch-free, loaded as a plugin) against its plain
// one-contact reference form (plugins/cundall_strack/reference_law.hpp), bit
// for bit, on every contact row of real sheared layers: disk walls with a
// per-contact µ from the healing updater, flat walls with the YADE stiffness
// and a viscous dashpot, and static/dynamic friction. Each step, the law's
// input table is kept, the engine steps, and the reference recomputes every
// row from the kept input; every state column must have the same bits, and
// so must every particle's force and torque (and each flat wall's), summed
// from the reference's rows. The test also counts the kinds of rows it saw (touching,
// forming, opening, sliding, across the period, at a flat wall), so that a
// layer that never exercised a branch fails instead of passing vacuously.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "physics_util.hpp"
#include "reference_law.hpp"

namespace gouge {
namespace {

using test::Sim;

struct Seen {
  std::size_t touching = 0, formed = 0, opened = 0, slid = 0, periodic = 0, wall = 0, rows = 0;
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// µ, µ_slide and cohesion of row k as the law reads them.
cundall::ReferenceFriction friction_of(const Table& C, std::size_t k, double mu_law) {
  cundall::ReferenceFriction f;
  const auto mu = C.find<double>("mu"), mu_slide = C.find<double>("mu_slide"), coh = C.find<double>("cohesion");
  f.mu = mu.valid() ? C.col(mu)[k] : mu_law;
  if (mu_slide.valid()) f.mu_slide = C.col(mu_slide)[k];
  if (coh.valid()) f.cohesion = C.col(coh)[k];
  return f;
}

// Steps the simulation `steps` times; at each step, after the law, checks
// every row against the reference form.
Seen check_steps(Sim& s, int steps, const contact::Stiffness& K, double mu_law) {
  Scene& sc = s.scene();
  Seen seen;
  std::size_t law_slot = s.sim->engines.size();
  for (std::size_t i = 0; i < s.sim->engines.size(); ++i)
    if (s.sim->engines[i].type == "cundall_strack") law_slot = i;
  EXPECT_LT(law_slot, s.sim->engines.size());
  contact::Columns cols;
  const Table& T = sc.contacts;
  cols.real = T.find<std::int8_t>("real");
  cols.sliding = T.find<std::int8_t>("sliding");
  cols.nx = T.find<double>("nx"), cols.ny = T.find<double>("ny"), cols.fn = T.find<double>("fn");
  cols.fsx = T.find<double>("fs_x"), cols.fsy = T.find<double>("fs_y");
  cols.kn = T.find<double>("kn"), cols.ks = T.find<double>("ks"), cols.slip = T.find<double>("slip");
  // kn and ks are columns only where the law keeps them per contact
  // (young); with a constant kn both forms read the law's constants.
  std::vector<const char*> doubles = {"nx", "ny", "fn", "fs_x", "fs_y", "slip"};
  if (cols.kn.valid()) doubles.insert(doubles.end(), {"kn", "ks"});
  auto particle_forces = [&sc] {
    return std::vector<Column<double>>{sc.particles.col(sc.p.fx), sc.particles.col(sc.p.fy),
                                            sc.particles.col(sc.p.torque)};
  };
  auto wall_forces = [&sc] {
    std::vector<double> f;
    for (const FlatWall& W : sc.flat_walls) f.insert(f.end(), {W.force[0], W.force[1]});
    return f;
  };
  for (int n = 0; n < steps; ++n) {
    for (std::size_t i = 0; i < s.sim->engines.size(); ++i) {
      auto& e = s.sim->engines[i];
      if (e.dead || sc.step % e.every != 0) continue;
      settle_force_reset(sc, e);  // as Simulation::step
      if (i != law_slot) {
        e.engine->step(sc);
        continue;
      }
      const Table before = sc.contacts;
      // The forces the law adds to: zero where the reset is pending, which
      // the law's reduction then carries out by putting its sums in place
      // (Engine::starts_force_sums): the reference below adds to zeros.
      auto forces_before = particle_forces();
      if (sc.force_reset_pending)
        for (auto& col : forces_before) std::fill(col.begin(), col.end(), 0.0);
      e.engine->step(sc);
      const Table after = sc.contacts;
      const auto forces_after = particle_forces();
      const auto walls_after = wall_forces();
      // The reference, from the same input, one row at a time, into force
      // columns (the batched law keeps its forces to itself: the particles'
      // sums below compare them).
      sc.contacts = before;
      auto scratch = [&](const char* name) { return sc.contacts.add<double>({name, ColumnType::Real, "", "", false}); };
      cols.fx = scratch("f_x"), cols.fy = scratch("f_y"), cols.t1 = scratch("torque1"), cols.t2 = scratch("torque2");
      const contact::ParticleView P(sc);
      const contact::ColumnPointers c(sc, cols);
      contact::EnergySums es;
      const std::int8_t* real_before = before.col(before.find<std::int8_t>("real")).data();
      for (std::size_t k = 0; k < sc.contacts.size(); ++k)
        cundall::reference_contact(c, k, P, K, sc.dt, friction_of(before, k, mu_law), es);
      // Compare. A contact that opened is left marked by both forms; the
      // engine has then erased its history (erase_opened), so only that
      // is compared for it.
      const auto& areal = after.col(after.find<std::int8_t>("real"));
      const auto& asl = after.col(after.find<std::int8_t>("sliding"));
      const auto& shx = before.col(sc.c.shift_x);
      const auto& id2 = before.col(sc.c.id2);
      int reported = 0;
      for (std::size_t k = 0; k < sc.contacts.size(); ++k) {
        ++seen.rows;
        if (c.real[k] == contact::kOpened) {
          ++seen.opened;
          EXPECT_EQ(areal[k], 0) << "row " << k << " opened: the engine should have erased it";
          continue;
        }
        if (c.real[k] == 1) {
          ++seen.touching;
          seen.formed += real_before[k] == 0;
          seen.slid += c.slip[k] > 0.0;
          seen.periodic += shx[k] != 0;
          seen.wall += id2[k] < 0;
        }
        bool ok = areal[k] == c.real[k] && asl[k] == c.sliding[k];
        std::string which = ok ? "" : "real/sliding";
        for (const char* name : doubles) {
          const double a = after.col(after.find<double>(name))[k];
          const double r = sc.contacts.col(sc.contacts.find<double>(name))[k];
          if (!same_bits(a, r)) {
            ok = false;
            which += std::string(" ") + name + " (batched " + test::num(a) + ", reference " + test::num(r) + ")";
          }
        }
        if (!ok && reported++ < 5)
          ADD_FAILURE() << "step " << sc.step << " row " << k << " (real before " << real_before[k]
                        << "): the batched law and the reference differ in" << which;
      }
      // The reference's forces and torques summed in the documented order
      // (ForceReduction::apply, which tests/test_reduction.cpp checks against
      // a plain sum) from the same particle forces: the engine's particles and
      // flat walls must have those bits.
      for (int a = 0; a < 3; ++a)
        sc.particles.col(a == 0 ? sc.p.fx : a == 1 ? sc.p.fy : sc.p.torque) = forces_before[static_cast<std::size_t>(a)];
      contact::ForceReduction red;
      red.refresh(sc);
      red.apply(sc, c.fx, c.fy, c.t1, c.t2);
      const auto forces_ref = particle_forces();
      for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t q = 0; q < sc.size(); ++q)
          if (!same_bits(forces_after[a][q], forces_ref[a][q]) && reported++ < 5)
            ADD_FAILURE() << "step " << sc.step << " particle " << q << ": " << (a == 0 ? "fx" : a == 1 ? "fy" : "torque")
                          << " batched " << test::num(forces_after[a][q]) << ", reference "
                          << test::num(forces_ref[a][q]);
      const auto walls_ref = wall_forces();
      for (std::size_t w = 0; w < walls_ref.size(); ++w)
        if (!same_bits(walls_after[w], walls_ref[w]) && reported++ < 5)
          ADD_FAILURE() << "step " << sc.step << " flat wall " << w / 2 << " force " << (w % 2 ? "y" : "x")
                        << ": batched " << test::num(walls_after[w]) << ", reference " << test::num(walls_ref[w]);
      sc.contacts = after;  // the run goes on with the engine's result
    }
    if (sc.force_reset_pending) sc.zero_forces();
    sc.time += sc.dt;
    sc.step += 1;
  }
  std::printf("rows %zu: touching %zu, formed %zu, opened %zu, slid %zu, across the period %zu, at a flat wall %zu\n",
              seen.rows, seen.touching, seen.formed, seen.opened, seen.slid, seen.periodic, seen.wall);
  return seen;
}

// The Morgan layer (2250 disks between rough walls of disks, periodic in
// x) sheared with healing: µ per contact from contact_healing.
TEST(LawReference, DiskWallLayerWithPerContactMuMatchesBitForBit) {
  Sim s("include: " GOUGE_TEST_SOURCE_DIR "/scenes/morgan2002/shear.yaml\n",
        {"particles.0.file=" GOUGE_TEST_SOURCE_DIR "/scenes/morgan2002/packings/seed1.txt", "output.snapshot_every=0",
         "engines.wall.program=[{velocity: 1 mm/s, strain: 1}]"});
  s.step(300);  // shearing fast: contacts form, open and slide
  contact::Stiffness K(s.sim->engines[2].params);
  const Seen seen = check_steps(s, 40, K, 0.3);
  EXPECT_GT(seen.touching, 40u * 2000u);
  EXPECT_GT(seen.formed, 10u);
  EXPECT_GT(seen.opened, 10u);
  EXPECT_GT(seen.slid, 100u);
  EXPECT_GT(seen.periodic, 100u);
  EXPECT_FALSE(s.scene().contacts.has("kn")) << "a constant kn is declared once, not stored per contact";
}

// Disks between two flat walls, one moving in, under gravity: YADE's
// stiffness from a Young's modulus and a viscous dashpot.
TEST(LawReference, FlatWallsYoungModulusAndDashpotMatchBitForBit) {
  Sim s(R"(plugins: [integrator, collider, cundall_strack, body_force, walls, packing]
domain:
  period_x: 4 mm
  flat_walls: [{name: piston, point: [0 m, 2.6 mm], normal: [0, -1], velocity: [0 m/s, -0.05 m/s]},
               {name: floor, point: [0 m, 0 m], normal: [0, 1]}]
time: {dt_safety: 0.3}
particles:
  - {type: random_disks, count: 300, y_range: [0.15 mm, 2.45 mm], distribution: uniform, r_min: 0.04 mm,
     r_max: 0.08 mm, seed: 7, density: 2650 kg/m^3}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: cundall_strack
    young: 1e8 Pa
    restitution: 0.6
    friction: 0.5
  - type: body_force
    acceleration: [15000 m/s^2, -20000 m/s^2]
  - type: newton
    damping: 0.05
run: {steps: 1}
)");
  s.step(4000);  // the piston has closed in by ~0.2 mm: a packed, stirred layer
  contact::Stiffness K(s.sim->engines[2].params);
  const Seen seen = check_steps(s, 40, K, 0.5);
  EXPECT_GT(seen.touching, 40u * 200u);
  EXPECT_GT(seen.wall, 100u);
  EXPECT_GT(seen.slid, 20u);
  EXPECT_GT(seen.formed + seen.opened, 5u);
  EXPECT_GT(seen.periodic, 10u);
  EXPECT_TRUE(s.scene().contacts.has("kn")) << "young: kn per contact";
}

// Static/dynamic friction (µ and µ_slide per contact from
// static_dynamic_friction) on the Morgan layer.
TEST(LawReference, StaticDynamicFrictionMatchesBitForBit) {
  Sim s("include: " GOUGE_TEST_SOURCE_DIR "/scenes/morgan2002/shear_static_dynamic.yaml\n",
        {"particles.0.file=" GOUGE_TEST_SOURCE_DIR "/scenes/morgan2002/packings/seed2.txt", "output.snapshot_every=0",
         "engines.wall.program=[{velocity: 1 mm/s, strain: 1}]"});
  s.step(300);
  contact::Stiffness K(s.sim->engines[2].params);
  const Seen seen = check_steps(s, 40, K, 0.3);
  EXPECT_GT(seen.touching, 40u * 2000u);
  EXPECT_GT(seen.slid, 100u);
}

}  // namespace
}  // namespace gouge
