// verlet_collider: keeps the contact table equal to the list of pairs whose
// surfaces are within a skin distance (Verlet list), rebuilt only when some
// particle has moved more than half the skin since the last build. Rows stay
// sorted by (id1, id2, image), and every contact column, including those
// plugins add (shear force, contact age, state), is carried over to the new
// list for pairs that persist: contact history survives rebuilds. Every
// `sort_every` rebuilds it first re-sorts the particle rows in space (strips
// of the cell grid across the long axis: spatial_order), so that neighbours
// stay close in memory as the layer mixes; particles keep their uid, and
// outputs are in uid order.
#pragma once

#include "gouge/engine.hpp"
#include "pair_search.hpp"

namespace gouge::collider {

class VerletCollider final : public Engine {
 public:
  static const ParamList& params();
  VerletCollider(const Params& p, Scene& s);
  Contract contract() const override {
    // It sorts the particle rows in space (particle.order) and rebuilds the
    // contact list, carrying the history of the pairs it keeps.
    return {{res::position, Access::Read}, {res::mass, Access::Read}, {res::contacts, Access::Write},
            {"particle.order", Access::Write}};
  }
  void setup(Scene& s) override;
  void step(Scene& s) override;
  void report(const Scene& s, Report& r) const override;
  void save_state(StateStore& st) const override;
  void load_state(const StateStore& st) override;

  // Rebuilds the pair list now (public for tests).
  void rebuild(Scene& s);

 private:
  bool needs_rebuild(const Scene& s) const;
  void sort_particles(Scene& s);
  double skin_ = 0.0, skin_factor_ = 0.5;
  std::int64_t sort_every_ = 10, rebuilds_ = 0;
  Column<double> ref_x_, ref_y_;  // read every step: aligned as the columns they copy
  std::vector<double> ref_walls_;
  // Reused from one rebuild to the next (see PairSearchScratch).
  PairSearchScratch scratch_;
  std::vector<std::int32_t> from_;  // rows fit in int32 (the pair columns are int32)
  bool built_ = false;
  std::size_t rebuilds_q_ = 0;
};

}  // namespace gouge::collider
