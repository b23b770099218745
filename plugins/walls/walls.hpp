// Rough walls and the wall controller of a sheared layer.
#pragma once

#include "gouge/contact/stiffness_view.hpp"
#include "gouge/engine.hpp"
#include "gouge/generator.hpp"
#include "velocity_program.hpp"

namespace gouge::walls {

class WallRow final : public Generator {
 public:
  static const ParamList& params();
  WallRow(const Params& p, Scene& s);
  void generate(Scene& s) override;

 private:
  Params p_;
};

// wall_controller: drives the moving wall (a group of blocked disks) of a
// sheared layer against a fixed base wall.
//   normal: constant normal stress σn, by a servo (velocity proportional to
//           the force error over the wall's contact stiffness, capped; a
//           viscous dashpot's force is left out of the error) or by a
//           constant force on a free wall of given mass;
//   shear:  a velocity program of segments (velocity with duration,
//           displacement or strain; 0 is a hold).
// It publishes the wall's force, displacement, thickness, strain and the work
// it does on the layer.
class WallController final : public Engine {
 public:
  static const ParamList& params();
  static const char* example() {
    return "{normal_stress: 40 MPa, max_normal_velocity: 1 um/s, program: [{velocity: 0.1 um/s, strain: 1.5}]}";
  }
  WallController(const Params& p, Scene& s);
  Contract contract() const override;
  void setup(Scene& s) override;
  void step(Scene& s) override;
  void report(const Scene& s, Report& r) const override;
  bool may_stop_run() const override { return stop_at_end_; }
  double progress(const Scene& s) const override;
  void save_state(StateStore& st) const override;
  void load_state(const StateStore& st) override;
  void branch(Scene& s) override;

 private:
  double mean_y(const Scene& s, const std::vector<std::int32_t>& members) const;
  double viscous_force_y(const Scene& s, std::size_t k, bool wall_is_1, const contact::StiffnessView& stiff) const;
  void find_members(const Scene& s) const;
  std::string label_;
  std::int32_t wall_group_, base_group_;
  mutable std::vector<std::int32_t> wall_, base_;  // member rows, in uid order
  mutable std::uint64_t members_generation_ = 0;   // scene.particles_generation they were found at
  // Contact rows with exactly one particle in the wall group (the servo's
  // stiffness sum), ascending, and the contacts_generation they were found at.
  std::vector<std::int32_t> wall_rows_;
  std::uint64_t wall_rows_generation_ = ~std::uint64_t{0};
  double sigma_n_, thickness_, length_ = 0;
  bool servo_;
  double gain_, vmax_, wall_mass_, wall_damping_;
  double r_wall_ = 0, r_base_ = 0;  // mean radii, to turn centre lines into surfaces
  double direction_ = 1;            // +1 if the wall is above the base
  VelocityProgram program_;
  bool stop_at_end_;
  // State
  bool started_ = false;
  double h0_ = 0, displacement_ = 0, work_ = 0, v_normal_ = 0, vx_prev_ = 0;
  ColumnId<double> fn_;
  contact::StiffnessColumns stiffness_;
  ColumnId<std::int8_t> real_;
  std::size_t viscous_q_ = Scene::npos;  // the contact law's viscous dissipation, if it publishes one
  struct Q {
    std::size_t fx, fy, base_fx, base_fy, displacement, thickness, strain, work, v_shear, v_normal, segment, sigma_target,
        sigma_n;
  } q_{};
};

}  // namespace gouge::walls
