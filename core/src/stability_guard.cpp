#include "gouge/stability_guard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gouge/energy.hpp"
#include "gouge/simulation.hpp"
#include "gouge/units.hpp"

namespace gouge {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

std::string joules(double v) { return num(v) + " J"; }

std::string at_step(const Scene& s) {
  return " at step " + std::to_string(s.step) + " (t = " + format_in(s.time, "s") + ")";
}

// "dt/dt_crit = 3.02": the first thing to look at in any blow-up.
std::string timestep_hint(const Simulation& sim) {
  const double crit = sim.critical_timestep();
  if (!std::isfinite(crit)) return "dt = " + format_in(sim.scene.dt, "s") + " (no engine gives a critical timestep)";
  std::string h = "dt/dt_crit = " + num(sim.scene.dt / crit);
  const std::size_t q = sim.scene.find_quantity("contact_law.kn_typical");
  if (q != Scene::npos) h += " with kn = " + format_in(sim.scene.quantities[q].value, "N/m");
  return h;
}

// Steps after the reference before the energy bound is applied (see check_energy).
constexpr std::int64_t kMinSteps = 10;

}  // namespace

void StabilityGuard::setup(const Simulation& sim, const GuardSettings& g) {
  g_ = g;
  work_ids_.clear();
  onset_ids_.clear();
  // The energy_balance measurement's convention: "<label>.work" (walls, body
  // forces) is work done on the particles; "<label>.<what>_work" is energy a
  // law brings in, such as the springs ½ kn δ² of contacts found already
  // overlapping. The guard counts the second only for the overlaps found at
  // the first step (the initial packing's): later, a large onset energy is
  // the symptom of a timestep too large (contacts found deep inside each
  // other), not a budget.
  for (std::size_t i = 0; i < sim.scene.quantities.size(); ++i) {
    const std::string& n = sim.scene.quantities[i].name;
    if (ends_with(n, ".work")) work_ids_.push_back(i);
    else if (ends_with(n, "_work")) onset_ids_.push_back(i);
  }
  const bool wall_work = !work_ids_.empty();
  energy_off_reason_.clear();
  if (g_.energy_factor <= 0) {
    energy_off_reason_ = "run.energy_guard is 0";
    return;
  }
  // Particles moved kinematically (blocked DOFs with a velocity) put energy
  // in; if no engine publishes that work, the account cannot close.
  const auto& P = sim.scene.particles;
  const auto& dofs = P.col(sim.scene.p.dofs);
  const auto& vx = P.col(sim.scene.p.vx);
  const auto& vy = P.col(sim.scene.p.vy);
  const auto& w = P.col(sim.scene.p.omega);
  for (std::size_t i = 0; i < P.size() && !wall_work; ++i) {
    const bool moved = (!dof::translation_free(dofs[i]) && (vx[i] != 0.0 || vy[i] != 0.0)) ||
                       ((dofs[i] & dof::rz) && w[i] != 0.0);
    if (moved) {
      energy_off_reason_ = "particles with blocked DOFs are given a velocity and no engine publishes their work (*.work)";
      break;
    }
  }
}

void StabilityGuard::report(Report& r) const {
  r.add("energy_guard", energy_off_reason_.empty() ? g_.energy_factor : 0.0, "",
        energy_off_reason_.empty() ? "the run stops if kinetic + elastic energy exceeds this x (reference + |work in|)"
                                   : "energy runaway check off: " + energy_off_reason_);
}

StabilityGuard::Account StabilityGuard::account(const Simulation& sim) const {
  const Scene& s = sim.scene;
  Account a;
  a.kinetic = free_kinetic_energy(s);
  for (const auto& e : sim.engines)
    if (!e.dead) a.elastic += e.engine->stored_energy(s);
  for (std::size_t q : work_ids_) a.work += s.quantities[q].value;
  for (std::size_t q : onset_ids_) a.onset += s.quantities[q].value;
  return a;
}

void StabilityGuard::check(const Simulation& sim) {
  check_finite(sim);
  if (!g_.allow_supercritical) check_timestep(sim);
  if (g_.max_overlap > 0) check_overlaps(sim);
  if (energy_off_reason_.empty()) check_energy(sim);
}

void StabilityGuard::check_finite(const Simulation& sim) const {
  const Scene& s = sim.scene;
  const auto& P = s.particles;
  const Column<double>* cols[] = {&P.col(s.p.x), &P.col(s.p.y), &P.col(s.p.vx), &P.col(s.p.vy), &P.col(s.p.omega)};
  static const char* names[] = {"x", "y", "vx", "vy", "omega"};
  const auto& uid = P.col(s.p.uid);
  for (int c = 0; c < 5; ++c) {
    const Column<double>& v = *cols[c];
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i]))
        throw GuardError("stability guard: particle " + std::to_string(uid[i]) + " has non-finite " + names[c] +
                         at_step(s) + "; likely cause: the timestep is too large for the contact stiffness (" +
                         timestep_hint(sim) + "), or two particle centres coincide");
  }
}

void StabilityGuard::check_timestep(const Simulation& sim) const {
  const double crit = sim.critical_timestep();
  if (sim.scene.dt > crit)
    throw GuardError("stability guard: dt/dt_crit = " + num(sim.scene.dt / crit) + at_step(sim.scene) +
                     " (contact stiffness or coordination grew); lower time.dt or time.dt_safety");
}

