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
  // A typical normal stiffness, for the stiffness number κ = kn/(σn t) that
  // the wall controller reports; named `contact_law.kn_typical` whatever the
  // label: one contact law per scene.
  const std::size_t q_kn = s.publish("contact_law.kn_typical", "N/m",
                                     "typical normal stiffness (kn, or E times the mean radius)", p.label());
  const auto& r = s.particles.col(s.p.radius);
  double rsum = 0;
  for (double ri : r) rsum += ri;
  s.quantities[q_kn].value = k_.self(r.empty() ? 0.0 : rsum / static_cast<double>(r.size()));
  q_friction_ = s.publish(p.label() + ".friction_dissipation", "J", "energy dissipated by Coulomb sliding since the start",
                          p.label());
  q_viscous_ = s.publish(p.label() + ".viscous_dissipation", "J",
                         "energy dissipated by viscous normal damping since the start", p.label());
  q_onset_ = s.publish(p.label() + ".onset_work", "J",
                       "elastic energy ½ kn δ² that contacts already had when detected (the leapfrog's discrete "
                       "onset; large at step 1 for a loaded packing)",
                       p.label());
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
  const std::int32_t* id1 = C.col(s.c.id1).data();
  const std::int32_t* id2 = C.col(s.c.id2).data();
  const std::int32_t* shx = C.col(s.c.shift_x).data();
  const std::int32_t* shy = C.col(s.c.shift_y).data();
  std::int32_t* real = C.col(c_.real).data();
  std::int32_t* sliding = C.col(c_.sliding).data();
  double* cnx = C.col(c_.nx).data();
  double* cny = C.col(c_.ny).data();
  double* cfn = C.col(c_.fn).data();
  double* fsx = C.col(c_.fsx).data();
  double* fsy = C.col(c_.fsy).data();
  double* ckn = C.col(c_.kn).data();
  double* cks = C.col(c_.ks).data();
  double* cslip = C.col(c_.slip).data();
  double* cfx = C.col(c_.fx).data();
  double* cfy = C.col(c_.fy).data();
  double* ct1 = C.col(c_.t1).data();
  double* ct2 = C.col(c_.t2).data();
  double* dfr = C.col(c_.diss_f).data();
  double* dvi = C.col(c_.diss_v).data();
  double* don = C.col(c_.onset).data();
  const double* mu_col = mu_col_.valid() ? C.col(mu_col_).data() : nullptr;
  const double* mu_slide_col = mu_slide_col_.valid() ? C.col(mu_slide_col_).data() : nullptr;
  const double* coh_col = cohesion_col_.valid() ? C.col(cohesion_col_).data() : nullptr;
  const contact::Stiffness K = k_;
  const double mu_c = mu_;
  const bool yade_tan = yade_tan_;
  constexpr std::int32_t kErased = -1;

#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < m; ++k) {
    cfx[k] = cfy[k] = ct1[k] = ct2[k] = dfr[k] = dvi[k] = don[k] = 0.0;
    contact::Geometry g;
    const contact::Touch t = contact::geometry(P, id1[k], id2[k], shx[k], shy[k], real[k] != 0, g);
    if (t == contact::Touch::None) continue;
    if (t == contact::Touch::Erase) {
      real[k] = kErased;
      continue;
    }
    double o = 0.0;  // sin of the rotation of the normal since last step
    if (!real[k]) {
      // A new contact: stiffness fixed for its life, no shear force yet, and
      // the elastic energy it already has is recorded (discrete onset).
      real[k] = 1;
      ckn[k] = K.normal(P.r[id1[k]], g.r2, g.wall);
      cks[k] = K.ks_ratio * ckn[k];
      fsx[k] = fsy[k] = 0.0;
      don[k] = 0.5 * ckn[k] * g.delta * g.delta;
    } else {
      o = cnx[k] * g.ny - cny[k] * g.nx;
    }
    const double kn = ckn[k], ks = cks[k];
    double sx = fsx[k], sy = fsy[k];
    contact::rotate_shear(sx, sy, o);
    const double vn = g.vrx * g.nx + g.vry * g.ny;
    sx -= ks * (g.vrx - vn * g.nx) * dt;
    sy -= ks * (g.vry - vn * g.ny) * dt;
    double fn = kn * g.delta;
    if (K.beta > 0.0) {
      // Linear dashpot, not clipped at zero (as LAMMPS gran/hooke): the force
      // may turn slightly attractive as the contact opens, which is what
      // makes the restitution coefficient come out as specified.
      const double cn = 2.0 * K.beta * std::sqrt(g.mstar * kn);
      dvi[k] = cn * g.vn_plain * g.vn_plain * dt;
      fn -= cn * g.vn_plain;
    }
    const double fn_pos = std::max(fn, 0.0);
    const double mu = mu_col ? mu_col[k] : mu_c;
    const double tanphi = yade_tan ? std::tan(std::atan(mu)) : mu;
    const double cap_static = fn_pos * tanphi + (coh_col ? coh_col[k] : 0.0);
    const double trial = std::sqrt(sx * sx + sy * sy);
    double cap = cap_static;
    bool slides;
    if (mu_slide_col) {
      // Static/dynamic: slip starts above the static cap and continues at the
      // dynamic one (no cohesion while sliding) until the contact sticks.
      const bool was_sliding = sliding[k] != 0;
      if (was_sliding || trial > cap_static) {
        cap = fn_pos * mu_slide_col[k];
        slides = trial > cap;
      } else {
        slides = false;
      }
    } else {
      slides = trial > cap_static;
    }
    double slip = 0.0;
    if (slides) {
      const double ratio = cap / trial;
      sx *= ratio;
      sy *= ratio;
      slip = (trial - cap) / ks;
      // YADE's plastic dissipation slip·cap: the form consistent with the
      // wall work F_n·Δx of the energy bookkeeping (docs/formulation.md §8).
      // A finite drop of strength (static to dynamic) releases ½ (T - cap)²/ks
      // more, which the balance then shows as residual.
      dfr[k] = slip * cap;
      sliding[k] = 1;
    } else {
      // At the cap to within 1e-6 counts as sliding (the measurements' criterion).
      sliding[k] = cap > 0.0 && trial >= (1.0 - 1e-6) * cap && !mu_slide_col;
    }
    fsx[k] = sx;
    fsy[k] = sy;
    cnx[k] = g.nx;
    cny[k] = g.ny;
    cfn[k] = fn;
    cslip[k] = slip;
    contact::forces(g, fn, sx, sy, cfx[k], cfy[k], ct1[k], ct2[k]);
  }

  // A contact that opened forgets everything, plugin history included.
  for (std::size_t k = 0; k < m; ++k) {
    if (real[k] != kErased) continue;
    for (std::size_t col : history_columns_) C.reset_cell(col, k);
    real[k] = 0;
  }
  reduction_.apply(s, cfx, cfy, ct1, ct2);
  s.quantities[q_friction_].value += fixed_order_sum(m, [&](std::size_t k) { return dfr[k]; });
  if (K.beta > 0.0) s.quantities[q_viscous_].value += fixed_order_sum(m, [&](std::size_t k) { return dvi[k]; });
  s.quantities[q_onset_].value += fixed_order_sum(m, [&](std::size_t k) { return don[k]; });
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
