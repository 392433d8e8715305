// Decaying Taylor-Green vortex (scenes/taylor_green_2d.json, periodic in x and y, Re = 100):
// the velocity amplitude, sqrt(KE(t)/KE(0)), decays as exp(-2 nu k^2 t).
//
// Measured and asserted: the decay rate over the first 0.1 s, while the particles still
// form a (sheared) lattice, is within 5 % of 2 nu k^2. Measured and reported: over 1 s the
// rate is about 30 % too high: plain WCSPH lets the particles disorder along the stretching
// directions of the vortex, which dissipates energy (resolution-independent: dp = L/50 and
// L/100 give the same curve); particle shifting or a transport-velocity formulation would be
// the remedy. The 1 s figure is asserted below 35 % as a guard against regressions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "impulse/diagnostics/conservation.hpp"
#include "impulse/scene/load_scene.hpp"
#include "impulse/simulation.hpp"

using namespace impulse;

TEST(TaylorGreen, VelocityDecayRate) {
  Simulation<2> sim(load_scene(IMPULSE_SOURCE_DIR "/scenes/taylor_green_2d.json"));
  const double nu = sim.settings().kinematic_viscosity, k = 2.0 * pi;
  const double exact_rate = 2.0 * nu * k * k;
  const Vec<2> zero = Vec<2>::Zero();
  const double start = diagnostics::measure_fluid(sim.particles(), zero, 1000.0).kinetic_energy;
  auto rate_at = [&](double t) {
    while (sim.time() < t) sim.step();
    const double ke = diagnostics::measure_fluid(sim.particles(), zero, 1000.0).kinetic_energy;
    return -std::log(std::sqrt(ke / start)) / sim.time();
  };
  const double early = rate_at(0.1);
  const double late = rate_at(1.0);
  std::printf("Taylor-Green, %zu particles: decay rate %.4f 1/s over 0.1 s (%+.2f %%), %.4f 1/s over 1 s (%+.2f %%); "
              "exact 2 nu k^2 = %.4f 1/s\n",
              sim.particles().size(), early, 100 * (early / exact_rate - 1), late, 100 * (late / exact_rate - 1),
              exact_rate);
  EXPECT_NEAR(early / exact_rate, 1.0, 0.05);
  EXPECT_LT(late / exact_rate, 1.35);
  EXPECT_GT(late / exact_rate, 1.0);  // it cannot decay slower than the viscosity says
}
