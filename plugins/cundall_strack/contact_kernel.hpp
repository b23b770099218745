// What every 2D disk contact law shares, as inline code for the laws' own
// fused per-contact loops (YADE's Ig2 geometry and Ip2 stiffness; the Law2
// part differs per law):
//   - the contact columns every law provides (real, sliding, normal, forces, stiffness),
//   - disk-disk and disk-flat-wall geometry with YADE's relative velocity,
//   - the shear-force rotation with the contact frame,
//   - the stiffness rule and its parameters,
//   - the loop over contacts in fixed blocks, with the energies summed per block,
//   - the per-particle force reduction in a fixed order (thread-count independent),
//   - the critical-timestep estimate from the contact stiffnesses.
// plugins/cundall_strack/cundall_strack.cpp and plugins/rate_state/rate_state.cpp
// are the two laws built on it; a new law copies one of them.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "gouge/params.hpp"
#include "gouge/reduce.hpp"
#include "gouge/scene.hpp"

namespace gouge::contact {

// ---- parameters shared by the laws ------------------------------------------
inline ParamList stiffness_params() {
  return {
      Param::real("young", "Pa", "YADE-style stiffness: kn = 2 E r1 r2/(r1 + r2) (disk-wall: 2 E r); give this or kn")
          .opt()
          .above(0),
      Param::real("kn", "N/m", "constant normal stiffness; give this or young").opt().above(0),
      Param::real("ks_ratio", "", "ks/kn (YADE's FrictMat.poisson)").def("1").at_least(0),
      Param::real("restitution", "", "normal restitution coefficient of viscous damping; absent: no viscous damping")
          .opt()
          .above(0)
          .at_most(1),
  };
}

// kn fixed when a contact forms (YADE's Ip2 runs once); ks = ratio · kn.
struct Stiffness {
  bool young = false;
  double E = 0, kn = 0, ks_ratio = 1;
  double beta = 0;  // viscous damping ratio from the restitution coefficient; 0: none

  explicit Stiffness(const Params& p) {
    const bool has_e = p.has("young"), has_k = p.has("kn");
    if (has_e == has_k) throw p.error(has_e ? "kn" : "young", "give exactly one of `young` (YADE-style) or `kn` (constant)");
    young = has_e;
    E = has_e ? p.real("young") : 0.0;
    kn = has_k ? p.real("kn") : 0.0;
    ks_ratio = p.real("ks_ratio");
    if (p.has("restitution")) {
      const double e = p.real("restitution");
      const double le = std::log(e);
      beta = e >= 1.0 ? 0.0 : -le / std::sqrt(M_PI * M_PI + le * le);
    }
  }
  double normal(double r1, double r2, bool wall) const {
    if (!young) return kn;
    return wall ? 2.0 * E * r1 : 2.0 * E * r1 * r2 / (r1 + r2);
  }
  // Normal stiffness of a contact with an equal disk (for estimates).
  double self(double r) const { return young ? E * r : kn; }
};

// ---- the contact columns every law provides ---------------------------------
struct Columns {
  ColumnId<std::int32_t> real, sliding;
  ColumnId<double> nx, ny, fn, fsx, fsy, kn, ks, slip;  // history and state
  ColumnId<double> fx, fy, t1, t2;                         // scratch, per step

