#include "thread_wait.hpp"

#include <unistd.h>

#include <cstdlib>

namespace impulse::cli {

// libgomp's default (no OMP_WAIT_POLICY) spins 300,000 times before a waiting thread sleeps:
// milliseconds, longer than the gap between a step's parallel regions, so a waiting thread
// never sleeps. When another process holds a core, the spinning thread then takes the time
// slices that the thread it waits for needs, at every region of every step. A spin of about the
// gaps of a lone run keeps its quick hand-over (a sleeping thread takes a system call and a
// wake-up to resume) and puts a thread that waits longer to sleep.
void bound_thread_wait(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  if (setenv("GOMP_SPINCOUNT", bounded_spin_count, 0) != 0) return;
  execv("/proc/self/exe", argv);
  unsetenv("GOMP_SPINCOUNT");  // not restarted: say nothing that is not in effect
}

}  // namespace impulse::cli
