// Two-way coupling against Archimedes in 3D (scenes/floating_bodies_3d.json): a cube and a
// sphere of 500 kg/m^3 released in still water settle to the draft that carries their weight,
// half the cube's height and the sphere's radius, within 5 %; a sphere of 2000 kg/m^3 sinks and
// comes to rest on the floor. No fluid particle ends inside a floating body or a wall.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "impulse/diagnostics/fluid_sampler.hpp"
#include "impulse/simulation.hpp"
#include "validation_scene.hpp"

using namespace impulse;

namespace {

// The free surface away from the bodies: the mean of the highest fluid particle (+ dp/2) over
// columns one spacing wide along the tank's two long sides, 0.05 m from the side walls and at
// least 0.07 m from every body.
double water_level(const Simulation<3>& sim) {
  const double dp = sim.settings().particle_spacing;
  const diagnostics::FluidSampler<3> sampler(sim.particles(), sim.settings().smoothing_kernel());
  double sum = 0.0;
  int columns = 0;
  for (double x = 0.05; x < 0.76; x += 0.05)
    for (double z : {0.05, 0.35}) {
      sum += sampler.surface_by_highest_particle(Vec<2>(x, z), dp, dp);
      ++columns;
    }
  return sum / columns;
}

}  // namespace

TEST(FloatingBodies3d, CubeAndSphereSettleToTheArchimedesDraftsAndADenseSphereSinks) {
  const auto settings = validation::load<3>(IMPULSE_SOURCE_DIR "/scenes/floating_bodies_3d.json");
  Simulation<3> sim(settings);
  const double dp = settings.particle_spacing;
  // Archimedes: the cube (0.16 m, 500 kg/m^3) floats half immersed, the sphere (500 kg/m^3)
  // with its centre on the surface.
  const std::array<double, 2> expected_draft{0.08, 0.08};
  std::array<double, 2> draft_sum{0.0, 0.0};
  int samples = 0;
  double next_sample = 1.5;
  const double end = settings.end_time;
  while (sim.time() < end) {
    sim.step();
    if (sim.time() < next_sample) continue;
    next_sample += 0.01;
    const double level = water_level(sim);
    for (std::size_t b = 0; b < 2; ++b)
      draft_sum[b] += level - sim.bodies()[b].vertical_extent(sim.bodies()[b].state).first;
    ++samples;
  }
  for (std::size_t b = 0; b < 2; ++b) {
    const auto& body = sim.bodies()[b];
    const double draft = draft_sum[b] / samples;
    std::printf(
        "%s (500 kg/m^3), dp = %.4f m: mean draft over 1.5-%.1f s %.5f m, Archimedes %.5f m (%+.2f %%), "
        "speed %.2e m/s, %zu fluid particles inside\n",
        body.name.c_str(), dp, end, draft, expected_draft[b], 100.0 * (draft / expected_draft[b] - 1.0),
        body.state.velocity.norm(),
        bodies::fluid_inside<3>(body, settings.bodies[b].shape, sim.particles().position, sim.particles().kind));
    EXPECT_NEAR(draft / expected_draft[b], 1.0, 0.05) << body.name;
  }
  const auto& stone = sim.bodies()[2];
  const double radius = 0.05;
  std::printf(
      "stone (2000 kg/m^3): centre at y = %.5f m (radius %.3f m, resting one spacing up: %.5f m), "
      "speed %.2e m/s\n",
      stone.state.centre.y(), radius, radius + dp, stone.state.velocity.norm());
  // Resting on the floor (y = 0) one spacing above it: Bullet's contact surfaces lie dp/2 out.
  EXPECT_NEAR(stone.state.centre.y(), radius + dp, 0.1 * dp);
  EXPECT_LT(stone.state.velocity.norm(), 0.01);
  // No leak through the floating bodies: no fluid particle past their first particle row (dp/2
  // inside the surface), the run's own check. The resting stone is not held to it: fluid seeps
  // into it through its top (docs/validation.md, "Rigid bodies in 3D").
  for (std::size_t b = 0; b < 2; ++b)
    EXPECT_EQ(bodies::fluid_inside<3>(sim.bodies()[b], settings.bodies[b].shape, sim.particles().position,
                                      sim.particles().kind, 0.5 * dp),
              0u)
        << sim.bodies()[b].name;
  std::printf("fluid particles deeper than dp/2 inside the stone: %zu\n",
              bodies::fluid_inside<3>(stone, settings.bodies[2].shape, sim.particles().position, sim.particles().kind,
                                      0.5 * dp));
  EXPECT_EQ(sim.fluid_inside_walls(), 0u);
  EXPECT_EQ(sim.removed_particles(), 0);
}
