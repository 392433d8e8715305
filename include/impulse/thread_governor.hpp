#pragma once
// How many OpenMP threads a run uses while other processes share the machine's cores.
//
// A step is a dozen parallel regions, and at the end of each one every thread waits for the
// last. When another process holds one of the cores a thread runs on, that thread gets a share
// of the core's time slices and every region waits for it: two runs at once, or one beside a
// compiler, slow down far more than their share of the machine (docs/performance.md, "A shared
// machine"). So a run measures, every few tens of milliseconds, how much of its cores other
// processes used, and runs on as many threads as there are cores left to it; the results do not
// depend on the thread count.
#include <optional>

namespace impulse {

// Cumulative use of the cores this process may run on (its affinity mask), in seconds: the wall
// clock, this process's CPU time, and the busy time of those cores by every process.
struct CoreUse {
  double wall = 0.0;
  double own = 0.0;
  double busy = 0.0;
  CoreUse operator-(const CoreUse& earlier) const {
    return {wall - earlier.wall, own - earlier.own, busy - earlier.busy};
  }
  CoreUse& operator+=(const CoreUse& more) {
    wall += more.wall, own += more.own, busy += more.busy;
    return *this;
  }
};

// The use so far (the steady clock, CLOCK_PROCESS_CPUTIME_ID, the cores' lines of /proc/stat),
// or nothing where /proc/stat cannot be read.
std::optional<CoreUse> read_core_use();

// The number of cores in this process's affinity mask.
int affinity_cores();

// The rule, apart from where its measurements come from. Other processes use
// (busy - own) / wall cores; the run fits round(cores - that) threads, at least 1 and at most
// max_threads. It takes fewer threads at the first interval that shows them (a thread without a
// core of its own stalls every region), and more only when a whole up_window shows room for
// them (a neighbour that pauses now and then does not make it flip back and forth).
class ThreadGovernor {
 public:
  // s of wall time between two decisions: /proc/stat counts in ticks of 10 ms, so over 0.1 s the
  // busy time of 2 cores reads within about 0.2 cores of the truth (0.4 over 0.05 s, measured)
  static constexpr double interval = 0.1;
  static constexpr double up_window = 0.5;  // s of wall time that must show room for more threads

  ThreadGovernor(int max_threads, int cores);

  // The thread count for what follows, given the use over the interval just past.
  int decide(const CoreUse& interval_use);
  int threads() const { return threads_; }
  int max_threads() const { return max_threads_; }

 private:
  int fit(const CoreUse& use) const;

  int max_threads_, cores_, threads_;
  CoreUse room_;  // the use since the count last changed, or since the window last closed
};

// Applies a ThreadGovernor to the OpenMP runtime: `poll` after every step reads the use when an
// interval has passed and sets the thread count it decides. Inactive (poll does nothing) where
// the run has one thread or the use cannot be read.
class SharedCores {
 public:
  SharedCores();   // up to omp_get_max_threads() threads
  ~SharedCores();  // gives the run its starting thread count back
  SharedCores(const SharedCores&) = delete;
  SharedCores& operator=(const SharedCores&) = delete;

  void poll();
  // Wall seconds run on fewer threads than the most, so far.
  double reduced_seconds() const { return reduced_seconds_; }
  int max_threads() const { return governor_.max_threads(); }
  int fewest_threads() const { return fewest_; }

 private:
  ThreadGovernor governor_;
  std::optional<CoreUse> last_;
  double reduced_seconds_ = 0.0;
  int fewest_;
};

}  // namespace impulse
