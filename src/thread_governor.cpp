#include "impulse/thread_governor.hpp"

#include <omp.h>
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <sstream>
#include <string>

namespace impulse {

namespace {

bool allowed(const cpu_set_t& mask, int cpu) { return cpu >= 0 && cpu < CPU_SETSIZE && CPU_ISSET(cpu, &mask); }

// The busy seconds of the cores in `mask` since boot, from the per-core lines of /proc/stat
// ("cpuN user nice system idle iowait irq softirq steal ..."): all but idle and iowait.
std::optional<double> busy_seconds(const cpu_set_t& mask) {
  std::ifstream stat("/proc/stat");
  if (!stat) return std::nullopt;
  const double tick = 1.0 / static_cast<double>(sysconf(_SC_CLK_TCK));
  double busy = 0.0;
  bool any = false;
  for (std::string line; std::getline(stat, line);) {
    if (line.size() < 4 || line.compare(0, 3, "cpu") != 0 || line[3] < '0' || line[3] > '9') continue;
    std::istringstream fields(line.substr(3));
    int cpu = -1;
    double user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
    fields >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal;
    if (!fields || !allowed(mask, cpu)) continue;
    busy += (user + nice + system + irq + softirq + steal) * tick;
    any = true;
  }
  if (!any) return std::nullopt;
  return busy;
}

double seconds(const timespec& t) { return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec); }

}  // namespace

int affinity_cores() {
  cpu_set_t mask;
  if (sched_getaffinity(0, sizeof mask, &mask) != 0) return 1;
  return std::max(1, CPU_COUNT(&mask));
}

std::optional<CoreUse> read_core_use() {
  cpu_set_t mask;
  if (sched_getaffinity(0, sizeof mask, &mask) != 0) return std::nullopt;
  const auto busy = busy_seconds(mask);
  timespec own{};
  if (!busy || clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &own) != 0) return std::nullopt;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  return CoreUse{wall, seconds(own), *busy};
}

ThreadGovernor::ThreadGovernor(int max_threads, int cores)
    : max_threads_(std::max(1, max_threads)), cores_(std::max(1, cores)), threads_(max_threads_) {}

int ThreadGovernor::fit(const CoreUse& use) const {
  if (use.wall <= 0.0) return threads_;
  const double others = std::max(0.0, (use.busy - use.own) / use.wall);
  const auto room = static_cast<int>(std::lround(static_cast<double>(cores_) - others));
  return std::clamp(room, 1, max_threads_);
}

int ThreadGovernor::decide(const CoreUse& interval_use) {
  if (const int now = fit(interval_use); now < threads_) {
    threads_ = now;
    room_ = {};
    return threads_;
  }
  room_ += interval_use;
  if (room_.wall >= up_window * (1.0 - 1e-9)) {  // a window of intervals that add up to it
    threads_ = std::max(threads_, fit(room_));
    room_ = {};
  }
  return threads_;
}

SharedCores::SharedCores() : governor_(omp_get_max_threads(), affinity_cores()), fewest_(governor_.max_threads()) {
  if (governor_.max_threads() > 1) last_ = read_core_use();
}

SharedCores::~SharedCores() {
  if (governor_.threads() != governor_.max_threads()) omp_set_num_threads(governor_.max_threads());
}

void SharedCores::poll() {
  if (!last_) return;
  const double now = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  if (now - last_->wall < ThreadGovernor::interval) return;
  const auto use = read_core_use();
  if (!use) return;
  const int before = governor_.threads();
  const CoreUse interval_use = *use - *last_;
  if (before < governor_.max_threads()) reduced_seconds_ += interval_use.wall;
  last_ = use;
  if (const int threads = governor_.decide(interval_use); threads != before) {
    omp_set_num_threads(threads);
    fewest_ = std::min(fewest_, threads);
  }
}

}  // namespace impulse
