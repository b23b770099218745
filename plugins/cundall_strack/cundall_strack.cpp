#include "cundall_strack.hpp"

#include <algorithm>
#include <cmath>

#include "gouge/error.hpp"
#include "gouge/reduce.hpp"

namespace gouge::cundall {

const ParamList& CundallStrack::params() {
  static const ParamList p = {
      Param::real("young", "Pa", "YADE-style stiffness: kn = 2 E r1 r2/(r1 + r2) (disk-wall: 2 E r); give this or kn")
          .opt()
          .above(0),
      Param::real("kn", "N/m", "constant normal stiffness; give this or young").opt().above(0),
      Param::real("ks_ratio", "", "ks/kn (YADE's FrictMat.poisson)").def("1").at_least(0),
      Param::real("friction", "", "interparticle friction coefficient µp (used unless a friction plugin sets µ per contact)")
          .at_least(0),
      Param::real("restitution", "", "normal restitution coefficient of viscous damping; absent: no viscous damping")
          .opt()
          .above(0)
          .at_most(1),
      Param::boolean("yade_friction_angle",
                     "use tan(atan(µ)) as YADE's FrictMat does (differs from µ by an ulp for some µ)")
          .def("false"),
  };
  return p;
}

CundallStrack::CundallStrack(const Params& p, Scene& s) {
  const bool has_e = p.has("young"), has_k = p.has("kn");
  if (has_e == has_k) throw p.error(has_e ? "kn" : "young", "give exactly one of `young` (YADE-style) or `kn` (constant)");
  mode_ = has_e ? StiffnessMode::Young : StiffnessMode::Constant;
  young_ = has_e ? p.real("young") : 0.0;
  kn_const_ = has_k ? p.real("kn") : 0.0;
  ks_ratio_ = p.real("ks_ratio");
  mu_ = p.real("friction");
  yade_tan_ = p.boolean("yade_friction_angle");
  if (p.has("restitution")) {
    const double e = p.real("restitution");
    const double le = std::log(e);
    beta_ = e >= 1.0 ? 0.0 : -le / std::sqrt(M_PI * M_PI + le * le);
  }
  auto& C = s.contacts;
  auto i32 = [&](const char* n, const char* doc) { return C.add<std::int32_t>({n, ColumnType::Int32, "", doc, true}); };
  auto real = [&](const char* n, const char* unit, const char* doc, bool ckpt = true) {
    return C.add<double>({n, ColumnType::Real, unit, doc, ckpt});
  };
  c_.real = i32("real", "1 while the pair is in contact (overlap >= 0), 0 otherwise");
  c_.sliding = i32("sliding", "1 if |Fs| >= (1 - 1e-6) µ Fn after the Coulomb cap this step");
  c_.nx = real("nx", "", "contact normal x, from particle 1 to 2");
  c_.ny = real("ny", "", "contact normal y");
  c_.fn = real("fn", "N", "normal force (repulsive > 0; slightly negative only with viscous damping as a contact opens)");
  c_.fsx = real("fs_x", "N", "shear force on particle 2, x (YADE's shearForce)");
  c_.fsy = real("fs_y", "N", "shear force on particle 2, y");
  c_.kn = real("kn", "N/m", "normal stiffness, fixed when the contact formed");
  c_.ks = real("ks", "N/m", "shear stiffness, fixed when the contact formed");
  c_.slip = real("slip", "m", "plastic slip this step: (|Fs trial| - µ Fn)/ks when sliding, else 0");
  c_.fx = real("f_x", "N", "contact force on particle 1, x (scratch)", false);
  c_.fy = real("f_y", "N", "contact force on particle 1, y (scratch)", false);
  c_.t1 = real("torque1", "N m", "torque on particle 1 (scratch)", false);
  c_.t2 = real("torque2", "N m", "torque on particle 2 (scratch)", false);
  c_.diss_f = real("dissipation_friction", "J", "frictional dissipation this step (scratch)", false);
  c_.diss_v = real("dissipation_viscous", "J", "viscous dissipation this step (scratch)", false);
  c_.onset = real("onset_energy", "J", "elastic energy a contact had when it formed this step (scratch)", false);
  // A typical normal stiffness, for the stiffness number κ = kn/(σn t) that
  // the wall controller reports.
  // Named `contact_law.kn_typical` whatever the label: one contact law per scene.
  const std::size_t q_kn = s.publish("contact_law.kn_typical", "N/m",
                                     "typical normal stiffness (kn, or E times the mean radius)", p.label());
  if (mode_ == StiffnessMode::Constant) {
    s.quantities[q_kn].value = kn_const_;
  } else {
    const auto& r = s.particles.col(s.p.radius);
    double sum = 0;
    for (double ri : r) sum += ri;
    s.quantities[q_kn].value = r.empty() ? 0.0 : young_ * sum / static_cast<double>(r.size());
  }
  q_friction_ = s.publish(p.label() + ".friction_dissipation", "J", "energy dissipated by Coulomb sliding since the start",
                          p.label());
  q_viscous_ = s.publish(p.label() + ".viscous_dissipation", "J",
                         "energy dissipated by viscous normal damping since the start", p.label());
  q_onset_ = s.publish(p.label() + ".onset_work", "J",
                       "elastic energy ½ kn δ² that contacts already had when detected (the leapfrog's discrete "
                       "onset; large at step 1 for a loaded packing)",
                       p.label());
}

Contract CundallStrack::contract() const {
  return {{res::contacts, Access::Read},       {res::position, Access::Read},  {res::velocity, Access::Read},
          {res::mass, Access::Read},           {res::force, Access::Accumulate}, {"contact.force", Access::Write},
          {"contact.sliding", Access::Write},  {"contact.mu", Access::ReadOptional}};
}

void CundallStrack::setup(Scene& s) {
  // A friction plugin adds `mu` in its constructor; every constructor has run.
  c_.mu = s.contacts.find<double>("mu");
  history_columns_.clear();
  for (std::size_t i = 0; i < s.contacts.column_count(); ++i) {
    const ColumnSpec& cs = s.contacts.spec(i);
    const bool core = cs.name == "id1" || cs.name == "id2" || cs.name == "shift_x" || cs.name == "shift_y";
    if (!core && cs.checkpointed) history_columns_.push_back(i);
  }
}

void CundallStrack::rebuild_index(const Scene& s) {
  const std::size_t n = s.size(), m = s.contacts.size();
  const std::int32_t* id1 = s.contacts.col(s.c.id1).data();
  const std::int32_t* id2 = s.contacts.col(s.c.id2).data();
  offsets_.assign(n + 1, 0);
  for (std::size_t k = 0; k < m; ++k) {
    ++offsets_[static_cast<std::size_t>(id1[k]) + 1];
    if (id2[k] >= 0) ++offsets_[static_cast<std::size_t>(id2[k]) + 1];
  }
  for (std::size_t i = 0; i < n; ++i) offsets_[i + 1] += offsets_[i];
  entries_.assign(static_cast<std::size_t>(offsets_[n]), 0);
  roles_.assign(entries_.size(), 0);
  std::vector<std::int32_t> fill(offsets_.begin(), offsets_.end() - 1);
  // Contacts in increasing index: each particle's sum runs in a fixed order.
  for (std::size_t k = 0; k < m; ++k) {
    std::int32_t a = fill[static_cast<std::size_t>(id1[k])]++;
    entries_[static_cast<std::size_t>(a)] = static_cast<std::int32_t>(k);
    roles_[static_cast<std::size_t>(a)] = 1;
    if (id2[k] >= 0) {
      std::int32_t b = fill[static_cast<std::size_t>(id2[k])]++;
      entries_[static_cast<std::size_t>(b)] = static_cast<std::int32_t>(k);
      roles_[static_cast<std::size_t>(b)] = -1;
    }
  }
  indexed_generation_ = s.contacts_generation;
}

void CundallStrack::step(Scene& s) {
  if (indexed_generation_ != s.contacts_generation || offsets_.size() != s.size() + 1) rebuild_index(s);
  auto& P = s.particles;
  auto& C = s.contacts;
  const std::size_t m = C.size();
  const double dt = s.dt;
  const double Lx = s.cell.period[0], Ly = s.cell.period[1];
  const double* x = P.col(s.p.x).data();
  const double* y = P.col(s.p.y).data();
  const double* vx = P.col(s.p.vx).data();
  const double* vy = P.col(s.p.vy).data();
  const double* w = P.col(s.p.omega).data();
  const double* r = P.col(s.p.radius).data();
  const double* mass = P.col(s.p.mass).data();
  const std::int32_t* dofs = P.col(s.p.dofs).data();
  const std::int32_t* id1 = C.col(s.c.id1).data();
  const std::int32_t* id2 = C.col(s.c.id2).data();
  const std::int32_t* shx = C.col(s.c.shift_x).data();
  const std::int32_t* shy = C.col(s.c.shift_y).data();
  std::int32_t* real = C.col(c_.real).data();
  std::int32_t* sliding = C.col(c_.sliding).data();
  double* cnx = C.col(c_.nx).data();
  double* cny = C.col(c_.ny).data();
  double* cfn = C.col(c_.fn).data();
  double* fsx = C.col(c_.fsx).data();
  double* fsy = C.col(c_.fsy).data();
  double* ckn = C.col(c_.kn).data();
  double* cks = C.col(c_.ks).data();
  double* cslip = C.col(c_.slip).data();
  double* cfx = C.col(c_.fx).data();
  double* cfy = C.col(c_.fy).data();
  double* ct1 = C.col(c_.t1).data();
  double* ct2 = C.col(c_.t2).data();
  double* dfr = C.col(c_.diss_f).data();
  double* dvi = C.col(c_.diss_v).data();
  double* don = C.col(c_.onset).data();
  const double* mu_col = c_.mu.valid() ? C.col(c_.mu).data() : nullptr;
  const FlatWall* walls = s.flat_walls.data();
  const bool young = mode_ == StiffnessMode::Young;
  const double E = young_, kn_c = kn_const_, ksr = ks_ratio_, mu_c = mu_, beta = beta_;
  const bool yade_tan = yade_tan_;
  constexpr std::int32_t kErased = -1;

#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < m; ++k) {
    cfx[k] = cfy[k] = ct1[k] = ct2[k] = dfr[k] = dvi[k] = don[k] = 0.0;
    bool onset_pending = false;
    const std::int32_t i = id1[k], j = id2[k];
    const bool wall = j < 0;
    double nx, ny, delta, arm1, arm2, vrx, vry, vn_plain, mstar, r2 = 0.0;
    if (!wall) {
      const double dx = x[j] + shx[k] * Lx - x[i], dy = y[j] + shy[k] * Ly - y[i];
      const double R = r[i] + r[j];
      const double d2 = dx * dx + dy * dy;
      // YADE makes a contact when (r1 + r2)² - |d|² >= 0 and erases it when δ < 0.
      if (!real[k] && R * R - d2 < 0) continue;
      const double d = std::sqrt(d2);
      nx = dx / d;
      ny = dy / d;
      delta = R - d;
      if (real[k] && delta < 0) {
        real[k] = kErased;
        continue;
      }
      r2 = r[j];
      arm1 = r[i] - 0.5 * delta;
      arm2 = r[j] - 0.5 * delta;
      // YADE's relative velocity at the contact (avoidGranularRatcheting):
      // α (v2 - v1) + (r1 ω1 + r2 ω2)(n_y, -n_x), α = (r1 + r2)/(r1 + r2 - δ).
      const double alpha = R / d;
      const double rw = r[i] * w[i] + r[j] * w[j];
      vrx = alpha * (vx[j] - vx[i]) + rw * ny;
      vry = alpha * (vy[j] - vy[i]) - rw * nx;
      vn_plain = (vx[j] - vx[i]) * nx + (vy[j] - vy[i]) * ny;
      const bool free1 = (dofs[i] & (dof::x | dof::y)) != (dof::x | dof::y);
      const bool free2 = (dofs[j] & (dof::x | dof::y)) != (dof::x | dof::y);
      mstar = free1 && free2 ? mass[i] * mass[j] / (mass[i] + mass[j]) : (free1 ? mass[i] : mass[j]);
    } else {
      const FlatWall& W = walls[-j - 1];
      const double h = (x[i] - W.point[0]) * W.normal[0] + (y[i] - W.point[1]) * W.normal[1];
      delta = r[i] - h;
      if (!real[k] && delta < 0) continue;
      if (real[k] && delta < 0) {
        real[k] = kErased;
        continue;
      }
      nx = -W.normal[0];  // from the particle (1) towards the wall (2)
      ny = -W.normal[1];
      arm1 = r[i] - 0.5 * delta;
      arm2 = 0.0;
      const double rw = r[i] * w[i];
      vrx = (W.velocity[0] - vx[i]) + rw * ny;
      vry = (W.velocity[1] - vy[i]) - rw * nx;
      vn_plain = (W.velocity[0] - vx[i]) * nx + (W.velocity[1] - vy[i]) * ny;
      mstar = mass[i];
    }
    double o = 0.0;  // sin of the rotation of the normal since last step
    if (!real[k]) {
      real[k] = 1;
      onset_pending = true;
      // Stiffness fixed for the life of the contact (YADE's Ip2 runs once).
      const double kn = young ? (wall ? 2.0 * E * r[i] : 2.0 * E * r[i] * r2 / (r[i] + r2)) : kn_c;
      ckn[k] = kn;
      cks[k] = ksr * kn;
      fsx[k] = fsy[k] = 0.0;
    } else {
      o = cnx[k] * ny - cny[k] * nx;
    }
    const double kn = ckn[k], ks = cks[k];
    if (onset_pending) don[k] = 0.5 * kn * delta * delta;
    // Rotate the shear force with the contact frame (YADE's first-order form,
    // not renormalised), then add the elastic increment.
    double sx = fsx[k] - fsy[k] * o;
    double sy = fsy[k] + fsx[k] * o;
    const double vn = vrx * nx + vry * ny;
    sx -= ks * (vrx - vn * nx) * dt;
    sy -= ks * (vry - vn * ny) * dt;
    double fn = kn * delta;
    if (beta > 0.0) {
      // Linear dashpot, not clipped at zero (as LAMMPS gran/hooke): the force
      // may turn slightly attractive as the contact opens, which is what
      // makes the restitution coefficient come out as specified.
      const double cn = 2.0 * beta * std::sqrt(mstar * kn);
      dvi[k] = cn * vn_plain * vn_plain * dt;
      fn -= cn * vn_plain;
    }
    const double mu = mu_col ? mu_col[k] : mu_c;
    const double tanphi = yade_tan ? std::tan(std::atan(mu)) : mu;
    const double max_fs = std::max(fn, 0.0) * tanphi;
    const double fs2 = sx * sx + sy * sy;
    double slip = 0.0;
    if (fs2 > max_fs * max_fs) {
      const double trial = std::sqrt(fs2);
      const double ratio = max_fs / trial;
      sx *= ratio;
      sy *= ratio;
      slip = (trial - max_fs) / ks;
      dfr[k] = slip * max_fs;
      sliding[k] = 1;
    } else {
      sliding[k] = max_fs > 0.0 && std::sqrt(fs2) >= (1.0 - 1e-6) * max_fs;
    }
    fsx[k] = sx;
    fsy[k] = sy;
    cnx[k] = nx;
    cny[k] = ny;
    cfn[k] = fn;
    cslip[k] = slip;
    const double fx = -fn * nx - sx, fy = -fn * ny - sy;
    cfx[k] = fx;
    cfy[k] = fy;
    const double cross = nx * fy - ny * fx;
    ct1[k] = arm1 * cross;
    ct2[k] = arm2 * cross;
  }

