// Plugin entry point: measurements of a sheared layer.
#include "gouge/plugin.hpp"
#include "layer_measurements.hpp"

namespace {
void register_components(gouge::ComponentRegistry& r) {
  using namespace gouge::layer;
  r.add_measurement<ShearLayer>("shear_layer",
                                "friction, stresses, thickness, volume and shear strain, porosity of a sheared layer");
  r.add_measurement<ContactStats>("contact_stats", "coordination number and sliding fraction of the layer's contacts");
  r.add_measurement<SpinEnergy>("spin_energy", "mean spin, kinetic energy and inertial number of the layer");
  r.add_measurement<VelocityProfile>("velocity_profile",
                                     "normalized shear velocity profile across the layer and a localization index");
  r.add_measurement<ContactAverage>("contact_average", "means of per-contact columns (age, µ, θ, ...) over the contacts");
  r.add_measurement<EnergyBalance>("energy_balance",
                                   "work in, elastic and kinetic energy, dissipation and the energy residual");
}
}  // namespace

GOUGE_PLUGIN_EXPORT const gouge::PluginInfo* gouge_plugin_info() {
  static const gouge::PluginInfo info = gouge::make_plugin_info(
      "layer_measurements", "0.1.0", "measurements of a sheared layer: friction, porosity, contacts, profiles, energy",
      &register_components);
  return &info;
}
