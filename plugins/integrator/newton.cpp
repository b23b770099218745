#include "newton.hpp"

#include <cmath>

#include "gouge/checkpoint.hpp"
#include "gouge/reduce.hpp"

namespace gouge::integrator {

const ParamList& Newton::params() {
  static const ParamList p = {
      Param::real("damping", "", "Cundall local damping λ of translations (YADE NewtonIntegrator.damping)")
          .def("0")
          .bounds(0, 1),
      Param::real("rotational_damping", "", "local damping of rotations; absent: same as `damping`").opt().bounds(0, 1),
      Param::real("rolling", "", "fraction of free rolling, 1 (free) to 0 (rotations fixed), as Morgan's % rolling")
          .def("1")
          .bounds(0, 1),
      Param::enumeration("rolling_method", {"damping", "scaling"},
                         "how rolling < 1 restricts rotation: local damping 1 - rolling, or scaling each rotation "
                         "increment by rolling")
          .def("damping"),
      Param::string("rolling_group", "group the rolling restriction applies to; empty: all particles").def(""),
  };
  return p;
}

Newton::Newton(const Params& p, Scene& s)
    : damping_(p.real("damping")),
      rot_damping_(p.has("rotational_damping") ? p.real("rotational_damping") : p.real("damping")),
      rolling_(p.real("rolling")),
      method_(p.str("rolling_method") == "scaling" ? Rolling::Scaling : Rolling::Damping) {
  if (rolling_ < 1.0 && method_ == Rolling::Damping && p.has("rotational_damping"))
    throw p.error("rotational_damping",
                  "with rolling < 1 and rolling_method damping, the rotational damping is 1 - rolling; do not give both");
  const std::string& g = p.str("rolling_group");
  if (!g.empty()) {
    rolling_group_ = s.group_id(g);
    if (rolling_group_ < 0) throw p.error("rolling_group", "no particle group '" + g + "'");
  }
  // Published in the constructor so measurements and other engines can find it.
  dissipation_q_ = s.publish(p.label() + ".damping_dissipation", "J",
                             "energy removed by local damping and the rolling restriction since the start", p.label());
}

Contract Newton::contract() const {
  return {{res::force, Access::ReadFinal},
          {res::mass, Access::Read},
          {res::velocity, Access::Write},
          {res::position, Access::Write}};
}

namespace {
inline double sgn(double v) { return (v > 0) - (v < 0); }
// Cundall local damping on an acceleration, YADE's form.
inline double damped(double a, double v, double dt, double lambda) {
  return a * (1.0 - lambda * sgn(a * (v + 0.5 * dt * a)));
}
}  // namespace

void Newton::step(Scene& s) {
  auto& P = s.particles;
  const std::size_t n = P.size();
  const double dt = s.dt;
  double* x = P.col(s.p.x).data();
  double* y = P.col(s.p.y).data();
  double* th = P.col(s.p.theta).data();
  double* vx = P.col(s.p.vx).data();
  double* vy = P.col(s.p.vy).data();
  double* w = P.col(s.p.omega).data();
  const double* fx = P.col(s.p.fx).data();
  const double* fy = P.col(s.p.fy).data();
  const double* tq = P.col(s.p.torque).data();
  const double* m = P.col(s.p.mass).data();
  const double* I = P.col(s.p.inertia).data();
  const std::int32_t* dofs = P.col(s.p.dofs).data();
  const std::int32_t* grp = P.col(s.p.group).data();
  const double lt = damping_, lr = rot_damping_, f = rolling_;
  const bool scaling = method_ == Rolling::Scaling;
  const std::int32_t rg = rolling_group_;

  // One DOF with acceleration a = F/mass (F times 1/mass: one division per
  // particle for x and y): returns the energy the damping removed.
  auto translate = [dt](double F, double mass, double inv_mass, double lambda, double& v) {
    const double a = F * inv_mass;
    const double ad = damped(a, v, dt, lambda);
    const double v_old = v;
    v += dt * ad;
    return -mass * (ad - a) * 0.5 * (v_old + v) * dt;
  };

  const double removed = fixed_order_sum(n, [&](std::size_t i) {
    const std::int32_t b = dofs[i];
    double e = 0.0;
    const double inv_m = 1.0 / m[i];
    if (!(b & dof::x)) e += translate(fx[i], m[i], inv_m, lt, vx[i]);
    if (!(b & dof::y)) e += translate(fy[i], m[i], inv_m, lt, vy[i]);
    if (!(b & dof::rz)) {
      const bool restricted = f < 1.0 && (rg < 0 || grp[i] == rg);
      const double inv_I = 1.0 / I[i];
      const double a = tq[i] * inv_I;
      const double w_old = w[i];
      if (restricted && f == 0.0) {
        // No rolling: rotation fixed; the kinetic energy of spin (zero after
        // the first step) is removed.
        w[i] = 0.0;
        e += 0.5 * I[i] * w_old * w_old;
      } else if (restricted && scaling) {
        const double ad = damped(a, w_old, dt, lr);
        const double w_free = w_old + dt * ad;
        e += -I[i] * (ad - a) * 0.5 * (w_old + w_free) * dt;
        w[i] = f * w_free;
        e += 0.5 * I[i] * (w_free * w_free - w[i] * w[i]);
      } else {
        e += translate(tq[i], I[i], inv_I, restricted ? 1.0 - f : lr, w[i]);
      }
    }
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    th[i] += dt * w[i];
    return e;
  });
  s.quantities[dissipation_q_].value += removed;
  // Flat walls move rigidly with their imposed velocity.
  for (auto& fw : s.flat_walls) {
    fw.point[0] += dt * fw.velocity[0];
    fw.point[1] += dt * fw.velocity[1];
  }
}

void Newton::report(const Scene&, Report& r) const {
  r.add("damping", damping_, "", "Cundall local damping of translations");
  r.add("rolling", rolling_, "", std::string("fraction of free rolling (method ") +
                                     (method_ == Rolling::Scaling ? "scaling" : "damping") + ")");
  r.add("rotational_damping", rot_damping_, "",
        rolling_ < 1.0 && method_ == Rolling::Damping ? "Cundall local damping of rotations outside the rolling group"
                                                      : "Cundall local damping of rotations");
}

void Newton::save_state(StateStore&) const {}
void Newton::load_state(const StateStore&) {}

}  // namespace gouge::integrator
