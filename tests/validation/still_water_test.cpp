// Still water stays still: after 2 s the fluid is at rest to 1 % of sqrt(g depth), no particle
// is lost, and the pressure of the bottom row is hydrostatic, rho0 g (depth - y), within 3 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "impulse/scene/load_scene.hpp"
#include "impulse/simulation.hpp"

using namespace impulse;

TEST(StillWater, StaysAtRestWithHydrostaticPressure) {
  const double depth = 0.5, dp = 0.02, g = 9.81;
  Simulation<2> sim(load_scene(IMPULSE_SOURCE_DIR "/scenes/still_water_2d.json",
                               {"/particle_spacing=" + std::to_string(dp)}));
  const std::size_t fluid_at_start = sim.particles().count(Kind::fluid);
  while (sim.time() < 2.0) sim.step();

  const auto& p = sim.particles();
  double max_speed = 0.0, bottom_pressure = 0.0, bottom_expected = 0.0, lowest_y = 1e9;
  int bottom = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    max_speed = std::max(max_speed, p.velocity[i].norm());
    lowest_y = std::min(lowest_y, p.position[i].y());
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid || p.position[i].y() > lowest_y + 0.5 * dp) continue;
    bottom_pressure += p.pressure[i];
    bottom_expected += sim.settings().reference_density * g * (depth - p.position[i].y());
    ++bottom;
  }
  const double relative = (bottom_pressure - bottom_expected) / bottom_expected;
  std::printf("still water, dp = %.3f m (%zu fluid particles), %lld steps to t = %.3f s: max speed %.3e m/s "
              "(%.2f %% of sqrt(g d)), bottom-row pressure %.1f Pa vs hydrostatic %.1f Pa (%+.2f %%), %d particles\n",
              dp, fluid_at_start, static_cast<long long>(sim.step_count()), sim.time(), max_speed,
              100 * max_speed / std::sqrt(g * depth), bottom_pressure / bottom, bottom_expected / bottom,
              100 * relative, bottom);
  EXPECT_EQ(p.count(Kind::fluid), fluid_at_start);
  EXPECT_EQ(sim.removed_particles(), 0);
  EXPECT_GE(bottom, 40);
  EXPECT_LT(max_speed, 0.01 * std::sqrt(g * depth));
  EXPECT_LT(std::abs(relative), 0.03);
}
