// The linear stiffness rule of the built-in laws (YADE's Ip2_FrictMat): its
// parameters and the stiffness of a contact when it forms. A law with
// another rule (Hertz-Mindlin, docs/examples/hertz_mindlin) does not use it.
#pragma once

#include <cmath>

#include "gouge/params.hpp"

namespace gouge::contact {

inline ParamList stiffness_params() {
  return {
      Param::real("young", "Pa", "YADE-style stiffness: kn = 2 E r1 r2/(r1 + r2) (disk-wall: 2 E r); give this or kn")
          .opt()
          .above(0),
      Param::real("kn", "N/m", "constant normal stiffness; give this or young").opt().above(0),
      Param::real("ks_ratio", "", "ks/kn (YADE's FrictMat.poisson)").def("1").at_least(0),
      Param::real("restitution", "", "normal restitution coefficient of viscous damping; absent: no viscous damping")
          .opt()
          .above(0)
          .at_most(1),
  };
}

// kn fixed when a contact forms (YADE's Ip2 runs once); ks = ratio · kn.
struct Stiffness {
  bool young = false;
  double E = 0, kn = 0, ks_ratio = 1;
  double beta = 0;  // viscous damping ratio from the restitution coefficient; 0: none

  explicit Stiffness(const Params& p) {
    const bool has_e = p.has("young"), has_k = p.has("kn");
    if (has_e == has_k)
      throw p.error(has_e ? "kn" : "young", "give exactly one of `young` (YADE-style) or `kn` (constant)");
    young = has_e;
    E = has_e ? p.real("young") : 0.0;
    kn = has_k ? p.real("kn") : 0.0;
    ks_ratio = p.real("ks_ratio");
    if (p.has("restitution")) {
      const double e = p.real("restitution");
      const double le = std::log(e);
      beta = e >= 1.0 ? 0.0 : -le / std::sqrt(M_PI * M_PI + le * le);
    }
  }
  double normal(double r1, double r2, bool wall) const {
    if (!young) return kn;
    return wall ? 2.0 * E * r1 : 2.0 * E * r1 * r2 / (r1 + r2);
  }
  // Normal stiffness of a contact with an equal disk (for estimates).
  double self(double r) const { return young ? E * r : kn; }
};

}  // namespace gouge::contact
