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
  Simulation<2> sim(load_scene(IMPULSE_SOURCE_DIR "/scenes/dam_break_2d.json",
                               {"/particle_spacing=0.0028575", "/time/integrator=\"" + integrator + "\""}));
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

INSTANTIATE_TEST_SUITE_P(Integrators, Threads, ::testing::Values("predictor_corrector", "verlet"));
