#include "rate_state.hpp"

#include <algorithm>
#include <cmath>

#include "gouge/error.hpp"
#include "gouge/reduce.hpp"

namespace gouge::ratestate {

double solve_slip_rate(const rsf::Law& law, double t_old, double t_trial, double fn, double ks, double dt, double theta,
                       double v_guess) {
  const double vmax = t_trial / (ks * dt);  // the whole trial force slips away
  if (!(fn > 0.0)) return vmax;             // no normal force: no friction
  if (!(vmax > 0.0)) return 0.0;
  // h(V) = (T_old + T - ks dt V)/(2 Fn) - µ(V, θ(Δt/2)): decreasing from
  // h(0) >= 0; a root in (0, vmax], or vmax if even that leaves stress over.
  auto h = [&](double v) {
    const double theta_mid = law.evolve(theta, v, 0.5 * dt);
    return (t_old + t_trial - ks * dt * v) / (2.0 * fn) - law.mu(v, theta_mid);
  };
  if (h(vmax) >= 0.0) return vmax;
  // Work in z = ln V between a bracket [zlo, zhi] with h(zlo) > 0 > h(zhi).
  double zhi = std::log(vmax), zlo = zhi - 100.0;
  if (h(std::exp(zlo)) <= 0.0) return std::exp(zlo);  // friction this weak cannot happen for sane parameters
  double z = (v_guess > 0.0) ? std::clamp(std::log(v_guess), zlo, zhi) : 0.5 * (zlo + zhi);
  for (int it = 0; it < 100; ++it) {
    const double v = std::exp(z);
    const double hv = h(v);
    if (hv > 0.0) zlo = z; else zhi = z;
    // Newton step in z with dh/dz ≈ V (-ks dt/(2 Fn) - ∂µ/∂V) (the weak
    // dependence of θ_mid on V left out); fall back to bisection when it
    // leaves the bracket.
    const double psi = law.psi(law.evolve(theta, v, 0.5 * dt));
    const double e = std::exp(psi / law.a) / (2.0 * law.v0);
    const double dmu_dv = law.a * e / std::sqrt(1.0 + (v * e) * (v * e));
    const double dhdz = v * (-ks * dt / (2.0 * fn) - dmu_dv);
    double znew = z - hv / dhdz;
    if (!(znew > zlo && znew < zhi)) znew = 0.5 * (zlo + zhi);
    if (std::fabs(znew - z) < 1e-14 * (1.0 + std::fabs(z)) || zhi - zlo < 1e-14 * (1.0 + std::fabs(z))) return std::exp(znew);
    z = znew;
  }
  return std::exp(z);
}

const ParamList& RateStateContacts::params() {
  static const ParamList p = [] {
    ParamList l = contact::stiffness_params();
    l.push_back(Param::real("mu0", "", "reference friction µ0 at V0 in steady state").above(0));
    l.push_back(Param::real("a", "", "direct-effect parameter a").above(0));
    l.push_back(Param::real("b", "", "evolution-effect parameter b").at_least(0));
    l.push_back(Param::real("v0", "m/s", "reference slip rate V0").above(0));
    l.push_back(Param::real("dc", "m", "characteristic slip distance Dc").above(0));
    l.push_back(Param::enumeration("evolution", {"aging", "slip"},
                                   "aging: dθ/dt = 1 - Vθ/Dc; slip: dθ/dt = -(Vθ/Dc) ln(Vθ/Dc)")
                    .def("aging"));
    l.push_back(Param::real("theta0", "s", "state of a new contact; absent: Dc/V0 (steady state at V0)").opt().above(0));
    return l;
  }();
  return p;
}

RateStateContacts::RateStateContacts(const Params& p, Scene& s) : k_(p) {
  law_.mu0 = p.real("mu0");
  law_.a = p.real("a");
  law_.b = p.real("b");
  law_.v0 = p.real("v0");
  law_.dc = p.real("dc");
  law_.slip_law = p.str("evolution") == "slip";
  theta0_ = p.has("theta0") ? p.real("theta0") : law_.dc / law_.v0;
  if (!(k_.ks_ratio > 0)) throw p.error("ks_ratio", "rate-and-state contacts need a shear stiffness (ks_ratio > 0)");
  auto& C = s.contacts;
  c_.add(C);
  theta_ = C.add<double>({"theta", ColumnType::Real, "s", "rate-and-state state variable θ", true, theta0_});
  rate_ = C.add<double>({"slip_rate", ColumnType::Real, "m/s", "slip rate V over the last step", true, 0.0});
  mu_ = C.add<double>({"mu", ColumnType::Real, "", "current friction µ(V, θ) = |Fs|/Fn", true, 0.0});
  energy_.publish(s, p, k_, c_);
}

Contract RateStateContacts::contract() const {
  return {{res::contacts, Access::ReadFinal},    {res::position, Access::Read},       {res::velocity, Access::Read},
          {res::mass, Access::Read},        {res::force, Access::Accumulate},    {"contact.force", Access::Write},
          {"contact.sliding", Access::Write}, {"contact.mu", Access::Write},       {"contact.state", Access::Write},
          {"contact.stiffness", Access::Write}, {"contact.slip", Access::Write}, {"flat_wall.force", Access::Write},
          {"contact.theta", Access::Write},   {"contact.slip_rate", Access::Write}};
}

void RateStateContacts::setup(Scene& s) { history_columns_ = contact::history_columns(s.contacts); }

void RateStateContacts::step(Scene& s) {
  reduction_.refresh(s);
  auto& C = s.contacts;
  const std::size_t m = C.size();
  const double dt = s.dt;
  const contact::ParticleView P(s);
  const contact::ColumnPointers c(s, c_);
  double* theta = C.col(theta_).data();
  double* rate = C.col(rate_).data();
  double* cmu = C.col(mu_).data();
  const contact::Stiffness K = k_;
  const rsf::Law law = law_;

  const contact::EnergySums e = contact::for_each_contact(m, energy_blocks_, [&](std::size_t k, contact::EnergySums& es) {
    contact::Geometry g;
    double o;
    if (!contact::begin_contact(c, k, P, K, g, o, es)) return;
    const double kn = c.kn[k], ks = c.ks[k];
    double sx = c.fsx[k], sy = c.fsy[k];
    contact::rotate_shear(sx, sy, o);
    const double t_old = std::sqrt(sx * sx + sy * sy);
    const double vn = g.vrx * g.nx + g.vry * g.ny;
    const double dux = (g.vrx - vn * g.nx) * dt, duy = (g.vry - vn * g.ny) * dt;
    sx -= ks * dux;
    sy -= ks * duy;
    double fn = kn * g.delta;
    if (K.beta > 0.0) {
      const double cn = 2.0 * K.beta * std::sqrt(contact::reduced_mass(P, c.id1[k], c.id2[k]) * kn);
      es.viscous += cn * g.vn_plain * g.vn_plain * dt;
      fn -= cn * g.vn_plain;
    }
    const double trial = std::sqrt(sx * sx + sy * sy);
    const double v = solve_slip_rate(law, t_old, trial, fn, ks, dt, theta[k], rate[k]);
    const double f_new = std::max(0.0, trial - ks * dt * v);
    if (trial > 0.0) {
      sx *= f_new / trial;
      sy *= f_new / trial;
    }
    theta[k] = law.evolve(theta[k], v, dt);
    rate[k] = v;
    cmu[k] = fn > 0.0 ? f_new / fn : 0.0;
    const double slip = v * dt;
    es.friction += slip * f_new;  // as cundall_strack: slip times the force after it
    // "Sliding": most of this step's tangential motion was slip.
    const double du = std::sqrt(dux * dux + duy * duy);
    c.sliding[k] = du > 0.0 && slip >= 0.5 * du;
    contact::store(c, k, g, fn, sx, sy, slip);
  });
  contact::erase_opened(C, c.real, history_columns_);
  reduction_.apply(s, c.fx, c.fy, c.t1, c.t2);
  energy_.add(s, e);
}

void RateStateContacts::report(const Scene&, Report& r) const {
  r.add("rsf_mu0", law_.mu0, "", "µ0 at V0");
  r.add("rsf_a", law_.a, "", "direct effect");
  r.add("rsf_b", law_.b, "", "evolution effect");
  r.add("rsf_a_minus_b", law_.a - law_.b, "", "> 0 velocity strengthening at contacts");
  r.add("rsf_dc", law_.dc, "m", "characteristic slip distance");
  r.add("rsf_v0", law_.v0, "m/s", "reference slip rate");
}

}  // namespace gouge::ratestate