  void add(Table& C) {
    auto i32 = [&](const char* n, const char* doc) { return C.add<std::int32_t>({n, ColumnType::Int32, "", doc, true}); };
    auto real_col = [&](const char* n, const char* unit, const char* doc, bool ckpt = true) {
      return C.add<double>({n, ColumnType::Real, unit, doc, ckpt});
    };
    real = i32("real", "1 while the pair is in contact (overlap >= 0), 0 otherwise");
    sliding = i32("sliding", "1 if the contact slid this step (see the law for the criterion)");
    nx = real_col("nx", "", "contact normal x, from particle 1 to 2");
    ny = real_col("ny", "", "contact normal y");
    fn = real_col("fn", "N", "normal force (repulsive > 0; slightly negative only with viscous damping as a contact opens)");
    fsx = real_col("fs_x", "N", "shear force on particle 2, x (YADE's shearForce)");
    fsy = real_col("fs_y", "N", "shear force on particle 2, y");
    kn = real_col("kn", "N/m", "normal stiffness, fixed when the contact formed");
    ks = real_col("ks", "N/m", "shear stiffness, fixed when the contact formed");
    slip = real_col("slip", "m", "plastic slip this step");
    fx = real_col("f_x", "N", "contact force on particle 1, x (scratch)", false);
    fy = real_col("f_y", "N", "contact force on particle 1, y (scratch)", false);
    t1 = real_col("torque1", "N m", "torque on particle 1 (scratch)", false);
    t2 = real_col("torque2", "N m", "torque on particle 2 (scratch)", false);
  }
};

// Raw pointers to the pair and the common columns, fetched once per step.
struct ColumnPointers {
  const std::int32_t *id1, *id2, *shx, *shy;
  std::int32_t *real, *sliding;
  double *nx, *ny, *fn, *fsx, *fsy, *kn, *ks, *slip, *fx, *fy, *t1, *t2;
  ColumnPointers(Scene& s, const Columns& c)
      : id1(s.contacts.col(s.c.id1).data()),
        id2(s.contacts.col(s.c.id2).data()),
        shx(s.contacts.col(s.c.shift_x).data()),
        shy(s.contacts.col(s.c.shift_y).data()),
        real(s.contacts.col(c.real).data()),
        sliding(s.contacts.col(c.sliding).data()),
        nx(s.contacts.col(c.nx).data()),
        ny(s.contacts.col(c.ny).data()),
        fn(s.contacts.col(c.fn).data()),
        fsx(s.contacts.col(c.fsx).data()),
        fsy(s.contacts.col(c.fsy).data()),
        kn(s.contacts.col(c.kn).data()),
        ks(s.contacts.col(c.ks).data()),
        slip(s.contacts.col(c.slip).data()),
        fx(s.contacts.col(c.fx).data()),
        fy(s.contacts.col(c.fy).data()),
        t1(s.contacts.col(c.t1).data()),
        t2(s.contacts.col(c.t2).data()) {}
};

// Marks a pair whose contact opened this step; erase_opened() then resets it.
inline constexpr std::int32_t kOpened = -1;

// This step's energies, summed over contacts (J).
struct EnergySums {
  double friction = 0.0;  // slip times the shear force after it
  double viscous = 0.0;   // the normal dashpot's dissipation
  double onset = 0.0;     // ½ kn δ² of the contacts that formed this step
};

// Calls block(lo, hi, sums) for fixed blocks [lo, hi) of kContactBlock rows
// covering [0, m), the blocks in parallel, each adding its energies to its
// own sums, and adds the block sums in block order: the sums have the same
// bits for any number of threads. The energies never go through per-contact
// columns (memory traffic the loop does not need).
inline constexpr std::size_t kContactBlock = 512;
template <class Block>
EnergySums for_each_block(std::size_t m, std::vector<EnergySums>& partial, Block&& block) {
  const std::size_t blocks = (m + kContactBlock - 1) / kContactBlock;
  partial.assign(blocks, EnergySums{});
  EnergySums* part = partial.data();
#pragma omp parallel for schedule(static) if (worth_threads(m))
  for (std::size_t b = 0; b < blocks; ++b) {
    EnergySums e;
    block(b * kContactBlock, std::min(m, (b + 1) * kContactBlock), e);
    part[b] = e;
  }
  EnergySums total;
  for (const EnergySums& e : partial) {
    total.friction += e.friction;
    total.viscous += e.viscous;
    total.onset += e.onset;
  }
  return total;
}

// Calls body(k, sums) for every contact k in [0, m), in for_each_block's
// blocks, each block's energies summed in row order.
template <class Body>
EnergySums for_each_contact(std::size_t m, std::vector<EnergySums>& partial, Body&& body) {
  return for_each_block(m, partial, [&](std::size_t lo, std::size_t hi, EnergySums& e) {
    for (std::size_t k = lo; k < hi; ++k) body(k, e);
  });
}

// The energy quantities every law publishes (`<label>.friction_dissipation`,
// `.viscous_dissipation`, `.onset_work`) and the `contact_law.kn_typical` the
// wall controller turns into the stiffness number.
struct EnergyQuantities {
  std::size_t friction = 0, viscous = 0, onset = 0;
  // Per flat wall: `<name>.force_x`, `.force_y` and `.work` (the work the wall
  // does on the particles; a moving flat wall feeds the energy balance).
  std::vector<std::size_t> wall_fx, wall_fy, wall_work;
  void publish(Scene& s, const Params& p, const Stiffness& k) {
    const std::string& l = p.label();
    friction = s.publish(l + ".friction_dissipation", "J", "energy dissipated by slip at contacts since the start", l);
    viscous = s.publish(l + ".viscous_dissipation", "J", "energy dissipated by viscous normal damping since the start", l);
    onset = s.publish(l + ".onset_work", "J",
                      "elastic energy ½ kn δ² that contacts already had when detected (the leapfrog's discrete onset; "
                      "large at step 1 for a loaded packing)",
                      l);
    for (const auto& w : s.flat_walls) {
      wall_fx.push_back(s.publish(w.name + ".force_x", "N", "force of the particles on flat wall " + w.name + ", x", l));
      wall_fy.push_back(s.publish(w.name + ".force_y", "N", "force of the particles on flat wall " + w.name + ", y", l));
      wall_work.push_back(s.publish(w.name + ".work", "J", "work flat wall " + w.name + " has done on the particles", l));
    }
    // One contact law per scene: the name does not carry the label.
    const std::size_t q_kn = s.publish("contact_law.kn_typical", "N/m", "typical normal stiffness (kn, or E times the mean radius)", l);
    const auto& r = s.particles.col(s.p.radius);
    double rsum = 0;
    for (double ri : r) rsum += ri;
    s.quantities[q_kn].value = k.self(r.empty() ? 0.0 : rsum / static_cast<double>(r.size()));
  }
  // Adds this step's energies (for_each_contact's sums) and the flat walls' work.
  void add(Scene& s, const EnergySums& e) const;
};

// Columns reset when a contact opens: everything but the pair and its image,
// and the per-step scratch. Call in setup(), after every plugin added its own.
inline std::vector<std::size_t> history_columns(const Table& C) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < C.column_count(); ++i) {
    const ColumnSpec& cs = C.spec(i);
    const bool core = cs.name == "id1" || cs.name == "id2" || cs.name == "shift_x" || cs.name == "shift_y";
    if (!core && cs.checkpointed) out.push_back(i);
  }
  return out;
}

