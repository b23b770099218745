// Contacts that remember: friction (and cohesion) that change with the time a
// contact has spent in static contact, and static/dynamic friction. Both
// provide per-contact columns that the Cundall-Strack law reads (mu,
// mu_slide, cohesion); a scene that uses neither carries no such column.
// Equations and parameters: docs/contact-laws.md.
#pragma once

#include "gouge/engine.hpp"

namespace gouge::memory {

// contact_healing: the healing updater. After the contact law has decided
// which contacts slid, it advances each contact's age (time in static
// contact, times the healing-clock factor) and sets
//   µ = µ0 + b L(age),  cohesion = c0 + c_b L(age),
//   L = ln(max(age/t0, 1))  (form log: µ = µ0 for age <= t0), or
//   L = ln(1 + age/t0)      (form log1p: smooth at age = 0).
// What resets the age: slipping (plastic slip in this step; the default), a
// slip distance accumulated since the last reset, or never (the age since the
// contact formed).
class ContactHealing final : public Engine {
 public:
  enum class Form { Log, Log1p };
  enum class Reset { Sliding, SlipDistance, Never };
  static const ParamList& params();
  static const char* example() { return "{mu0: 0.3, b: 0.01}"; }
  ContactHealing(const Params& p, Scene& s);
  Contract contract() const override;
  void setup(Scene& s) override;
  void step(Scene& s) override;
  void report(const Scene& s, Report& r) const override;

  // µ0 + b L(age) (public for tests and measurements).
  double healed(double base, double rate, double age) const;

 private:
  double mu0_, b_, t0_, factor_, c0_, cb_, reset_distance_;
  Form form_;
  Reset reset_;
  ColumnId<double> age_, mu_, slip_acc_, cohesion_;
  ColumnId<std::int8_t> real_;
  ColumnId<double> slip_;
};

// static_dynamic_friction: µs while a contact sticks, µd from the onset of
// slip until it sticks again. It provides the contact columns mu (µs) and
// mu_slide (µd); the switching happens inside the contact law, in the step in
// which slip starts, so this engine has nothing to do per step.
class StaticDynamicFriction final : public Engine {
 public:
  static const ParamList& params();
  static const char* example() { return "{mu_static: 0.3, mu_dynamic: 0.25}"; }
  StaticDynamicFriction(const Params& p, Scene& s);
  Contract contract() const override {
    return {{"contact.mu", Access::Provide}, {"contact.mu_slide", Access::Provide}};
  }
  void step(Scene&) override {}
  void report(const Scene& s, Report& r) const override;

 private:
  double mu_s_, mu_d_;
};

}  // namespace gouge::memory
