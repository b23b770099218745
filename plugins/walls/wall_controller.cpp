#include <algorithm>
#include <cmath>

#include "gouge/checkpoint.hpp"
#include "gouge/error.hpp"
#include "walls.hpp"

namespace gouge::walls {

const ParamList& WallController::params() {
  static const ParamList p = {
      Param::string("wall", "group of the moving wall's disks").def("top_wall"),
      Param::string("base", "group of the fixed wall's disks").def("bottom_wall"),
      Param::real("normal_stress", "Pa", "normal stress σn held on the layer (compression > 0)").above(0).may_branch(),
      Param::enumeration("normal_control", {"servo", "force"},
                         "servo: wall velocity from the force error; force: a free wall of mass wall_mass under a constant load")
          .def("servo"),
      // The layer behind the wall's contacts is much softer than they are, so
      // a gain of 1 corrects only a fraction of the error per step and is
      // stable; 0.05 let σn wander by ±20 % in a sheared 2000-disk layer.
      // With a viscous dashpot the servo leaves the dashpot's force out of
      // the error (see step()), which keeps 1 stable for any restitution.
      Param::real("servo_gain", "",
                  "fraction of the force error the servo would correct per step if the layer were as stiff as the "
                  "wall's contacts (it is softer: 1 is stable, with or without viscous damping, and holds the mean "
                  "σn to ~1 %)")
          .def("1")
          .above(0)
          .at_most(1),
      Param::real("max_normal_velocity", "m/s", "cap on the servo's normal wall velocity").opt().above(0).may_branch(),
      Param::real("wall_mass", "kg", "mass of the free wall (normal_control: force)").opt().above(0),
      Param::real("wall_damping", "", "local damping of the free wall's normal motion").def("0").bounds(0, 1),
      Param::real("thickness", "m", "out-of-plane thickness t: stress = force / (period_x · t)").def("1 m").above(0),
      Param::records("program", VelocityProgram::segment_params(),
                     "shear velocity program: segments {velocity, duration | displacement | strain, ramp}")
          .may_branch(),
      Param::boolean("stop_at_end", "end the run when the program's last segment ends").def("true").may_branch(),
  };
  return p;
}

WallController::WallController(const Params& p, Scene& s)
    : sigma_n_(p.real("normal_stress")),
      thickness_(p.real("thickness")),
      servo_(p.str("normal_control") == "servo"),
      gain_(p.real("servo_gain")),
      vmax_(p.has("max_normal_velocity") ? p.real("max_normal_velocity") : 0.0),
      wall_mass_(p.has("wall_mass") ? p.real("wall_mass") : 0.0),
      wall_damping_(p.real("wall_damping")),
      program_(p.records("program")),
      stop_at_end_(p.boolean("stop_at_end")) {
  auto group = [&](const char* key) {
    std::int32_t g = s.group_id(p.str(key));
    if (g < 0) {
      std::string groups;
      for (const auto& n : s.group_names) groups += " " + n;
      throw p.error(key, "no particle group '" + p.str(key) + "' (groups:" + groups + ")");
    }
    return g;
  };
  wall_group_ = group("wall");
  base_group_ = group("base");
  if (wall_group_ == base_group_) throw p.error("base", "the wall and the base must be different groups");
  if (servo_ && !p.has("max_normal_velocity"))
    throw p.error("max_normal_velocity", "the servo needs a velocity cap (e.g. 10x the shear velocity)");
  if (!servo_ && !p.has("wall_mass")) throw p.error("wall_mass", "normal_control: force needs the wall's mass");
  if (!s.cell.periodic(0)) throw p.error("wall", "a sheared layer needs a periodic domain along x (domain.period_x)");
  if (program_.size() == 0) throw p.error("program", "the velocity program has no segment");
  length_ = s.cell.period[0];
  find_members(s);
  const auto& dofs = s.particles.col(s.p.dofs);
  for (auto* members : {&wall_, &base_})
    for (std::int32_t i : *members)
      if ((dofs[i] & (dof::x | dof::y)) != (dof::x | dof::y))
        throw p.error("wall", "wall disks must have blocked x and y (they are moved kinematically); particle " +
                                  std::to_string(i) + " is free");
  const auto& r = s.particles.col(s.p.radius);
  for (std::int32_t i : wall_) r_wall_ += r[i] / static_cast<double>(wall_.size());
  for (std::int32_t i : base_) r_base_ += r[i] / static_cast<double>(base_.size());
  direction_ = mean_y(s, wall_) > mean_y(s, base_) ? 1.0 : -1.0;

  label_ = p.label();
  auto pub = [&](const std::string& n, const char* unit, const char* doc) { return s.publish(label_ + "." + n, unit, doc, label_); };
  q_.fx = pub("force_x", "N", "force of the layer on the moving wall, x");
  q_.fy = pub("force_y", "N", "force of the layer on the moving wall, y");
  q_.base_fx = pub("base_force_x", "N", "force of the layer on the base wall, x");
  q_.base_fy = pub("base_force_y", "N", "force of the layer on the base wall, y");
  q_.displacement = pub("displacement", "m", "shear displacement of the moving wall since the start");
  q_.thickness = pub("thickness", "m", "layer thickness between the wall surfaces (centre lines minus mean radii)");
  q_.strain = pub("shear_strain", "", "shear displacement / initial thickness");
  q_.work = pub("work", "J", "work done by the moving wall on the layer since the start");
  q_.v_shear = pub("shear_velocity", "m/s", "current shear velocity of the wall");
  q_.v_normal = pub("normal_velocity", "m/s", "current normal velocity of the wall, outward > 0");
  q_.segment = pub("segment", "", "index of the current velocity-program segment");
  q_.sigma_target = pub("normal_stress_target", "Pa", "the normal stress the controller holds");
  q_.sigma_n = pub("normal_stress", "Pa", "normal stress on the moving wall, force / (period_x · t)");
  s.quantities[q_.sigma_target].value = sigma_n_;
}

Contract WallController::contract() const {
  // The servo reads the contact stiffnesses and normal forces (columns kn,
  // fn, real of the law: contact.stiffness, contact.force, contact.state)
  // and, with viscous damping, the overlaps of the wall's contacts
  // (positions and radii).
  return {{res::force, Access::ReadFinal},
          {res::position, Access::Read},
          {res::mass, Access::Read},
          {res::velocity, Access::Write},
          {res::contacts, Access::Read},
          {"contact.force", servo_ ? Access::Read : Access::ReadOptional},
          {"contact.stiffness", servo_ ? Access::Read : Access::ReadOptional},
          {"contact.state", servo_ ? Access::Read : Access::ReadOptional}};
}

void WallController::setup(Scene& s) {
  // The wall moves at the program's first velocity from t = 0: the contact
  // law of step 1 must see it (as YADE's clump members carry it). On
  // --resume the checkpoint then restores whatever velocity the wall had.
  if (members_generation_ != s.particles_generation) find_members(s);
  double* pvx = s.particles.col(s.p.vx).data();
  for (std::int32_t i : wall_) pvx[i] = program_.velocity();
  vx_prev_ = program_.velocity();
  stiffness_ = contact::StiffnessColumns::find(s);
  fn_ = s.contacts.find<double>("fn");
  real_ = s.contacts.find<std::int8_t>("real");
  if (servo_ && !real_.valid())
    throw Error("the servo needs a contact law that provides contact column `real` (e.g. cundall_strack)");
  if (servo_) stiffness_.require("the servo");
  // Whether the law has a viscous dashpot shows in its viscous dissipation
  // (`<law label>.viscous_dissipation`, exactly 0 without one); the law is
  // the owner of `contact_law.kn_typical`. A law without these quantities
  // or without an `fn` column gets the servo without the dashpot term.
  viscous_q_ = Scene::npos;
  const std::size_t kq = s.find_quantity("contact_law.kn_typical");
  if (servo_ && fn_.valid() && kq != Scene::npos)
    viscous_q_ = s.find_quantity(s.quantities[kq].owner + ".viscous_dissipation");
}

// Member rows in uid order, so the sums over a wall come out the same
// whichever order the collider keeps the rows in. The members are found in
// row order and sorted by uid: no array of every particle's row (4 B per
// disk of the run's peak at 1e6, while the law's workspace is held).
void WallController::find_members(const Scene& s) const {
  const std::int32_t* grp = s.particles.col(s.p.group).data();
  const std::int32_t* uid = s.particles.col(s.p.uid).data();
  wall_.clear();
  base_.clear();
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (grp[i] == wall_group_) wall_.push_back(static_cast<std::int32_t>(i));
    if (grp[i] == base_group_) base_.push_back(static_cast<std::int32_t>(i));
  }
  const auto by_uid = [uid](std::int32_t a, std::int32_t b) { return uid[a] < uid[b]; };
  std::sort(wall_.begin(), wall_.end(), by_uid);
  std::sort(base_.begin(), base_.end(), by_uid);
  members_generation_ = s.particles_generation;
}