// Resets every history column of the pairs marked kOpened (a contact that
// opened forgets everything, plugin history included). Rows are independent:
// in parallel (serial, it would cap two threads' speed-up at 1e4 disks).
inline void erase_opened(Table& C, std::int32_t* real, const std::vector<std::size_t>& history) {
  const std::size_t m = C.size();
#pragma omp parallel for schedule(static) if (worth_threads(m))
  for (std::size_t k = 0; k < m; ++k) {
    if (real[k] != kOpened) continue;
    for (std::size_t col : history) C.reset_cell(col, k);
    real[k] = 0;
  }
}

// ---- geometry -----------------------------------------------------------------
// Raw pointers to the particle state, fetched once per step.
struct ParticleView {
  const double *x, *y, *vx, *vy, *w, *r, *m;
  const std::int32_t* dofs;
  double Lx, Ly;
  const FlatWall* walls;
  explicit ParticleView(const Scene& s)
      : x(s.particles.col(s.p.x).data()),
        y(s.particles.col(s.p.y).data()),
        vx(s.particles.col(s.p.vx).data()),
        vy(s.particles.col(s.p.vy).data()),
        w(s.particles.col(s.p.omega).data()),
        r(s.particles.col(s.p.radius).data()),
        m(s.particles.col(s.p.mass).data()),
        dofs(s.particles.col(s.p.dofs).data()),
        Lx(s.cell.period[0]),
        Ly(s.cell.period[1]),
        walls(s.flat_walls.data()) {}
};

