// Still water stays still, in 2D and 3D: after 2 s the fluid is at rest to 1 % of sqrt(g depth),
// no particle is lost, and the pressure of the bottom row is hydrostatic, rho0 g (depth - y),
// within 3 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "impulse/diagnostics/fluid_sampler.hpp"
#include "impulse/scene/load_scene.hpp"
#include "impulse/simulation.hpp"
#include "validation_scene.hpp"

using namespace impulse;

namespace {

// The scene's still water after 2 s at spacing dp (2D or 3D; y up in both): at rest to 1 % of
// sqrt(g d), no particle lost or in a wall, the bottom row's pressure hydrostatic within
// `pressure_bound`.
template <int Dim>
void expect_still_water_at_rest(const std::string& scene, double dp, const std::string& time_override,
                                double pressure_bound) {
  const double depth = 0.5, g = 9.81;
  std::vector<std::string> overrides{"/particle_spacing=" + std::to_string(dp)};
  if (!time_override.empty()) overrides.push_back("/time=" + time_override);
  Simulation<Dim> sim(validation::load<Dim>(IMPULSE_SOURCE_DIR "/scenes/" + scene, overrides));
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
  // The sampler at the tank's middle (x = 0.25 m in 3D, at mid-width): the surface where the
  // fluid fraction is 1/2, and the pressure at mid-depth, from the final state.
  const diagnostics::FluidSampler<Dim> sampler(p, sim.settings().smoothing_kernel());
  Horizontal<Dim> middle;
  Vec<Dim> mid_depth = Vec<Dim>::Zero();
  if constexpr (Dim == 2) {
    middle = 0.5;
    mid_depth = Vec<2>(0.5, 0.5 * depth);
  } else {
    middle = Vec<2>(0.25, 0.1);
    mid_depth = Vec<3>(0.25, 0.5 * depth, 0.1);
  }
  const double level = sampler.surface_by_fluid_fraction(middle);
  const double probe = sampler.interpolate(mid_depth, p.pressure, diagnostics::wet_fraction);
  const double probe_expected = sim.settings().reference_density * g * 0.5 * depth;
  std::printf(
      "still water %dD, %s, dp = %.3f m (%zu fluid particles), %lld steps to t = %.3f s: max speed %.3e m/s "
      "(%.2f %% of sqrt(g d)), bottom-row pressure %.1f Pa vs hydrostatic %.1f Pa (%+.2f %%), %d particles; "
      "surface %.4f m, mid-depth pressure %.1f Pa vs %.1f Pa (%+.2f %%)\n",
      Dim, time_override.empty() ? "the scene's integrator" : time_override.c_str(), dp, fluid_at_start,
      static_cast<long long>(sim.step_count()), sim.time(), max_speed, 100 * max_speed / std::sqrt(g * depth),
      bottom_pressure / bottom, bottom_expected / bottom, 100 * relative, bottom, level, probe, probe_expected,
      100 * (probe / probe_expected - 1.0));
  EXPECT_EQ(p.count(Kind::fluid), fluid_at_start);
  EXPECT_EQ(sim.removed_particles(), 0);
  EXPECT_EQ(sim.fluid_inside_walls(), 0u);
  EXPECT_GE(bottom, 40);
  EXPECT_LT(max_speed, 0.01 * std::sqrt(g * depth));
  EXPECT_LT(std::abs(relative), pressure_bound);
  EXPECT_NEAR(level, depth, 0.5 * dp) << "the surface to within half a particle spacing";
  EXPECT_NEAR(probe, probe_expected, pressure_bound * probe_expected);
}

}  // namespace

TEST(StillWater, StaysAtRestWithHydrostaticPressure) {
  expect_still_water_at_rest<2>("still_water_2d.json", 0.02, "", 0.03);
}

// The kick-drift-kick leapfrog at CFL 1.0, 1.25 times the scene's step: the same bounds.
TEST(StillWater, StaysAtRestWithTheKickDriftKickSchemeAtCfl1) {
  expect_still_water_at_rest<2>("still_water_2d.json", 0.02,
                                R"({"integrator": "kick_drift_kick", "cfl": 1.0, "end": 2.0})", 0.03);
}

// The 3D tank, 0.5 m deep (20 particles at dp = 0.025 m), with the 2D bounds: the bottom row's
// pressure rises by 0.4-2.2 % above hydrostatic over these 2 s in 2D, and 0.4-1.8 % in 3D
// (docs/validation.md, "Still water in 3D").
TEST(StillWater, StaysAtRestIn3d) { expect_still_water_at_rest<3>("still_water_3d.json", 0.025, "", 0.03); }

