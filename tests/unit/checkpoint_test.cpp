// A run restarted from a checkpoint continues bit for bit (one thread): predictor-corrector with a
// coupled body in Bullet, Verlet with a prescribed one. Bad checkpoints are refused with a message.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "impulse/errors.hpp"
#include "impulse/run.hpp"
#include "impulse/scene/load_scene.hpp"
#include "impulse/simulation.hpp"

using namespace impulse;

namespace {

Settings<2> restart_scene(const std::string& integrator, const std::string& motion,
                          const std::string& water_corner = "[0.3, 0.2]",
                          const std::string& boundary_pressure = "dynamic") {
  return parse_scene(nlohmann::json::parse(R"({
    "name": "restart",
    "domain": { "min": [0, 0], "max": [0.6, 0.4] },
    "particle_spacing": 0.01,
    "kernel": "wendland_c2", "smoothing_length_ratio": 1.4142,
    "fluid_properties": { "sound_speed": 15 },
    "gravity": [0, -9.81],
    "viscosity": { "model": "laminar_sps", "correction": "bonet_lok" },
    "density_filter": { "type": "shepard", "every": 7 },
    "time": { "integrator": ")" + integrator +
                                           R"(", "end": 1 },
    "boundary_pressure": ")" + boundary_pressure +
                                           R"(",
    "fluid": [ { "box": { "min": [0, 0], "max": )" +
                                           water_corner + R"( } } ],
    "walls": [ { "tank": { "min": [0, 0], "max": [0.6, 0.4] } } ],
    "bodies": [ { "name": "box", "box": { "min": [0.4, 0.25], "max": [0.5, 0.3] }, "motion": )" +
                                           motion + R"( } ],
    "output": { "directory": "unused", "interval": 1 }
  })"),
                     "restart.json");
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

template <int Dim>
void expect_restart_is_exact(const Settings<Dim>& settings, int before, int after) {
  omp_set_num_threads(1);
  Simulation<Dim> original(settings);
  for (int k = 0; k < before; ++k) original.step();
  std::stringstream checkpoint;
  original.save_checkpoint(checkpoint);
  for (int k = 0; k < after; ++k) original.step();

  Simulation<Dim> restarted(settings);
  restarted.load_checkpoint(checkpoint, "test checkpoint");
  for (int k = 0; k < after; ++k) restarted.step();

  const auto& a = original.particles();
  const auto& b = restarted.particles();
  EXPECT_EQ(original.time(), restarted.time());
  EXPECT_EQ(original.step_count(), restarted.step_count());
  EXPECT_TRUE(same_bits(a.id, b.id));
  EXPECT_TRUE(same_bits(a.position, b.position));
  EXPECT_TRUE(same_bits(a.velocity, b.velocity));
  EXPECT_TRUE(same_bits(a.density, b.density));
  ASSERT_EQ(original.bodies().size(), restarted.bodies().size());
  for (std::size_t k = 0; k < original.bodies().size(); ++k) {
    const auto& body_a = original.bodies()[k].state;
    const auto& body_b = restarted.bodies()[k].state;
    EXPECT_TRUE(body_a.centre == body_b.centre);
    EXPECT_TRUE(body_a.velocity == body_b.velocity);
    if constexpr (Dim == 2) {
      EXPECT_EQ(body_a.orientation, body_b.orientation);
    } else {
      EXPECT_TRUE(body_a.orientation.coeffs() == body_b.orientation.coeffs());
      EXPECT_TRUE(body_a.angular_velocity == body_b.angular_velocity);
    }
  }
  EXPECT_GT(original.time(), 0.0);
  omp_set_num_threads(omp_get_num_procs());
}

}  // namespace

TEST(Checkpoint, PredictorCorrectorWithACoupledBodyContinuesBitForBit) {
  // The box falls freely, spinning (it meets the water after the steps run here); Bullet's state is
  // restored raw (pose matrix, velocities).
  expect_restart_is_exact(
      restart_scene("predictor_corrector", R"({ "type": "coupled", "density": 800, "angular_velocity": 3 })"), 23, 40);
}

TEST(Checkpoint, VerletWithAPrescribedBodyContinuesBitForBit) {
  expect_restart_is_exact(restart_scene("verlet", R"({ "type": "velocity", "velocity": ["0.1*t", -0.5] })"), 45, 40);
}

// Kick-drift-kick carries its rates from one step to the next: the run that saves must
// re-evaluate them as the restarted one does.
TEST(Checkpoint, KickDriftKickWithAPrescribedBodyContinuesBitForBit) {
  expect_restart_is_exact(restart_scene("kick_drift_kick", R"({ "type": "velocity", "velocity": ["0.1*t", -0.5] })"),
                          45, 40);
}

// Extrapolated boundary pressure reads the bodies' last-step accelerations: a box in the water,
// accelerating sideways, continues bit for bit only if the checkpoint carries them.
TEST(Checkpoint, ExtrapolatedBoundaryPressureWithAnAcceleratingBodyContinuesBitForBit) {
  expect_restart_is_exact(restart_scene("predictor_corrector", R"({ "type": "velocity", "velocity": ["-20*t", 0] })",
                                        "[0.6, 0.28]", "extrapolated"),
                          30, 30);
}

// A checkpoint of another format version (the 4 bytes after the magic) is refused with both versions named.
// A 3D scene, periodic along z, with the density filter (an extra evaluation) between the
// checkpoint and the end: the same bits.
TEST(Checkpoint, ThreeDimensionalPeriodicSceneContinuesBitForBit) {
  const auto settings = parse_scene<3>(nlohmann::json::parse(R"({
    "name": "restart_3d", "dimension": 3,
    "domain": { "min": [0, 0, 0], "max": [0.3, 0.3, 0.2] },
    "particle_spacing": 0.02,
    "kernel": "wendland_c2", "smoothing_length_ratio": 1.4142,
    "fluid_properties": { "sound_speed": 15 },
    "gravity": [0, -9.81, 0],
    "periodic": ["z"],
    "density_filter": { "type": "shepard", "every": 7 },
    "time": { "integrator": "kick_drift_kick", "end": 1 },
    "fluid": [ { "box": { "min": [0, 0, 0], "max": [0.1, 0.2, 0.2] } } ],
    "walls": [ { "tank": { "min": [0, 0, 0], "max": [0.3, 0.3, 0.2] } } ],
    "output": { "directory": "unused", "interval": 1 }
  })"),
                                       "restart_3d.json");
  expect_restart_is_exact(settings, 20, 25);
}

// A 3D coupled cube, spinning about a tilted axis as it falls towards the water: its quaternion
// and Bullet's raw state come back exactly.
TEST(Checkpoint, ThreeDimensionalCoupledBodyContinuesBitForBit) {
  const auto settings = parse_scene<3>(nlohmann::json::parse(R"({
    "name": "restart_body_3d", "dimension": 3,
    "domain": { "min": [0, 0, 0], "max": [0.4, 0.4, 0.2] },
    "particle_spacing": 0.02,
    "kernel": "wendland_c2", "smoothing_length_ratio": 1.4142,
    "fluid_properties": { "sound_speed": 15 },
    "gravity": [0, -9.81, 0],
    "time": { "integrator": "predictor_corrector", "end": 1 },
    "fluid": [ { "box": { "min": [0, 0, 0], "max": [0.4, 0.1, 0.2] } } ],
    "walls": [ { "tank": { "min": [0, 0, 0], "max": [0.4, 0.4, 0.2] } } ],
    "bodies": [ { "name": "cube", "box": { "min": [0.14, 0.2, 0.04], "max": [0.26, 0.32, 0.16] },
                  "motion": { "type": "coupled", "density": 700, "angular_velocity": [1, 2, -3] } } ],
    "output": { "directory": "unused", "interval": 1 }
  })"),
                                       "restart_body_3d.json");
  expect_restart_is_exact(settings, 15, 20);
}

TEST(Checkpoint, AnotherFormatVersionIsRefusedByName) {
  Simulation<2> a(restart_scene("verlet", R"({ "type": "fixed" })"));
  a.step();
  std::stringstream checkpoint;
  a.save_checkpoint(checkpoint);
  std::string bytes = checkpoint.str();
  const std::size_t at = std::strlen("IMPULSE-CHECKPOINT") + 1;
  std::uint32_t version;
  std::memcpy(&version, bytes.data() + at, sizeof version);
  const std::uint32_t older = version - 1;
  std::memcpy(bytes.data() + at, &older, sizeof older);
  std::stringstream patched(bytes);
  try {
    a.load_checkpoint(patched, "old.checkpoint");
    FAIL() << "loaded a checkpoint of format version " << older;
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), ("old.checkpoint: the checkpoint has format version " + std::to_string(older) +
                            "; this build of impulse reads version " + std::to_string(version) +
                            " only (rerun the scene, or continue it with the build that wrote it)")
                               .c_str());
  }
}