  // A contact that opened forgets everything, plugin history included.
  for (std::size_t k = 0; k < m; ++k) {
    if (real[k] != kErased) continue;
    for (std::size_t col : history_columns_)
      std::visit([k](auto& v) { v[k] = typename std::decay_t<decltype(v)>::value_type{}; }, C.storage(col));
    real[k] = 0;
  }

  // Per particle, in contact order: deterministic for any thread count.
  double* fx = P.col(s.p.fx).data();
  double* fy = P.col(s.p.fy).data();
  double* tq = P.col(s.p.torque).data();
  const std::size_t n = s.size();
  const std::int32_t* off = offsets_.data();
  const std::int32_t* ent = entries_.data();
  const std::int8_t* role = roles_.data();
#pragma omp parallel for schedule(static)
  for (std::size_t p = 0; p < n; ++p) {
    double sx = 0, sy = 0, st = 0;
    for (std::int32_t e = off[p]; e < off[p + 1]; ++e) {
      const std::int32_t k = ent[e];
      if (role[e] > 0) {
        sx += cfx[k];
        sy += cfy[k];
        st += ct1[k];
      } else {
        sx -= cfx[k];
        sy -= cfy[k];
        st += ct2[k];
      }
    }
    fx[p] += sx;
    fy[p] += sy;
    tq[p] += st;
  }
  for (auto& W : s.flat_walls) W.force[0] = W.force[1] = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    if (id2[k] >= 0) continue;
    FlatWall& W = s.flat_walls[static_cast<std::size_t>(-id2[k] - 1)];
    W.force[0] -= cfx[k];
    W.force[1] -= cfy[k];
  }
  s.quantities[q_friction_].value += fixed_order_sum(m, [&](std::size_t k) { return dfr[k]; });
  if (beta_ > 0.0) s.quantities[q_viscous_].value += fixed_order_sum(m, [&](std::size_t k) { return dvi[k]; });
  s.quantities[q_onset_].value += fixed_order_sum(m, [&](std::size_t k) { return don[k]; });
}

