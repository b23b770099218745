#include "cundall_strack.hpp"

#include <algorithm>
#include <cmath>

#include "gouge/error.hpp"
#include "gouge/reduce.hpp"

namespace gouge::cundall {

const ParamList& CundallStrack::params() {
  static const ParamList p = [] {
    ParamList l = contact::stiffness_params();
    l.push_back(Param::real("friction", "",
                            "interparticle friction coefficient µp (used unless a friction plugin sets µ per contact)")
                    .at_least(0));
    l.push_back(Param::boolean("yade_friction_angle",
                               "use tan(atan(µ)) as YADE's FrictMat does (differs from µ by an ulp for some µ)")
                    .def("false"));
    return l;
  }();
  return p;
}

CundallStrack::CundallStrack(const Params& p, Scene& s)
    : k_(p), mu_(p.real("friction")), yade_tan_(p.boolean("yade_friction_angle")) {
  c_.add(s.contacts);
  energy_.publish(s, p, k_);
}

Contract CundallStrack::contract() const {
  return {{res::contacts, Access::Read},      {res::position, Access::Read},
          {res::velocity, Access::Read},      {res::mass, Access::Read},
          {res::force, Access::Accumulate},   {"contact.force", Access::Write},
          {"contact.sliding", Access::Write}, {"contact.mu", Access::ReadOptional},
          {"contact.mu_slide", Access::ReadOptional}, {"contact.cohesion", Access::ReadOptional}};
}

void CundallStrack::setup(Scene& s) {
  // Friction plugins add their columns in their constructors; all have run.
  mu_col_ = s.contacts.find<double>("mu");
  mu_slide_col_ = s.contacts.find<double>("mu_slide");
  cohesion_col_ = s.contacts.find<double>("cohesion");
  history_columns_ = contact::history_columns(s.contacts);
}

void CundallStrack::step(Scene& s) {
  reduction_.refresh(s);
  auto& C = s.contacts;
  const std::size_t m = C.size();
  const double dt = s.dt;
  const contact::ParticleView P(s);
  const contact::ColumnPointers c(s, c_);
  const double* mu_col = mu_col_.valid() ? C.col(mu_col_).data() : nullptr;
  const double* mu_slide_col = mu_slide_col_.valid() ? C.col(mu_slide_col_).data() : nullptr;
  const double* coh_col = cohesion_col_.valid() ? C.col(cohesion_col_).data() : nullptr;
  const contact::Stiffness K = k_;
  const double mu_c = mu_;
  const bool yade_tan = yade_tan_;

  const contact::EnergySums e = contact::for_each_contact(m, energy_blocks_, [&](std::size_t k, contact::EnergySums& es) {
    contact::Geometry g;
    double o;
    if (!contact::begin_contact(c, k, P, K, g, o, es)) return;
    const double kn = c.kn[k], ks = c.ks[k];
    double sx = c.fsx[k], sy = c.fsy[k];
    contact::rotate_shear(sx, sy, o);
    const double vn = g.vrx * g.nx + g.vry * g.ny;
    sx -= ks * (g.vrx - vn * g.nx) * dt;
    sy -= ks * (g.vry - vn * g.ny) * dt;
    double fn = kn * g.delta;
    if (K.beta > 0.0) {
      // Linear dashpot, not clipped at zero (as LAMMPS gran/hooke): the force
      // may turn slightly attractive as the contact opens, which is what
      // makes the restitution coefficient come out as specified.
      const double cn = 2.0 * K.beta * std::sqrt(contact::reduced_mass(P, c.id1[k], c.id2[k]) * kn);
      es.viscous += cn * g.vn_plain * g.vn_plain * dt;
      fn -= cn * g.vn_plain;
    }
    const double fn_pos = std::max(fn, 0.0);
    const double mu = mu_col ? mu_col[k] : mu_c;
    const double tanphi = yade_tan ? std::tan(std::atan(mu)) : mu;
    const double cap_static = fn_pos * tanphi + (coh_col ? coh_col[k] : 0.0);
    // Compared squared, as YADE does: the square root only for a contact
    // that slides (most do not).
    const double trial2 = sx * sx + sy * sy;
    double cap = cap_static;
    bool slides;
    if (mu_slide_col) {
      // Static/dynamic: slip starts above the static cap and continues at the
      // dynamic one (no cohesion while sliding) until the contact sticks.
      const bool was_sliding = c.sliding[k] != 0;
      if (was_sliding || trial2 > cap_static * cap_static) {
        cap = fn_pos * mu_slide_col[k];
        slides = trial2 > cap * cap;
      } else {
        slides = false;
      }
    } else {
      slides = trial2 > cap_static * cap_static;
    }
    double slip = 0.0;
    if (slides) {
      const double trial = std::sqrt(trial2);
      const double ratio = cap / trial;
      sx *= ratio;
      sy *= ratio;
      slip = (trial - cap) / ks;
      // YADE's plastic dissipation slip·cap: the form consistent with the
      // wall work F_n·Δx of the energy bookkeeping (docs/formulation.md §8).
      // A finite drop of strength (static to dynamic) releases ½ (T - cap)²/ks
      // more, which the balance then shows as residual.
      es.friction += slip * cap;
      c.sliding[k] = 1;
    } else {
      // At the cap to within 1e-6 counts as sliding (the measurements' criterion).
      constexpr double at_cap = (1.0 - 1e-6) * (1.0 - 1e-6);
      c.sliding[k] = cap > 0.0 && trial2 >= at_cap * cap * cap && !mu_slide_col;
    }
    contact::store(c, k, g, fn, sx, sy, slip);
  });

  contact::erase_opened(C, c.real, history_columns_);
  reduction_.apply(s, c.fx, c.fy, c.t1, c.t2);
  energy_.add(s, e);
}

void CundallStrack::report(const Scene&, Report& r) const {
  if (k_.young)
    r.add("young", k_.E, "Pa", "kn = 2 E r1 r2/(r1 + r2)");
  else
    r.add("kn", k_.kn, "N/m", "constant normal stiffness");
  r.add("ks/kn", k_.ks_ratio, "", "shear to normal stiffness");
  r.add("friction", mu_, "", mu_col_.valid() ? "base µp (a friction plugin sets µ per contact)" : "interparticle friction µp");
  if (k_.beta > 0) r.add("damping_ratio", k_.beta, "", "viscous normal damping ratio from the restitution coefficient");
}

}  // namespace gouge::cundall