TEST(Checkpoint, AnotherScenesCheckpointIsRefused) {
  Simulation<2> a(restart_scene("predictor_corrector", R"({ "type": "fixed" })"));
  a.step();
  std::stringstream checkpoint;
  a.save_checkpoint(checkpoint);
  Simulation<2> b(restart_scene("verlet", R"({ "type": "fixed" })"));
  try {
    b.load_checkpoint(checkpoint, "a.checkpoint");
    FAIL() << "loaded a predictor-corrector checkpoint into a Verlet run";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "a.checkpoint: not a checkpoint of this scene: another integrator");
  }
  std::stringstream truncated(checkpoint.str().substr(0, 100));
  Simulation<2> c(restart_scene("predictor_corrector", R"({ "type": "fixed" })"));
  EXPECT_THROW(c.load_checkpoint(truncated, "a.checkpoint"), InputError);
  std::stringstream garbage("not a checkpoint at all, just text");
  try {
    c.load_checkpoint(garbage, "notes.txt");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "notes.txt: not a checkpoint of this scene: it does not start with IMPULSE-CHECKPOINT");
  }
}

// The command-line path: a run stopped part-way (as by Ctrl-C) and restarted from its checkpoint
// leaves the same output files, byte for byte, as a run that went through.
TEST(Checkpoint, RestartedRunWritesTheSameFiles) {
  namespace fs = std::filesystem;
  omp_set_num_threads(1);
  auto settings = restart_scene("predictor_corrector", R"({ "type": "coupled", "density": 800 })");
  settings.end_time = 0.06;
  settings.output.interval = 0.005;
  auto read = [](const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  RunOptions options;
  options.quiet = true;
  options.checkpoint_every = 0.02;
  std::ostringstream log;
  options.output_directory = testing::TempDir() + "impulse_restart_through";
  fs::remove_all(options.output_directory);
  Simulation<2> through(settings);
  run(through, options, log);

  const std::string through_directory = options.output_directory;
  options.output_directory = testing::TempDir() + "impulse_restart_stopped";
  fs::remove_all(options.output_directory);
  {
    Simulation<2> stopped(settings);
    options.max_steps = 150;  // past the checkpoint at 0.02 s, before the one at 0.04 s
    const auto summary = run(stopped, options, log);
    EXPECT_LT(summary.simulated_time, 0.04);
    EXPECT_GT(summary.simulated_time, 0.02);
  }
  Simulation<2> restarted(settings);
  options.max_steps = -1;
  options.restart_from = options.output_directory + "/checkpoint.bin";
  run(restarted, options, log);
  for (const char* file : {"diagnostics.csv", "fluid.pvd", "bodies/box.csv", "fluid_000010.vtp"}) {
    ASSERT_TRUE(fs::exists(options.output_directory + "/" + file)) << file;
    EXPECT_EQ(read(through_directory + "/" + file), read(options.output_directory + "/" + file)) << file;
  }
  omp_set_num_threads(omp_get_num_procs());
}