double CundallStrack::critical_timestep(const Scene& s) const {
  // Per particle: dt_i = min(sqrt(m/K_t), sqrt(I/K_r)) with K summed over its
  // contacts (YADE's GlobalStiffnessTimeStepper convention), and at least the
  // stiffness of 4 contacts with an equal disk, so a loose packing that will
  // densify is not given a timestep it cannot keep.
  const auto& P = s.particles;
  const auto& C = s.contacts;
  const std::size_t n = s.size(), m = C.size();
  std::vector<double> kx(n, 0.0), ky(n, 0.0), kr(n, 0.0);
  const auto& id1 = C.col(s.c.id1);
  const auto& id2 = C.col(s.c.id2);
  const auto& real = C.col(c_.real);
  const auto& cnx = C.col(c_.nx);
  const auto& cny = C.col(c_.ny);
  const auto& ckn = C.col(c_.kn);
  const auto& cks = C.col(c_.ks);
  const auto& r = P.col(s.p.radius);
  for (std::size_t k = 0; k < m; ++k) {
    if (real[k] <= 0) continue;
    const double nx2 = cnx[k] * cnx[k], ny2 = cny[k] * cny[k];
    for (std::int32_t p : {id1[k], id2[k]}) {
      if (p < 0) continue;
      kx[p] += ckn[k] * nx2 + cks[k] * ny2;
      ky[p] += ckn[k] * ny2 + cks[k] * nx2;
      kr[p] += cks[k] * r[p] * r[p];
    }
  }
  const auto& mass = P.col(s.p.mass);
  const auto& inertia = P.col(s.p.inertia);
  const auto& dofs = P.col(s.p.dofs);
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double kn_self = mode_ == StiffnessMode::Young ? young_ * r[i] : kn_const_;
    const double k_floor = 4.0 * kn_self * (1.0 + ks_ratio_);
    if ((dofs[i] & (dof::x | dof::y)) != (dof::x | dof::y))
      dt = std::min(dt, std::sqrt(mass[i] / std::max({kx[i], ky[i], k_floor})));
    if (!(dofs[i] & dof::rz) && ks_ratio_ > 0.0)
      dt = std::min(dt, std::sqrt(inertia[i] / std::max(kr[i], 4.0 * kn_self * ks_ratio_ * r[i] * r[i])));
  }
  return dt;
}

void CundallStrack::report(const Scene&, Report& r) const {
  if (mode_ == StiffnessMode::Young)
    r.add("young", young_, "Pa", "kn = 2 E r1 r2/(r1 + r2)");
  else
    r.add("kn", kn_const_, "N/m", "constant normal stiffness");
  r.add("ks/kn", ks_ratio_, "", "shear to normal stiffness");
  r.add("friction", mu_, "", c_.mu.valid() ? "base µp (a friction plugin sets µ per contact)" : "interparticle friction µp");
  if (beta_ > 0) r.add("damping_ratio", beta_, "", "viscous normal damping ratio from the restitution coefficient");
}

}  // namespace gouge::cundall
