// Spinning disc (scenes/spinning_disc_2d.json): a rigid rotation with a free surface, no
// torque from outside, so its angular momentum L is constant; any drift is numerical.
// Measured: |L(t) - L(0)| / L(0) after 0.5 s (0.4 revolutions) for the laminar and the
// laminar + SPS models, uncorrected and with the Bonet-Lok correction of the viscous terms.
// Asserted: the corrected drift is smaller than the uncorrected one, for both models; and
// artificial viscosity (central pair forces) keeps L to round-off with the predictor-corrector.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "impulse/diagnostics/conservation.hpp"
#include "impulse/scene/load_scene.hpp"
#include "impulse/simulation.hpp"

using namespace impulse;

namespace {

double angular_momentum_drift(const std::vector<std::string>& overrides) {
  Simulation<2> sim(load_scene(IMPULSE_SOURCE_DIR "/scenes/spinning_disc_2d.json", overrides));
  const Vec<2> no_gravity = Vec<2>::Zero();
  const double start = diagnostics::measure_fluid(sim.particles(), no_gravity, 1000.0).angular_momentum_about_centre;
  while (sim.time() < 0.5) sim.step();
  const double end = diagnostics::measure_fluid(sim.particles(), no_gravity, 1000.0).angular_momentum_about_centre;
  return std::abs(end - start) / std::abs(start);
}

}  // namespace

TEST(SpinningDisc, CorrectionReducesTheAngularMomentumDrift) {
  for (const std::string model : {"laminar", "laminar_sps"}) {
    const std::string set_model = "/viscosity/model=" + model;
    const double uncorrected = angular_momentum_drift({set_model, "/viscosity/correction=none"});
    const double corrected = angular_momentum_drift({set_model, "/viscosity/correction=bonet_lok"});
    const double all = angular_momentum_drift({set_model, "/viscosity/correction=bonet_lok_all"});
    std::printf("spinning disc, %s: |L(0.5 s) - L(0)|/L(0) = %.3e uncorrected, %.3e corrected (viscous terms, "
                "factor %.2f), %.3e corrected (all gradients)\n",
                model.c_str(), uncorrected, corrected, uncorrected / corrected, all);
    EXPECT_LT(corrected, uncorrected) << model;
  }
  const double artificial = angular_momentum_drift({"/viscosity={\"model\": \"artificial\", \"alpha\": 0.1}"});
  std::printf("spinning disc, artificial viscosity: %.3e\n", artificial);
  EXPECT_LT(artificial, 1e-12);
}
