// Measurements of a sheared granular layer between a moving rough wall
// (group `wall`, default "top_wall") and a fixed base (group `base`, default
// "bottom_wall"), both rows of blocked disks (walls plugin). "Layer
// particles" are all particles in neither group.
//
// Notation (all sampled at the end of a step; forces are those of the step
// just done, velocities are leapfrog half-step values):
//   Fw = (Σ fx, Σ fy) over the wall disks, Fb the same over the base disks
//   dir = +1 if the wall is above the base (mean y at setup), else -1
//   s = +1: the shear direction is +x (friction > 0 when the wall is sheared
//       towards +x; shearing towards -x gives friction < 0)
//   L = period_x, t = out-of-plane thickness (param `thickness`)
//   ȳw, ȳb, x̄w, v̄w, v̄b: mean y, x, vx of the wall / base disks; r̄w, r̄b mean radii
//   surfaces: y_base = ȳb + dir r̄b, y_wall = ȳw - dir r̄w
//   h = dir (ȳw - ȳb) - r̄w - r̄b                       (layer thickness)
//   h0, x̄w0: h and x̄w at setup (the initial state, before step 0)
//
// shear_layer
//   N = dir Fw_y,  friction = -s Fw_x / N  (NaN if N = 0)
//   Nb = -dir Fb_y, friction_bottom = s Fb_x / Nb  (NaN if Nb = 0)
//   normal_stress = N/(L t), shear_stress = -s Fw_x/(L t)
//   volume_strain = (h - h0)/h0: in 2D at fixed period the volume strain is the
//       thickness strain (< 0 compaction, > 0 dilation)
//   shear_strain = (x̄w - x̄w0)/h0
//   porosity = 1 - Σ π r² / (L h), the sum over layer disks whose centre lies
//       between the two wall surfaces (disks are counted whole)
//
// contact_stats (needs contact columns `real`, `sliding`: cundall_strack)
//   over real contacts touching at least one layer particle:
//   contacts = their number
//   coordination = Σ over layer particles of their real contacts / (number of
//       layer particles) = (2 C_ll + C_lw)/n_layer, C_ll: layer-layer,
//       C_lw: layer with a wall disk or a flat wall
//   sliding_fraction = (those with sliding = 1)/contacts
//
// spin_energy
//   mean_spin = mean |ω| of layer particles
//   kinetic_energy = Σ_layer ½ m v² + ½ I ω²
//   inertial_number I = γ̇ d̄ / sqrt(σ/ρ), γ̇ = |v̄w - v̄b|/h, d̄ = mean 2r of
//       layer particles, ρ = Σ m / Σ π r² t (layer), σ = |N|/(L t); NaN if σ = 0
//
// velocity_profile (B_n = `bins` slabs of equal height between the surfaces)
//   vprofile_kk = (mean vx of layer particles with centre in slab k - v̄b)/(v̄w - v̄b)
//       (NaN if the slab is empty or v̄w = v̄b); slab k holds
//       k/B_n <= dir (y - y_base)/h < (k+1)/B_n (the top slab includes 1)
//   localization: the normalized profile with v = 0 at the base (u = 0) and
//       1 at the wall (u = 1), sampled at slab centres u_k = (k + ½)/B_n
//       (empty slabs skipped), gives intervals of shear rate g_i = |Δv|/Δu_i;
//       the participation ratio PR = (Σ g_i Δu_i)² / Σ g_i² Δu_i is 1 for
//       uniform shear and Δu when all the shear is in one interval;
//       localization = (1 - PR)/(1 - 1/B_n), clipped to [0, 1]: 0 uniform
//       shear, 1 all shear within one slab. NaN if v̄w = v̄b or every slab is empty.
//       Fluctuations of an instantaneous profile add increments and raise
//       the index: for a steady value, average the profiles over samples and
//       apply the definition to the mean profile.
//
// energy_balance (needs a contact law that publishes `<label>.elastic_energy`)
//   work_in = Σ published quantities named *.work (e.g. wall_controller.work,
//       body_force.work: `<engine label>.work`)
//   dissipation = Σ published quantities named *_dissipation
//       (e.g. newton.damping_dissipation, cundall_strack.friction_dissipation)
//   elastic_energy = Σ published quantities named *.elastic_energy: each
//       contact law's own (gouge/contact/energy.hpp; ½ fn²/kn + ½ |fs|²/ks
//       for the linear laws, (2/5) kn_h δ^2.5 + ... for a Hertzian one)
//   kinetic_energy_all = Σ ½ m v² over particles whose x and y are not both
//       blocked + Σ ½ I ω² over particles whose rotation is not blocked
//   energy_residual = ΔW - (ΔE_el + ΔE_k + ΔD), Δ: change since setup (the
//       initial state; published quantities at their initial values)
//   energy_residual_relative = energy_residual/|ΔW| (NaN if ΔW = 0)
//   The work of flat walls is published by the contact law
//   (`<wall name>.work`, cundall_strack) and counted in work_in.
//
// Nothing here keeps state that changes during a run: reference values are
// computed in setup() from the scene as loaded, which is the same for a fresh
// and a resumed run, so a restart reproduces the series exactly.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "gouge/measurement.hpp"

