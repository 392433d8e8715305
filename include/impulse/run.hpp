#pragma once
// Driving a simulation to its end time: output frames, diagnostics, checkpoints, progress, the
// final report. What the run writes, and output_pipeline (the passes it adds to the step's), are
// in output/output_series.hpp.
#include <atomic>
#include <cstdint>
#include <ostream>
#include <string>

#include "impulse/output/output_series.hpp"
#include "impulse/simulation.hpp"

namespace impulse {

struct RunOptions {
  std::string output_directory;   // empty: the scene's /output/directory
  bool quiet = false;             // no progress line
  std::int64_t max_steps = -1;    // stop after this many steps (benchmarks); -1: none
  bool write_output = true;       // frames and diagnostics
  double checkpoint_every = 0.0;  // s of simulated time between checkpoints (<out>/checkpoint.bin); 0: none
  std::string restart_from;       // continue from this checkpoint (of the same scene)
  // Polled after every step; once true the run writes a frame and a checkpoint and returns
  // (the command line sets it on Ctrl-C).
  const std::atomic<bool>* stop_requested = nullptr;
  // Fewer threads while other processes use the cores, back up to the most when they are free
  // (thread_governor.hpp; the command line's default).
  bool share_cores = false;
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
  bool interrupted = false;                     // stopped on request before the end time
  std::string checkpoint_file;                  // the last checkpoint written, if any
  double peak_resident_bytes = 0.0;             // the process's peak resident memory (getrusage), bytes
  double neighbour_entries_per_particle = 0.0;  // of the list at the end (within support + skin)
  int max_threads = 1;                          // the threads the run had
  int fewest_threads = 1;                       // the fewest it ran on while sharing the cores
  double reduced_thread_seconds = 0.0;          // wall seconds on fewer threads than max_threads
};

// Runs until the end time (or max_steps, or a stop request). A SimulationError is rethrown after
// the last good state has been written as a frame and a checkpoint; its message names the file.
// A run restarted from a checkpoint resumes the output files: each keeps its rows and frames up
// to the checkpoint's time and continues from there.
template <int Dim>
RunSummary run(Simulation<Dim>& simulation, const RunOptions& options, std::ostream& log);
extern template RunSummary run(Simulation<2>&, const RunOptions&, std::ostream&);
extern template RunSummary run(Simulation<3>&, const RunOptions&, std::ostream&);

// The end-of-run report: wall time, steps, throughput, time per pass.
void print_report(const RunSummary& summary, const PassTimers& timers, std::ostream& out);

}  // namespace impulse
