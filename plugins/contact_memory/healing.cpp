#include <cmath>

#include "contact_memory.hpp"
#include "gouge/reduce.hpp"
#include "gouge/error.hpp"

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
  // After the contact law: it must know which contacts slid this step.
  Contract c = {{res::contacts, Access::Read},
                {"contact.sliding", Access::ReadFinal},
                {"contact.mu", Access::Write},
                {"contact.age", Access::Write}};
  if (cohesion_.valid()) c.push_back({"contact.cohesion", Access::Write});
  return c;
}

void ContactHealing::setup(Scene& s) {
  auto& C = s.contacts;
  real_ = C.require<std::int32_t>("real", "contact_healing");
  slip_ = C.require<double>("slip", "contact_healing");
}

double ContactHealing::healed(double base, double rate, double age) const {
  const double L = form_ == Form::Log ? (age > t0_ ? std::log(age / t0_) : 0.0) : std::log1p(age / t0_);
  return base + rate * L;
}

void ContactHealing::step(Scene& s) {
  auto& C = s.contacts;
  const std::size_t m = C.size();
  const std::int32_t* real = C.col(real_).data();
  double* age = C.col(age_).data();
  double* mu = C.col(mu_).data();
  double* acc = slip_acc_.valid() ? C.col(slip_acc_).data() : nullptr;
  const double* slip = slip_.valid() ? C.col(slip_).data() : nullptr;
  double* coh = cohesion_.valid() ? C.col(cohesion_).data() : nullptr;
  const double dclock = s.dt * factor_;
#pragma omp parallel for schedule(static) if (worth_threads(m))
  for (std::size_t k = 0; k < m; ++k) {
    if (real[k] != 1) continue;  // open pairs keep their initial values (µ0, age 0)
    bool reset = false;
    switch (reset_) {
      // "Sliding" here is slipping: plastic slip this step. A contact left at
      // its Coulomb limit without slipping (the measurements count it as
      // sliding) heals, and so is no longer at the limit.
      case Reset::Sliding: reset = slip[k] > 0.0; break;
      case Reset::SlipDistance:
        acc[k] += slip[k];
        reset = acc[k] >= reset_distance_;
        break;
      case Reset::Never: break;
    }
    if (reset) {
      age[k] = 0.0;
      if (acc) acc[k] = 0.0;
    } else {
      age[k] += dclock;
    }
    mu[k] = healed(mu0_, b_, age[k]);
    if (coh) coh[k] = healed(c0_, cb_, age[k]);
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
