// Disk-disk and disk-flat-wall contact geometry with YADE's relative
// velocity (Ig2_Sphere_Sphere_ScGeom in 2D), the rotation of the shear force
// with the contact frame, and a contact's forces and torques. One
// implementation, pair_geometry<L>, written over gouge/lanes.hpp: the scalar
// laws run it on one contact (geometry() below, L = lanes::S),
// cundall_strack's batched loop on several at a time (L = lanes::W), with the
// same operations and so the same bits.
#pragma once

#include <cmath>
#include <cstdint>

#include "gouge/lanes.hpp"
#include "gouge/scene.hpp"

namespace gouge::contact {

// Raw pointers to the particle state, fetched once per step.
struct ParticleView {
  const double *x, *y, *vx, *vy, *w, *r, *m;
  const std::int32_t* dofs;
  double Lx, Ly;
  const FlatWall* walls;
  explicit ParticleView(const Scene& s)
      : x(s.particles.col(s.p.x).data()),
        y(s.particles.col(s.p.y).data()),
        vx(s.particles.col(s.p.vx).data()),
        vy(s.particles.col(s.p.vy).data()),
        w(s.particles.col(s.p.omega).data()),
        r(s.particles.col(s.p.radius).data()),
        m(s.particles.col(s.p.mass).data()),
        dofs(s.particles.col(s.p.dofs).data()),
        Lx(s.cell.period[0]),
        Ly(s.cell.period[1]),
        walls(s.flat_walls.data()) {}
};

struct Geometry {
  double nx, ny;      // normal, from 1 to 2
  double delta;       // overlap
  double arm1, arm2;  // torque arms r - δ/2 (arm2 = 0 for a wall)
  double vrx, vry;    // YADE's relative velocity at the contact
  double vn_plain;    // (v2 - v1)·n, for viscous damping
  double r2;          // radius of 2 (0 for a wall)
  bool wall;
};

enum class Touch { None, Erase, Contact };

// The geometry of L::width pairs from what their particles give: the
// separation (dx, dy) from 1 to 2 with the periodic image, R = r1 + r2 (a
// wall: r1), the radii (a wall: r2 = 0), v2 - v1 (a wall: its velocity - v1)
// and r1 ω1 + r2 ω2; for a flat wall (`wall` set) the disk centre's distance
// h from it and its normal (wnx, wny) from the disk into the wall, and any
// finite (dx, dy) (its disk-disk arithmetic is selected away).
template <class L>
struct PairGeometry {
  typename L::V nx, ny;      // normal, from 1 to 2
  typename L::V d2, delta;   // |d|² (disk pairs), overlap
  typename L::V arm1, arm2;  // torque arms r - δ/2 (arm2 = 0 for a wall)
  typename L::V vrx, vry;    // YADE's relative velocity at the contact
  typename L::V vn_plain;    // (v2 - v1)·n, for viscous damping
};

// Always inlined: a scalar law's geometry() must fold `wall` away at compile
// time (called out of line it made the Hertz-Mindlin example's step 1.14x
// the built-in law's instead of 1.04-1.09x).
template <class L>
[[gnu::always_inline]] inline PairGeometry<L> pair_geometry(typename L::V dx, typename L::V dy, typename L::V R, typename L::V r1,
                                     typename L::V r2, typename L::V h, typename L::V wnx, typename L::V wny,
                                     typename L::V dvx, typename L::V dvy, typename L::V rw, typename L::M wall) {
  using V = typename L::V;
  const V one = L::set(1.0), half = L::set(0.5), zero = L::set(0.0);
  PairGeometry<L> g;
  g.d2 = dx * dx + dy * dy;
  const V d = L::sqrt(g.d2);
  // One division for the normal and α (YADE divides three times; the
  // products differ from its quotients by an ulp at most).
  const V inv_d = one / d;
  g.nx = L::select(wall, wnx, dx * inv_d);
  g.ny = L::select(wall, wny, dy * inv_d);
  g.delta = L::select(wall, R - h, R - d);
  // α (v2 - v1) + (r1 ω1 + r2 ω2)(n_y, -n_x), α = (r1 + r2)/(r1 + r2 - δ)
  // (YADE's avoidGranularRatcheting; 1 for a wall); rotational branch r,
  // not r - δ/2.
  const V alpha = L::select(wall, one, R * inv_d);
  g.vrx = alpha * dvx + rw * g.ny;
  g.vry = alpha * dvy - rw * g.nx;
  g.vn_plain = dvx * g.nx + dvy * g.ny;
  g.arm1 = r1 - half * g.delta;
  g.arm2 = L::select(wall, zero, r2 - half * g.delta);
  return g;
}

// A pair becomes a contact when (r1 + r2)² - |d|² >= 0 and stops being one
// when δ < 0 (YADE). `was_real`: the pair was a contact last step. One
// contact's pair_geometry.
inline Touch geometry(const ParticleView& P, std::int32_t i, std::int32_t j, std::int32_t sx, std::int32_t sy,
                      bool was_real, Geometry& g) {
  using S = lanes::S;
  g.wall = j < 0;
  PairGeometry<S> q;
  if (!g.wall) {
    const double dx = P.x[j] + sx * P.Lx - P.x[i], dy = P.y[j] + sy * P.Ly - P.y[i];
    const double R = P.r[i] + P.r[j];
    if (!was_real && R * R - (dx * dx + dy * dy) < 0) return Touch::None;
    q = pair_geometry<S>(dx, dy, R, P.r[i], P.r[j], 0.0, 0.0, 0.0, P.vx[j] - P.vx[i], P.vy[j] - P.vy[i],
                         P.r[i] * P.w[i] + P.r[j] * P.w[j], false);
    g.r2 = P.r[j];
  } else {
    const FlatWall& W = P.walls[-j - 1];
    const double h = (P.x[i] - W.point[0]) * W.normal[0] + (P.y[i] - W.point[1]) * W.normal[1];
    if (!was_real && P.r[i] - h < 0) return Touch::None;
    q = pair_geometry<S>(1.0, 0.0, P.r[i], P.r[i], 0.0, h, -W.normal[0], -W.normal[1], W.velocity[0] - P.vx[i],
                         W.velocity[1] - P.vy[i], P.r[i] * P.w[i], true);
    g.r2 = 0.0;
  }
  if (was_real && q.delta < 0) return Touch::Erase;
  g.nx = q.nx;
  g.ny = q.ny;
  g.delta = q.delta;
  g.arm1 = q.arm1;
  g.arm2 = q.arm2;
  g.vrx = q.vrx;
  g.vry = q.vry;
  g.vn_plain = q.vn_plain;
  return Touch::Contact;
}

// The reduced mass of a pair (a particle with blocked x and y counts as
// infinitely heavy; a flat wall too), for the viscous dashpot only: a
// division the undamped law does not pay.
inline double reduced_mass(const ParticleView& P, std::int32_t i, std::int32_t j) {
  if (j < 0) return P.m[i];
  const bool free1 = (P.dofs[i] & (dof::x | dof::y)) != (dof::x | dof::y);
  const bool free2 = (P.dofs[j] & (dof::x | dof::y)) != (dof::x | dof::y);
  return free1 && free2 ? P.m[i] * P.m[j] / (P.m[i] + P.m[j]) : (free1 ? P.m[i] : P.m[j]);
}

// YADE's first-order rotation of the shear force with the contact frame,
// Fs <- Fs - Fs × (0, 0, o), o = n_old × n; not renormalised.
inline void rotate_shear(double& fsx, double& fsy, double o) {
  const double x = fsx - fsy * o, y = fsy + fsx * o;
  fsx = x;
  fsy = y;
}

// Force on 1 and torques from the normal force and the shear force (on 2).
inline void forces(const Geometry& g, double fn, double fsx, double fsy, double& fx, double& fy, double& t1,
                   double& t2) {
  fx = -fn * g.nx - fsx;
  fy = -fn * g.ny - fsy;
  const double cross = g.nx * fy - g.ny * fx;
  t1 = g.arm1 * cross;
  t2 = g.arm2 * cross;
}

}  // namespace gouge::contact
