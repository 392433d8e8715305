#pragma once
// How long the OpenMP threads of this program wait actively at the end of a parallel region.

namespace impulse::cli {

// The number of spins of libgomp's busy wait (GOMP_SPINCOUNT) the program runs with unless the
// user chose a wait policy (set once in CMakeLists.txt, which gives the tests the same);
// docs/performance.md ("A shared machine") gives the measurements.
inline constexpr const char* bounded_spin_count = IMPULSE_SPIN_COUNT;

// libgomp reads OMP_WAIT_POLICY and GOMP_SPINCOUNT once, when it is loaded, before main runs. If
// the user set neither, this sets GOMP_SPINCOUNT to bounded_spin_count and starts the program
// again with the same arguments (it returns only if that is not possible, and the run goes on
// with libgomp's default wait). If either is set, it returns at once.
void bound_thread_wait(char** argv);

}  // namespace impulse::cli