struct Geometry {
  double nx, ny;      // normal, from 1 to 2
  double delta;       // overlap
  double arm1, arm2;  // torque arms r - δ/2 (arm2 = 0 for a wall)
  double vrx, vry;    // YADE's relative velocity at the contact
  double vn_plain;    // (v2 - v1)·n, for viscous damping
  double r2;          // radius of 2 (0 for a wall)
  bool wall;
};

enum class Touch { None, Erase, Contact };

// A pair becomes a contact when (r1 + r2)² - |d|² >= 0 and stops being one
// when δ < 0 (YADE). `was_real`: the pair was a contact last step.
inline Touch geometry(const ParticleView& P, std::int32_t i, std::int32_t j, std::int32_t sx, std::int32_t sy,
                      bool was_real, Geometry& g) {
  g.wall = j < 0;
  if (!g.wall) {
    const double dx = P.x[j] + sx * P.Lx - P.x[i], dy = P.y[j] + sy * P.Ly - P.y[i];
    const double R = P.r[i] + P.r[j];
    const double d2 = dx * dx + dy * dy;
    if (!was_real && R * R - d2 < 0) return Touch::None;
    const double d = std::sqrt(d2);
    // One division for the normal and α (YADE divides three times; the
    // products differ from its quotients by an ulp at most).
    const double inv_d = 1.0 / d;
    g.nx = dx * inv_d;
    g.ny = dy * inv_d;
    g.delta = R - d;
    if (was_real && g.delta < 0) return Touch::Erase;
    g.r2 = P.r[j];
    g.arm1 = P.r[i] - 0.5 * g.delta;
    g.arm2 = P.r[j] - 0.5 * g.delta;
    // α (v2 - v1) + (r1 ω1 + r2 ω2)(n_y, -n_x), α = (r1 + r2)/(r1 + r2 - δ)
    // (YADE's avoidGranularRatcheting); rotational branch r, not r - δ/2.
    const double alpha = R * inv_d;
    const double rw = P.r[i] * P.w[i] + P.r[j] * P.w[j];
    g.vrx = alpha * (P.vx[j] - P.vx[i]) + rw * g.ny;
    g.vry = alpha * (P.vy[j] - P.vy[i]) - rw * g.nx;
    g.vn_plain = (P.vx[j] - P.vx[i]) * g.nx + (P.vy[j] - P.vy[i]) * g.ny;
    return Touch::Contact;
  }
  const FlatWall& W = P.walls[-j - 1];
  const double h = (P.x[i] - W.point[0]) * W.normal[0] + (P.y[i] - W.point[1]) * W.normal[1];
  g.delta = P.r[i] - h;
  if (!was_real && g.delta < 0) return Touch::None;
  if (was_real && g.delta < 0) return Touch::Erase;
  g.nx = -W.normal[0];  // from the particle (1) towards the wall (2)
  g.ny = -W.normal[1];
  g.r2 = 0.0;
  g.arm1 = P.r[i] - 0.5 * g.delta;
  g.arm2 = 0.0;
  const double rw = P.r[i] * P.w[i];
  g.vrx = (W.velocity[0] - P.vx[i]) + rw * g.ny;
  g.vry = (W.velocity[1] - P.vy[i]) - rw * g.nx;
  g.vn_plain = (W.velocity[0] - P.vx[i]) * g.nx + (W.velocity[1] - P.vy[i]) * g.ny;
  return Touch::Contact;
}

