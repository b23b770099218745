#include "newton.hpp"

#include <cmath>

namespace gouge::integrator {

const ParamList& Newton::params() {
  static const ParamList p = {
      Param::real("damping", "", "Cundall local damping λ of translations (YADE NewtonIntegrator.damping)")
          .def("0")
          .bounds(0, 1),
      Param::real("rotational_damping", "", "local damping of rotations; absent: same as `damping`").opt().bounds(0, 1),
  };
  return p;
}

Newton::Newton(const Params& p, Scene&)
    : damping_(p.real("damping")),
      rot_damping_(p.has("rotational_damping") ? p.real("rotational_damping") : p.real("damping")) {}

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
  const double lt = damping_, lr = rot_damping_;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t b = dofs[i];
    if (!(b & dof::x)) vx[i] += dt * damped(fx[i] / m[i], vx[i], dt, lt);
    if (!(b & dof::y)) vy[i] += dt * damped(fy[i] / m[i], vy[i], dt, lt);
    if (!(b & dof::rz)) w[i] += dt * damped(tq[i] / I[i], w[i], dt, lr);
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    th[i] += dt * w[i];
  }
}

void Newton::report(const Scene&, Report& r) const {
  r.add("damping", damping_, "", "Cundall local damping of translations");
  r.add("rotational_damping", rot_damping_, "", "Cundall local damping of rotations");
}

}  // namespace gouge::integrator
