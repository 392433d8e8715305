// Decaying Taylor-Green vortex (scenes/taylor_green_2d.json, periodic in x and y, Re = 100):
// the velocity amplitude, sqrt(KE(t)/KE(0)), decays as exp(-2 nu k^2 t).
//
// Asserted: the decay rate measured from t = 0 to 0.2, 0.5 and 1 s is within 5 % of 2 nu k^2,
// with particle shifting on (the scene's setting). Reported beside it: the same vortex without
// shifting, whose rate is too high (the particles of plain WCSPH line up
// along the stretching directions and dissipate energy; resolution-independent). The same
// assertion for the central laminar form (Monaghan & Cleary), which models nu0 through the same
// kernel sums as a pair force along r_ab.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "impulse/diagnostics/conservation.hpp"
#include "impulse/scene/load_scene.hpp"
#include "impulse/simulation.hpp"
#include "validation_scene.hpp"

using namespace impulse;

namespace {

// Decay rates of the amplitude from t = 0 to each of `times`.
std::vector<double> decay_rates(const std::vector<std::string>& overrides, const std::vector<double>& times,
                                std::size_t& particles) {
  Simulation<2> sim(validation::load(IMPULSE_SOURCE_DIR "/scenes/taylor_green_2d.json", overrides));
  particles = sim.particles().size();
  const Vec<2> zero = Vec<2>::Zero();
  const double start = diagnostics::measure_fluid(sim.particles(), zero, 1000.0).kinetic_energy;
  std::vector<double> rates;
  for (double t : times) {
    while (sim.time() < t) sim.step();
    const double ke = diagnostics::measure_fluid(sim.particles(), zero, 1000.0).kinetic_energy;
    rates.push_back(-std::log(std::sqrt(ke / start)) / sim.time());
  }
  return rates;
}

}  // namespace

TEST(TaylorGreen, VelocityDecayRate) {
  const double nu = 0.01, k = 2.0 * pi, exact_rate = 2.0 * nu * k * k;
  const std::vector<double> times{0.2, 0.5, 1.0};
  std::size_t particles = 0;
  const auto shifted = decay_rates({}, times, particles);
  const auto plain = decay_rates({"/particle_shifting/coefficient=1e-12"}, times, particles);
  std::printf("Taylor-Green, %zu particles, exact 2 nu k^2 = %.4f 1/s; decay rate from t = 0:\n", particles,
              exact_rate);
  for (std::size_t i = 0; i < times.size(); ++i) {
    std::printf("  to t = %.1f s: %.4f 1/s (%+.2f %%) with shifting, %.4f 1/s (%+.2f %%) without\n", times[i],
                shifted[i], 100 * (shifted[i] / exact_rate - 1), plain[i], 100 * (plain[i] / exact_rate - 1));
    EXPECT_NEAR(shifted[i] / exact_rate, 1.0, 0.05) << "t = " << times[i];
  }
}

namespace {

// The central form at h = 2.5 dp: at the scene's 2 dp the early decay is 6 % fast, while the
// particles still stand on the initial lattice, whose fourth kernel moments are anisotropic
// (docs/validation.md). With its isotropic pair weights it runs at the scene's h.
// Returns the relative errors of the decay rates; asserts them within 5 % unless `coarse`.
std::vector<double> expect_central_form_decay(double dp, bool weighted, bool coarse = false) {
  const double nu = 0.01, k = 2.0 * pi, exact_rate = 2.0 * nu * k * k;
  const std::vector<double> times{0.2, 0.5, 1.0};
  std::size_t particles = 0;
  std::vector<std::string> overrides{"/viscosity/laminar_form=central", "/particle_spacing=" + std::to_string(dp)};
  overrides.push_back(weighted ? "/viscosity/isotropic_weights=true" : "/smoothing_length_ratio=2.5");
  const auto rates = decay_rates(overrides, times, particles);
  std::vector<double> errors;
  std::printf("Taylor-Green, central form, %s, %zu particles, exact 2 nu k^2 = %.4f 1/s; decay rate from t = 0:\n",
              weighted ? "weighted, h = 2 dp" : "h = 2.5 dp", particles, exact_rate);
  for (std::size_t i = 0; i < times.size(); ++i) {
    std::printf("  to t = %.1f s: %.4f 1/s (%+.2f %%) with shifting\n", times[i], rates[i],
                100 * (rates[i] / exact_rate - 1));
    errors.push_back(rates[i] / exact_rate - 1.0);
    if (!coarse) {
      EXPECT_NEAR(rates[i] / exact_rate, 1.0, 0.05) << "t = " << times[i] << ", dp = " << dp;
    }
  }
  return errors;
}

}  // namespace

TEST(TaylorGreen, CentralFormVelocityDecayRate) { expect_central_form_decay(0.02, false); }
TEST(TaylorGreen, WeightedCentralFormVelocityDecayRate) { expect_central_form_decay(0.02, true); }

// Long (minutes; not in the default run): the same at dp = L/25 and L/100.
//   ./build/tests/taylor_green_test --gtest_also_run_disabled_tests --gtest_filter='*ThreeSpacings*'
TEST(TaylorGreen, DISABLED_CentralFormAtThreeSpacings) {
  for (const double dp : {0.04, 0.01}) expect_central_form_decay(dp, false);
}
// Weighted at h = 2 dp the coarsest spacing, L/25, is 6 % fast early on: there it is not held to
// 5 %, but each finer spacing must bring every error down.
TEST(TaylorGreen, DISABLED_WeightedCentralFormAtThreeSpacings) {
  std::vector<std::vector<double>> errors;
  for (const double dp : {0.04, 0.02, 0.01}) errors.push_back(expect_central_form_decay(dp, true, dp > 0.03));
  for (std::size_t i = 1; i < errors.size(); ++i)
    for (std::size_t t = 0; t < errors[i].size(); ++t) EXPECT_LT(std::abs(errors[i][t]), std::abs(errors[i - 1][t]));
}
