// cundall_strack: the elastic-frictional contact law of Cundall & Strack
// (1979) as YADE computes it for spheres (Ig2_Sphere_Sphere_ScGeom,
// Ip2_FrictMat_FrictMat_FrictPhys, Law2_ScGeom_FrictPhys_CundallStrack),
// reduced to 2D. The equations, step by step, are in docs/formulation.md.
//
// Per contact (rows of the contact table made by the collider):
//   geometry  n, δ = r1 + r2 - |d| from positions; a pair becomes a contact
//             when δ >= 0 and stops being one (all its history erased) when δ < 0
//   normal    Fn = kn δ  (- cn vn, optional viscous damping set by a restitution coefficient)
//   shear     Fs rotated with the contact frame, Fs -= ks Δus, capped at µ Fn
//   forces    on particle 1: f = -Fn n - Fs; on 2: -f; torques (r - δ/2)(n × f)
//
// Forces are written per contact, then summed per particle in contact order:
// the result does not depend on the thread count. Disk-wall contacts (flat
// walls) go through the same law.
//
// Friction µ: the `friction` parameter, or per contact from a `mu` column if
// a friction plugin (healing, static/dynamic, rate-and-state) provides one.
#pragma once

#include "gouge/engine.hpp"

namespace gouge::cundall {

class CundallStrack final : public Engine {
 public:
  static const ParamList& params();
  CundallStrack(const Params& p, Scene& s);
  Contract contract() const override;
  void setup(Scene& s) override;
  void step(Scene& s) override;
  double critical_timestep(const Scene& s) const override;
  void report(const Scene& s, Report& r) const override;

 private:
  void rebuild_index(const Scene& s);

  enum class StiffnessMode { Constant, Young } mode_;
  double kn_const_ = 0, young_ = 0, ks_ratio_ = 1, mu_ = 0;
  double beta_ = 0;  // viscous damping ratio from the restitution coefficient; 0 = none
  bool yade_tan_ = false;

  struct Cols {
    ColumnId<std::int32_t> real, sliding;
    ColumnId<double> nx, ny, fn, fsx, fsy, kn, ks, slip;  // history and state
    ColumnId<double> fx, fy, t1, t2, diss_f, diss_v, onset;  // scratch, per step
    ColumnId<double> mu;                                  // optional, from a friction plugin
  } c_;
  std::vector<std::size_t> history_columns_;  // erased when a contact opens

  // Per-particle contact index (CSR) in contact order, rebuilt when the
  // collider changes the list. sign +1: the particle is id1; -1: id2.
  std::uint64_t indexed_generation_ = ~std::uint64_t{0};
  std::vector<std::int32_t> offsets_, entries_;
  std::vector<std::int8_t> roles_;

  std::size_t q_friction_ = 0, q_viscous_ = 0, q_onset_ = 0;
};

}  // namespace gouge::cundall
