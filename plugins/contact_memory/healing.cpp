#include <cmath>

#include "contact_memory.hpp"
#include "gouge/error.hpp"
#include "gouge/lanes.hpp"
#include "gouge/reduce.hpp"
#include "gouge/thread_team.hpp"

namespace gouge::memory {

const ParamList& ContactHealing::params() {
  // Every parameter may change in a branch (`gouge run --from`): a hold with
  // healing and its b = 0 control start from one state.
  static const ParamList p = {
      Param::real("mu0", "", "friction of a fresh (or just slipped) contact, µ0").at_least(0).may_branch(),
      Param::real("b", "", "healing rate: µ grows by b per e-fold of contact age").at_least(0).may_branch(),
      Param::real("t0", "s", "reference time of the logarithm (the paper's law has none: t0 = 1 s)").def("1 s").above(0).may_branch(),
      Param::enumeration("form", {"log", "log1p"}, "log: µ0 + b ln(max(t/t0, 1)); log1p: µ0 + b ln(1 + t/t0)").def("log").may_branch(),
      Param::enumeration("reset", {"sliding", "slip_distance", "never"},
                         "what resets the age: sliding, a slip distance since the last reset, or never (age since "
                         "the contact formed)")
          .def("sliding").may_branch(),
      Param::real("reset_distance", "m", "slip that resets the age (reset: slip_distance)").opt().above(0).may_branch(),
      Param::real("clock_factor", "", "healing clock = factor x simulated time (see docs/contact-laws.md)").def("1").above(0).may_branch(),
      Param::real("cohesion0", "N", "cohesive shear strength of a fresh contact").def("0 N").at_least(0).may_branch(),
      Param::real("cohesion_b", "N", "cohesion healing rate per e-fold of age").def("0 N").at_least(0).may_branch(),
  };
  return p;
}

ContactHealing::ContactHealing(const Params& p, Scene& s)
    : mu0_(p.real("mu0")),
      b_(p.real("b")),
      t0_(p.real("t0")),
      factor_(p.real("clock_factor")),
      c0_(p.real("cohesion0")),
      cb_(p.real("cohesion_b")),
      reset_distance_(p.has("reset_distance") ? p.real("reset_distance") : 0.0),
      form_(p.str("form") == "log1p" ? Form::Log1p : Form::Log) {
  const std::string& r = p.str("reset");
  reset_ = r == "never" ? Reset::Never : r == "slip_distance" ? Reset::SlipDistance : Reset::Sliding;
  if (reset_ == Reset::SlipDistance && !p.has("reset_distance"))
    throw p.error("reset_distance", "reset: slip_distance needs the reset distance");
  auto& C = s.contacts;
  age_ = C.add<double>({"age", ColumnType::Real, "s", "time in static contact (healing clock) since the last reset", true, 0.0});
  mu_ = C.add<double>({"mu", ColumnType::Real, "", "current friction coefficient of the contact", true, mu0_});
  if (reset_ == Reset::SlipDistance)
    slip_acc_ = C.add<double>({"slip_since_reset", ColumnType::Real, "m", "plastic slip since the age was last reset", true, 0.0});
  if (c0_ > 0 || cb_ > 0)
    cohesion_ = C.add<double>({"cohesion", ColumnType::Real, "N", "current cohesive shear strength of the contact", true, c0_});
}

Contract ContactHealing::contract() const {
  // After the contact law: it must know which contacts slipped this step
  // (the `slip` column) and which are in contact (`real`).
  Contract c = {{res::contacts, Access::Read},
                {"contact.slip", Access::ReadFinal},
                {"contact.state", Access::ReadFinal},
                {"contact.mu", Access::Provide},
                {"contact.age", Access::Write}};
  if (cohesion_.valid()) c.push_back({"contact.cohesion", Access::Provide});
  return c;
}

void ContactHealing::setup(Scene& s) {
  auto& C = s.contacts;
  real_ = C.require<std::int8_t>("real", "contact_healing");
  slip_ = C.require<double>("slip", "contact_healing");
}

namespace {
// base + rate L(age): the law, as a function of plain values so that the
// per-contact loop keeps them in registers.
inline double heal_law(ContactHealing::Form form, double t0, double base, double rate, double age) {
  const double L = form == ContactHealing::Form::Log ? (age > t0 ? std::log(age / t0) : 0.0) : std::log1p(age / t0);
  return base + rate * L;
}

// The age of rows k .. k + L::width - 1 (one lane or two, gouge/lanes.hpp:
// the same bits either way), without a branch: a touching pair's age
// advances by the clock or resets to 0; an open pair keeps its values. A
// rule with a constant µ (rate 0) writes it here too: base + 0 L = base
// exactly (L is finite and >= 0), so the no-healing control needs no
// logarithm.
template <class L>
inline void advance(ContactHealing::Reset reset, std::size_t k, const std::int8_t* real, const double* slip,
                    double* acc, double* age, double dclock, double dist, double* fixed_mu, double mu0) {
  using V = typename L::V;
  using M = typename L::M;
  const V zero = L::set(0.0);
  const M live = L::not_(L::ne(L::load_i8(real + k), L::set(1.0)));
  const V a = L::load(age + k), next = a + L::set(dclock);
  V out = next;
  switch (reset) {
    // "Sliding" is slipping: plastic slip this step. A contact left at its
    // Coulomb limit without slipping (the measurements count it as sliding)
    // heals, and so is no longer at the limit.
    case ContactHealing::Reset::Sliding: out = L::select(L::gt(L::load(slip + k), zero), zero, next); break;
    case ContactHealing::Reset::SlipDistance: {
      const V c0 = L::load(acc + k), c = L::select(live, c0 + L::load(slip + k), c0);
      const M r = L::and_(live, L::ge(c, L::set(dist)));
      L::store(acc + k, L::select(r, zero, c));
      out = L::select(r, zero, next);
      break;
    }
    case ContactHealing::Reset::Never: break;
  }
  L::store(age + k, L::select(live, out, a));
  if (fixed_mu) L::store(fixed_mu + k, L::select(live, L::set(mu0), L::load(fixed_mu + k)));
}
}  // namespace

double ContactHealing::healed(double base, double rate, double age) const { return heal_law(form_, t0_, base, rate, age); }

void ContactHealing::step(Scene& s) {
  auto& C = s.contacts;
  const std::size_t m = C.size();
  const std::int8_t* real = C.col(real_).data();
  double* age = C.col(age_).data();
  double* mu = C.col(mu_).data();
  double* acc = slip_acc_.valid() ? C.col(slip_acc_).data() : nullptr;
  const double* slip = slip_.valid() ? C.col(slip_).data() : nullptr;
  double* coh = cohesion_.valid() ? C.col(cohesion_).data() : nullptr;
  const double dclock = s.dt * factor_, dist = reset_distance_, t0 = t0_;
  const Form form = form_;
  const Reset reset = reset_;
  // µ (and cohesion) of the touching pairs from their new age: written in
  // `advance` where the rate is 0, with the logarithm here otherwise.
  double* fixed_mu = b_ == 0.0 ? mu : nullptr;
  const bool heal_mu = !fixed_mu, heal_coh = coh != nullptr;
  const double mu0 = mu0_, b = b_, c0 = c0_, cb = cb_;
  auto heal = [&](std::size_t k) {
    if (real[k] != 1) return;
    if (heal_mu) mu[k] = heal_law(form, t0, mu0, b, age[k]);
    if (heal_coh) coh[k] = heal_law(form, t0, c0, cb, age[k]);
  };
  const std::size_t pairs = m / 2;
  parallel_ranges(pairs, worth_threads(m), [&](std::size_t lo, std::size_t hi) {
    for (std::size_t j = lo; j < hi; ++j) {
      advance<lanes::P2>(reset, 2 * j, real, slip, acc, age, dclock, dist, fixed_mu, mu0);
      if (heal_mu || heal_coh) {
        heal(2 * j);
        heal(2 * j + 1);
      }
    }
  });
  if (m % 2) {
    advance<lanes::S>(reset, m - 1, real, slip, acc, age, dclock, dist, fixed_mu, mu0);
    heal(m - 1);
  }
}

void ContactHealing::report(const Scene&, Report& r) const {
  r.add("healing_mu0", mu0_, "", "µ of a fresh contact");
  r.add("healing_b", b_, "", "µ = µ0 + b ln(t/t0)");
  r.add("healing_t0", t0_, "s", "reference time");
  r.add("healing_clock_factor", factor_, "", "healing clock / simulated time; µ shifts by b ln(factor)");
  r.add("healing_mu_at_1000_t0", healed(mu0_, b_, 1000 * t0_), "", "µ after a static contact of 1000 t0");
}

}  // namespace gouge::memory