namespace gouge::layer {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kShearSign = 1.0;  // s: the shear direction is +x

// A group named by parameter `key`. With allow_empty, "" means "no such group"
// (returns -1); otherwise the group must exist and have at least one particle.
std::int32_t resolve_group(const Params& p, const Scene& s, const std::string& key, bool allow_empty);

// Sums over the wall and base disks (one serial pass).
struct WallState {
  double x_wall = 0, y_wall = 0, vx_wall = 0, r_wall = 0, fx_wall = 0, fy_wall = 0;
  double x_base = 0, y_base = 0, vx_base = 0, r_base = 0, fx_base = 0, fy_base = 0;
};

// The wall/base pair of a measurement: parameters `wall` and `base`.
class Walls {
 public:
  static ParamList params();  // wall, base
  Walls(const Params& p, const Scene& s);
  void setup(const Scene& s);  // dir, h0, x̄w0 from the initial state
  WallState state(const Scene& s) const;
  double thickness(const WallState& w) const { return dir_ * (w.y_wall - w.y_base) - w.r_wall - w.r_base; }
  double base_surface(const WallState& w) const { return w.y_base + dir_ * w.r_base; }
  double wall_surface(const WallState& w) const { return w.y_wall - dir_ * w.r_wall; }
  bool in_layer(std::int32_t g) const { return g != wall_ && g != base_; }
  std::int32_t wall() const { return wall_; }
  std::int32_t base() const { return base_; }
  double dir() const { return dir_; }
  double h0() const { return h0_; }
  double x0() const { return x0_; }

 private:
  std::int32_t wall_, base_;
  double dir_ = 1, h0_ = 0, x0_ = 0;
};

// period_x, or an error on parameter `key` if the domain is not periodic in x.
double require_period_x(const Params& p, const Scene& s, const std::string& key);

class ShearLayer final : public Measurement {
 public:
  static const ParamList& params();
  ShearLayer(const Params& p, const Scene& s);
  void setup(const Scene& s) override;
  std::vector<SeriesSpec> series() const override;
  void sample(const Scene& s, double* out) const override;

 private:
  std::string prefix_;
  Walls walls_;
  double length_, thickness_;
};

class ContactStats final : public Measurement {
 public:
  static const ParamList& params();
  ContactStats(const Params& p, const Scene& s);
  void setup(const Scene& s) override;
  std::vector<SeriesSpec> series() const override;
  void sample(const Scene& s, double* out) const override;

 private:
  std::string prefix_;
  std::int32_t wall_, base_;  // -1: none
  ColumnId<std::int8_t> real_, sliding_;
};

class SpinEnergy final : public Measurement {
 public:
  static const ParamList& params();
  SpinEnergy(const Params& p, const Scene& s);
  void setup(const Scene& s) override;
  std::vector<SeriesSpec> series() const override;
  void sample(const Scene& s, double* out) const override;

 private:
  std::string prefix_;
  Walls walls_;
  double length_, thickness_;
};

class VelocityProfile final : public Measurement {
 public:
  static const ParamList& params();
  VelocityProfile(const Params& p, const Scene& s);
  void setup(const Scene& s) override;
  std::vector<SeriesSpec> series() const override;
  void sample(const Scene& s, double* out) const override;

 private:
  std::string prefix_;
  Walls walls_;
  std::size_t bins_;
};

class EnergyBalance final : public Measurement {
 public:
  static const ParamList& params();
  EnergyBalance(const Params& p, const Scene& s);
  void setup(const Scene& s) override;
  std::vector<SeriesSpec> series() const override;
  void sample(const Scene& s, double* out) const override;

 private:
  double elastic(const Scene& s) const;
  double kinetic(const Scene& s) const;
  double sum_of(const Scene& s, const std::vector<std::size_t>& ids) const;
  std::string prefix_;
  std::vector<std::size_t> work_ids_, diss_ids_, elastic_ids_;
  std::string work_names_, diss_names_, elastic_names_;
  double w0_ = 0, d0_ = 0, el0_ = 0, k0_ = 0;
};

// contact_average: the mean of per-contact columns over the real contacts
// (real = 1), e.g. [age, mu] of contact_healing or [theta, slip_rate, mu] of
// rate_state_contacts. Series `mean_<column>`; NaN when there is no contact.
class ContactAverage final : public Measurement {
 public:
  static const ParamList& params();
  ContactAverage(const Params& p, const Scene& s);
  void setup(const Scene& s) override;
  std::vector<SeriesSpec> series() const override;
  void sample(const Scene& s, double* out) const override;

 private:
  std::string prefix_;
  std::vector<std::string> names_;
  std::vector<ColumnId<double>> cols_;
  std::vector<SeriesSpec> specs_;
  ColumnId<std::int8_t> real_;
  SourceLoc where_;
};

}  // namespace gouge::layer
