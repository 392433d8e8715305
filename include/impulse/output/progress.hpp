#pragma once
// The progress line on stderr: simulated time, % done, steps/s, ETA. On a terminal it is
// redrawn in place a few times a second; otherwise it is a plain line every 10 s of wall time.
#include <chrono>
#include <cstdint>
#include <ostream>

namespace impulse::output {

class Progress {
 public:
  Progress(std::ostream& out, bool enabled, bool terminal, double end_time);
  void update(double time, std::int64_t step);
  void finish(double time, std::int64_t step);

 private:
  void print(double time, std::int64_t step, double elapsed);
  std::ostream& out_;
  bool enabled_;
  bool terminal_;
  double end_time_;
  std::chrono::steady_clock::time_point start_;
  double last_print_ = -1e30;
};

}  // namespace impulse::output
