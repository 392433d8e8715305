// Results do not depend on the thread count: the same dam break on 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <map>

#include "impulse/scene/load_scene.hpp"
#include "impulse/simulation.hpp"

using namespace impulse;

namespace {

std::map<std::int64_t, std::pair<Vec<2>, double>> run_with(int threads, const std::string& integrator) {
  omp_set_num_threads(threads);
  Simulation<2> sim(load_scene(
      IMPULSE_SOURCE_DIR "/scenes/dam_break_2d.json",
      {"/particle_spacing=0.0028575", "/time={\"integrator\": \"" + integrator + "\", \"cfl\": 0.2, \"end\": 0.4}"}));
  for (int n = 0; n < 300; ++n) sim.step();
  std::map<std::int64_t, std::pair<Vec<2>, double>> state;
  const auto& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) state[p.id[i]] = {p.position[i], p.density[i]};
  return state;
}

}  // namespace

class Threads : public ::testing::TestWithParam<std::string> {};

TEST_P(Threads, OneAndTwoThreadsAgree) {
  const auto one = run_with(1, GetParam());
  const auto two = run_with(2, GetParam());
  ASSERT_EQ(one.size(), two.size());
  double position_difference = 0.0, density_difference = 0.0;
  for (const auto& [id, state] : one) {
    position_difference = std::max(position_difference, (state.first - two.at(id).first).norm());
    density_difference = std::max(density_difference, std::abs(state.second - two.at(id).second));
  }
  EXPECT_LE(position_difference, 1e-12);
  EXPECT_LE(density_difference, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Integrators, Threads, ::testing::Values("predictor_corrector", "verlet", "kick_drift_kick"));

// Coupled<2> bodies: the fluid's load is reduced serially in particle order, and Bullet runs on one
// thread, so the bodies' states are the same bits on 1 and 2 threads.
TEST(Threads, CoupledBodiesAgreeBitForBit) {
  auto body_states = [](int threads) {
    omp_set_num_threads(threads);
    Simulation<2> sim(load_scene(IMPULSE_SOURCE_DIR "/scenes/floating_boxes_2d.json", {"/particle_spacing=0.02"}));
    for (int n = 0; n < 300; ++n) sim.step();
    std::vector<double> values;
    for (const auto& body : sim.bodies())
      values.insert(values.end(), {body.state.centre.x(), body.state.centre.y(), body.state.velocity.y(),
                                   body.fluid_force.x(), body.fluid_force.y(), body.fluid_torque});
    return values;
  };
  const auto one = body_states(1);
  const auto two = body_states(2);
  EXPECT_EQ(one, two);
  EXPECT_NE(one[1], 0.4375);  // the light box did move
}