// The reduced mass of a pair (a particle with blocked x and y counts as
// infinitely heavy; a flat wall too), for the viscous dashpot only: a
// division the undamped law does not pay.
inline double reduced_mass(const ParticleView& P, std::int32_t i, std::int32_t j) {
  if (j < 0) return P.m[i];
  const bool free1 = (P.dofs[i] & (dof::x | dof::y)) != (dof::x | dof::y);
  const bool free2 = (P.dofs[j] & (dof::x | dof::y)) != (dof::x | dof::y);
  return free1 && free2 ? P.m[i] * P.m[j] / (P.m[i] + P.m[j]) : (free1 ? P.m[i] : P.m[j]);
}

// YADE's first-order rotation of the shear force with the contact frame,
// Fs <- Fs - Fs × (0, 0, o), o = n_old × n; not renormalised.
inline void rotate_shear(double& fsx, double& fsy, double o) {
  const double x = fsx - fsy * o, y = fsy + fsx * o;
  fsx = x;
  fsy = y;
}

// Force on 1 and torques from the normal force and the shear force (on 2).
inline void forces(const Geometry& g, double fn, double fsx, double fsy, double& fx, double& fy, double& t1, double& t2) {
  fx = -fn * g.nx - fsx;
  fy = -fn * g.ny - fsy;
  const double cross = g.nx * fy - g.ny * fx;
  t1 = g.arm1 * cross;
  t2 = g.arm2 * cross;
}

// For a pair that touches this step: a new contact gets its stiffness (fixed
// for its life, YADE's Ip2 runs once), no shear force yet, and its onset
// energy counted, and the rotation is 0; an existing contact returns
// o = n_old × n, the sine of its normal's rotation since the last step.
inline double form_or_rotate(const ColumnPointers& c, std::size_t k, const Geometry& g, const Stiffness& K, double r1,
                             EnergySums& e) {
  if (!c.real[k]) {
    c.real[k] = 1;
    c.kn[k] = K.normal(r1, g.r2, g.wall);
    c.ks[k] = K.ks_ratio * c.kn[k];
    c.fsx[k] = c.fsy[k] = 0.0;
    e.onset += 0.5 * c.kn[k] * g.delta * g.delta;
    return 0.0;
  }
  return c.nx[k] * g.ny - c.ny[k] * g.nx;
}

// The start of every law's per-contact step: clears the row's per-step
// scratch, computes the geometry, marks a contact that opened (kOpened) and
// forms or rotates one that touches. Returns false when the pair is not in
// contact this step; otherwise `o` is the normal's rotation (form_or_rotate).
inline bool begin_contact(const ColumnPointers& c, std::size_t k, const ParticleView& P, const Stiffness& K, Geometry& g,
                          double& o, EnergySums& e) {
  c.fx[k] = c.fy[k] = c.t1[k] = c.t2[k] = 0.0;
  const Touch t = geometry(P, c.id1[k], c.id2[k], c.shx[k], c.shy[k], c.real[k] != 0, g);
  if (t == Touch::None) return false;
  if (t == Touch::Erase) {
    c.real[k] = kOpened;
    return false;
  }
  o = form_or_rotate(c, k, g, K, P.r[c.id1[k]], e);
  return true;
}

// Stores a contact's new state (its normal becomes next step's n_old) and
// its forces and torques.
inline void store(const ColumnPointers& c, std::size_t k, const Geometry& g, double fn, double sx, double sy, double slip) {
  c.fsx[k] = sx;
  c.fsy[k] = sy;
  c.nx[k] = g.nx;
  c.ny[k] = g.ny;
  c.fn[k] = fn;
  c.slip[k] = slip;
  forces(g, fn, sx, sy, c.fx[k], c.fy[k], c.t1[k], c.t2[k]);
}

