#include "gouge/error.hpp"
#include "packing.hpp"

namespace gouge::packing {

ParamList Material::params() {
  return {
      Param::real("density", "kg/m^3", "material density (before density scaling)").above(0),
      Param::enumeration("mass_model", {"disk", "sphere"}, "disk: m = ρπr²t, I = ½mr²; sphere: as YADE").def("disk"),
      Param::real("thickness", "m", "out-of-plane thickness t of disks").def("1 m").above(0),
      Param::real("density_scale", "", "mass scaling factor (masses and inertias multiplied by it)").def("1").above(0),
      Param::string("blocked_dofs", "blocked degrees of freedom, letters of xyzXYZ").def(""),
  };
}

Material::Material(const Params& p)
    : density(p.real("density")),
      thickness(p.real("thickness")),
      density_scale(p.real("density_scale")),
      model(parse_mass_model(p.str("mass_model"))) {
  try {
    dofs = dof::parse(p.str("blocked_dofs"));
  } catch (const Error& e) {
    throw p.error("blocked_dofs", e.what());
  }
}

std::size_t Material::add(Scene& s, std::int32_t group, double x, double y, double r) const {
  const std::size_t i = s.particles.append_rows(1);
  auto& P = s.particles;
  P.col(s.p.x)[i] = x;
  P.col(s.p.y)[i] = y;
  P.col(s.p.radius)[i] = r;
  double m, I;
  mass_and_inertia(model, density, r, thickness, m, I);
  P.col(s.p.mass)[i] = m * density_scale;
  P.col(s.p.inertia)[i] = I * density_scale;
  P.col(s.p.group)[i] = group;
  P.col(s.p.dofs)[i] = dofs;
  return i;
}

}  // namespace gouge::packing