// A long run: 20 s of still water at a coarse resolution. No particle lost or through a wall at
// any sampled time, the water at rest at the end, and the total energy drift reported and bounded.
TEST(StillWater, TwentySecondsWithoutLeaksOrDrift) {
  const double depth = 0.5, dp = 0.025, g = 9.81;
  Simulation<2> sim(validation::load(IMPULSE_SOURCE_DIR "/scenes/still_water_2d.json",
                                     {"/particle_spacing=" + std::to_string(dp), "/time/end=20"}));
  auto energy = [&] {
    double e = 0.0;
    const auto& p = sim.particles();
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == Kind::fluid) e += p.mass[i] * (0.5 * p.velocity[i].squaredNorm() + g * p.position[i].y());
    return e;
  };
  const double energy_at_start = energy();
  std::size_t most_inside_walls = 0;
  double worst_drift = 0.0, next_sample = 0.5;
  while (sim.time() < 20.0) {
    sim.step();
    if (sim.time() < next_sample) continue;
    next_sample += 0.5;
    most_inside_walls = std::max(most_inside_walls, sim.fluid_inside_walls());
    worst_drift = std::max(worst_drift, std::abs(energy() / energy_at_start - 1.0));
  }
  double max_speed = 0.0;
  for (std::size_t i = 0; i < sim.particles().size(); ++i)
    if (sim.particles().kind[i] == Kind::fluid) max_speed = std::max(max_speed, sim.particles().velocity[i].norm());
  std::printf(
      "still water, dp = %.3f m, 20 s (%lld steps): max speed %.2e m/s (%.2f %% of sqrt(g depth)), largest "
      "|E/E0 - 1| %.2e (E = kinetic + potential above the floor), %zu particles inside walls at worst, "
      "%lld removed\n",
      dp, static_cast<long long>(sim.step_count()), max_speed, 100.0 * max_speed / std::sqrt(g * depth), worst_drift,
      most_inside_walls, static_cast<long long>(sim.removed_particles()));
  EXPECT_LT(max_speed, 0.01 * std::sqrt(g * depth));
  EXPECT_EQ(sim.removed_particles(), 0);
  EXPECT_EQ(most_inside_walls, 0u);
  EXPECT_LT(worst_drift, 1e-2);
}

// delta-SPH at rest: the Fourtakas et al. (2019) form keeps the hydrostatic pressure at the bottom;
// the plain Molteni & Colagrossi term diffuses the hydrostatic density gradient away.
TEST(StillWater, FourtakasDeltaSphKeepsTheHydrostaticPressure) {
  const double depth = 0.5, dp = 0.02, g = 9.81, probe_y = 0.01;
  auto bottom_pressure = [&](const std::string& form) {
    Simulation<2> sim(
        validation::load(IMPULSE_SOURCE_DIR "/scenes/still_water_2d.json",
                         {"/particle_spacing=" + std::to_string(dp),
                          R"(/density_filter={"type": "none", "delta_sph": 0.1, "delta_sph_form": ")" + form + "\"}"}));
    double sum = 0.0;
    int samples = 0;
    while (sim.time() < 2.0) {
      sim.step();
      if (sim.time() < 1.0) continue;
      const diagnostics::FluidSampler sampler(sim.particles(), sim.settings().smoothing_kernel());
      sum += sampler.interpolate({0.5, probe_y}, sim.particles().pressure, 0.1);
      ++samples;
    }
    return sum / samples;
  };
  const double hydrostatic = 1000.0 * g * (depth - probe_y);
  const double fourtakas = bottom_pressure("fourtakas"), plain = bottom_pressure("molteni_colagrossi");
  std::printf(
      "mean pressure at (0.5, %.2f) m over 1-2 s: Fourtakas %.1f Pa (%+.2f %%), Molteni-Colagrossi %.1f Pa "
      "(%+.2f %%), hydrostatic %.1f Pa\n",
      probe_y, fourtakas, 100.0 * (fourtakas / hydrostatic - 1.0), plain, 100.0 * (plain / hydrostatic - 1.0),
      hydrostatic);
  EXPECT_NEAR(fourtakas / hydrostatic, 1.0, 0.01);
  EXPECT_LT(plain / hydrostatic, 0.95);  // the known defect the Fourtakas form removes
}
