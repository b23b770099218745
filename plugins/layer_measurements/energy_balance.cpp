#include <cmath>

#include "gouge/energy.hpp"
#include "gouge/error.hpp"
#include "gouge/reduce.hpp"
#include "layer_measurements.hpp"

namespace gouge::layer {

namespace {
bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}
}  // namespace

const ParamList& EnergyBalance::params() {
  static const ParamList p = {
      Param::string("prefix", "prefix of the series names").def(""),
  };
  return p;
}

EnergyBalance::EnergyBalance(const Params& p, const Scene&) : prefix_(p.str("prefix")) {}

void EnergyBalance::setup(const Scene& s) {
  // Engines publish in their constructor or setup, both before this.
  std::string published;
  for (std::size_t i = 0; i < s.quantities.size(); ++i) {
    const std::string& n = s.quantities[i].name;
    published += " " + n;
    // Inputs: "<label>.work" (walls, body forces) and "<label>.<what>_work"
    // (e.g. the energy a contact law's discrete contact onset brings in).
    if (ends_with(n, ".work") || ends_with(n, "_work")) {
      work_ids_.push_back(i);
      work_names_ += (work_names_.empty() ? "" : " + ") + n;
    } else if (ends_with(n, "_dissipation")) {
      diss_ids_.push_back(i);
      diss_names_ += (diss_names_.empty() ? "" : " + ") + n;
    } else if (ends_with(n, ".elastic_energy")) {
      elastic_ids_.push_back(i);
      elastic_names_ += (elastic_names_.empty() ? "" : " + ") + n;
    }
  }
  if (work_ids_.empty())
    throw Error("energy_balance needs the work put into the system: a published quantity named *.work, from a "
                "wall controller (plugin walls, e.g. wall_controller.work) or a body force (plugin body_force, e.g. "
                "body_force.work); "
                "published:" +
                (published.empty() ? std::string(" (none)") : published));
  // The elastic energy is the contact law's own: only it knows its springs.
  if (elastic_ids_.empty())
    throw Error("energy_balance needs the elastic energy stored in the contacts: a published quantity named "
                "*.elastic_energy, from a contact law (e.g. cundall_strack.elastic_energy; a law built on "
                "gouge/contact/energy.hpp publishes it); published:" +
                (published.empty() ? std::string(" (none)") : published));
  // Reference: the state as loaded (before step 0), the same for a resumed run.
  w0_ = sum_of(s, work_ids_);
  d0_ = sum_of(s, diss_ids_);
  el0_ = elastic(s);
  k0_ = kinetic(s);
}

double EnergyBalance::sum_of(const Scene& s, const std::vector<std::size_t>& ids) const {
  double v = 0.0;
  for (std::size_t i : ids) v += s.quantities[i].value;
  return v;
}

double EnergyBalance::elastic(const Scene& s) const {
  double e = 0.0;
  for (std::size_t i : elastic_ids_) e += s.quantity_value(i);
  return e;
}

double EnergyBalance::kinetic(const Scene& s) const { return free_kinetic_energy(s); }

std::vector<SeriesSpec> EnergyBalance::series() const {
  return {
      {prefix_ + "work_in", "J", "work done on the system: " + work_names_},
      {prefix_ + "elastic_energy", "J", "elastic energy in the contacts: " + elastic_names_},
      {prefix_ + "dissipation", "J", "energy dissipated: " + (diss_names_.empty() ? std::string("(none published)") : diss_names_)},
      {prefix_ + "kinetic_energy_all", "J", "½ m v² of particles with free translation + ½ I ω² of free rotation"},
      {prefix_ + "energy_residual", "J", "ΔW - (ΔE_el + ΔE_k + ΔD) since the start; 0 for exact bookkeeping"},
      {prefix_ + "energy_residual_relative", "", "energy_residual / |ΔW| (NaN while ΔW = 0)"},
  };
}

void EnergyBalance::sample(const Scene& s, double* out) const {
  const double W = sum_of(s, work_ids_), D = sum_of(s, diss_ids_);
  const double El = elastic(s), K = kinetic(s);
  const double dW = W - w0_;
  const double res = dW - ((El - el0_) + (K - k0_) + (D - d0_));
  out[0] = W;
  out[1] = El;
  out[2] = D;
  out[3] = K;
  out[4] = res;
  out[5] = dW != 0.0 ? res / std::fabs(dW) : kNaN;
}

}  // namespace gouge::layer
