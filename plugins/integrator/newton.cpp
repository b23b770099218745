#include "newton.hpp"

#include <algorithm>
#include <cmath>

#include "gouge/checkpoint.hpp"
#include "gouge/lanes.hpp"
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
      Param::enumeration("damping_frame", {"absolute", "shear_flow"},
                         "velocity the translational local damping opposes: the particle's own (YADE), or its "
                         "velocity relative to the mean shear flow between two wall groups (no drag on grains "
                         "that move with a wall)")
          .def("absolute"),
      Param::string("flow_base", "damping_frame shear_flow: group of the fixed wall").def("bottom_wall"),
      Param::string("flow_wall", "damping_frame shear_flow: group of the moving wall").def("top_wall"),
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
  if (p.str("damping_frame") == "shear_flow") {
    for (const char* key : {"flow_base", "flow_wall"}) {
      const std::int32_t id = s.group_id(p.str(key));
      if (id < 0) throw p.error(key, "no particle group '" + p.str(key) + "' for the shear-flow damping frame");
      flow_groups_.push_back(id);
    }
    if (flow_groups_[0] == flow_groups_[1]) throw p.error("flow_wall", "the two walls must be different groups");
  }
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
          {res::position, Access::Write},
          {"flat_wall.position", Access::Write}};
}

namespace {

// The damped update of one free degree of freedom, with acceleration
// a = F/mass as F · (1/mass) (one division per particle for x and y):
// Cundall local damping as YADE writes it, a (1 - λ sgn(a (v - v_ref + ½ dt
// a))), then v += dt a_damped. v_ref is the velocity the damping is relative
// to: 0 (YADE; v - 0 is v, bit for bit) or the mean shear flow at the
// particle. Returns the energy the damping removed. Written once for one
// lane or two (gouge/lanes.hpp): the same bits either way.
template <class L>
typename L::V translate(typename L::V F, typename L::V mass, typename L::V inv_mass, typename L::V lambda,
                        typename L::V& v, double dt, typename L::V v_ref = L::set(0.0)) {
  using V = typename L::V;
  const V zero = L::set(0.0), one = L::set(1.0), vdt = L::set(dt), half = L::set(0.5);
  const V a = F * inv_mass;
  const V probe = a * ((v - v_ref) + half * vdt * a);
  const V sgn = L::select(L::gt(probe, zero), one, L::select(L::lt(probe, zero), -one, zero));
  const V ad = a * (one - lambda * sgn);
  const V v_old = v;
  v = v + vdt * ad;
  return -mass * (ad - a) * half * (v_old + v) * vdt;
}

}  // namespace

// The mean shear flow: the velocity of the base wall at its mean height,
// of the moving wall at its mean height, linear in between and constant
// outside. Walls are summed in uid order: the same bits for any row order.
void Newton::update_flow(const Scene& s) {
  if (members_generation_ != s.particles_generation || flow_members_[0].empty()) {
    const std::vector<std::int32_t> rows = s.rows_by_uid();
    const std::int32_t* grp = s.particles.col(s.p.group).data();
    for (auto& m : flow_members_) m.clear();
    for (std::size_t u = 0; u < s.size(); ++u) {
      const std::int32_t i = rows.empty() ? static_cast<std::int32_t>(u) : rows[u];
      for (int k = 0; k < 2; ++k)
        if (grp[i] == flow_groups_[k]) flow_members_[k].push_back(i);
    }
    members_generation_ = s.particles_generation;
  }
  const double* y = s.particles.col(s.p.y).data();
  const double* vx = s.particles.col(s.p.vx).data();
  const double* vy = s.particles.col(s.p.vy).data();
  for (int k = 0; k < 2; ++k) {
    double sy = 0, svx = 0, svy = 0;
    for (std::int32_t i : flow_members_[k]) {
      sy += y[i];
      svx += vx[i];
      svy += vy[i];
    }
    const double n = static_cast<double>(std::max<std::size_t>(1, flow_members_[k].size()));
    flow_y_[k] = sy / n;
    flow_vx_[k] = svx / n;
    flow_vy_[k] = svy / n;
  }
}

