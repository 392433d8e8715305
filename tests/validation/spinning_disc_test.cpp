// Spinning disc (scenes/spinning_disc_2d.json): a rigid rotation with a free surface, held by
// a central body force that exerts no torque, so its angular momentum L is constant; any
// drift is numerical. Reported: |L(0.5 s) - L(0)| / L(0) (0.4 revolutions) for the laminar
// term in the Lo & Shao form (the paper's eq. 11) and in the stress form (divergence of
// 2 rho nu S), each uncorrected and with the Bonet-Lok correction of the viscous terms.
//
// Asserted: in the Lo & Shao form the correction does not reduce the drift: that operator never
// forms the strain rate, so the exact gradient of a rigid rotation does not make its viscous
// force vanish. In the stress form the drift is orders of magnitude smaller, and the correction,
// which makes S of a rigid rotation exactly zero, reduces it further (figures in
// docs/validation.md).
//
// The central form (a pair force along r_ab, equal and opposite) keeps L to round-off, laminar
// and laminar + SPS, at the scene's omega = 5 rad/s over its whole run and at 0.5 rad/s over
// 2 s, on 1 and 2 threads: |dL|/L <= 1e-12 (the double-precision sum of a few thousand terms,
// each exact to 1e-16 relative, over some 10^4 steps).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>

#include "impulse/diagnostics/conservation.hpp"
#include "impulse/scene/load_scene.hpp"
#include "impulse/simulation.hpp"
#include "validation_scene.hpp"

using namespace impulse;

namespace {

// The drift of L over `duration`; `fallbacks`: how many particles may do without the correction
// (or, with the central form's isotropic weights, have their weights blended toward 1 at the
// disc's free edge).
double angular_momentum_drift(const std::vector<std::string>& overrides, double duration = 0.5,
                              bool edge_fallbacks = false) {
  Simulation<2> sim(validation::load(IMPULSE_SOURCE_DIR "/scenes/spinning_disc_2d.json", overrides));
  const Vec<2> no_gravity = Vec<2>::Zero();
  const double start = diagnostics::measure_fluid(sim.particles(), no_gravity, 1000.0).angular_momentum_about_centre;
  while (sim.time() < duration) sim.step();
  EXPECT_EQ(sim.removed_particles(), 0);
  if (!edge_fallbacks) {
    EXPECT_EQ(sim.correction_fallbacks(), 0);  // the disc stays whole: every particle corrected
  }
  const double end = diagnostics::measure_fluid(sim.particles(), no_gravity, 1000.0).angular_momentum_about_centre;
  return std::abs(end - start) / std::abs(start);
}

}  // namespace

TEST(SpinningDisc, AngularMomentumDriftWithAndWithoutTheCorrection) {
  const double lo_shao = angular_momentum_drift({"/viscosity/correction=none"});
  const double lo_shao_corrected = angular_momentum_drift({"/viscosity/correction=bonet_lok"});
  const double stress = angular_momentum_drift({"/viscosity/laminar_form=stress", "/viscosity/correction=none"});
  const double stress_corrected =
      angular_momentum_drift({"/viscosity/laminar_form=stress", "/viscosity/correction=bonet_lok"});
  const double sps_stress_corrected = angular_momentum_drift(
      {"/viscosity/model=laminar_sps", "/viscosity/laminar_form=stress", "/viscosity/correction=bonet_lok"});
  std::printf(
      "spinning disc, |L(0.5 s) - L(0)|/L(0):\n"
      "  Lo & Shao form: %.3e uncorrected, %.3e corrected (ratio corrected/uncorrected %.2f)\n"
      "  stress form:    %.3e uncorrected, %.3e corrected (reduced by a factor %.2f)\n"
      "  laminar + SPS, stress form, corrected: %.3e\n",
      lo_shao, lo_shao_corrected, lo_shao_corrected / lo_shao, stress, stress_corrected, stress / stress_corrected,
      sps_stress_corrected);
  EXPECT_LT(stress_corrected, stress);
  EXPECT_LT(stress, 0.01 * lo_shao);
  EXPECT_GT(lo_shao_corrected, lo_shao);  // the finding above; a change here is news
  EXPECT_LT(sps_stress_corrected, 1e-4);
}

TEST(SpinningDisc, ArtificialViscosityKeepsAngularMomentumToRoundOff) {
  // Central pair forces and the predictor-corrector: L is conserved exactly.
  const double artificial = angular_momentum_drift({"/viscosity={\"model\": \"artificial\", \"alpha\": 0.1}"});
  std::printf("spinning disc, artificial viscosity: %.3e\n", artificial);
  EXPECT_LT(artificial, 1e-12);
}

namespace {

// |dL|/L with the central form of `model` at omega = 5 rad/s over 1 s and 0.5 rad/s over 2 s, on
// each of `thread_counts`.
void expect_central_form_keeps_angular_momentum(bool weighted, const std::vector<const char*>& models,
                                                const std::vector<int>& thread_counts) {
  const std::vector<std::string> slow = {"/fluid/0/constants/omega=0.5"};
  for (const char* model : models)
    for (const int threads : thread_counts) {
      omp_set_num_threads(threads);
      std::vector<std::string> central = {std::string("/viscosity/model=") + model, "/viscosity/laminar_form=central",
                                          std::string("/viscosity/isotropic_weights=") + (weighted ? "true" : "false")};
      const double fast = angular_momentum_drift(central, 1.0, weighted);
      central.insert(central.end(), slow.begin(), slow.end());
      const double slow_drift = angular_momentum_drift(central, 2.0, weighted);
      std::printf(
          "spinning disc, central form%s, %s, %d thread(s): |dL|/L %.3e (omega 5 rad/s, 1 s), %.3e (0.5 rad/s, 2 s)\n",
          weighted ? " with isotropic weights" : "", model, threads, fast, slow_drift);
      EXPECT_LT(fast, 1e-12) << model << ", " << threads << " thread(s)";
      EXPECT_LT(slow_drift, 1e-12) << model << ", " << threads << " thread(s)";
    }
  omp_set_num_threads(omp_get_num_procs());
}

}  // namespace

TEST(SpinningDisc, CentralFormKeepsAngularMomentumToRoundOff) {
  expect_central_form_keeps_angular_momentum(false, {"laminar", "laminar_sps"}, {1, 2});
}
// The weights change each pair force's size, not its direction: still central, still exact. In
// the default run laminar + SPS on 2 threads; the long run has both models on 1 and 2 threads:
//   ./build/tests/spinning_disc_test --gtest_also_run_disabled_tests --gtest_filter='*WeightedCentral*'
TEST(SpinningDisc, WeightedCentralFormKeepsAngularMomentumToRoundOff) {
  expect_central_form_keeps_angular_momentum(true, {"laminar_sps"}, {2});
}
TEST(SpinningDisc, DISABLED_WeightedCentralFormOnOneAndTwoThreads) {
  expect_central_form_keeps_angular_momentum(true, {"laminar", "laminar_sps"}, {1, 2});
}
