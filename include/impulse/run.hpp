#pragma once
// Driving a simulation to its end time: output frames, diagnostics, progress, the final report.
#include <cstdint>
#include <ostream>
#include <string>

#include "impulse/simulation.hpp"

namespace impulse {

struct RunOptions {
  std::string output_directory;     // empty: the scene's /output/directory
  bool quiet = false;               // no progress line
  std::int64_t max_steps = -1;      // stop after this many steps (benchmarks); -1: none
  bool write_output = true;         // frames and diagnostics
};

struct RunSummary {
  double wall_seconds = 0.0;
  std::int64_t steps = 0;
  std::int64_t rate_evaluations = 0;
  std::size_t particles = 0;
  double simulated_time = 0.0;
  double particle_steps_per_second = 0.0;
  double particle_force_evaluations_per_second = 0.0;
  std::string output_directory;
};

// Runs until the end time (or max_steps). A SimulationError is rethrown after the last good
// frame has been written.
RunSummary run(Simulation<2>& simulation, const RunOptions& options, std::ostream& log);

// The end-of-run report: wall time, steps, throughput, time per pass.
void print_report(const RunSummary& summary, const PassTimers& timers, std::ostream& out);

}  // namespace impulse
