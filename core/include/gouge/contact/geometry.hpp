// Disk-disk and disk-flat-wall contact geometry with YADE's relative
// velocity (Ig2_Sphere_Sphere_ScGeom in 2D), the rotation of the shear force
// with the contact frame, and a contact's forces and torques. One
// implementation: the scalar laws call it, cundall_strack's batched loop is
// checked against it bit for bit (tests/test_law_reference.cpp).
#pragma once

#include <cmath>
#include <cstdint>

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

// A pair becomes a contact when (r1 + r2)² - |d|² >= 0 and stops being one
// when δ < 0 (YADE). `was_real`: the pair was a contact last step.
inline Touch geometry(const ParticleView& P, std::int32_t i, std::int32_t j, std::int32_t sx, std::int32_t sy,
                      bool was_real, Geometry& g) {
  g.wall = j < 0;
  if (!g.wall) {
    const double dx = P.x[j] + sx * P.Lx - P.x[i], dy = P.y[j] + sy * P.Ly - P.y[i];
    const double R = P.r[i] + P.r[j];
    const double d2 = dx * dx + dy * dy;
    if (!was_real && R * R - d2 < 0) return Touch::None;
    const double d = std::sqrt(d2);
    // One division for the normal and α (YADE divides three times; the
    // products differ from its quotients by an ulp at most).
    const double inv_d = 1.0 / d;
    g.nx = dx * inv_d;
    g.ny = dy * inv_d;
    g.delta = R - d;
    if (was_real && g.delta < 0) return Touch::Erase;
    g.r2 = P.r[j];
    g.arm1 = P.r[i] - 0.5 * g.delta;
    g.arm2 = P.r[j] - 0.5 * g.delta;
    // α (v2 - v1) + (r1 ω1 + r2 ω2)(n_y, -n_x), α = (r1 + r2)/(r1 + r2 - δ)
    // (YADE's avoidGranularRatcheting); rotational branch r, not r - δ/2.
    const double alpha = R * inv_d;
    const double rw = P.r[i] * P.w[i] + P.r[j] * P.w[j];
    g.vrx = alpha * (P.vx[j] - P.vx[i]) + rw * g.ny;
    g.vry = alpha * (P.vy[j] - P.vy[i]) - rw * g.nx;
    g.vn_plain = (P.vx[j] - P.vx[i]) * g.nx + (P.vy[j] - P.vy[i]) * g.ny;
    return Touch::Contact;
  }
  const FlatWall& W = P.walls[-j - 1];
  const double h = (P.x[i] - W.point[0]) * W.normal[0] + (P.y[i] - W.point[1]) * W.normal[1];
  g.delta = P.r[i] - h;
  if (!was_real && g.delta < 0) return Touch::None;
  if (was_real && g.delta < 0) return Touch::Erase;
  g.nx = -W.normal[0];  // from the particle (1) towards the wall (2)
  g.ny = -W.normal[1];
  g.r2 = 0.0;
  g.arm1 = P.r[i] - 0.5 * g.delta;
  g.arm2 = 0.0;
  const double rw = P.r[i] * P.w[i];
  g.vrx = (W.velocity[0] - P.vx[i]) + rw * g.ny;
  g.vry = (W.velocity[1] - P.vy[i]) - rw * g.nx;
  g.vn_plain = (W.velocity[0] - P.vx[i]) * g.nx + (W.velocity[1] - P.vy[i]) * g.ny;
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
