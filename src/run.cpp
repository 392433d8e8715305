#include "impulse/run.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "impulse/diagnostics/conservation.hpp"
#include "impulse/errors.hpp"
#include "impulse/output/body_csv.hpp"
#include "impulse/output/diagnostics_csv.hpp"
#include "impulse/output/progress.hpp"
#include "impulse/output/vtk_writer.hpp"

namespace impulse {

namespace {

// Frames, their collections and diagnostics.csv in one output directory.
class OutputSeries {
 public:
  OutputSeries(const std::string& directory, const OutputSettings& settings, const std::vector<bodies::Body>& bodies)
      : directory_(directory),
        settings_(settings),
        fluid_(directory + "/fluid.pvd"),
        boundary_(directory + "/boundary.pvd"),
        diagnostics_(directory + "/diagnostics.csv") {
    if (bodies.empty()) return;
    std::filesystem::create_directories(directory + "/bodies");
    for (const auto& body : bodies) {
      const std::string base = directory + "/bodies/" + body.name;
      body_series_.push_back({output::BodyCsv(base + ".csv"), output::PvdCollection(base + ".pvd"),
                              output::PvdCollection(base + "_outline.pvd")});
    }
  }

  void write(Simulation<2>& sim) {
    const std::vector<double> vorticity = settings_.vorticity ? sim.vorticity() : std::vector<double>{};
    char name[64];
    std::snprintf(name, sizeof name, "fluid_%06d.vtp", frame_);
    output::write_particles_vtp(directory_ + "/" + name, sim.particles(), Kind::fluid, settings_, vorticity);
    fluid_.add(sim.time(), name);
    if (settings_.write_boundaries) {
      std::snprintf(name, sizeof name, "boundary_%06d.vtp", frame_);
      output::write_particles_vtp(directory_ + "/" + name, sim.particles(), Kind::wall, settings_);
      boundary_.add(sim.time(), name);
    }
    for (std::size_t b = 0; b < body_series_.size(); ++b) write_body(sim, b);
    diagnostics_.write({sim.time(), sim.last_time_step(), sim.step_count(), sim.particles().size(),
                        sim.removed_particles(), sim.correction_fallbacks(),
                        diagnostics::measure_fluid(sim.particles(), sim.settings().gravity,
                                                   sim.settings().reference_density)});
    ++frame_;
  }

 private:
  // bodies/<name>.csv, and bodies/<name>_NNNNNN.vtp (particles) and _outline_NNNNNN.vtp.
  void write_body(Simulation<2>& sim, std::size_t b) {
    const auto& body = sim.bodies()[b];
    auto& series = body_series_[b];
    series.csv.write(sim.time(), body);
    char name[64];
    std::snprintf(name, sizeof name, "_%06d.vtp", frame_);
    output::write_particles_vtp(directory_ + "/bodies/" + body.name + name, sim.particles(), Kind::body, settings_, {},
                                {body.first_id, body.end_id});
    series.particles.add(sim.time(), body.name + name);
    std::vector<Vec<2>> outline;
    for (const auto& offset : body.outline_offsets) outline.push_back(bodies::point_position(body.state, offset));
    std::snprintf(name, sizeof name, "_outline_%06d.vtp", frame_);
    output::write_outline_vtp(directory_ + "/bodies/" + body.name + name, outline);
    series.outline.add(sim.time(), body.name + name);
  }

  struct BodySeries {
    output::BodyCsv csv;
    output::PvdCollection particles;
    output::PvdCollection outline;
  };
  std::vector<BodySeries> body_series_;
  std::string directory_;
  OutputSettings settings_;
  output::PvdCollection fluid_;
  output::PvdCollection boundary_;
  output::DiagnosticsCsv diagnostics_;
  int frame_ = 0;
};

std::string prepare_directory(const std::string& directory, const std::string& scene_file) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory))
    throw InputError(scene_file, "/output/directory",
                     "cannot create the output directory \"" + directory + "\": " + error.message());
  const std::string probe = directory + "/.impulse-write-test";
  if (std::FILE* f = std::fopen(probe.c_str(), "w")) {
    std::fclose(f);
    std::filesystem::remove(probe, error);
  } else {
    throw InputError(scene_file, "/output/directory", "the output directory \"" + directory + "\" is not writable");
  }
  return directory;
}

}  // namespace

RunSummary run(Simulation<2>& sim, const RunOptions& options, std::ostream& log) {
  const auto& settings = sim.settings();
  RunSummary summary;
  summary.output_directory = options.output_directory.empty() ? settings.output.directory : options.output_directory;
  std::unique_ptr<OutputSeries> series;
  if (options.write_output)
    series = std::make_unique<OutputSeries>(prepare_directory(summary.output_directory, settings.file),
                                            settings.output, sim.bodies());
  output::Progress progress(log, !options.quiet, isatty(STDERR_FILENO) == 1, settings.end_time);

  const auto start = std::chrono::steady_clock::now();
  double particle_steps = 0.0, particle_evaluations = 0.0;
  double last_frame_time = -1.0;
  auto write_frame = [&] {
    if (series) sim.timers().time("output", [&] { series->write(sim); });
    last_frame_time = sim.time();
  };
  write_frame();
  double next_output = settings.output.interval;
  try {
    while (sim.time() < settings.end_time && (options.max_steps < 0 || sim.step_count() < options.max_steps)) {
      const auto evaluations_before = sim.rate_evaluations();
      sim.step();
      particle_steps += static_cast<double>(sim.particles().size());
      particle_evaluations += static_cast<double>(sim.particles().size()) *
                              static_cast<double>(sim.rate_evaluations() - evaluations_before);
      if (sim.time() >= next_output - 1e-12 * settings.end_time) {
        write_frame();
        while (next_output <= sim.time()) next_output += settings.output.interval;
      }
      progress.update(sim.time(), sim.step_count());
    }
  } catch (const SimulationError&) {
    write_frame();  // the particles were rolled back to the last good state
    progress.finish(sim.time(), sim.step_count());
    throw;
  }
  if (last_frame_time != sim.time()) write_frame();  // the final state, off the output grid
  progress.finish(sim.time(), sim.step_count());
  summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.steps = sim.step_count();
  summary.rate_evaluations = sim.rate_evaluations();
  summary.particles = sim.particles().size();
  summary.simulated_time = sim.time();
  summary.particle_steps_per_second = summary.wall_seconds > 0 ? particle_steps / summary.wall_seconds : 0.0;
  summary.particle_force_evaluations_per_second =
      summary.wall_seconds > 0 ? particle_evaluations / summary.wall_seconds : 0.0;
  return summary;
}

void print_report(const RunSummary& s, const PassTimers& timers, std::ostream& out) {
  char line[200];
  std::snprintf(line, sizeof line,
                "simulated %.6f s in %.2f s of wall time: %lld steps, %lld rate evaluations, %zu particles\n"
                "throughput: %.3g particle-steps/s, %.3g particle-force-evaluations/s\n",
                s.simulated_time, s.wall_seconds, static_cast<long long>(s.steps),
                static_cast<long long>(s.rate_evaluations), s.particles, s.particle_steps_per_second,
                s.particle_force_evaluations_per_second);
  out << line << "time per pass:\n";
  for (const auto& [name, seconds] : timers.passes()) {
    std::snprintf(line, sizeof line, "  %-24s %9.3f s  %5.1f %%\n", name.c_str(), seconds,
                  s.wall_seconds > 0 ? 100.0 * seconds / s.wall_seconds : 0.0);
    out << line;
  }
}

}  // namespace impulse