void StabilityGuard::check_overlaps(const Simulation& sim) const {
  const Scene& s = sim.scene;
  const auto& P = s.particles;
  const auto& C = s.contacts;
  const double* x = P.col(s.p.x).data();
  const double* y = P.col(s.p.y).data();
  const double* r = P.col(s.p.radius).data();
  const std::int32_t* uid = P.col(s.p.uid).data();
  const std::int32_t* id1 = C.col(s.c.id1).data();
  const std::int32_t* id2 = C.col(s.c.id2).data();
  const std::int32_t* sx = C.col(s.c.shift_x).data();
  const std::int32_t* sy = C.col(s.c.shift_y).data();
  const double Lx = s.cell.period[0], Ly = s.cell.period[1];
  // Overlap of every listed pair as a fraction of its smaller radius; the
  // collider's list holds every touching pair.
  double worst = 0.0;
  std::size_t worst_k = 0;
  for (std::size_t k = 0; k < C.size(); ++k) {
    const std::int32_t i = id1[k], j = id2[k];
    double delta, rmin;
    if (j < 0) {
      const FlatWall& w = s.flat_walls[static_cast<std::size_t>(-j - 1)];
      delta = r[i] - ((x[i] - w.point[0]) * w.normal[0] + (y[i] - w.point[1]) * w.normal[1]);
      rmin = r[i];
    } else {
      const double dx = x[j] + sx[k] * Lx - x[i], dy = y[j] + sy[k] * Ly - y[i];
      delta = r[i] + r[j] - std::sqrt(dx * dx + dy * dy);
      rmin = std::min(r[i], r[j]);
    }
    const double f = delta / rmin;
    if (f > worst) {
      worst = f;
      worst_k = k;
    }
  }
  if (!(worst > g_.max_overlap)) return;
  const std::int32_t i = id1[worst_k], j = id2[worst_k];
  const std::string other = j < 0 ? "flat wall " + s.flat_walls[static_cast<std::size_t>(-j - 1)].name
                                  : "particle " + std::to_string(uid[j]);
  throw GuardError("stability guard: particle " + std::to_string(uid[i]) + " overlaps " + other + " by " +
                   num(100.0 * worst) + " % of the smaller radius" + at_step(s) + " (run.max_overlap = " +
                   num(100.0 * g_.max_overlap) + " %); likely cause: the contacts are too soft for the load (stiffness "
                   "number too low) or the timestep too large (" + timestep_hint(sim) + ")");
}

void StabilityGuard::check_energy(const Simulation& sim) {
  const Scene& s = sim.scene;
  // The reference is the state at the first check: step 0 of a fresh run
  // (no forces yet, so no elastic energy: the springs of initial overlaps
  // enter through the law's onset work, a *_work quantity), or the state a
  // resumed run starts from (forces from the checkpoint).
  const Account a = account(sim);
  const double e = a.kinetic + a.elastic;
  if (!have_ref_) {
    have_ref_ = true;
    e_ref_ = e;
    w_ref_ = a.work;
    onset_ref_ = a.onset;
    ref_step_ = s.step;
    return;
  }
  if (!have_onset0_) {  // the first check after the reference: one step later
    have_onset0_ = true;
    onset0_ = a.onset - onset_ref_;
  }
  if (!std::isfinite(e))
    throw GuardError("stability guard: the kinetic + elastic energy overflowed" + at_step(s) + " (kinetic " +
                     joules(a.kinetic) + ", elastic " + joules(a.elastic) + "); likely cause: " + timestep_hint(sim) +
                     ", or a force far too large");
  // Work is summed from the velocities at the start of each step (half a step
  // behind the leapfrog's kinetic energy): from rest under a constant force
  // the kinetic energy leads the work by n/(n-1) after n steps. Ten steps
  // bring that under 1.12, well inside any factor >= 2.
  if (s.step - ref_step_ < kMinSteps) return;
  // Without dissipation e = e_ref + onset0 + (W - W_ref); |W - W_ref| keeps
  // the bound honest when walls take energy out. A stable run stays below it
  // (the energy balance closes to < 1e-3); a run above dt_crit gains a factor
  // per step and crosses any bound within a few tens of steps.
  const double bound = g_.energy_factor * (e_ref_ + onset0_ + std::fabs(a.work - w_ref_));
  if (!(e > bound)) return;
  // The particle with the most kinetic energy: where to look first.
  const auto& P = s.particles;
  const auto& vx = P.col(s.p.vx);
  const auto& vy = P.col(s.p.vy);
  const auto& m = P.col(s.p.mass);
  const auto& dofs = P.col(s.p.dofs);
  std::size_t top = 0;
  double top_e = -1.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!dof::translation_free(dofs[i])) continue;
    const double ek = 0.5 * m[i] * (vx[i] * vx[i] + vy[i] * vy[i]);
    if (ek > top_e) {
      top_e = ek;
      top = i;
    }
  }
  std::string who;
  if (top_e >= 0)
    who = "; the fastest particle is " + std::to_string(P.col(s.p.uid)[top]) + " at " +
          num(std::hypot(vx[top], vy[top])) + " m/s";
  throw GuardError("stability guard: energy runaway" + at_step(s) + ": kinetic " + joules(a.kinetic) +
                   " + elastic " + joules(a.elastic) + " exceeds " + num(g_.energy_factor) + " x (" +
                   joules(e_ref_) + " at step " + std::to_string(ref_step_) + " + initial overlaps " + joules(onset0_) +
                   " + |work in since| " + joules(std::fabs(a.work - w_ref_)) + ")" + who +
                   "; contacts found already overlapping since the first step brought " +
                   joules(a.onset - onset_ref_ - onset0_) + "; likely cause: " +
                   (sim.scene.dt > 0.5 * sim.critical_timestep()
                        ? "the timestep is too large for the contact stiffness (" + timestep_hint(sim) + ")"
                        : "an engine puts in energy that no *.work quantity accounts for (" + timestep_hint(sim) + ")") +
                   "; run.energy_guard sets the factor (0: off)");
}

}  // namespace gouge