// The y force on the wall of contact k's dashpot: the law's normal force fn
// less its elastic part kn δ, with δ from the positions as the law computed
// it this step (the controller runs after the law, before the integrator
// moves anything). On particle 1 the normal force acts as -fn n, on 2 as
// +fn n; `wall_is_1` says which one is the wall's disk.
double WallController::viscous_force_y(const Scene& s, std::size_t k, bool wall_is_1,
                                       const contact::StiffnessView& stiff) const {
  const auto& P = s.particles;
  const auto& C = s.contacts;
  const std::int32_t i = C.col(s.c.id1)[k], j = C.col(s.c.id2)[k];
  const double* x = P.col(s.p.x).data();
  const double* y = P.col(s.p.y).data();
  const double* r = P.col(s.p.radius).data();
  const double dx = x[j] + C.col(s.c.shift_x)[k] * s.cell.period[0] - x[i];
  const double dy = y[j] + C.col(s.c.shift_y)[k] * s.cell.period[1] - y[i];
  const double d = std::sqrt(dx * dx + dy * dy);
  const double f_viscous = C.col(fn_)[k] - stiff.kn(k) * ((r[i] + r[j]) - d);
  const double ny = dy / d;
  return wall_is_1 ? -f_viscous * ny : f_viscous * ny;
}

