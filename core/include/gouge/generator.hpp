// Generators create particles: inline lists, packings, imported files.
#pragma once

#include "gouge/component.hpp"
#include "gouge/scene.hpp"

namespace gouge {

class Generator : public Component {
 public:
  // Appends particles (and groups) to the scene.
  virtual void generate(Scene&) = 0;
  // Derived numbers printed at start (e.g. the mass scaling applied).
  virtual void report(const Scene&, Report&) const {}
};

// Mass models for disks of radius r and density rho.
//   disk:   m = rho π r² t,     I = ½ m r²   (a 2D disk of thickness t)
//   sphere: m = rho 4/3 π r³,   I = 2/5 m r² (as YADE's spheres)
enum class MassModel { Disk, Sphere };
MassModel parse_mass_model(const std::string& s);
void mass_and_inertia(MassModel model, double rho, double r, double thickness, double& m, double& inertia);

}  // namespace gouge
