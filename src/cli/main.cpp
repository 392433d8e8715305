// impulse: run or check a scene. Every error reaches the user here as one message and a
// non-zero exit code; the library itself never exits.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>
#include <variant>

#include "impulse/errors.hpp"
#include "impulse/run.hpp"
#include "impulse/scene/load_scene.hpp"
#include "impulse/scene/options.hpp"
#include "impulse/simulation.hpp"

namespace {

// Ctrl-C asks the run to stop after the current step (with a frame and a checkpoint); a second
// Ctrl-C ends the program at once.
std::atomic<bool> stop_requested{false};

extern "C" void request_stop(int) {
  stop_requested = true;
  std::signal(SIGINT, SIG_DFL);
}

template <int Dim>
void print_check(const impulse::Simulation<Dim>& sim) {
  const auto& s = sim.settings();
  const auto& p = sim.particles();
  const std::size_t fluid = p.count(impulse::Kind::fluid);
  const std::size_t walls = p.count(impulse::Kind::wall);
  const std::size_t body_particles = p.count(impulse::Kind::body);
  // Per particle: SoA state, rates, the start-of-step snapshot; plus the neighbour entries
  // (about 40 in 2D and 120 in 3D at the default h/dp).
  constexpr double vector = 8.0 * Dim, neighbours = Dim == 2 ? 40 : 120;
  const double bytes_per_particle = 2 * vector + 4 * 8 + 8 + 8 + 1 + 8 + 2 * vector + 8 + neighbours * 4 + 8;
  std::printf("scene        %s (%s), %dD\n", s.name.c_str(), s.file.c_str(), Dim);
  if (body_particles == 0)
    std::printf("particles    %zu fluid, %zu wall, %zu total\n", fluid, walls, p.size());
  else
    std::printf("particles    %zu fluid, %zu wall, %zu body, %zu total\n", fluid, walls, body_particles, p.size());
  for (const auto& body : sim.bodies()) {
    const auto* coupled = std::get_if<impulse::bodies::Coupled<Dim>>(&body.motion);
    const std::string motion =
        coupled ? "coupled, mass " + std::to_string(coupled->mass) + (Dim == 2 ? " kg per m of depth" : " kg")
                : "prescribed";
    std::string centroid;
    for (int d = 0; d < Dim; ++d) {
      char value[32];
      std::snprintf(value, sizeof value, "%s%.6g", d ? ", " : "", body.initial.centre[d]);
      centroid += value;
    }
    std::printf("body         %s: %lld particles, centroid (%s) m, %s\n", body.name.c_str(),
                static_cast<long long>(body.end_id - body.first_id), centroid.c_str(), motion.c_str());
  }
  std::printf("dp           %.6g m, h = %.6g m (h/dp = %.3g), kernel support %.6g m\n", s.particle_spacing,
              s.smoothing_length(), s.smoothing_length_ratio, sim.neighbours().support_radius());
  std::printf("c0           %.6g m/s, rho0 = %.6g kg/m^3, gamma = %.3g\n", s.sound_speed, s.reference_density, s.gamma);
  const std::string viscosity(impulse::options::viscosity_model.key_of(s.viscosity));
  const auto& correction = impulse::options::correction.choice_of(s.correction);
  const std::string corrected = std::string(correction.key) + " (" + std::string(correction.description) + ")";
  std::string periodic;
  for (int d = 0; d < Dim; ++d)
    if (s.periodic[d]) periodic += std::string(periodic.empty() ? ", periodic in " : " and ") + "xyz"[d];
  std::printf("viscosity    %s, correction %s%s\n", viscosity.c_str(), corrected.c_str(), periodic.c_str());
  std::printf("dt estimate  %.6g s (first step), end time %.6g s, about %.3g steps\n", sim.initial_time_step_estimate(),
              s.end_time, s.end_time / sim.initial_time_step_estimate());
  std::printf("memory       about %.1f MiB\n", bytes_per_particle * static_cast<double>(p.size()) / 1048576.0);
}

// The passes the run will execute, with the variant the scene compiled into each.
template <int Dim>
void print_pipeline(const impulse::Simulation<Dim>& sim) {
  std::printf("pipeline     (per step, in order; then at output times)\n");
  auto print = [](const std::vector<impulse::PipelinePass>& passes) {
    for (const auto& p : passes) {
      const std::string name = std::string(2 * static_cast<std::size_t>(p.depth), ' ') + p.name;
      std::printf("  %-38s %s\n", name.c_str(), p.variant.c_str());
    }
  };
  print(sim.pipeline());
  print(impulse::output_pipeline(sim.settings().output));
}

// What the command line asked for, beside the scene.
struct Command {
  std::string scene_file;
  bool check = false;          // impulse check: print, do not run
  bool show_pipeline = false;  // impulse run --print-pipeline
  impulse::RunOptions options;
};

// Checks or runs a scene of either dimension; the exit code.
template <int Dim>
int execute(const impulse::Settings<Dim>& settings, const Command& command) {
  impulse::Simulation<Dim> sim(settings);
  if (command.check) {
    print_check(sim);
    print_pipeline(sim);
    return 0;
  }
  if (command.show_pipeline) print_pipeline(sim);
  std::signal(SIGINT, request_stop);
  std::cerr << "impulse: " << settings.name << ", " << sim.particles().size() << " particles, " << omp_get_max_threads()
            << " thread(s)\n";
  const auto summary = impulse::run(sim, command.options, std::cerr);
  impulse::print_report(summary, sim.timers(), std::cerr);
  std::cerr << "output: " << summary.output_directory << "/fluid.pvd (open in ParaView)\n";
  if (summary.interrupted) {
    std::cerr << "impulse: interrupted at t = " << summary.simulated_time << " s; continue with: impulse run "
              << command.scene_file << " --out " << summary.output_directory << " --restart " << summary.checkpoint_file
              << " (and the same --set options)\n";
    return 130;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Impulse: weakly compressible SPH for impulsive water waves"};
  app.require_subcommand(1);

  std::string scene_file, output_directory;
  std::vector<std::string> overrides;
  int threads = 0;
  bool quiet = false;
  long long max_steps = -1;
  double checkpoint_every = 0.0;
  std::string restart_from;

  auto* run = app.add_subcommand("run", "run a scene");
  run->add_option("scene", scene_file, "scene file (JSON)")->required();
  run->add_option("--out", output_directory, "output directory (default: the scene's /output/directory)");
  run->add_option("--set", overrides, "override a scene value: /json/pointer=value (repeatable)");
  run->add_option("--threads", threads, "OpenMP threads, at most (default: all cores)")->check(CLI::PositiveNumber);
  bool fixed_threads = false;
  run->add_flag("--fixed-threads", fixed_threads,
                "keep all the threads while other processes use the cores (default: run on the cores left free)");
  run->add_option("--max-steps", max_steps, "stop after this many steps (for benchmarks)");
  run->add_flag("--quiet", quiet, "no progress line");
  bool show_pipeline = false;
  run->add_flag("--print-pipeline", show_pipeline, "print the passes of the step (as impulse check does) and run");
  run->add_option("--checkpoint-every", checkpoint_every,
                  "write <out>/checkpoint.bin every this many seconds of simulated time")
      ->check(CLI::PositiveNumber);
  run->add_option("--restart", restart_from, "continue from a checkpoint written by a run of the same scene");

  auto* check = app.add_subcommand("check", "validate a scene and print what it will create");
  check->add_option("scene", scene_file, "scene file (JSON)")->required();
  check->add_option("--set", overrides, "override a scene value: /json/pointer=value (repeatable)");

  CLI11_PARSE(app, argc, argv);
  try {
    if (threads > 0) omp_set_num_threads(threads);
    Command command;
    command.scene_file = scene_file;
    command.check = check->parsed();
    command.show_pipeline = show_pipeline;
    command.options.output_directory = output_directory;
    command.options.quiet = quiet;
    command.options.max_steps = max_steps;
    command.options.checkpoint_every = checkpoint_every;
    command.options.restart_from = restart_from;
    command.options.stop_requested = &stop_requested;
    command.options.share_cores = !fixed_threads;
    return std::visit([&](const auto& settings) { return execute(settings, command); },
                      impulse::load_any_scene(scene_file, overrides));
  } catch (const impulse::InputError& e) {
    std::cerr << "impulse: error: " << e.what() << '\n';
    return 2;
  } catch (const impulse::SimulationError& e) {
    std::cerr << "\nimpulse: the run failed: " << e.what() << '\n';
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "impulse: error: " << e.what() << '\n';
    return 1;
  }
}
