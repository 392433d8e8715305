#include "impulse/run.hpp"

#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "impulse/checkpoint_file.hpp"
#include "impulse/errors.hpp"
#include "impulse/output/output_series.hpp"
#include "impulse/output/progress.hpp"
#include "impulse/thread_governor.hpp"

namespace impulse {

namespace {

// The next time on an output grid of `interval` after `time`, by the same repeated addition a
// run uses as it goes, so a restarted run keeps the grid to the last bit.
double next_on_grid(double interval, double time) {
  double next = interval;
  while (next <= time) next += interval;
  return next;
}

}  // namespace

template <int Dim>
RunSummary run(Simulation<Dim>& sim, const RunOptions& options, std::ostream& log) {
  const auto& settings = sim.settings();
  RunSummary summary;
  summary.output_directory = options.output_directory.empty() ? settings.output.directory : options.output_directory;
  const bool restarted = !options.restart_from.empty();
  if (restarted) read_checkpoint_file(sim, options.restart_from);
  std::unique_ptr<output::OutputSeries<Dim>> series;
  if (options.write_output)
    series = std::make_unique<output::OutputSeries<Dim>>(
        output::prepare_output_directory(summary.output_directory, settings.file), settings, sim.bodies(),
        restarted ? std::optional(sim.time()) : std::nullopt);
  const std::string checkpoint = summary.output_directory + "/checkpoint.bin";
  auto save_checkpoint = [&] {
    if (!series) return;
    sim.timers().time("checkpoints", [&] { write_checkpoint_file(sim, checkpoint); });
    summary.checkpoint_file = checkpoint;
  };
  output::Progress progress(log, !options.quiet, isatty(STDERR_FILENO) == 1, settings.end_time);
  std::optional<SharedCores> cores;
  if (options.share_cores) cores.emplace();

  const auto start = std::chrono::steady_clock::now();
  double particle_steps = 0.0, particle_evaluations = 0.0;
  double last_frame_time = restarted ? sim.time() : -1.0;  // a restart's first frame was written before
  auto write_frame = [&] {
    if (series) sim.timers().time("output", [&] { series->write(sim); });
    last_frame_time = sim.time();
  };
  if (!restarted) {
    write_frame();
    if (series && series->measures()) series->measure(sim);
  }
  double next_output = next_on_grid(settings.output.interval, sim.time());
  double next_checkpoint = options.checkpoint_every > 0.0 ? next_on_grid(options.checkpoint_every, sim.time()) : 0.0;
  try {
    while (sim.time() < settings.end_time && (options.max_steps < 0 || sim.step_count() < options.max_steps)) {
      const auto evaluations_before = sim.rate_evaluations();
      sim.step();
      if (cores) cores->poll();
      particle_steps += static_cast<double>(sim.particles().size());
      particle_evaluations += static_cast<double>(sim.particles().size()) *
                              static_cast<double>(sim.rate_evaluations() - evaluations_before);
      if (sim.time() >= next_output - 1e-12 * settings.end_time) {
        write_frame();
        while (next_output <= sim.time()) next_output += settings.output.interval;
      }
      if (series && series->measures()) sim.timers().time("measurements", [&] { series->measure(sim); });
      if (options.checkpoint_every > 0.0 && sim.time() >= next_checkpoint - 1e-12 * settings.end_time) {
        save_checkpoint();
        while (next_checkpoint <= sim.time()) next_checkpoint += options.checkpoint_every;
      }
      progress.update(sim.time(), sim.step_count());
      if (options.stop_requested && options.stop_requested->load()) {
        summary.interrupted = true;
        break;
      }
    }
  } catch (const SimulationError& error) {
    // The particles were rolled back to the last good state: keep it as a frame and a checkpoint.
    write_frame();
    save_checkpoint();
    progress.finish(sim.time(), sim.step_count());
    if (!series) throw;
    throw SimulationError(std::string(error.what()) + "; the last good state is in " + checkpoint +
                          " (impulse run --restart)");
  }
  if (last_frame_time != sim.time()) write_frame();  // the final state, off the output grid
  if (summary.interrupted) save_checkpoint();
  progress.finish(sim.time(), sim.step_count());
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.steps = sim.step_count();
  summary.rate_evaluations = sim.rate_evaluations();
  summary.particles = sim.particles().size();
  if (summary.particles > 0)
    summary.neighbour_entries_per_particle =
        static_cast<double>(sim.neighbours().entries()) / static_cast<double>(summary.particles);
  summary.simulated_time = sim.time();
  summary.max_threads = cores ? cores->max_threads() : omp_get_max_threads();
  summary.fewest_threads = cores ? cores->fewest_threads() : summary.max_threads;
  summary.reduced_thread_seconds = cores ? cores->reduced_seconds() : 0.0;
  summary.particle_steps_per_second = summary.wall_seconds > 0 ? particle_steps / summary.wall_seconds : 0.0;
  summary.particle_force_evaluations_per_second =
      summary.wall_seconds > 0 ? particle_evaluations / summary.wall_seconds : 0.0;
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) == 0) summary.peak_resident_bytes = 1024.0 * static_cast<double>(usage.ru_maxrss);
  return summary;
}

template RunSummary run(Simulation<2>&, const RunOptions&, std::ostream&);
template RunSummary run(Simulation<3>&, const RunOptions&, std::ostream&);

void print_report(const RunSummary& s, const PassTimers& timers, std::ostream& out) {
  char line[200];
  std::snprintf(line, sizeof line,
                "simulated %.6f s in %.2f s of wall time: %lld steps, %lld rate evaluations, %zu particles\n"
                "throughput: %.3g particle-steps/s, %.3g particle-force-evaluations/s\n",
                s.simulated_time, s.wall_seconds, static_cast<long long>(s.steps),
                static_cast<long long>(s.rate_evaluations), s.particles, s.particle_steps_per_second,
                s.particle_force_evaluations_per_second);
  out << line;
  if (s.peak_resident_bytes > 0 && s.particles > 0) {
    std::snprintf(line, sizeof line, "memory: peak resident %.1f MiB (the whole process), %.0f bytes per particle\n",
                  s.peak_resident_bytes / 1048576.0, s.peak_resident_bytes / static_cast<double>(s.particles));
    out << line;
  }
  if (s.neighbour_entries_per_particle > 0) {
    std::snprintf(line, sizeof line, "neighbours: %.1f list entries per particle at the end (within support + skin)\n",
                  s.neighbour_entries_per_particle);
    out << line;
  }
  if (s.reduced_thread_seconds > 0) {
    std::snprintf(line, sizeof line,
                  "threads: %d, down to %d for %.2f s of the wall time while other processes used the cores "
                  "(--fixed-threads keeps %d)\n",
                  s.max_threads, s.fewest_threads, s.reduced_thread_seconds, s.max_threads);
    out << line;
  }
  out << "time per pass:\n";
  int width = 24;  // the names' column: as wide as the longest, so the figures line up
  for (const auto& [name, seconds] : timers.passes()) width = std::max(width, static_cast<int>(name.size()));
  for (const auto& [name, seconds] : timers.passes()) {
    std::snprintf(line, sizeof line, "  %-*s %9.3f s  %5.1f %%\n", width, name.c_str(), seconds,
                  s.wall_seconds > 0 ? 100.0 * seconds / s.wall_seconds : 0.0);
    out << line;
  }
}

}  // namespace impulse
