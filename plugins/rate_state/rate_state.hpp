// rate_state_contacts: a contact law with Dieterich-Ruina rate-and-state
// friction at every contact (rsf.hpp), on the same geometry, stiffness and
// normal force as cundall_strack (gouge/contact.hpp). There is no static
// Coulomb cap: every loaded contact slips at the rate its friction law gives,
// however small.
//
// Per step, with T_old = |Fs| at the start (rotated with the frame) and
// T = |Fs*| the elastic trial (T_old plus ks Δus), the slip rate V over the
// step solves, in the trial direction,
//   F_new = T - ks Δt V,   µ(V, θ_mid) = (T_old + F_new) / (2 Fn),
// with θ_mid the state after Δt/2 at rate V: a trapezoidal (second-order)
// update of the shear force, implicit in V, solved per contact by a
// safeguarded Newton iteration in ln V. The state then advances exactly over
// Δt at rate V (rsf.hpp). Contacts store θ, V and µ.
#pragma once

#include "gouge/contact.hpp"
#include "gouge/engine.hpp"
#include "rsf.hpp"

namespace gouge::ratestate {

// The slip rate over a step (see above). Public for tests.
double solve_slip_rate(const rsf::Law& law, double t_old, double t_trial, double fn, double ks, double dt, double theta,
                       double v_guess);

class RateStateContacts final : public Engine {
 public:
  static const ParamList& params();
  static const char* example() { return "{kn: 4e11 N/m, mu0: 0.3, a: 0.01, b: 0.015, v0: 0.1 um/s, dc: 10 nm}"; }
  RateStateContacts(const Params& p, Scene& s);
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
  rsf::Law law_;
  double theta0_;
  contact::Columns c_;
  ColumnId<double> theta_, rate_, mu_;
  std::vector<std::size_t> history_columns_;
  contact::ForceReduction reduction_;
  std::vector<contact::EnergySums> energy_blocks_;  // for_each_contact's per-block sums
  contact::EnergyQuantities energy_;
};

}  // namespace gouge::ratestate
