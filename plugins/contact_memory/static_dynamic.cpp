#include "contact_memory.hpp"

namespace gouge::memory {

const ParamList& StaticDynamicFriction::params() {
  static const ParamList p = {
      Param::real("mu_static", "", "friction of a sticking contact, µs").at_least(0).may_branch(),
      Param::real("mu_dynamic", "", "friction of a sliding contact, µd (<= µs)").at_least(0).may_branch(),
  };
  return p;
}

StaticDynamicFriction::StaticDynamicFriction(const Params& p, Scene& s)
    : mu_s_(p.real("mu_static")), mu_d_(p.real("mu_dynamic")) {
  if (mu_d_ > mu_s_) throw p.error("mu_dynamic", "the dynamic friction must not exceed the static friction");
  s.contacts.add<double>({"mu", ColumnType::Real, "", "static friction coefficient µs of the contact", true, mu_s_});
  s.contacts.add<double>({"mu_slide", ColumnType::Real, "", "dynamic friction coefficient µd of the contact", true, mu_d_});
}

void StaticDynamicFriction::report(const Scene&, Report& r) const {
  r.add("mu_static", mu_s_, "", "static friction µs");
  r.add("mu_dynamic", mu_d_, "", "dynamic friction µd, from the onset of slip until the contact sticks");
}

}  // namespace gouge::memory
