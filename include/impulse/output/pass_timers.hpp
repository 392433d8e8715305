#pragma once
// Wall time spent in each named pass of the step, for the end-of-run report.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace impulse {

class PassTimers {
 public:
  // Runs fn() and adds its wall time to the pass called `name`.
  template <class Fn>
  decltype(auto) time(const char* name, Fn&& fn) {
    const auto start = std::chrono::steady_clock::now();
    struct Stop {
      PassTimers& timers;
      const char* name;
      std::chrono::steady_clock::time_point start;
      ~Stop() { timers.add(name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()); }
    } stop{*this, name, start};
    return fn();
  }

  void add(const char* name, double seconds) {
    for (auto& [n, s] : passes_)
      if (n == name) {
        s += seconds;
        return;
      }
    passes_.emplace_back(name, seconds);
  }

  const std::vector<std::pair<std::string, double>>& passes() const { return passes_; }

 private:
  std::vector<std::pair<std::string, double>> passes_;
};

}  // namespace impulse