// ---- the per-particle reduction ------------------------------------------------
// Each particle sums, in a fixed order, first the contacts where it is id1 (a
// contiguous run of rows: the collider keeps the table sorted by id1), then
// those where it is id2 (in row order): the same bits for any number of
// threads, and no branch per contact. Rebuilt when the contact list changes.
class ForceReduction {
 public:
  void refresh(const Scene& s) {
    if (generation_ == s.contacts_generation && first1_.size() == s.size() + 1) return;
    const std::size_t n = s.size(), m = s.contacts.size();
    const std::int32_t* id1 = s.contacts.col(s.c.id1).data();
    const std::int32_t* id2 = s.contacts.col(s.c.id2).data();
    first1_.assign(n + 1, 0);
    first2_.assign(n + 1, 0);
    for (std::size_t k = 0; k < m; ++k) {
      ++first1_[static_cast<std::size_t>(id1[k]) + 1];
      if (id2[k] >= 0) ++first2_[static_cast<std::size_t>(id2[k]) + 1];
    }
    for (std::size_t i = 0; i < n; ++i) {
      first1_[i + 1] += first1_[i];
      first2_[i + 1] += first2_[i];
    }
    sorted_by_id1_ = true;
    for (std::size_t k = 1; k < m && sorted_by_id1_; ++k) sorted_by_id1_ = id1[k - 1] <= id1[k];
    as1_.clear();
    if (!sorted_by_id1_) {  // a table not sorted by id1 (not from verlet_collider): list the rows
      as1_.assign(m, 0);
      std::vector<std::int32_t> fill(first1_.begin(), first1_.end() - 1);
      for (std::size_t k = 0; k < m; ++k) as1_[static_cast<std::size_t>(fill[static_cast<std::size_t>(id1[k])]++)] = static_cast<std::int32_t>(k);
    }
    as2_.assign(static_cast<std::size_t>(first2_[n]), 0);
    std::vector<std::int32_t> fill(first2_.begin(), first2_.end() - 1);
    walls_.clear();
    for (std::size_t k = 0; k < m; ++k) {
      if (id2[k] >= 0)
        as2_[static_cast<std::size_t>(fill[static_cast<std::size_t>(id2[k])]++)] = static_cast<std::int32_t>(k);
      else
        walls_.push_back(static_cast<std::int32_t>(k));
    }
    generation_ = s.contacts_generation;
  }

  // Adds the contacts' forces and torques to the particles (and flat walls).
  void apply(Scene& s, const double* cfx, const double* cfy, const double* ct1, const double* ct2) const {
    double* fx = s.particles.col(s.p.fx).data();
    double* fy = s.particles.col(s.p.fy).data();
    double* tq = s.particles.col(s.p.torque).data();
    const std::size_t n = s.size();
    const std::int32_t* f1 = first1_.data();
    const std::int32_t* f2 = first2_.data();
    const std::int32_t* a1 = sorted_by_id1_ ? nullptr : as1_.data();
    const std::int32_t* a2 = as2_.data();
#pragma omp parallel for schedule(static) if (worth_threads(n + s.contacts.size()))
    for (std::size_t p = 0; p < n; ++p) {
      double sx = 0, sy = 0, st = 0;
      for (std::int32_t e = f1[p]; e < f1[p + 1]; ++e) {
        const std::int32_t k = a1 ? a1[e] : e;
        sx += cfx[k];
        sy += cfy[k];
        st += ct1[k];
      }
      for (std::int32_t e = f2[p]; e < f2[p + 1]; ++e) {
        const std::int32_t k = a2[e];
        sx -= cfx[k];
        sy -= cfy[k];
        st += ct2[k];
      }
      fx[p] += sx;
      fy[p] += sy;
      tq[p] += st;
    }
    const std::int32_t* id2 = s.contacts.col(s.c.id2).data();
    for (auto& W : s.flat_walls) W.force[0] = W.force[1] = 0.0;
    for (std::int32_t k : walls_) {
      FlatWall& W = s.flat_walls[static_cast<std::size_t>(-id2[k] - 1)];
      W.force[0] -= cfx[k];
      W.force[1] -= cfy[k];
    }
  }

 private:
  std::uint64_t generation_ = ~std::uint64_t{0};
  bool sorted_by_id1_ = true;
  std::vector<std::int32_t> first1_, first2_, as1_, as2_, walls_;
};