void Newton::step(Scene& s) {
  using lanes::S;
  using lanes::W;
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
  auto restricted = [&](std::size_t i) { return f < 1.0 && (rg < 0 || grp[i] == rg); };
  const bool uniform = !(f < 1.0) || rg < 0;  // restricted(i) the same for every particle
  const bool flow = !flow_groups_.empty();
  if (flow) update_flow(s);
  const double y0 = flow_y_[0], span = flow_y_[1] - flow_y_[0];
  // The mean flow's velocity at height yi (0 in the absolute frame).
  auto ref = [&](double yi, const double* v_walls) {
    if (!flow || span == 0.0) return 0.0;
    const double xi = std::clamp((yi - y0) / span, 0.0, 1.0);
    return v_walls[0] + xi * (v_walls[1] - v_walls[0]);
  };

  // One particle, any blocked DOFs and rolling restriction: returns the
  // energy damping and the restriction removed.
  auto one = [&](std::size_t i) {
    const std::int32_t b = dofs[i];
    double e = 0.0;
    const double inv_m = 1.0 / m[i];
    if (!(b & dof::x)) e += translate<S>(fx[i], m[i], inv_m, lt, vx[i], dt, ref(y[i], flow_vx_));
    if (!(b & dof::y)) e += translate<S>(fy[i], m[i], inv_m, lt, vy[i], dt, ref(y[i], flow_vy_));
    if (!(b & dof::rz)) {
      const bool r = restricted(i);
      const double inv_I = 1.0 / I[i];
      const double w_old = w[i];
      if (r && f == 0.0) {
        // No rolling: rotation fixed; the kinetic energy of spin (zero after
        // the first step) is removed.
        w[i] = 0.0;
        e += 0.5 * I[i] * w_old * w_old;
      } else if (r && scaling) {
        double w_free = w_old;
        e += translate<S>(tq[i], I[i], inv_I, lr, w_free, dt);
        w[i] = f * w_free;
        e += 0.5 * I[i] * (w_free * w_free - w[i] * w[i]);
      } else {
        e += translate<S>(tq[i], I[i], inv_I, r ? 1.0 - f : lr, w[i], dt);
      }
    }
    x[i] += dt * vx[i];
    y[i] += dt * vy[i];
    th[i] += dt * w[i];
    return e;
  };

  // Free particles (no blocked DOF, the absolute damping frame) take the
  // wide path W::width at a time (gouge/lanes.hpp), with the rotation rule
  // of `one`, when inside or outside the rolling restriction as their
  // group's first is (the bulk of a layer); the rest of the group (a wall's
  // disks, say) go one at a time. Each block sums its particles' energies in particle
  // order, as one at a time would.
  const double removed = fixed_order_block_sum(n, [&](std::size_t lo, std::size_t hi) {
    double e[kBlock];
    std::size_t i = lo;
    for (; i + W::width <= hi; i += W::width) {
      // The group's lanes that take the wide path: free, and inside or
      // outside the rolling restriction as its first lane is. The others keep
      // their old state through the wide path's stores (selected back) and
      // then go through `one`.
      const bool r = restricted(i);
      double lane_free[W::width];
      bool some_free, all_free;
      W::M free;
      if (uniform && !flow) {
        // Free: no blocked DOF, from one compare. (The mask assembled lane
        // by lane in memory and loaded whole waited on the stores' forwarding:
        // a fifth of this loop's samples at 2e3 disks.)
        const W::M blocked = W::ne(W::load_i32(dofs + i), W::set(0.0));
        free = W::not_(blocked);
        all_free = !W::any(blocked);
        some_free = W::any(free);
        if (!all_free)
          for (int l = 0; l < W::width; ++l) lane_free[l] = dofs[i + l] == 0 ? 1.0 : 0.0;
      } else {
        int n_free = 0;
        for (int l = 0; l < W::width; ++l) {
          const bool fr = !flow && dofs[i + l] == 0 && restricted(i + l) == r;
          lane_free[l] = fr ? 1.0 : 0.0;
          n_free += fr;
        }
        free = W::load_mask(lane_free);
        some_free = n_free > 0;
        all_free = n_free == W::width;
      }
      if (some_free) {
        const W::V mass = W::load(m + i), inertia = W::load(I + i);
        const W::V inv_m = W::set(1.0) / mass;
        const W::V vx0 = W::load(vx + i), vy0 = W::load(vy + i), w0 = W::load(w + i);
        W::V vxi = vx0, vyi = vy0, wi = w0;
        W::V ei = W::set(0.0);
        ei = ei + translate<W>(W::load(fx + i), mass, inv_m, W::set(lt), vxi, dt);
        ei = ei + translate<W>(W::load(fy + i), mass, inv_m, W::set(lt), vyi, dt);
        if (r && f == 0.0) {
          ei = ei + W::set(0.5) * inertia * wi * wi;
          wi = W::set(0.0);
        } else if (r && scaling) {
          W::V w_free = wi;
          ei = ei + translate<W>(W::load(tq + i), inertia, W::set(1.0) / inertia, W::set(lr), w_free, dt);
          wi = W::set(f) * w_free;
          ei = ei + W::set(0.5) * inertia * (w_free * w_free - wi * wi);
        } else {
          ei = ei + translate<W>(W::load(tq + i), inertia, W::set(1.0) / inertia, W::set(r ? 1.0 - f : lr), wi, dt);
        }
        const W::V x_old = W::load(x + i), y_old = W::load(y + i), th_old = W::load(th + i);
        W::store(vx + i, W::select(free, vxi, vx0));
        W::store(vy + i, W::select(free, vyi, vy0));
        W::store(w + i, W::select(free, wi, w0));
        W::store(x + i, W::select(free, x_old + W::set(dt) * vxi, x_old));
        W::store(y + i, W::select(free, y_old + W::set(dt) * vyi, y_old));
        W::store(th + i, W::select(free, th_old + W::set(dt) * wi, th_old));
        W::store(e + (i - lo), ei);
      }
      if (!all_free)
        for (int l = 0; l < W::width; ++l)
          if (lane_free[l] == 0.0) e[i + l - lo] = one(i + l);
    }
    for (; i < hi; ++i) e[i - lo] = one(i);
    return lane_sum(e, hi - lo);
  }, &s.particle_split, kBlock);
  s.quantities[dissipation_q_].value += removed;
  // Flat walls move rigidly with their imposed velocity.
  for (auto& fw : s.flat_walls) {
    fw.point[0] += dt * fw.velocity[0];
    fw.point[1] += dt * fw.velocity[1];
  }
}

void Newton::report(const Scene&, Report& r) const {
  r.add("damping", damping_, "",
        flow_groups_.empty() ? "Cundall local damping of translations"
                             : "Cundall local damping of translations relative to the mean shear flow");
  r.add("rolling", rolling_, "", std::string("fraction of free rolling (method ") +
                                     (method_ == Rolling::Scaling ? "scaling" : "damping") + ")");
  r.add("rotational_damping", rot_damping_, "",
        rolling_ < 1.0 && method_ == Rolling::Damping ? "Cundall local damping of rotations outside the rolling group"
                                                      : "Cundall local damping of rotations");
}

void Newton::save_state(StateStore&) const {}
void Newton::load_state(const StateStore&) {}

}  // namespace gouge::integrator