double WallController::mean_y(const Scene& s, const std::vector<std::int32_t>& members) const {
  const auto& y = s.particles.col(s.p.y);
  double sum = 0;
  for (std::int32_t i : members) sum += y[i];
  return members.empty() ? 0.0 : sum / static_cast<double>(members.size());
}

void WallController::step(Scene& s) {
  if (members_generation_ != s.particles_generation) find_members(s);
  auto& P = s.particles;
  const double dt = s.dt;
  const double* fx = P.col(s.p.fx).data();
  const double* fy = P.col(s.p.fy).data();
  double Fx = 0, Fy = 0, Bx = 0, By = 0;
  for (std::int32_t i : wall_) {
    Fx += fx[i];
    Fy += fy[i];
  }
  for (std::int32_t i : base_) {
    Bx += fx[i];
    By += fy[i];
  }
  const double thickness = direction_ * (mean_y(s, wall_) - mean_y(s, base_)) - r_wall_ - r_base_;
  if (!started_) {
    h0_ = thickness;
    started_ = true;
  }
  const double area = length_ * thickness_;
  const double N = direction_ * Fy;  // the layer pushing the wall outward
  const double target = sigma_n_ * area;

  const double v_old = v_normal_, vx_old = vx_prev_;
  double v = v_normal_;
  if (servo_) {
    // Stiffness of the wall's contacts: the force error over it is the
    // displacement that would cancel the error; correct a fraction per step.
    //
    // With a viscous dashpot (Fn = kn δ - cn v_n) the error leaves out the
    // dashpot's part D of N. A velocity command v reaches the elastic force
    // through the overlaps, K Δt v a step later, but the dashpot at once,
    // C v with C = Σ cn. Let r = C/(K Δt) and e the error of N. Over one
    // step the grains at the wall hardly move (kn Δt²/m ~ 0.02), so
    //   e' = e - K Δt v' - C (v' - v),
    // and with v' = g e/(K Δt), e'' - (1 - g(1 + r)) e' - g r e = 0: stable
    // only for g (1 + 2r) < 2; the root leaving the unit circle is -1, the
    // wall's velocity flipping sign every step. Per contact
    // r = 2β sqrt(m/kn)/Δt, Δt being a fraction of the lightest grain's
    // sqrt(m/ΣK): in the 2000-disk layer r ≈ 15β, i.e. 0.5, 1.5, 3.3 for
    // restitution 0.9, 0.73, 0.5, and g = 1 chattered at the cap for 0.73
    // and 0.5 (0.9 was at the margin; K = Σ kn overestimates the stiffness
    // along y). Dividing by K + C/Δt instead is stable for g <= 1 but leaves
    // roots ±sqrt(r/(1 + r)) at g = 1, a slowly decaying sign flip. The
    // elastic part E = N - D has no such memory: E' = E - K Δt v', so its
    // error decays as (1 - g) per step, the loop without damping, for any
    // cn. D sums -cn v_n over the wall's contacts; its time average
    // vanishes (∫ v_n dt is the change of a bounded overlap), so holding E
    // at the target holds the mean of N too. D is measured, not modelled:
    // fn - kn δ of each wall contact, the law's own dashpot force.
    const bool dashpot = viscous_q_ != Scene::npos && s.quantities[viscous_q_].value > 0.0;
    double K = 0, D = 0;
    const std::int32_t* id1 = s.contacts.col(s.c.id1).data();
    const std::int32_t* id2 = s.contacts.col(s.c.id2).data();
    const std::int8_t* real = s.contacts.col(real_).data();
    const contact::StiffnessView stiff(s, stiffness_);
    const std::int32_t* grp = P.col(s.p.group).data();
    // The pairs that join the wall to the layer change only when the contact
    // list is rebuilt: found then, in row order (the sum's order).
    if (wall_rows_generation_ != s.contacts_generation) {
      wall_rows_.clear();
      for (std::size_t k = 0; k < s.contacts.size(); ++k)
        if (id2[k] >= 0 && (grp[id1[k]] == wall_group_) != (grp[id2[k]] == wall_group_))
          wall_rows_.push_back(static_cast<std::int32_t>(k));
      wall_rows_generation_ = s.contacts_generation;
    }
    for (const std::int32_t k : wall_rows_) {
      if (real[k] <= 0) continue;
      K += stiff.kn(k);
      if (dashpot) D += viscous_force_y(s, k, grp[id1[k]] == wall_group_, stiff);
    }
    // Without a dashpot: N - target as it always was (the same bits).
    const double error = dashpot ? (N - target) - direction_ * D : N - target;
    v = K > 0 ? gain_ * error / (K * dt) : -vmax_;
    v = std::clamp(v, -vmax_, vmax_);
  } else {
    double a = (N - target) / wall_mass_;
    const double sg = (a * (v + 0.5 * dt * a) > 0) - (a * (v + 0.5 * dt * a) < 0);
    a *= 1.0 - wall_damping_ * sg;
    v += dt * a;
  }
  v_normal_ = v;
  const double vx = program_.velocity();
  const double vy = direction_ * v;
  double* pvx = P.col(s.p.vx).data();
  double* pvy = P.col(s.p.vy).data();
  for (std::int32_t i : wall_) {
    pvx[i] = vx;
    pvy[i] = vy;
  }
  // Work on the layer with the mid-step velocity (v_old + v_new)/2, as the
  // integrator's kinetic-energy bookkeeping: exact for a free wall, which is
  // a leapfrog body too, and the same as v_new for a servo that changes the
  // velocity slowly.
  const double vx_mid = 0.5 * (vx_old + vx), vy_mid = 0.5 * direction_ * (v_old + v);
  work_ -= (Fx * vx_mid + Fy * vy_mid) * dt;
  vx_prev_ = vx;
  displacement_ += vx * dt;
  program_.advance(dt, vx * dt, h0_);
  if (program_.done() && stop_at_end_ && s.stop_request.empty())
    s.stop_request = "the velocity program of the wall controller ended";

  auto& q = s.quantities;
  q[q_.fx].value = Fx;
  q[q_.fy].value = Fy;
  q[q_.base_fx].value = Bx;
  q[q_.base_fy].value = By;
  q[q_.displacement].value = displacement_;
  q[q_.thickness].value = thickness;
  q[q_.strain].value = displacement_ / h0_;
  q[q_.work].value = work_;
  q[q_.v_shear].value = vx;
  q[q_.v_normal].value = v;
  q[q_.segment].value = static_cast<double>(program_.index());
  q[q_.sigma_n].value = N / area;
}