// ---- timestep -----------------------------------------------------------------
// Per particle: dt_i = min(sqrt(m/K_t), sqrt(I/K_r)) with K summed over its
// contacts (YADE's GlobalStiffnessTimeStepper convention), and at least the
// stiffness of 4 contacts with an equal disk, so a loose packing that will
// densify is not given a timestep it cannot keep.
inline double critical_timestep(const Scene& s, const Columns& c, const Stiffness& k) {
  const auto& P = s.particles;
  const auto& C = s.contacts;
  const std::size_t n = s.size(), m = C.size();
  std::vector<double> kx(n, 0.0), ky(n, 0.0), kr(n, 0.0);
  const auto& id1 = C.col(s.c.id1);
  const auto& id2 = C.col(s.c.id2);
  const auto& real = C.col(c.real);
  const auto& cnx = C.col(c.nx);
  const auto& cny = C.col(c.ny);
  const auto& ckn = C.col(c.kn);
  const auto& cks = C.col(c.ks);
  const auto& r = P.col(s.p.radius);
  for (std::size_t q = 0; q < m; ++q) {
    if (real[q] <= 0) continue;
    const double nx2 = cnx[q] * cnx[q], ny2 = cny[q] * cny[q];
    for (std::int32_t p : {id1[q], id2[q]}) {
      if (p < 0) continue;
      kx[p] += ckn[q] * nx2 + cks[q] * ny2;
      ky[p] += ckn[q] * ny2 + cks[q] * nx2;
      kr[p] += cks[q] * r[p] * r[p];
    }
  }
  const auto& mass = P.col(s.p.mass);
  const auto& inertia = P.col(s.p.inertia);
  const auto& dofs = P.col(s.p.dofs);
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const double kself = k.self(r[i]);
    const double k_floor = 4.0 * kself * (1.0 + k.ks_ratio);
    if ((dofs[i] & (dof::x | dof::y)) != (dof::x | dof::y))
      dt = std::min(dt, std::sqrt(mass[i] / std::max({kx[i], ky[i], k_floor})));
    if (!(dofs[i] & dof::rz) && k.ks_ratio > 0.0)
      dt = std::min(dt, std::sqrt(inertia[i] / std::max(kr[i], 4.0 * kself * k.ks_ratio * r[i] * r[i])));
  }
  return dt;
}

// ---- stored energy ----------------------------------------------------------------
// ½ fn²/kn + ½ |fs|²/ks over the contacts (the linear springs' energy), for
// the stability guard's energy account (Engine::stored_energy). The same sum
// as the energy_balance measurement's elastic energy.
inline double elastic_energy(const Scene& s, const Columns& c) {
  const auto& C = s.contacts;
  const std::int32_t* real = C.col(c.real).data();
  const double* fn = C.col(c.fn).data();
  const double* fsx = C.col(c.fsx).data();
  const double* fsy = C.col(c.fsy).data();
  const double* kn = C.col(c.kn).data();
  const double* ks = C.col(c.ks).data();
  return fixed_order_sum(C.size(), [&](std::size_t k) {
    if (real[k] <= 0) return 0.0;
    double e = kn[k] > 0.0 ? 0.5 * fn[k] * fn[k] / kn[k] : 0.0;
    if (ks[k] > 0.0) e += 0.5 * (fsx[k] * fsx[k] + fsy[k] * fsy[k]) / ks[k];
    return e;
  });
}

inline void EnergyQuantities::add(Scene& s, const EnergySums& e) const {
  s.quantities[friction].value += e.friction;
  s.quantities[viscous].value += e.viscous;
  s.quantities[onset].value += e.onset;
  // Flat walls move with their imposed velocity this step (newton moves them).
  for (std::size_t w = 0; w < wall_fx.size(); ++w) {
    const FlatWall& W = s.flat_walls[w];
    s.quantities[wall_fx[w]].value = W.force[0];
    s.quantities[wall_fy[w]].value = W.force[1];
    s.quantities[wall_work[w]].value -= (W.force[0] * W.velocity[0] + W.force[1] * W.velocity[1]) * s.dt;
  }
}

}  // namespace gouge::contact
