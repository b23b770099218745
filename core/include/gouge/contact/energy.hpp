// A contact law's energies: what it publishes, how its per-step sums are
// added, and the linear springs' elastic energy.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "gouge/contact/blocks.hpp"
#include "gouge/contact/columns.hpp"
#include "gouge/contact/stiffness.hpp"
#include "gouge/contact/stiffness_view.hpp"
#include "gouge/params.hpp"
#include "gouge/reduce.hpp"
#include "gouge/scene.hpp"

namespace gouge::contact {

// A contact law's energy account: the quantities every law publishes,
//   <label>.friction_dissipation, .viscous_dissipation   J, summed each step
//   <label>.onset_work     J, the elastic energy contacts already had when detected
//   <label>.elastic_energy J, the energy in the law's springs now: computed when
//                          read (Scene::publish_computed) by the law's own rule,
//                          so energy_balance needs no knowledge of the law
//   <wall>.force_x, .force_y, .work   per flat wall
//   contact_law.kn_typical N/m, what the wall controller turns into the stiffness number κ
// and a law may publish more dissipations of its own (`<label>.<what>_dissipation`:
// energy_balance sums every quantity so named).
struct EnergyQuantities {
  std::size_t friction = 0, viscous = 0, onset = 0, elastic = 0;
  // Per flat wall: `<name>.force_x`, `.force_y` and `.work` (the work the wall
  // does on the particles; a moving flat wall feeds the energy balance).
  std::vector<std::size_t> wall_fx, wall_fy, wall_work;
  // `elastic(scene)` returns the law's stored elastic energy (J);
  // `kn_typical` the normal stiffness of a typical contact (N/m).
  void publish(Scene& s, const Params& p, double kn_typical, std::function<double(const Scene&)> elastic_energy) {
    const std::string& l = p.label();
    friction = s.publish(l + ".friction_dissipation", "J", "energy dissipated by slip at contacts since the start", l);
    viscous =
        s.publish(l + ".viscous_dissipation", "J", "energy dissipated by viscous normal damping since the start", l);
    onset = s.publish(l + ".onset_work", "J",
                      "elastic energy that contacts already had when detected (the leapfrog's discrete onset; "
                      "large at step 1 for a loaded packing)",
                      l);
    elastic = s.publish_computed(l + ".elastic_energy", "J", "elastic energy stored in the contacts now", l,
                                 std::move(elastic_energy));
    for (const auto& w : s.flat_walls) {
      wall_fx.push_back(
          s.publish(w.name + ".force_x", "N", "force of the particles on flat wall " + w.name + ", x", l));
      wall_fy.push_back(
          s.publish(w.name + ".force_y", "N", "force of the particles on flat wall " + w.name + ", y", l));
      wall_work.push_back(
          s.publish(w.name + ".work", "J", "work flat wall " + w.name + " has done on the particles", l));
    }
    // One contact law per scene: the name does not carry the label.
    const std::size_t q_kn =
        s.publish("contact_law.kn_typical", "N/m", "typical normal stiffness (kn, or E times the mean radius)", l);
    s.quantities[q_kn].value = kn_typical;
  }
  // The linear laws' form: E times the mean radius (or kn), ½ fn²/kn + ½ |fs|²/ks.
  void publish(Scene& s, const Params& p, const Stiffness& k, const Columns& c) {
    publish(s, p, k.self(mean_radius(s)), [c](const Scene& sc) { return linear_elastic_energy(sc, c); });
  }
  // Adds this step's energies (for_each_contact's sums) and the flat walls' work.
  void add(Scene& s, const EnergySums& e) const;

  static double mean_radius(const Scene& s) {
    const auto& r = s.particles.col(s.p.radius);
    double rsum = 0;
    for (double ri : r) rsum += ri;
    return r.empty() ? 0.0 : rsum / static_cast<double>(r.size());
  }
  static double linear_elastic_energy(const Scene& s, const Columns& c);
};

// ½ fn²/kn + ½ |fs|²/ks over the contacts, summed in row order: the
// energy of linear springs (kn, ks constant over the contact's life).
inline double EnergyQuantities::linear_elastic_energy(const Scene& s, const Columns& c) {
  const auto& C = s.contacts;
  const std::int8_t* real = C.col(c.real).data();
  const double* fn = C.col(c.fn).data();
  const double* fsx = C.col(c.fsx).data();
  const double* fsy = C.col(c.fsy).data();
  const StiffnessView k_of(s, StiffnessColumns::of(c.kn, c.ks));
  return fixed_order_sum(C.size(), [&](std::size_t k) {
    if (real[k] <= 0) return 0.0;
    const double kn = k_of.kn(k), ks = k_of.ks(k);
    double e = kn > 0.0 ? 0.5 * fn[k] * fn[k] / kn : 0.0;
    if (ks > 0.0) e += 0.5 * (fsx[k] * fsx[k] + fsy[k] * fsy[k]) / ks;
    return e;
  });
}

inline void EnergyQuantities::add(Scene& s, const EnergySums& e) const {
  s.quantities[friction].value += e.friction;
  s.quantities[viscous].value += e.viscous;
  s.quantities[onset].value += e.onset;
  // Flat walls move with their imposed velocity this step (newton moves them).
  for (std::size_t w = 0; w < wall_fx.size(); ++w) {
    const FlatWall& W = s.flat_walls[w];
    s.quantities[wall_fx[w]].value = W.force[0];
    s.quantities[wall_fy[w]].value = W.force[1];
    s.quantities[wall_work[w]].value -= (W.force[0] * W.velocity[0] + W.force[1] * W.velocity[1]) * s.dt;
  }
}

}  // namespace gouge::contact
