// The wall controller's servo with a viscous normal dashpot in the contact
// law, at its default gain (servo_gain: 1, as scenes/base/layer_2000.yaml
// sets it): the 2000-disk layer of scenes/shear_basic.yaml sheared for 2500
// steps with `restitution` 0.73 and 0.5 must hold σn at its target without
// the wall's velocity flipping sign step after step, and the energy balance
// must close. Before the servo left the dashpot's force out of its error
// (plugins/walls/wall_controller.cpp), the loop was unstable for
// g (1 + 2 C/(K Δt)) > 2: from step 3 the wall jumped between ±max_normal_
// velocity, σn swung between -30 and 130 MPa and the residual was -14x the
// work in.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "gouge/h5.hpp"
#include "gouge/run_loop.hpp"
#include "gouge/simulation.hpp"
#include "test_util.hpp"

namespace {
using namespace gouge;

constexpr double kTarget = 40e6;       // Pa, the scene's normal_stress
constexpr double kMaxVelocity = 1e-6;  // m/s, the scene's max_normal_velocity
constexpr std::int64_t kSteps = 2500;
constexpr std::size_t kTransient = 250;  // steps left out of the statistics

struct Series {
  std::vector<double> sigma_n, v_normal, residual_relative;
};

Series run_layer(const std::string& out, const std::string& restitution) {
  PluginManager pm;
  LoadOptions lo;
  lo.output = out;
  lo.overrides = {"run.steps=" + std::to_string(kSteps), "output.every=1", "output.writers=[]",
                  "engines.cundall_strack.restitution=" + restitution};
  Simulation sim(std::string(GOUGE_TEST_SOURCE_DIR) + "/scenes/shear_basic.yaml", lo, pm);
  RunOutcome r = run_simulation(sim, {});
  EXPECT_EQ(r.status, RunOutcome::Status::Finished) << r.message;
  h5::Id f = h5::open_file(out, false);
  h5::Id s = h5::open_group(f, "series");
  return {h5::read_array<double>(s, "normal_stress"), h5::read_array<double>(s, "wall.normal_velocity"),
          h5::read_array<double>(s, "energy_residual_relative")};
}

class ServoWithDashpot : public ::testing::TestWithParam<const char*> {};

TEST_P(ServoWithDashpot, DefaultGainHoldsNormalStressWithoutChattering) {
  test::TempDir dir;
  const Series s = run_layer(dir.file("layer.h5"), GetParam());
  ASSERT_EQ(s.sigma_n.size(), static_cast<std::size_t>(kSteps + 1));  // steps 0..kSteps

  // σn over the sheared layer after the first 250 steps (the servo settles
  // within ~10; the old one had diverged by then): mean within 2 % of the
  // target, and steady (the undamped layer's standard deviation is ~0.4 %).
  double sum = 0, sum2 = 0;
  std::size_t n = 0, flips = 0, capped = 0;
  for (std::size_t k = kTransient; k < s.sigma_n.size(); ++k) {
    sum += s.sigma_n[k];
    sum2 += s.sigma_n[k] * s.sigma_n[k];
    ++n;
    if (s.v_normal[k] * s.v_normal[k - 1] < 0) ++flips;
    if (std::fabs(s.v_normal[k]) >= kMaxVelocity) ++capped;
  }
  const double mean = sum / static_cast<double>(n);
  const double sd = std::sqrt(std::max(0.0, sum2 / static_cast<double>(n) - mean * mean));
  EXPECT_NEAR(mean / kTarget, 1.0, 0.02) << "mean σn " << mean / 1e6 << " MPa";
  EXPECT_LT(sd / kTarget, 0.02) << "σn standard deviation " << sd / 1e6 << " MPa";

  // Chattering: the unstable servo reversed the wall every step at the cap.
  // A stable one changes direction a few times in 2250 steps.
  EXPECT_LT(static_cast<double>(flips) / static_cast<double>(n), 0.02) << flips << " sign changes in " << n << " steps";
  EXPECT_EQ(capped, 0u) << "steps at ±max_normal_velocity";

  // The energy balance closes (the chattering servo's residual was -14x the work in).
  EXPECT_LT(std::fabs(s.residual_relative.back()), 0.01) << "energy_residual_relative " << s.residual_relative.back();
}

INSTANTIATE_TEST_SUITE_P(Restitution, ServoWithDashpot, ::testing::Values("0.73", "0.5"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           return std::string(p.param) == "0.73" ? "e073" : "e050";
                         });

}  // namespace
