// newton: the leapfrog integrator of YADE's NewtonIntegrator, reduced to 2D
// (docs/formulation.md):
//
//   a = F/m;  a <- a (1 - λ sign(a (v + dt a / 2)))   (Cundall local damping, per DOF)
//   v <- v + dt a;  x <- x + dt v
//
// and the same about z with T/I and ω. A blocked DOF gets no acceleration and
// keeps the velocity it was given (that is how velocity-driven walls move).
// sign(0) = 0.
//
// Rolling restriction (Morgan's "% rolling", a proxy for grain angularity),
// `rolling` = f from 1 (free rolling) to 0 (no rolling):
//   method damping: rotational local damping λ_rot = 1 - f
//   method scaling: ω <- f (ω + dt a_rot), i.e. every rotation increment scaled by f
//   f = 0 (either method): rotations fixed, ω = 0.
//
// damping_frame shear_flow: the translational damping opposes v - v_flow(y)
// instead of v, with v_flow linear between the mean velocities of two wall
// groups at their mean heights: grains carried along by the shear are not
// dragged (local damping in the absolute frame biases µf by dragging the
// grains that move with the wall). Rotations keep the absolute frame.
//
// It publishes `<label>.damping_dissipation`: the energy the local damping
// and the rolling restriction removed, Σ -F_d · (v_old + v_new)/2 dt, which
// makes the kinetic-energy bookkeeping of the leapfrog exact.
#pragma once

#include "gouge/balance.hpp"
#include "gouge/engine.hpp"

namespace gouge::integrator {

class Newton final : public Engine {
 public:
  enum class Rolling { Damping, Scaling };
  static const ParamList& params();
  Newton(const Params& p, Scene& s);
  Contract contract() const override;
  void step(Scene& s) override;
  void report(const Scene& s, Report& r) const override;
  void save_state(StateStore& st) const override;
  void load_state(const StateStore& st) override;

 private:
  double damping_;
  double rot_damping_;  // Cundall damping of rotations outside the rolling restriction
  double rolling_;
  Rolling method_;
  std::int32_t rolling_group_ = -1;  // -1: all particles
  // damping_frame shear_flow: the wall groups (base, moving), their member
  // rows and mean height and velocity this step.
  void update_flow(const Scene& s);
  std::vector<std::int32_t> flow_groups_;
  std::vector<std::int32_t> flow_members_[2];
  std::uint64_t members_generation_ = ~std::uint64_t{0};
  double flow_y_[2] = {0, 0}, flow_vx_[2] = {0, 0}, flow_vy_[2] = {0, 0};
  std::size_t dissipation_q_ = 0;
  // The particles in the scene's blocks of kParticleBlock (128) for the
  // dissipation's sum, through the scene's partition (Scene::particle_split),
  // which the force reduction before it uses too: 16 blocks at 2e3 disks,
  // enough for the split to follow the threads' speeds (with kSumBlock's
  // 1024, ten blocks at 1e4: an even split, and two threads gave 1.2x).
  static constexpr std::size_t kBlock = kParticleBlock;
};

}  // namespace gouge::integrator