double WallController::progress(const Scene&) const { return program_.fraction(h0_); }

void WallController::report(const Scene& s, Report& r) const {
  if (members_generation_ != s.particles_generation) find_members(s);
  r.add("normal_stress", sigma_n_, "Pa", "σn held by the wall controller");
  const double h = started_ ? h0_ : direction_ * (mean_y(s, wall_) - mean_y(s, base_)) - r_wall_ - r_base_;
  r.add("layer_thickness", h, "m", "between the wall surfaces");
  double vmax = 0;
  for (const auto& seg : program_.segments()) vmax = std::max(vmax, std::fabs(seg.velocity));
  r.add("max_shear_velocity", vmax, "m/s", "fastest segment of the velocity program");
  const double rate = vmax / h;
  r.add("shear_rate", rate, "1/s", "max shear velocity / thickness");
  // Inertial number I = γ̇ d / sqrt(σn/ρ), from the free (layer) particles,
  // with their actual (possibly density-scaled) masses.
  const auto& P = s.particles;
  const auto& grp = P.col(s.p.group);
  const auto& rad = P.col(s.p.radius);
  const auto& m = P.col(s.p.mass);
  double msum = 0, asum = 0, dsum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (grp[i] == wall_group_ || grp[i] == base_group_) continue;
    msum += m[i];
    asum += M_PI * rad[i] * rad[i] * thickness_;
    dsum += 2 * rad[i];
    ++n;
  }
  if (n > 0) {
    const double rho = msum / asum, d = dsum / static_cast<double>(n);
    r.add("inertial_number", rate * d / std::sqrt(sigma_n_ / rho), "",
          "I = γ̇ d / sqrt(σn/ρ) at the fastest segment; quasi-static below 1e-3");
  }
  std::size_t kq = s.find_quantity("contact_law.kn_typical");
  if (kq != Scene::npos)
    r.add("stiffness_number", s.quantities[kq].value / (sigma_n_ * thickness_), "",
          "κ = kn / (σn t); overlaps ~ d/κ; rigid-grain limit above ~1e4");
}

