#include "cundall_strack.hpp"

#include <algorithm>
#include <cmath>

#include "contact_batch.hpp"
#include "gouge/lanes.hpp"
#include "gouge/error.hpp"
#include "gouge/reduce.hpp"

namespace gouge::cundall {

// What split_reduction_rows -1 (the default) means: never, at any SIMD
// width. On the Intel Xeon (AVX-512 build, first session) storing in order
// was 1.47x faster at 1e4 disks (24000 rows), when the reduction gathered
// each row's force from three columns; since the fourth session's row
// records (one 32-byte load per row) it has measured slower on every
// machine: on the AMD EPYC Zen 3 (AVX2 build) the law 1.17x at 1e3, 1.21x at
// 2e3, 1.10x at 1e4, 1.13x at 1e5 and at 1e6; on the AMD EPYC Zen 5 (AVX-512
// build, eleventh session, from 8192 rows as the Intel default had it) the
// step 1.25x at 1e4 and 1.42x at 1e6, and 67 B per disk more at 1e6
// (interleaved A/B, same bits; docs/performance.md). The Intel machine was
// not measured with the row records.
constexpr std::size_t kSplitRowsDefault = 0;
static std::size_t split_rows(std::int64_t setting) {
  return setting < 0 ? kSplitRowsDefault : static_cast<std::size_t>(setting);
}

const ParamList& CundallStrack::params() {
  static const ParamList p = [] {
    ParamList l = contact::stiffness_params();
    l.push_back(Param::real("friction", "",
                            "interparticle friction coefficient µp (used unless a friction plugin sets µ per contact)")
                    .at_least(0));
    l.push_back(Param::boolean("yade_friction_angle",
                               "use tan(atan(µ)) as YADE's FrictMat does (differs from µ by an ulp for some µ)")
                    .def("false"));
    l.push_back(Param::boolean("one_at_a_time",
                               "compute one contact at a time instead of the build's SIMD width (GOUGE_SIMD): the "
                               "same bits, slower; to check the wide kernel, and the baseline a plugin law written one "
                               "contact at a time is timed against (tests/hertz_mindlin_example.sh)")
                    .def("false")
                    .speed_setting());
    l.push_back(Param::integer("split_reduction_rows",
                               "contact rows from which the law also stores each row's force in the force "
                               "reduction's particle-2 order, so that the reduction reads it in order instead of "
                               "gathering it (the same sums in the same order, so the same bits); 0: never; -1: "
                               "never, what measured faster on every machine since the row records (the AMD EPYC "
                               "Zen 3 and Zen 5: docs/performance.md); an A/B setting for other CPUs")
                    .def("-1")
                    .at_least(-1)
                    .speed_setting());
    l.push_back(Param::integer("record_ring_rows",
                               "on one thread, a table of more contact rows than this keeps the rows' force "
                               "records in a ring of this many rows, which the force reduction reads as the law "
                               "writes them (a power of two, at least 512; 0: every row's record kept until the "
                               "reduction, as with two threads). The same sums in the same order, so the same "
                               "bits; against no ring the step 0.96x at 1e3 and 2e3 disks, 0.98x at 1e4 and 0.92x at 1e6 "
                               "(docs/performance.md)")
                    .def("2048")
                    .at_least(0)
                    .speed_setting());
    return l;
  }();
  return p;
}

CundallStrack::CundallStrack(const Params& p, Scene& s)
    : k_(p),
      mu_(p.real("friction")),
      yade_tan_(p.boolean("yade_friction_angle")),
      one_lane_(p.boolean("one_at_a_time")),
      split_rows_(split_rows(p.integer("split_reduction_rows"))) {
  const auto ring = static_cast<std::size_t>(p.integer("record_ring_rows"));  // at_least(0)
  if (!contact::ForceReduction::valid_ring_rows(ring))
    throw p.error("record_ring_rows", std::to_string(ring) + " is not 0 or a power of two of at least " +
                                          std::to_string(2 * contact::kContactBlock));
  reduction_.set_ring_rows(ring);
  // Its forces go in the scene's workspace; with a constant kn, every
  // contact's kn and ks are declared once instead of stored per pair.
  c_.add(s.contacts, contact::Columns::kNoForceColumns,
         k_.young ? contact::Columns::kStiffnessColumns : contact::Columns::kStiffnessUniform);
  if (!k_.young) {
    const Scene::UniformStiffness mine{true, k_.kn, k_.ks_ratio * k_.kn};
    if (s.uniform_stiffness.set && (s.uniform_stiffness.kn != mine.kn || s.uniform_stiffness.ks != mine.ks))
      throw p.error("kn", "another contact law of this scene declared other constant stiffnesses");
    s.uniform_stiffness = mine;
  }
  energy_.publish(s, p, k_, c_);
}

Contract CundallStrack::contract() const {
  return {{res::contacts, Access::ReadFinal},      {res::position, Access::Read},
          {res::velocity, Access::Read},      {res::mass, Access::Read},
          {res::force, Access::Accumulate},   {"contact.force", Access::Write},
          {"contact.sliding", Access::Write}, {"contact.state", Access::Write},
          {"contact.stiffness", Access::Write}, {"contact.slip", Access::Write},
          {"flat_wall.force", Access::Write}, {"contact.mu", Access::ReadOptional},
          {"contact.mu_slide", Access::ReadOptional}, {"contact.cohesion", Access::ReadOptional}};
}

void CundallStrack::setup(Scene& s) {
  // Friction plugins add their columns in their constructors; all have run.
  mu_col_ = s.contacts.find<double>("mu");
  mu_slide_col_ = s.contacts.find<double>("mu_slide");
  cohesion_col_ = s.contacts.find<double>("cohesion");
  history_columns_ = contact::history_columns(s.contacts);
}

namespace {

// Per-contact inputs that are either a column (a friction plugin's) or one
// value for every contact, as a pointer to the batch's rows.
struct BatchInputs {
  // Where each row's force and particle 2's torque go for the reduction
  // (ForceReduction::split_apply), when `split`.
  bool split;
  const std::int32_t* pos2;
  double *f2x, *f2y, *t2;
  Table* contacts;                          // for erase_opened_rows
  const std::vector<std::size_t>* history;  // the columns a contact forgets when it opens
  const double* mu;        // friction coefficient per contact, or null: mu_value
  double mu_value;         // (tan(atan µ) with yade_friction_angle)
  const double* mu_slide;  // static/dynamic only
  const double* cohesion;  // or null: none
  double* rows;            // row k's (fx, fy, t1, t2) at rows + 4 (k & rows_mask) (ForceReduction::apply_rows_after)
  std::size_t rows_mask;   // all ones, or a ring's rows less one (ForceReduction::record_layout)
};

// What the law needs of a pair's two particles (or particle and flat wall).
template <class L>
struct PairInputs {
  typename L::V dx, dy, R, r1, r2, h, wnx, wny, dvx, dvy, rw, mred;
  typename L::M wall;
};

// The law's parts as policy types (in the spirit of MercuryDPM's
// Species<Normal, Tangential>): law_batch<Pairs, Stiffness, Dashpot,
// Friction> is the law made of one choice of each, chosen at run time by
// pick() below. A new variant of a part is one more type with the same
// static members, and one more choice in step().

// Pairs: where a pair's inputs come from.
struct DiskPairs {  // no flat walls: straight from the particle columns
  static constexpr bool walls = false;
};
struct WithFlatWalls {  // gathered per batch, a wall pair made to look like a disk pair
  static constexpr bool walls = true;
};

// Stiffness: kn of a contact that forms now (YADE's Ip2 runs once), in
// contact::Stiffness::normal's operations.
// per_contact: whether kn and ks are contact columns (else every contact's
// are K.kn and ks_ratio·K.kn, declared once in Scene::uniform_stiffness).
struct ConstantKn {
  static constexpr bool per_contact = false;
  template <class L>
  static typename L::V onset_kn(const contact::Stiffness& K, const PairInputs<L>&) {
    return L::set(K.kn);
  }
};
struct YoungKn {  // kn = 2 E r1 r2/(r1 + r2); a wall: 2 E r
  static constexpr bool per_contact = true;
  template <class L>
  static typename L::V onset_kn(const contact::Stiffness& K, const PairInputs<L>& q) {
    const typename L::V E2 = L::set(2.0 * K.E);
    return L::select(q.wall, E2 * q.r1, E2 * q.r1 * q.r2 / q.R);
  }
};

// Dashpot: the viscous part of the normal force.
struct NoDashpot {
  static constexpr bool needs_mass = false;
  template <class L>
  static void apply(const contact::PairBatch&, std::size_t, const contact::Stiffness&, typename L::V,
                    typename L::V, typename L::V&, typename L::V&) {}
};
struct LinearDashpot {
  static constexpr bool needs_mass = true;
  // fn -= cn vn with cn = 2β sqrt(m kn), not clipped at zero (as LAMMPS
  // gran/hooke): the force may turn slightly attractive as the contact
  // opens, which is what makes the restitution coefficient come out as
  // specified. `visc` is the energy it dissipates this step.
  template <class L>
  static void apply(const contact::PairBatch& b, std::size_t i, const contact::Stiffness& K, typename L::V kn,
                    typename L::V vdt, typename L::V& fn, typename L::V& visc) {
    const typename L::V vn_plain = L::load(b.g_vn_plain + i);
    const typename L::V cn = L::set(2.0 * K.beta) * L::sqrt(L::load(b.mred + i) * kn);
    visc = cn * vn_plain * vn_plain * vdt;
    fn -= cn * vn_plain;
  }
};

// Friction: the Coulomb cap on the trial shear force (compared squared, as
// YADE does), whether the contact slides, and whether it is at the limit
// (the measurements' `sliding`).
template <class L>
struct Cap {
  typename L::V cap;
  typename L::M slides, at_limit;
};
struct Coulomb {
  template <class L>
  static Cap<L> cap(typename L::V cap_static, typename L::M over_static, typename L::V trial2, typename L::V,
                    typename L::V, const BatchInputs&, std::size_t) {
    // At the cap to within 1e-6 counts as sliding (the measurements' criterion).
    constexpr double at_cap = (1.0 - 1e-6) * (1.0 - 1e-6);
    const typename L::M at_limit = L::or_(
        over_static, L::and_(L::gt(cap_static, L::set(0.0)), L::ge(trial2, L::set(at_cap) * cap_static * cap_static)));
    return {cap_static, over_static, at_limit};
  }
};
struct StaticDynamicCoulomb {
  // Slip starts above the static cap and continues at the dynamic one
  // (mu_slide, no cohesion while sliding) until the contact sticks.
  template <class L>
  static Cap<L> cap(typename L::V cap_static, typename L::M over_static, typename L::V trial2, typename L::V fn_pos,
                    typename L::V sliding_old, const BatchInputs& in, std::size_t k) {
    const typename L::M dynamic = L::or_(L::ne(sliding_old, L::set(0.0)), over_static);
    const typename L::V cap = L::select(dynamic, fn_pos * L::load(in.mu_slide + k), cap_static);
    const typename L::M slides = L::and_(dynamic, L::gt(trial2, cap * cap));
    return {cap, slides, slides};
  }
};

// From the batch's gathered arrays (scenes with flat walls).
template <class L, bool Damped>
inline PairInputs<L> from_batch(const contact::PairBatch& b, std::size_t i) {
  PairInputs<L> q;
  q.dx = L::load(b.dx + i), q.dy = L::load(b.dy + i), q.R = L::load(b.R + i);
  q.r1 = L::load(b.r1 + i), q.r2 = L::load(b.r2 + i), q.h = L::load(b.h + i);
  q.wnx = L::load(b.wnx + i), q.wny = L::load(b.wny + i);
  q.dvx = L::load(b.dvx + i), q.dvy = L::load(b.dvy + i), q.rw = L::load(b.rw + i);
  q.mred = Damped ? L::load(b.mred + i) : L::set(0.0);
  q.wall = L::ne(L::load(b.wall + i), L::set(0.0));
  return q;
}

// Straight from the particle columns (no flat walls: every pair is two
// disks), in the operations of contact::geometry (the scalar form rate_state
// uses; a change to the geometry goes into both).
template <class L, bool Damped>
inline PairInputs<L> from_particles(const contact::ParticleView& P, const contact::ColumnPointers& c, std::size_t k) {
  using V = typename L::V;
  PairInputs<L> q;
  const std::int32_t *p = c.id1 + k, *o = c.id2 + k;
  const V x1 = L::gather(P.x, p), y1 = L::gather(P.y, p), x2 = L::gather(P.x, o), y2 = L::gather(P.y, o);
  q.r1 = L::gather(P.r, p), q.r2 = L::gather(P.r, o);
  q.dx = x2 + L::load_i32(c.shx + k) * L::set(P.Lx) - x1;
  q.dy = y2 + L::load_i32(c.shy + k) * L::set(P.Ly) - y1;
  q.R = q.r1 + q.r2;
  q.dvx = L::gather(P.vx, o) - L::gather(P.vx, p);
  q.dvy = L::gather(P.vy, o) - L::gather(P.vy, p);
  q.rw = q.r1 * L::gather(P.w, p) + q.r2 * L::gather(P.w, o);
  q.h = q.wnx = q.wny = L::set(0.0);
  q.wall = L::ne(q.h, q.h);
  if constexpr (Damped) {
    typename L::V m;
    L::for_lanes(m, [&](int l) { return contact::reduced_mass(P, p[l], o[l]); });
    q.mred = m;
  } else {
    q.mred = L::set(0.0);
  }
  return q;
}

// The law in two stages over a batch, each a loop of short, independent
// iterations: one long chain per row (indexed loads, square root, division,
// then again for the shear force) would leave the out-of-order core waiting
// on latency; two shorter chains let it overlap several rows. Stage one
// leaves its results in the batch's arrays (L1-resident).

// Stage one, L::width rows from contact k = k0 + i: the geometry
// (contact::pair_geometry, the one implementation the scalar laws use too),
// whether the pair touches, the stiffness of a contact that forms now.
template <class L, class Stiffness, class Dashpot>
inline void geometry_rows(const contact::ColumnPointers& c, std::size_t k0, std::size_t i, const PairInputs<L>& q,
                          const contact::Stiffness& K, contact::PairBatch& b) {
  using V = typename L::V;
  using M = typename L::M;
  const std::size_t k = k0 + i;
  const V zero = L::set(0.0);
  const M was_real = L::ne(L::load_i8(c.real + k), zero);
  const contact::PairGeometry<L> g =
      contact::pair_geometry<L>(q.dx, q.dy, q.R, q.r1, q.r2, q.h, q.wnx, q.wny, q.dvx, q.dvy, q.rw, q.wall);
  // A pair becomes a contact when (r1 + r2)² - |d|² >= 0 (a wall: δ >= 0)
  // and stops being one when δ < 0.
  const M touching = L::ge(g.delta, zero);
  const M forms = L::select_m(q.wall, touching, L::ge(q.R * q.R - g.d2, zero));
  const M touch = L::select_m(was_real, touching, forms);
  L::store(b.g_vrx + i, g.vrx);
  L::store(b.g_vry + i, g.vry);
  if constexpr (Dashpot::needs_mass) {
    L::store(b.g_vn_plain + i, g.vn_plain);
    L::store(b.mred + i, q.mred);
  }
  L::store(b.g_nx + i, g.nx);
  L::store(b.g_ny + i, g.ny);
  L::store(b.g_delta + i, g.delta);
  L::store(b.g_arm1 + i, g.arm1);
  L::store(b.g_arm2 + i, g.arm2);
  if constexpr (Stiffness::per_contact) L::store(b.g_kn_new + i, Stiffness::template onset_kn<L>(K, q));
  L::store_mask(b.g_touch + i, touch);
  L::store_mask(b.g_was_real + i, was_real);
}

// Stage two, the same rows: the law proper, branch-free, in the same
// operations (the same bits) as the one-contact reference form,
// reference_law.hpp (tests/test_law_reference.cpp compares them on sheared
// layers), whatever the width.
template <class L, class Stiffness, class Dashpot, class Friction>
inline bool law_rows(const contact::ColumnPointers& c, std::size_t k0, std::size_t i, const BatchInputs& in,
                     const contact::Stiffness& K, double dt, contact::PairBatch& b) {
  using V = typename L::V;
  using M = typename L::M;
  const std::size_t k = k0 + i;
  const V zero = L::set(0.0), one = L::set(1.0), half = L::set(0.5), vdt = L::set(dt);
  const V nx = L::load(b.g_nx + i), ny = L::load(b.g_ny + i), delta = L::load(b.g_delta + i);
  const V vrx = L::load(b.g_vrx + i), vry = L::load(b.g_vry + i);
  const M touch = L::load_mask(b.g_touch + i), was_real = L::load_mask(b.g_was_real + i);
  // A pair not in contact holds its reset state (zeros: erase_opened), so
  // fn and slip need not be read: a pair that does not touch stores 0.
  const V nx_old = L::load(c.nx + k), ny_old = L::load(c.ny + k);
  const V fsx_old = L::load(c.fsx + k), fsy_old = L::load(c.fsy + k);
  const V mu = in.mu ? L::load(in.mu + k) : L::set(in.mu_value);
  const V coh = in.cohesion ? L::load(in.cohesion + k) : zero;
  const V sliding_old = L::load_i8(c.sliding + k);
  const M is_new = L::and_(touch, L::not_(was_real));
  // A new contact's springs, or the ones it formed with; with a constant kn
  // the same values for all (the same bits either way for a pair in contact,
  // the only rows whose kn and ks reach a result).
  V kn, ks, kn_old = zero, ks_old = zero;
  if constexpr (Stiffness::per_contact) {
    const V kn_new = L::load(b.g_kn_new + i);
    kn_old = L::load(c.kn + k), ks_old = L::load(c.ks + k);
    kn = L::select(is_new, kn_new, kn_old);
    ks = L::select(is_new, L::set(K.ks_ratio) * kn_new, ks_old);
  } else {
    kn = L::set(K.kn);
    ks = L::set(K.ks_ratio) * kn;
  }
  // The shear force, rotated with the contact frame (o = n_old × n), then
  // incremented by -ks Δus from the tangential relative velocity.
  const V o = L::select(is_new, zero, nx_old * ny - ny_old * nx);
  const V fsx0 = L::select(is_new, zero, fsx_old), fsy0 = L::select(is_new, zero, fsy_old);
  V sx = fsx0 - fsy0 * o, sy = fsy0 + fsx0 * o;
  const V vn = vrx * nx + vry * ny;
  sx -= ks * (vrx - vn * nx) * vdt;
  sy -= ks * (vry - vn * ny) * vdt;
  V fn = kn * delta;
  V visc = zero;
  Dashpot::template apply<L>(b, i, K, kn, vdt, fn, visc);
  const V fn_pos = L::select(L::lt(fn, zero), zero, fn);
  const V cap_static = fn_pos * mu + coh;
  const V trial2 = sx * sx + sy * sy;
  const M over_static = L::gt(trial2, cap_static * cap_static);
  const Cap<L> f = Friction::template cap<L>(cap_static, over_static, trial2, fn_pos, sliding_old, in, k);
  const V cap = f.cap;
  const M slides = f.slides, at_limit = f.at_limit;
  // The square root and two divisions only for a group where a lane slides
  // (a fifth of the contacts: about three groups of eight in five, three of
  // four in five): the divider is what bounds this loop.
  // Energies (PairBatch's partial sums, only where nonzero): YADE's plastic
  // slip·cap, the onset ½ kn δ², the dashpot's.
  V slip = zero;
  if (L::any(slides)) {
    const V trial = L::sqrt(trial2);
    const V ratio = L::select(slides, cap / trial, one);
    sx *= ratio;
    sy *= ratio;
    slip = L::select(slides, (trial - cap) / ks, zero);
    contact::add_to_lanes<L>(b.s_friction, i, L::select(touch, slip * cap, zero));
  }
  if (L::any(is_new)) contact::add_to_lanes<L>(b.s_onset, i, L::select(is_new, half * kn * delta * delta, zero));
  if constexpr (Dashpot::needs_mass) contact::add_to_lanes<L>(b.s_viscous, i, L::select(touch, visc, zero));
  // Forces on particle 1 and the torques, zero for a pair not in contact,
  // as the row's record (a 4x4 transpose in the four-lane form).
  const V fx = -fn * nx - sx, fy = -fn * ny - sy;
  const V cross = nx * fy - ny * fx;
  const V arm1 = L::load(b.g_arm1 + i), arm2 = L::load(b.g_arm2 + i);
  const V fx_c = L::select(touch, fx, zero), fy_c = L::select(touch, fy, zero);
  const V t2_c = L::select(touch, arm2 * cross, zero);
  L::store_rows4(in.rows + 4 * (k & in.rows_mask), fx_c, fy_c, L::select(touch, arm1 * cross, zero), t2_c);
  if (in.split) {
    L::scatter(in.f2x, in.pos2 + k, fx_c);
    L::scatter(in.f2y, in.pos2 + k, fy_c);
    L::scatter(in.t2, in.pos2 + k, t2_c);
  }
  // The new state; a pair not in contact keeps its (reset) state, and one
  // that opened is marked for erase_opened. `real`, kn and ks change only
  // when a contact forms or opens (a few rows in a thousand per step): they
  // are stored only then, so their cache lines are not written back every
  // step. Returns whether a contact opened in these rows.
  const M opened = L::and_(was_real, L::not_(touch));
  if (L::any(L::or_(is_new, opened)))
    L::store_i8(c.real + k, L::select(touch, one, L::select(was_real, L::set(contact::kOpened), zero)));
  if constexpr (Stiffness::per_contact)
    if (L::any(is_new)) {
      L::store(c.kn + k, L::select(touch, kn, kn_old));
      L::store(c.ks + k, L::select(touch, ks, ks_old));
    }
  L::store_i8(c.sliding + k, L::select(touch, L::select(at_limit, one, zero), sliding_old));
  L::store(c.nx + k, L::select(touch, nx, nx_old));
  L::store(c.ny + k, L::select(touch, ny, ny_old));
  L::store(c.fn + k, L::select(touch, fn, zero));
  L::store(c.fsx + k, L::select(touch, sx, fsx_old));
  L::store(c.fsy + k, L::select(touch, sy, fsy_old));
  L::store(c.slip + k, L::select(touch, slip, zero));
  return L::any(opened);
}

// Width: how many rows at a time.
struct Wide {  // the build's widest lanes (GOUGE_SIMD)
  using L = lanes::W;
};
struct OneLane {  // one at a time (the parameter one_at_a_time): the same bits
  using L = lanes::S;
};

// The law on the n rows of a batch: W::width at a time, then the rest one at
// a time.
template <class Width, class Pairs, class Stiffness, class Dashpot, class Friction>
void law_batch(const contact::ParticleView& P, const contact::ColumnPointers& c, std::size_t k0, std::size_t n,
               contact::PairBatch& b, const BatchInputs& in, const contact::Stiffness& K, double dt) {
  using lanes::S;
  using W = typename Width::L;
  constexpr bool walls = Pairs::walls, mass = Dashpot::needs_mass;
  if constexpr (walls) contact::gather(P, c, k0, n, mass, b);
  // (No prefetch of particle 2's columns: with the particles in strips
  // (collider::spatial_order) particle 2 is within a few strips of particle
  // 1, in L1 or L2, and asking for the next batch's made the law 1.05x
  // slower at 1e6 disks; with Morton order it had made it 0.93x.)
  std::size_t i = 0;
  for (; i + W::width <= n; i += W::width) {
    const PairInputs<W> q = walls ? from_batch<W, mass>(b, i) : from_particles<W, mass>(P, c, k0 + i);
    geometry_rows<W, Stiffness, Dashpot>(c, k0, i, q, K, b);
  }
  for (; i < n; ++i) {
    const PairInputs<S> q = walls ? from_batch<S, mass>(b, i) : from_particles<S, mass>(P, c, k0 + i);
    geometry_rows<S, Stiffness, Dashpot>(c, k0, i, q, K, b);
  }
  bool opened = false;
  for (i = 0; i + W::width <= n; i += W::width)
    opened |= law_rows<W, Stiffness, Dashpot, Friction>(c, k0, i, in, K, dt, b);
  for (; i < n; ++i) opened |= law_rows<S, Stiffness, Dashpot, Friction>(c, k0, i, in, K, dt, b);
  // The contacts that opened forget their history now, while the batch's
  // rows are in cache (contact::erase_opened, on this batch's rows only).
  if (opened) contact::erase_opened_rows(*in.contacts, c.real, *in.history, k0, k0 + n);
}

using LawBatch = void (*)(const contact::ParticleView&, const contact::ColumnPointers&, std::size_t, std::size_t,
                          contact::PairBatch&, const BatchInputs&, const contact::Stiffness&, double);

// A run-time choice between two policies of one part: B when `second`.
template <class A, class B>
struct Either {
  bool second;
};

// law_batch of one policy per part, each chosen at run time:
// pick<>(Either<A1, B1>{x}, Either<A2, B2>{y}, ...) instantiates every
// combination (here 2^5) and returns the chosen one.
template <class... Chosen>
LawBatch pick() {
  return &law_batch<Chosen...>;
}
template <class... Chosen, class A, class B, class... Rest>
LawBatch pick(Either<A, B> part, Rest... rest) {
  return part.second ? pick<Chosen..., B>(rest...) : pick<Chosen..., A>(rest...);
}

}  // namespace

void CundallStrack::step(Scene& s) {
  auto& C = s.contacts;
  const std::size_t m = C.size();
  // From split_reduction_rows rows the law also stores each row's force in
  // the order the reduction reads it (where gathered loads miss the cache:
  // a third of the step at 1e4 disks on the Intel machine); a smaller table
  // is gathered. The same sums in the same order either way.
  const bool split = split_rows_ > 0 && m >= split_rows_;
  reduction_.refresh(s, split);
  const double dt = s.dt;
  const contact::ParticleView P(s);
  const contact::ColumnPointers c(s, c_);
  const double* mu_col = mu_col_.valid() ? C.col(mu_col_).data() : nullptr;
  const double* mu_slide_col = mu_slide_col_.valid() ? C.col(mu_slide_col_).data() : nullptr;
  const double* coh_col = cohesion_col_.valid() ? C.col(cohesion_col_).data() : nullptr;
  const contact::Stiffness K = k_;
  const double mu_c = yade_tan_ ? std::tan(std::atan(mu_)) : mu_;
  const bool yade_tan = yade_tan_;
  const bool damped = K.beta > 0.0;
  const LawBatch law = pick<>(Either<Wide, OneLane>{one_lane_}, Either<DiskPairs, WithFlatWalls>{!s.flat_walls.empty()},
                              Either<ConstantKn, YoungKn>{K.young},
                              Either<NoDashpot, LinearDashpot>{damped}, Either<Coulomb, StaticDynamicCoulomb>{mu_slide_col != nullptr});
  // µ per contact: the friction plugin's column (through tan(atan µ) for
  // YADE's rounding, into a scratch column), or the law's constant.
  const double* mu_rows = mu_col;
  if (mu_col && yade_tan) {
    mu_tan_.resize(m);
    for (std::size_t k = 0; k < m; ++k) mu_tan_[k] = std::tan(std::atan(mu_col[k]));
    mu_rows = mu_tan_.data();
  }
  // The force records (fx, fy, t1, t2) per row, dead once the reduction
  // below has read them: every row's, or, on one thread, a ring the
  // reduction reads as the loop goes (ForceReduction::record_layout). The
  // scene's workspace, which the collider hands back to the system before
  // it rebuilds (workspace.hpp).
  const contact::ForceReduction::RecordLayout layout = reduction_.record_layout(s);
  double* const rows = s.workspace.doubles(4 * layout.rows);
  const BatchInputs in{split, reduction_.pos2(), reduction_.id2_force_x(), reduction_.id2_force_y(), reduction_.id2_torque(),
                       &C, &history_columns_, mu_rows, mu_c, mu_slide_col, coh_col, rows, layout.mask};

  // The rows are sorted by id1: the contacts of the particles' partition's
  // ranges (Scene::particle_split) are, near enough, the same shares of the
  // rows, so the loop takes those shares and the particles the reduction and
  // newton then update on a core are the ones whose contacts it computed.
  contact_split_.follow(&s.particle_split);
  contact::EnergyBlocks blocks(m, energy_blocks_);
  auto batches = [&](std::size_t lo, std::size_t hi, contact::EnergySums& es) {
    contact::for_each_batch_of(lo, hi, [&](std::size_t k0, std::size_t n) {
      contact::PairBatch b;
      b.clear_energies();
      law(P, c, k0, n, b, in, K, dt);
      es.friction += lane_partials_total(b.s_friction);
      es.viscous += lane_partials_total(b.s_viscous);
      es.onset += lane_partials_total(b.s_onset);
    });
  };
  auto block = [&](std::size_t bi) { blocks.run(bi, batches); };
  // The reduction reads the rows the loop wrote: both in one run() of the
  // thread team with a barrier between (apply_rows_after), or, in the split form, two.
  if (split) {
    for_blocks(&contact_split_, blocks.count(), worth_threads(m), block);
    reduction_.split_apply_rows(s, rows);
  } else {
    reduction_.apply_rows_after(s, rows, contact_split_, blocks.count(), block);
  }
  const contact::EnergySums e = blocks.total();
  energy_.add(s, e);
}

void CundallStrack::report(const Scene&, Report& r) const {
  if (k_.young)
    r.add("young", k_.E, "Pa", "kn = 2 E r1 r2/(r1 + r2)");
  else
    r.add("kn", k_.kn, "N/m", "constant normal stiffness");
  r.add("ks/kn", k_.ks_ratio, "", "shear to normal stiffness");
  r.add("friction", mu_, "", mu_col_.valid() ? "base µp (a friction plugin sets µ per contact)" : "interparticle friction µp");
  if (k_.beta > 0) r.add("damping_ratio", k_.beta, "", "viscous normal damping ratio from the restitution coefficient");
}

}  // namespace gouge::cundall
