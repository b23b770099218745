// cundall_strack: the elastic-frictional contact law of Cundall & Strack
// (1979) as YADE computes it for spheres (Ig2_Sphere_Sphere_ScGeom,
// Ip2_FrictMat_FrictMat_FrictPhys, Law2_ScGeom_FrictPhys_CundallStrack),
// reduced to 2D. The equations, step by step, are in docs/formulation.md.
//
// Per contact (rows of the contact table made by the collider):
//   geometry  n, δ = r1 + r2 - |d| from positions; a pair becomes a contact
//             when δ >= 0 and stops being one (all its history erased) when δ < 0
//   normal    Fn = kn δ  (- cn vn, optional viscous damping set by a restitution coefficient)
//   shear     Fs rotated with the contact frame, Fs -= ks Δus, capped at µ Fn (+ cohesion)
//   forces    on particle 1: f = -Fn n - Fs; on 2: -f; torques (r - δ/2)(n × f)
//
// Forces are written per contact (one record of fx, fy, t1, t2 per row, in
// the scene's workspace), then summed per particle in contact order
// (ForceReduction::apply_rows): the result does not depend on the thread
// count. Disk-wall contacts (flat
// walls) go through the same law.
//
// Contact memory comes from friction plugins (docs/contact-laws.md), which
// provide per-contact columns this law reads when present:
//   mu        friction coefficient (else the `friction` parameter)
//   mu_slide  friction while sliding: slip starts when |Fs| exceeds µ Fn and
//             goes on at mu_slide until the contact sticks again (static/dynamic)
//   cohesion  a shear strength in N added to the cap while the contact sticks
#pragma once

#include "gouge/balance.hpp"
#include "gouge/contact.hpp"
#include "gouge/engine.hpp"

namespace gouge::cundall {

class CundallStrack final : public Engine {
 public:
  static const ParamList& params();
  static const char* example() { return "{kn: 4e11 N/m, friction: 0.3}"; }
  CundallStrack(const Params& p, Scene& s);
  Contract contract() const override;
  void setup(Scene& s) override;
  void step(Scene& s) override;
  double critical_timestep(const Scene& s) const override { return contact::critical_timestep(s, c_, k_); }
  double stored_energy(const Scene& s) const override { return s.quantity_value(energy_.elastic); }
  // Its force reduction puts the particles' sums where a reset is pending
  // (ForceReduction::with_assign): the law touches no particle force before.
  bool starts_force_sums() const override { return true; }
  void report(const Scene& s, Report& r) const override;

 private:
  contact::Stiffness k_;
  double mu_ = 0;
  bool yade_tan_ = false;
  bool one_lane_ = false;  // one_at_a_time
  std::size_t split_rows_ = 0;  // split_reduction_rows; 0: never
  contact::Columns c_;
  ColumnId<double> mu_col_, mu_slide_col_, cohesion_col_;  // optional, from friction plugins
  std::vector<std::size_t> history_columns_;               // erased when a contact opens
  contact::ForceReduction reduction_;
  std::vector<contact::EnergySums> energy_blocks_;  // contact::EnergyBlocks' per-block sums
  BalancedSplit contact_split_;                     // the threads' ranges of contact blocks (balance.hpp)
  std::vector<double> mu_tan_;                      // tan(atan µ) per contact (yade_friction_angle)
  contact::EnergyQuantities energy_;
};

}  // namespace gouge::cundall
