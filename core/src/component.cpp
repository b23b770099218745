#include "gouge/component.hpp"

#include <cmath>

#include "gouge/error.hpp"
#include "gouge/generator.hpp"

namespace gouge {

const char* to_string(ComponentKind k) {
  switch (k) {
    case ComponentKind::Engine: return "engine";
    case ComponentKind::Measurement: return "measurement";
    case ComponentKind::Writer: return "writer";
    case ComponentKind::Generator: return "generator";
  }
  return "?";
}

MassModel parse_mass_model(const std::string& s) {
  if (s == "disk") return MassModel::Disk;
  if (s == "sphere") return MassModel::Sphere;
  throw Error("unknown mass model '" + s + "' (disk or sphere)");
}

void mass_and_inertia(MassModel model, double rho, double r, double thickness, double& m, double& inertia) {
  if (model == MassModel::Disk) {
    m = rho * M_PI * r * r * thickness;
    inertia = 0.5 * m * r * r;
  } else {
    m = rho * 4.0 / 3.0 * M_PI * r * r * r;
    inertia = 0.4 * m * r * r;
  }
}

}  // namespace gouge
