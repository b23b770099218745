// The tangent stiffnesses of the contacts, for the engines that read them
// (the servo's wall stiffness, the critical timestep, the elastic energy):
// from the contact columns kn and ks of a law that keeps them per contact
// (YADE-style `young`, a nonlinear law), or the one pair of values a law with
// a constant kn declares for all its contacts (Scene::uniform_stiffness).
#pragma once

#include <cstddef>
#include <string>

#include "gouge/error.hpp"
#include "gouge/scene.hpp"

namespace gouge::contact {

// Which of the two the scene has; found once, in an engine's setup().
struct StiffnessColumns {
  ColumnId<double> kn, ks;
  bool uniform = false;
  static StiffnessColumns find(const Scene& s) {
    StiffnessColumns c = of(s.contacts.find<double>("kn"), s.contacts.find<double>("ks"));
    c.uniform = c.uniform && s.uniform_stiffness.set;
    return c;
  }
  // A law's own columns (contact::Columns' kn, ks): uniform where it has none.
  static StiffnessColumns of(ColumnId<double> kn, ColumnId<double> ks) { return {kn, ks, !kn.valid()}; }
  bool available() const { return uniform || (kn.valid() && ks.valid()); }
  // Throws, naming `who`, if the scene's law gives neither.
  void require(const std::string& who) const {
    if (!available())
      throw Error(who + " needs the contacts' stiffnesses: a contact law with contact columns `kn` and `ks`, or one "
                        "with a constant kn (e.g. cundall_strack)");
  }
};

// Raw pointers for one pass (fetch after the collider may have rebuilt the
// table). kn(k), ks(k): of a pair in contact (real > 0) only; a column holds
// 0 for a pair that is not, the uniform value does not.
struct StiffnessView {
  const double *kn_col = nullptr, *ks_col = nullptr;
  double kn_all = 0.0, ks_all = 0.0;
  StiffnessView(const Scene& s, const StiffnessColumns& c) {
    if (c.uniform && !s.uniform_stiffness.set)
      throw Error("internal: a contact law without columns kn and ks did not declare Scene::uniform_stiffness");
    if (c.uniform) {
      kn_all = s.uniform_stiffness.kn;
      ks_all = s.uniform_stiffness.ks;
    } else {
      kn_col = s.contacts.col(c.kn).data();
      ks_col = s.contacts.col(c.ks).data();
    }
  }
  double kn(std::size_t k) const { return kn_col ? kn_col[k] : kn_all; }
  double ks(std::size_t k) const { return ks_col ? ks_col[k] : ks_all; }
};

}  // namespace gouge::contact
