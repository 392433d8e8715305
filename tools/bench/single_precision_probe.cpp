// What a single-precision build would gain: the micro-benchmarks of microbench.cpp compiled with
// every `double` of the library's header-only passes read as `float` (the macro below) and every
// floating literal as single precision (-fsingle-precision-constant, CMakeLists.txt). Compare
// with build/impulse_microbench, e.g.
//   OMP_NUM_THREADS=1 build/impulse_float_probe --benchmark_repetitions=5
// A measuring experiment, not a supported build: it links none of the library's compiled code
// (whose functions take doubles) and checks no result. docs/performance.md has the figures.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

// Only the project's headers, all included below this line, see the substitution.
#define IMPULSE_SCALAR_ONLY
#define double float
#include "microbench.cpp"
#undef double

// The library's vector neighbour search is compiled code: here the lists come from the scalar
// sweeps of the header, in float.
namespace impulse::neighbours {
bool vector_lists(const CandidateRuns<2>&, std::vector<std::size_t>&, std::vector<std::uint32_t>&) { return false; }
bool vector_lists(const CandidateRuns<3>&, std::vector<std::size_t>&, std::vector<std::uint32_t>&) { return false; }
}  // namespace impulse::neighbours
