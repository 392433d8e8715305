// Body-force-driven Poiseuille flow (scenes/poiseuille_2d.json, periodic in x, walls with
// mirrored no-slip velocity): the steady profile is u(y) = f y (H - y) / (2 nu).
// Asserted: after 8 s (0.1 % from steady), the centre-line speed, averaged over the particles
// within dp of the centre line and compared with the exact profile at their y, is within 2 %,
// and the RMS error of the whole profile is within 2 % of the peak.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "impulse/scene/load_scene.hpp"
#include "impulse/simulation.hpp"
#include "validation_scene.hpp"

using namespace impulse;

namespace {

struct ProfileErrors {
  double centre;  // centre-line speed / exact - 1
  double rms;     // RMS error of the profile / exact peak
};

ProfileErrors steady_profile_errors(const std::vector<std::string>& overrides) {
  Simulation<2> sim(validation::load(IMPULSE_SOURCE_DIR "/scenes/poiseuille_2d.json", overrides));
  const double H = 0.1, f = sim.settings().gravity.x(), nu = sim.settings().kinematic_viscosity;
  const double dp = sim.settings().particle_spacing, peak = f * H * H / (8 * nu);
  while (sim.time() < 8.0) sim.step();
  const auto& p = sim.particles();
  double centre_sim = 0.0, centre_exact = 0.0, squared = 0.0;
  int centre = 0, fluid = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    const double y = p.position[i].y();
    const double exact = f * y * (H - y) / (2 * nu);
    squared += (p.velocity[i].x() - exact) * (p.velocity[i].x() - exact);
    ++fluid;
    if (std::abs(y - 0.5 * H) < dp) {
      centre_sim += p.velocity[i].x();
      centre_exact += exact;
      ++centre;
    }
  }
  const ProfileErrors errors{centre_sim / centre_exact - 1.0, std::sqrt(squared / fluid) / peak};
  std::printf(
      "Poiseuille (%s), dp = %g m, %d fluid particles, t = %.2f s: centre-line speed %.5f m/s vs exact %.5f m/s "
      "(%+.3f %%), profile RMS error %.3f %% of the peak\n",
      sim.settings().laminar_form == fluid::LaminarForm::central ? "central form" : "Lo & Shao form", dp, fluid,
      sim.time(), centre_sim / centre, centre_exact / centre, 100 * errors.centre, 100 * errors.rms);
  EXPECT_EQ(sim.removed_particles(), 0);
  EXPECT_EQ(sim.fluid_inside_walls(), 0u);
  return errors;
}

}  // namespace

TEST(Poiseuille, SteadyProfileMatchesTheExactSolution) {
  const ProfileErrors e = steady_profile_errors({});
  EXPECT_LT(std::abs(e.centre), 0.02);
  EXPECT_LT(e.rms, 0.02);
}

// The central form at h = 2.5 dp (walls 5 layers thick to cover its support): at the scene's
// h = 1.3 dp the kernel sums of a lattice that the central force needs (fourth moments of r_ab)
// are anisotropic and the centre-line speed is 10 % too fast (docs/validation.md).
const std::vector<std::string> central_form = {"/viscosity/laminar_form=central", "/smoothing_length_ratio=2.5",
                                               "/walls/0/layers=5", "/walls/1/layers=5"};

TEST(Poiseuille, CentralFormMatchesTheExactSolution) {
  const ProfileErrors e = steady_profile_errors(central_form);
  EXPECT_LT(std::abs(e.centre), 0.02);
  EXPECT_LT(e.rms, 0.02);
}

// The central form with its isotropic pair weights at the scene's h = 1.3 dp: the weights make
// the lattice's fourth moments isotropic, so the anisotropy above is gone.
const std::vector<std::string> weighted_central_form = {"/viscosity/laminar_form=central",
                                                        "/viscosity/isotropic_weights=true"};

TEST(Poiseuille, WeightedCentralFormMatchesTheExactSolution) {
  const ProfileErrors e = steady_profile_errors(weighted_central_form);
  EXPECT_LT(std::abs(e.centre), 0.02);
  EXPECT_LT(e.rms, 0.02);
}

// Long (minutes; not in the default run): the central form at dp = H/20, H/40, H/80 with h/dp
// fixed, unweighted at h = 2.5 dp and weighted at the scene's 1.3 dp, and the observed order of
// the centre-line error.
//   ./build/tests/poiseuille_test --gtest_also_run_disabled_tests --gtest_filter='*ThreeSpacings*'
void three_spacings(const std::vector<std::string>& form) {
  std::vector<double> errors;
  for (const double dp : {0.005, 0.0025, 0.00125}) {
    std::vector<std::string> overrides = form;
    overrides.push_back("/particle_spacing=" + std::to_string(dp));
    if (dp > 0.004)  // the periodic cell must hold three kernel reaches
      overrides.insert(overrides.end(),
                       {"/domain/max=[0.1, 0.1]", "/fluid/0/box/max=[0.1, 0.1]", "/walls/0/polyline=[[0, 0], [0.1, 0]]",
                        "/walls/1/polyline=[[0, 0.1], [0.1, 0.1]]"});
    const ProfileErrors e = steady_profile_errors(overrides);
    EXPECT_LT(std::abs(e.centre), 0.02) << "dp = " << dp;
    errors.push_back(std::abs(e.centre));
  }
  std::printf("observed order of the centre-line error: %.2f (H/20 to H/40), %.2f (H/40 to H/80)\n",
              std::log2(errors[0] / errors[1]), std::log2(errors[1] / errors[2]));
}

TEST(Poiseuille, DISABLED_CentralFormAtThreeSpacings) { three_spacings(central_form); }
TEST(Poiseuille, DISABLED_WeightedCentralFormAtThreeSpacings) { three_spacings(weighted_central_form); }
