// Rate-and-state contacts: a single contact dragged at constant V reaches
// µss = a asinh(V/(2V0) exp((µ0 + b ln(V0/V))/a)) ≈ µ0 + (a − b) ln(V/V0);
// its response to a ×100 velocity step matches an independent high-accuracy
// (RK4) integration of the same spring-slider ODE to 1e-6.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "physics_util.hpp"

namespace {
using namespace gouge;
using test::Sim;
using test::num;


// Parameters of the contact (also used by the independent ODE).
constexpr double kN = 10.0, kKs = 1e5, kA = 0.01, kB = 0.015, kMu0 = 0.6, kV0 = 1e-6, kDc = 1e-6;

// A disk held at a fixed overlap on a floor (normal force N), its x velocity
// imposed: the contact is a spring (ks) in series with a rate-and-state slider.
std::string dragged(double dt, const std::string& evolution, double normal = kN) {
  return std::string("plugins: [integrator, collider, rate_state]\n") + R"(
domain:
  flat_walls: [{name: floor, point: [0 m, 0 m], normal: [0, 1]}]
time: {dt: )" + num(dt) + R"( s}
particles:
  - {type: inline, density: 1000 kg/m^3, xyr: [[0 m, )" + num(1e-3 - normal / 1e5) + R"( m, 1 mm]], blocked_dofs: xyZ}
engines:
  - type: force_resetter
  - type: verlet_collider
  - type: rate_state_contacts
    kn: 1e5 N/m
    ks_ratio: 1
    mu0: )" + num(kMu0) + R"(
    a: )" + num(kA) + R"(
    b: )" + num(kB) + R"(
    v0: )" + num(kV0) + R"( m/s
    dc: )" + num(kDc) + R"( m
    evolution: )" + evolution + R"(
  - type: newton
run: {steps: 1}
)";
}

double steady(double v) { return kA * std::asinh(v / (2 * kV0) * std::exp((kMu0 + kB * std::log(kV0 / v)) / kA)); }

TEST(RateState, ConstantVelocityReachesSteadyStateFriction) {
  for (const char* evo : {"aging", "slip"}) {
    for (double v : {1e-6, 1e-5}) {
      // N = 1 N: the spring loads to µss N within µ N/ks = 6 Dc of drag.
      Sim s(dragged(2e-4, evo, 1.0));
      s.vx(0) = v;
      // 60 Dc of drag: the transients have decayed far below 1e-9.
      s.step(static_cast<std::int64_t>(60 * kDc / v / 2e-4));
      const double mu = s.creal("mu")[0];
      EXPECT_NEAR(mu, steady(v), 1e-9) << evo << " V = " << v;
      // The familiar log form, to its approximation error (V >> V0 exp(-µ0/a)).
      EXPECT_NEAR(mu, kMu0 + (kA - kB) * std::log(v / kV0), 1e-9) << evo << " V = " << v;
      EXPECT_NEAR(s.creal("theta")[0], kDc / v, 1e-6 * kDc / v) << evo;
      EXPECT_NEAR(s.creal("slip_rate")[0], v, 1e-9 * v) << evo;
    }
  }
}

// The independent reference: the spring-slider ODE
//   dF/dt = ks (V_load − V),  V = 2 V0 sinh(F/(a N)) exp(−(µ0 + b ln(V0 θ/Dc))/a),
//   dθ/dt = 1 − V θ/Dc (aging),
// integrated with classical RK4 at a step far below the DEM's.
struct Ode {
  double F, theta;
  static double slip_rate(double F, double theta) {
    return 2 * kV0 * std::sinh(F / (kA * kN)) * std::exp(-(kMu0 + kB * std::log(kV0 * theta / kDc)) / kA);
  }
  void rhs(double f, double th, double vload, double& df, double& dth) const {
    const double v = slip_rate(f, th);
    df = kKs * (vload - v);
    dth = 1 - v * th / kDc;
  }
  void advance(double vload, double h) {
    double k1f, k1t, k2f, k2t, k3f, k3t, k4f, k4t;
    rhs(F, theta, vload, k1f, k1t);
    rhs(F + 0.5 * h * k1f, theta + 0.5 * h * k1t, vload, k2f, k2t);
    rhs(F + 0.5 * h * k2f, theta + 0.5 * h * k2t, vload, k3f, k3t);
    rhs(F + h * k3f, theta + h * k3t, vload, k4f, k4t);
    F += h / 6 * (k1f + 2 * k2f + 2 * k3f + k4f);
    theta += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
  }
};

TEST(RateState, VelocityStepMatchesAnIndependentIntegrationOfTheOde) {
  const double dt = 2e-6, v1 = 1e-6, v2 = 1e-4;  // a ×100 step, as Morgan's
  Sim s(dragged(dt, "aging"));
  // Put the contact in steady sliding at V1 (shear force µss(V1) N, θ = Dc/V1),
  // slide a little at V1, then step the load point to V2. The ODE starts from
  // the DEM's state at the step.
  s.vx(0) = v1;
  s.step(1);
  auto& C = s.scene().contacts;
  C.col(C.find<double>("fs_x"))[0] = steady(v1) * kN;  // the shear force on the floor, along +x
  C.col(C.find<double>("theta"))[0] = kDc / v1;
  s.step(1000);
  Ode ode{std::fabs(s.creal("fs_x")[0]), s.creal("theta")[0]};
  EXPECT_NEAR(ode.F / kN, steady(v1), 1e-9);
  s.vx(0) = v2;
  double peak = 0;
  const int sub = 50;  // RK4 steps per DEM step
  double worst = 0;
  // 0.5 s: 50 Dc/V2 of slip; ks is twice the critical (b - a) N/Dc, so the
  // approach to the new steady state is a slowly decaying oscillation.
  for (int n = 1; n <= 250000; ++n) {
    s.step();
    for (int k = 0; k < sub; ++k) ode.advance(v2, dt / sub);
    peak = std::max(peak, s.creal("mu")[0]);
    if (n % 500 == 0) {
      const double mu_dem = s.creal("mu")[0], mu_ode = ode.F / kN;
      worst = std::max(worst, std::fabs(mu_dem - mu_ode) / mu_ode);
    }
  }
  std::printf("worst relative difference from the RK4 integration: %.3g\n", worst);
  EXPECT_LT(worst, 1e-6);
  // And it went where rate and state say: a direct jump up by nearly a ln(100)
  // (the spring limits it), then the evolution down to µss(V2) = µss(V1) + (a − b) ln 100.
  EXPECT_GT(peak, steady(v1) + 0.7 * kA * std::log(100.0));
  EXPECT_LT(peak, steady(v1) + kA * std::log(100.0));
  EXPECT_NEAR(s.creal("mu")[0], steady(v2), 1e-4);
  EXPECT_LT(steady(v2), steady(v1));  // a < b: velocity weakening at the contact
}

}  // namespace
