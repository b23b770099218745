// wall_row: a rough rigid wall, a row of disks along x (touching, or at a
// given spacing), optionally with seeded random radii for roughness. The
// disks have blocked DOFs x, y and rotation: they move only with the velocity
// a wall controller gives them, as one rigid body.
#include <cmath>

#include "gouge/generator.hpp"
#include "gouge/random.hpp"
#include "walls.hpp"

namespace gouge::walls {

const ParamList& WallRow::params() {
  static const ParamList p = {
      Param::string("group", "group of the wall disks, e.g. bottom_wall"),
      Param::real("y", "m", "height of the disk centres"),
      Param::real("radius", "m", "disk radius (mean radius with radius_spread)").above(0),
      Param::real("radius_spread", "", "radii uniform in radius·[1 - s, 1 + s] (roughness); 0: equal disks").def("0").bounds(0, 0.9),
      Param::real("x_start", "m", "x of the first disk centre").def("0 m"),
      Param::real("length", "m", "length covered; absent: the periodic length along x").opt().above(0),
      Param::integer("seed", "random seed for the radii").def("1"),
      Param::real("density", "kg/m^3", "density (wall disks are driven kinematically; mass is reported only)").def("2650 kg/m^3").above(0),
      Param::enumeration("mass_model", {"disk", "sphere"}, "mass model").def("disk"),
      Param::real("thickness", "m", "out-of-plane thickness of disks").def("1 m").above(0),
  };
  return p;
}

WallRow::WallRow(const Params& p, Scene& s) : p_(p) {
  if (!p.has("length") && !s.cell.periodic(0))
    throw p.error("length", "give the wall length, or make the domain periodic along x (domain.period_x)");
}

void WallRow::generate(Scene& s) {
  const double L = p_.has("length") ? p_.real("length") : s.cell.period[0];
  const double r0 = p_.real("radius"), spread = p_.real("radius_spread");
  Random rng(static_cast<std::uint64_t>(p_.integer("seed")));
  // Place disks edge to edge; the last one must also clear the first across
  // the periodic boundary, so the radii are rescaled to fill L exactly.
  std::vector<double> radii;
  double total = 0;
  while (total < L) {
    double r = r0 * (1.0 + spread * (2.0 * rng.uniform() - 1.0));
    radii.push_back(r);
    total += 2.0 * r;
  }
  if (total - L > radii.back()) {  // drop the last if it overshoots by more than half
    total -= 2.0 * radii.back();
    radii.pop_back();
  }
  const double scale = L / total;
  std::int32_t g = s.add_group(p_.str("group"));
  MassModel model = parse_mass_model(p_.str("mass_model"));
  std::size_t first = s.particles.append_rows(radii.size());
  double x = p_.real("x_start");
  auto& P = s.particles;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const double r = radii[k] * scale;
    const std::size_t i = first + k;
    x += (k == 0 ? 0.0 : r);
    P.col(s.p.x)[i] = x;
    P.col(s.p.y)[i] = p_.real("y");
    P.col(s.p.radius)[i] = r;
    double m, I;
    mass_and_inertia(model, p_.real("density"), r, p_.real("thickness"), m, I);
    P.col(s.p.mass)[i] = m;
    P.col(s.p.inertia)[i] = I;
    P.col(s.p.group)[i] = g;
    P.col(s.p.dofs)[i] = dof::x | dof::y | dof::rz;
    x += r;
  }
}

}  // namespace gouge::walls