void WallController::save_state(StateStore& st) const {
  st.put("scalars", std::vector<double>{started_ ? 1.0 : 0.0, h0_, displacement_, work_, v_normal_, vx_prev_});
  st.put("program", program_.state());
}

void WallController::load_state(const StateStore& st) {
  const auto& v = st.real("scalars");
  if (v.size() != 6) throw Error("bad wall controller state in checkpoint");
  started_ = v[0] != 0;
  h0_ = v[1];
  displacement_ = v[2];
  work_ = v[3];
  v_normal_ = v[4];
  vx_prev_ = v[5];
  program_.set_state(st.real("program"));
}

// A run branching from this state (`gouge run --from`): the new program
// starts its first segment now; the displacement, the work, the initial
// thickness h0 (strain goes on counting) and the servo's state carry on. The
// wall takes the first segment's velocity at once, as it does at t = 0,
// unless that segment ramps.
void WallController::branch(Scene& s) {
  // A ramped first segment starts from the velocity the wall had.
  program_.set_state({0.0, 0.0, 0.0, vx_prev_});
  if (members_generation_ != s.particles_generation) find_members(s);
  double* pvx = s.particles.col(s.p.vx).data();
  for (std::int32_t i : wall_) pvx[i] = program_.velocity();
  vx_prev_ = program_.velocity();
}

}  // namespace gouge::walls
