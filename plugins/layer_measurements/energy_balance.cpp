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
    }
  }
  if (work_ids_.empty())
    throw Error("energy_balance needs the work put into the system: a published quantity named *.work, from a "
                "wall controller (plugin walls, e.g. wall_controller.work) or a body force (plugin body_force, e.g. "
                "body_force.work); "
                "published:" +
                (published.empty() ? std::string(" (none)") : published));
  auto need_i = [&](const char* n) {
    ColumnId<std::int32_t> id = s.contacts.find<std::int32_t>(n);
    if (!id.valid())
      throw Error(std::string("energy_balance needs the contact column `") + n +
                  "` for the elastic energy; it comes from a contact law such as cundall_strack (plugin cundall_strack)");
    return id;
  };
  auto need_r = [&](const char* n) {
    ColumnId<double> id = s.contacts.find<double>(n);
    if (!id.valid())
      throw Error(std::string("energy_balance needs the contact column `") + n +
                  "` for the elastic energy; it comes from a contact law such as cundall_strack (plugin cundall_strack)");
    return id;
  };
  real_ = need_i("real");
  fn_ = need_r("fn");
  fsx_ = need_r("fs_x");
  fsy_ = need_r("fs_y");
  kn_ = need_r("kn");
  ks_ = need_r("ks");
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
  const auto& C = s.contacts;
  const std::int32_t* real = C.col(real_).data();
  const double* fn = C.col(fn_).data();
  const double* fsx = C.col(fsx_).data();
  const double* fsy = C.col(fsy_).data();
  const double* kn = C.col(kn_).data();
  const double* ks = C.col(ks_).data();
  return fixed_order_sum(C.size(), [&](std::size_t k) {
    if (real[k] <= 0) return 0.0;
    double e = kn[k] > 0.0 ? 0.5 * fn[k] * fn[k] / kn[k] : 0.0;
    if (ks[k] > 0.0) e += 0.5 * (fsx[k] * fsx[k] + fsy[k] * fsy[k]) / ks[k];
    return e;
  });
}

double EnergyBalance::kinetic(const Scene& s) const { return free_kinetic_energy(s); }

std::vector<SeriesSpec> EnergyBalance::series() const {
  return {
      {prefix_ + "work_in", "J", "work done on the system: " + work_names_},
      {prefix_ + "elastic_energy", "J", "Σ over real contacts ½ fn²/kn + ½ |fs|²/ks"},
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
