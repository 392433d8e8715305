// Every shipped scene loads and runs a few steps with output, and writes what ParaView opens.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <variant>

#include "impulse/run.hpp"
#include "impulse/scene/load_scene.hpp"

using namespace impulse;
namespace fs = std::filesystem;

class ShippedScene : public ::testing::TestWithParam<std::string> {};

namespace {

// A scene of either dimension; `scene` its file.
template <int Dim>
void runs_a_few_steps(const Settings<Dim>& settings, const std::string& scene) {
  Simulation<Dim> sim(settings);
  RunOptions options;
  options.output_directory = testing::TempDir() + "impulse_smoke_" + fs::path(scene).stem().string();
  options.quiet = true;
  options.max_steps = 10;
  std::ostringstream log;
  const auto summary = run(sim, options, log);
  EXPECT_EQ(summary.steps, 10);
  EXPECT_GT(sim.time(), 0.0);
  EXPECT_TRUE(fs::exists(options.output_directory + "/fluid.pvd"));
  EXPECT_TRUE(fs::exists(options.output_directory + "/fluid_000000.vtp"));
  EXPECT_TRUE(fs::exists(options.output_directory + "/diagnostics.csv"));
  EXPECT_EQ(sim.removed_particles(), 0);
  EXPECT_EQ(sim.fluid_inside_bodies(), 0u);
  EXPECT_EQ(sim.fluid_inside_walls(), 0u);
  if (const auto& surface = sim.settings().output.free_surface; surface && !surface->gauges.empty()) {
    EXPECT_TRUE(fs::exists(options.output_directory + "/surface_gauges.csv"));  // its first row is at t = 0
  }
  // What ran is what the scene compiled into (Simulation::pipeline and the run's output passes):
  // every listed step pass ran, and nothing else did.
  std::set<std::string> listed, ran;
  for (const auto& p : sim.pipeline()) listed.insert(p.name);
  for (const auto& p : output_pipeline(sim.settings().output)) listed.insert(p.name);
  for (const auto& [name, seconds] : sim.timers().passes()) ran.insert(name);
  for (const auto& name : ran) EXPECT_TRUE(listed.count(name)) << name << " ran but is not in the pipeline";
  for (const auto& p : sim.pipeline()) {
    if (p.group) continue;
    EXPECT_TRUE(ran.count(p.name)) << p.name << " is in the pipeline but never ran";
  }
  bool coupled = false;
  for (const auto& body : sim.bodies()) coupled = coupled || body.coupled();
  EXPECT_EQ(sim.has_bullet_world(), coupled) << "a Bullet world exists exactly when a body is coupled";
  const auto& s = sim.settings();
  if (s.viscosity == fluid::ViscosityModel::artificial && s.correction == fluid::CorrectionMode::none) {
    for (const auto& name : ran) {
      EXPECT_TRUE(name.find("Bonet-Lok") == std::string::npos && name.find("stress") == std::string::npos)
          << name << " ran in a scene with artificial viscosity and no correction";
    }
  }
  const auto& output = sim.settings().output;
  if (output.vorticity) {
    EXPECT_TRUE(ran.count("vorticity")) << "the frame at t = 0 asks for the vorticity";
  }
  if (!output.vorticity && !output.vorticity_grid) {
    EXPECT_FALSE(ran.count("vorticity")) << "vorticity computed though no output asks for it";
  }
  bool stl_walls = false;
  for (const auto& wall : sim.settings().walls) stl_walls = stl_walls || wall.solid;
  EXPECT_EQ(fs::exists(options.output_directory + "/walls.vtp"), stl_walls) << "walls.vtp exactly with STL walls";
  for (const auto& body : sim.bodies()) {
    const std::string base = options.output_directory + "/bodies/" + body.name;
    EXPECT_TRUE(fs::exists(base + ".csv"));
    EXPECT_TRUE(fs::exists(base + ".pvd"));
    EXPECT_TRUE(fs::exists(base + "_000000.vtp"));
    EXPECT_TRUE(fs::exists(base + "_outline_000000.vtp"));
  }
}

// The stages that run are, in order, the stages the listing shows: each step's trace is the
// listing, where a conditional group (with its stages) may be skipped.
template <int Dim>
void stages_run_in_the_order_listed(const Settings<Dim>& settings) {
  Simulation<Dim> sim(settings);
  const auto listed = sim.pipeline();
  std::vector<std::string> trace;
  sim.trace_stages(&trace);
  for (int step = 0; step < 12; ++step) {
    trace.clear();
    sim.step();
    std::size_t t = 0;
    for (std::size_t k = 0; k < listed.size(); ++k) {
      const auto& stage = listed[k];
      if (t < trace.size() && trace[t] == stage.name) {
        ++t;
        continue;
      }
      ASSERT_TRUE(stage.conditional) << "step " << step << ": \"" << stage.name << "\" (listed " << k
                                     << ") did not run, found \"" << (t < trace.size() ? trace[t] : "the end") << "\"";
      while (k + 1 < listed.size() && listed[k + 1].depth > stage.depth) ++k;  // the group's stages with it
    }
    EXPECT_EQ(t, trace.size()) << "step " << step << ": \"" << trace[t] << "\" ran after the listing's last stage";
    if (step == 0) {
      EXPECT_EQ(trace.size(), listed.size()) << "the first step runs every stage listed";
    }
  }
}

}  // namespace

TEST_P(ShippedScene, RunsAFewSteps) {
  std::visit([&](const auto& settings) { runs_a_few_steps(settings, GetParam()); }, load_any_scene(GetParam()));
}

TEST_P(ShippedScene, StagesRunInTheOrderListed) {
  std::visit([](const auto& settings) { stages_run_in_the_order_listed(settings); }, load_any_scene(GetParam()));
}

static std::vector<std::string> shipped_scenes() {
  std::vector<std::string> scenes;
  for (const auto& entry : fs::directory_iterator(IMPULSE_SOURCE_DIR "/scenes"))
    if (entry.path().extension() == ".json") scenes.push_back(entry.path().string());
  std::sort(scenes.begin(), scenes.end());
  return scenes;
}

INSTANTIATE_TEST_SUITE_P(AllScenes, ShippedScene, ::testing::ValuesIn(shipped_scenes()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return fs::path(info.param).stem().string();
                         });
