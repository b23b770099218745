// The Cundall-Strack law for one contact, written plainly: the reference
// form of what cundall_strack.cpp's batched loop computes lanes::W rows at a time
// without branches. It is built from gouge/contact/'s scalar helpers
// (YADE's geometry, the shear rotation, the force and torques) and must give
// the batched form's bits for every row, touching or not, opening, sliding,
// across the period, with flat walls, the YADE stiffness, the viscous
// dashpot and static/dynamic friction: tests/test_law_reference.cpp checks
// it. A change to the law goes into both, and the test says where they part.
//
// It is not used to run simulations (the batched form is 1.2-1.3x faster on
// a sheared layer); it is the statement of the law to read and to copy.
#pragma once

#include <cmath>
#include <cstddef>

#include "gouge/contact.hpp"

namespace gouge::cundall {

// What the law reads per contact besides the pair: µ (the law's constant or
// a friction plugin's column), µ_slide (static/dynamic friction; NaN:
// none) and the cohesion (0: none).
struct ReferenceFriction {
  double mu = 0.0;
  double mu_slide = std::nan("");
  double cohesion = 0.0;
};

// One step of contact row k: the row's state, forces and torques updated in
// place (a contact that opened is marked contact::kOpened, as the batched
// loop leaves it for erase_opened), its energies added to e.
inline void reference_contact(const contact::ColumnPointers& c, std::size_t k, const contact::ParticleView& P,
                              const contact::Stiffness& K, double dt, const ReferenceFriction& f,
                              contact::EnergySums& e) {
  contact::Geometry g;
  double o = 0.0;
  // Geometry; a new contact gets its stiffness, an old one its rotation o.
  if (!contact::begin_contact(c, k, P, K, g, o, e)) return;
  // The springs it formed with: its columns, or the law's constants.
  const double kn = c.kn ? c.kn[k] : K.kn, ks = c.ks ? c.ks[k] : K.ks_ratio * K.kn;
  // The shear force, rotated with the contact frame, then incremented by
  // -ks Δus from the tangential relative velocity.
  double sx = c.fsx[k], sy = c.fsy[k];
  contact::rotate_shear(sx, sy, o);
  const double vn = g.vrx * g.nx + g.vry * g.ny;
  sx -= ks * (g.vrx - vn * g.nx) * dt;
  sy -= ks * (g.vry - vn * g.ny) * dt;
  double fn = kn * g.delta;
  if (K.beta > 0.0) {
    // A linear dashpot, not clipped at zero (LAMMPS's gran/hooke).
    const double cn = 2.0 * K.beta * std::sqrt(contact::reduced_mass(P, c.id1[k], c.id2[k]) * kn);
    e.viscous += cn * g.vn_plain * g.vn_plain * dt;
    fn -= cn * g.vn_plain;
  }
  // Coulomb, compared squared as YADE does; with static/dynamic friction a
  // contact that slid last step, or slides now, is capped at µ_slide (and
  // has no cohesion) until it sticks again.
  const double fn_pos = fn < 0.0 ? 0.0 : fn;
  const double cap_static = fn_pos * f.mu + f.cohesion;
  const double trial2 = sx * sx + sy * sy;
  double cap = cap_static;
  bool slides = trial2 > cap_static * cap_static;
  const bool static_dynamic = !std::isnan(f.mu_slide);
  if (static_dynamic && (c.sliding[k] != 0 || slides)) {
    cap = fn_pos * f.mu_slide;
    slides = trial2 > cap * cap;
  }
  double slip = 0.0;
  if (slides) {
    const double trial = std::sqrt(trial2);
    sx *= cap / trial;
    sy *= cap / trial;
    slip = (trial - cap) / ks;
    e.friction += slip * cap;
  }
  // Sliding as the measurements count it: slipping, or (without
  // static/dynamic friction) at the cap to within 1e-6.
  constexpr double at_cap = (1.0 - 1e-6) * (1.0 - 1e-6);
  const bool at_limit = slides || (!static_dynamic && cap > 0.0 && trial2 >= at_cap * cap * cap);
  c.sliding[k] = at_limit ? 1 : 0;
  contact::store(c, k, g, fn, sx, sy, slip);
}

}  // namespace gouge::cundall
