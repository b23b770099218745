// A contact's step from start to end, for a law's per-contact loop: clear
// the row's scratch, compute the geometry, mark a contact that opened
// (erase_opened() then resets its history), form a new contact or rotate an
// existing one's shear force; at the end store the new state and forces.
#pragma once

#include <cstddef>
#include <cstdint>

#include "gouge/contact/blocks.hpp"
#include "gouge/contact/columns.hpp"
#include "gouge/contact/geometry.hpp"
#include "gouge/contact/stiffness.hpp"

namespace gouge::contact {

// The generic start of a contact's step: false when the pair is not in
// contact this step. Otherwise `formed` says whether the contact formed this
// step (real is set to 1 and the shear force to 0: the law sets its
// stiffnesses and counts its onset energy) and `o` is the sine of the
// normal's rotation since the last step (0 for a new contact).
inline bool touch(const ColumnPointers& c, std::size_t k, const ParticleView& P, Geometry& g, double& o, bool& formed) {
  c.fx[k] = c.fy[k] = c.t1[k] = c.t2[k] = 0.0;
  const Touch t = geometry(P, c.id1[k], c.id2[k], c.shx[k], c.shy[k], c.real[k] != 0, g);
  if (t == Touch::None) return false;
  if (t == Touch::Erase) {
    c.real[k] = kOpened;
    return false;
  }
  formed = !c.real[k];
  if (formed) {
    c.real[k] = 1;
    c.fsx[k] = c.fsy[k] = 0.0;
    o = 0.0;
  } else {
    o = c.nx[k] * g.ny - c.ny[k] * g.nx;
  }
  return true;
}

// touch() for the linear laws: a new contact gets its springs (fixed for
// its life, YADE's Ip2 runs once; stored where the law has stiffness
// columns) and its onset energy ½ kn δ² counted.
inline bool begin_contact(const ColumnPointers& c, std::size_t k, const ParticleView& P, const Stiffness& K,
                          Geometry& g, double& o, EnergySums& e) {
  bool formed = false;
  if (!touch(c, k, P, g, o, formed)) return false;
  if (formed) {
    const double kn = K.normal(P.r[c.id1[k]], g.r2, g.wall);
    if (c.kn) {
      c.kn[k] = kn;
      c.ks[k] = K.ks_ratio * kn;
    }
    e.onset += 0.5 * kn * g.delta * g.delta;
  }
  return true;
}

// Stores a contact's new state (its normal becomes next step's n_old) and
// its forces and torques.
inline void store(const ColumnPointers& c, std::size_t k, const Geometry& g, double fn, double sx, double sy,
                  double slip) {
  c.fsx[k] = sx;
  c.fsy[k] = sy;
  c.nx[k] = g.nx;
  c.ny[k] = g.ny;
  c.fn[k] = fn;
  c.slip[k] = slip;
  forces(g, fn, sx, sy, c.fx[k], c.fy[k], c.t1[k], c.t2[k]);
}

}  // namespace gouge::contact
