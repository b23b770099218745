// The stability guard: checks, every `run.guard_every` steps, that the run is
// still physics and stops it loudly when it is not. A DEM run that goes
// unstable does not crash by itself: it writes garbage at full speed (an
// explicit integrator above its critical timestep gains energy every step).
// The guard names the step, the particle or contact, the quantity and the
// likely cause. Checks, cheapest first:
//   1. non-finite positions or velocities;
//   2. dt above the current critical estimate (unless allow_supercritical_dt);
//   3. overlaps beyond `run.max_overlap` of the smaller radius;
//   4. energy runaway: kinetic + stored elastic energy exceeding
//      `run.energy_guard` x (its reference value + the springs of the
//      overlaps found at the first step + |work done since|).
// Each check is O(particles + contacts) and runs every guard_every steps, so
// it costs a fraction of a percent of stepping.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "gouge/error.hpp"

namespace gouge {

class Simulation;
struct Report;

// Thrown by the guard; the run loop writes the failed state beside the last
// good checkpoint (see run_loop.hpp) and the runner exits non-zero.
class GuardError : public Error {
 public:
  using Error::Error;
};

struct GuardSettings {
  double max_overlap = 0.6;   // fraction of the smaller radius; 0 = off
  double energy_factor = 2.0; // energy runaway threshold; 0 = off
  bool allow_supercritical = false;
};

class StabilityGuard {
 public:
  // Reads the published work quantities and decides whether the energy
  // account is closed (every driven particle's work is published).
  void setup(const Simulation& sim, const GuardSettings& g);
  // Throws GuardError naming the cause. The run loop calls it at the start
  // (fresh or resumed: the energy reference), after the first step (the
  // springs of initial overlaps), every guard_every steps and at the end.
  void check(const Simulation& sim);
  // Whether the energy check is active and, if not, why (for `gouge check`).
  void report(Report& r) const;

  // The energy account at the last check (J), for tests and messages.
  struct Account {
    double kinetic = 0, elastic = 0;
    double work = 0;   // Σ "*.work": walls, body forces
    double onset = 0;  // Σ "*_work": a law's discrete contact onset
  };
  Account account(const Simulation& sim) const;

 private:
  void check_finite(const Simulation& sim) const;
  void check_timestep(const Simulation& sim) const;
  void check_overlaps(const Simulation& sim) const;
  void check_energy(const Simulation& sim);

  GuardSettings g_;
  std::vector<std::size_t> work_ids_, onset_ids_;
  std::string energy_off_reason_;  // empty: the energy check is on
  bool have_ref_ = false, have_onset0_ = false;
  double e_ref_ = 0.0, w_ref_ = 0.0, onset_ref_ = 0.0, onset0_ = 0.0;
  std::int64_t ref_step_ = 0;
};

}  // namespace gouge
