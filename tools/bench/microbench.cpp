// Google Benchmark micro-benchmarks of the two hot passes: the neighbour-list rebuild (sort by
// cell + lists) and the pair pass (continuity + momentum), on a jittered square lattice of
// water at rest with a hydrostatic-like pressure, 10k, 100k and 1M particles; and the paper's
// laminar pass with and without its correction in the elliptic drop's setting (drop_*).
//   build/impulse_microbench [--benchmark_filter=...]
//   IMPULSE_BENCH_SIMD=sse4|avx2|avx3 build/impulse_microbench ...   the vector passes on that
//   instruction set only (one the CPU has), to compare the sets on one machine.
// Measures only; asserts nothing.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <type_traits>
#include <utility>

#include "impulse/fluid/eos_tait.hpp"
#include "impulse/fluid/lo_shao_corrected.hpp"
#include "impulse/fluid/rates.hpp"
#ifndef IMPULSE_SCALAR_ONLY  // the single-precision probe times the scalar passes only
#include <hwy/targets.h>

#include "impulse/fluid/vector_instruction_sets.hpp"
#include "impulse/fluid/vector_rates.hpp"
#endif

using namespace impulse;

namespace {

// A square of side x side water particles at spacing dp, jittered by up to 0.1 dp, sorted by
// cell, with its neighbour list (skin 0.25 h). `state(depth, x, y, jitter)` gives a particle's
// velocity and density; `centred` puts the square's centre at the origin, else its corner.
template <class Kernel>
struct Lattice {
  ParticleSet<2> particles;
  NeighbourList<2> neighbours;
  Kernel kernel;

  template <class State>
  Lattice(std::int64_t count, double dp, const Kernel& kernel_, const fluid::TaitEquationOfState& eos, bool centred,
          State&& state)
      : kernel(kernel_) {
    const int side = static_cast<int>(std::sqrt(static_cast<double>(count)));
    const double corner = centred ? -0.5 * side * dp : 0.0;
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> jitter(-0.1 * dp, 0.1 * dp);
    auto next_jitter = [&] { return jitter(rng); };
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i) {
        const double x = corner + (i + 0.5) * dp + next_jitter();
        const double y = corner + (j + 0.5) * dp + next_jitter();
        const auto [velocity, density] = state((side - j) * dp, x, y, next_jitter);
        particles.add(Vec<2>(x, y), velocity, density, density * dp * dp, Kind::fluid);
      }
    fluid::apply_equation_of_state(eos, particles.density, particles.pressure, particles.sound_speed);
    neighbours = NeighbourList<2>(Vec<2>(corner, corner), Vec<2>(corner + side * dp, corner + side * dp),
                                  kernel.support_radius(), 0.25 * kernel.h);
    particles.permute(neighbours.cell_order(particles.position));
    neighbours.build(particles.position);
  }
};

// Water nearly at rest with a hydrostatic-like pressure: a kernel at h = 1.4142 dp (Wendland C2
// unless given), dp = 0.01 m.
template <class Kernel = kernels::WendlandC2<2>>
struct WaterBlock : Lattice<Kernel> {
  explicit WaterBlock(std::int64_t count)
      : Lattice<Kernel>(count, 0.01, Kernel{1.4142 * 0.01}, eos, false,
                        [](double depth, double, double, auto&& jitter) {
                          const double vx = jitter(), vy = jitter();
                          return std::pair{Vec<2>(vx, vy), eos.density_at(1000.0 * 9.81 * depth * 0.01)};
                        }) {}
  static constexpr fluid::TaitEquationOfState eos{1000.0, 20.0, 7.0};
};
using Block = WaterBlock<>;

// The elliptic drop's setting (scenes/elliptic_drop_2d.json at dp = 0.0125 m): cubic spline at
// h = 1.3 dp, the drop's velocity (-100 x, 100 y) and pressure 5e6 (1 - x^2 - y^2), c0 = 1000 m/s;
// no walls and no density diffusion, the leanest pair pass.
struct DropBlock : Lattice<kernels::CubicSpline<2>> {
  explicit DropBlock(std::int64_t count)
      : Lattice(
            count, 0.0125, kernels::CubicSpline<2>{1.3 * 0.0125}, eos, true, [](double, double x, double y, auto&&) {
              return std::pair{Vec<2>(-100.0 * x, 100.0 * y), eos.density_at(5e6 * std::max(0.0, 1.0 - x * x - y * y))};
            }) {}
  static constexpr fluid::TaitEquationOfState eos{1000.0, 1000.0, 7.0};
};

// The rebuild (sort by cell, then the lists) or the lists alone (`sort` false: the particles stay
// in cell order), on the vector sweeps where the CPU has lanes or on the scalar reference.
template <bool vector_search, bool sort = true>
void neighbour_rebuild(benchmark::State& state) {
  Block block(state.range(0));
  block.neighbours.use_vector_search(vector_search);
  for (auto _ : state) {
    if (sort) {
      const auto order = block.neighbours.cell_order(block.particles.position);
      block.particles.permute(order);
    }
    block.neighbours.build(block.particles.position);
    benchmark::DoNotOptimize(block.neighbours.entries());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["neighbours_per_particle"] =
      static_cast<double>(block.neighbours.entries()) / static_cast<double>(block.particles.size());
}

// Times `pass(in, out)` on the block: the pair-pass variants differ only in the call.
template <class BlockType = Block, class Pass>
void time_pair_pass(benchmark::State& state, Pass&& pass) {
  BlockType block(state.range(0));
  auto& p = block.particles;
  std::vector<double> density_rate(p.size()), signal(p.size());
  std::vector<Vec<2>> acceleration(p.size());
  const fluid::RatesInput<2> in{p.position,    p.velocity, p.density, p.pressure,
                                p.sound_speed, p.mass,     p.kind,    p.velocity};
  const fluid::RatesOutput<2> out{density_rate, acceleration, signal};
  for (auto _ : state) {
    pass(block, in, out);
    benchmark::DoNotOptimize(acceleration.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void pair_pass(benchmark::State& state) {
  time_pair_pass(state, [](const Block& block, const auto& in, const auto& out) {
    fluid::continuity_and_momentum<2, fluid::NoCorrection>(
        block.kernel, fluid::ArtificialViscosity{0.02, block.kernel.h}, boundaries::OpenSpace<2>{}, block.neighbours,
        in, Vec<2>(0, -9.81), out);
  });
}

#ifndef IMPULSE_SCALAR_ONLY
// The same pass on SIMD lanes (fluid/vector_rates.hpp), the instruction set Highway picks, with
// the pair terms in double or in single precision.
using fluid::vector::Precision;
template <Precision precision>
void pair_pass_vector(benchmark::State& state) {
  time_pair_pass(state, [](const Block& block, const auto& in, const auto& out) {
    const AnyKernel<2> kernel = block.kernel;
    const fluid::AnyViscosity viscosity = fluid::ArtificialViscosity{0.02, block.kernel.h};
    fluid::vector::continuity_and_momentum(
        fluid::vector::PairPassArguments<2>{kernel, viscosity, fluid::NoCorrection{}, boundaries::OpenSpace<2>{},
                                            fluid::NoDensityDiffusion{}, block.neighbours, in, precision},
        Vec<2>(0, -9.81), out);
  });
  state.SetLabel(fluid::vector::instruction_set());
}

// Every kernel and viscosity model the vector pass covers, scalar, vector and vector in single
// precision (100k particles).
enum class Lanes { scalar, vector, vector_single };
template <Lanes lanes, class Kernel, class Model>
void pair_pass_model(benchmark::State& state) {
  time_pair_pass<WaterBlock<Kernel>>(state, [](const WaterBlock<Kernel>& block, const auto& in, const auto& out) {
    const double h = block.kernel.h;
    const Model model = [&] {
      if constexpr (std::is_same_v<Model, fluid::ArtificialViscosity>)
        return Model{0.02, h};
      else
        return Model{1e-6};
    }();
    if constexpr (lanes == Lanes::scalar) {
      fluid::continuity_and_momentum<2, fluid::NoCorrection>(block.kernel, model, boundaries::OpenSpace<2>{},
                                                             block.neighbours, in, Vec<2>(0, -9.81), out);
    } else {
      const AnyKernel<2> kernel = block.kernel;
      const fluid::AnyViscosity viscosity = model;
      const Precision precision =
          lanes == Lanes::vector_single ? Precision::single_precision : Precision::double_precision;
      fluid::vector::continuity_and_momentum(
          fluid::vector::PairPassArguments<2>{kernel, viscosity, fluid::NoCorrection{}, boundaries::OpenSpace<2>{},
                                              fluid::NoDensityDiffusion{}, block.neighbours, in, precision},
          Vec<2>(0, -9.81), out);
    }
  });
}

#endif

// The paper's viscous model with and without its correction: Lo & Shao laminar viscosity, and
// the same with L_a grad W in the viscous term (L_a summed in the same sweep).
void pair_pass_laminar(benchmark::State& state) {
  time_pair_pass(state, [](const Block& block, const auto& in, const auto& out) {
    fluid::continuity_and_momentum<2, fluid::NoCorrection>(block.kernel, fluid::LaminarViscosity{1e-6},
                                                           boundaries::OpenSpace<2>{}, block.neighbours, in,
                                                           Vec<2>(0, -9.81), out);
  });
}

// The corrected Lo & Shao model's fused pass, scalar or on lanes (where the build has them).
template <bool on_lanes, class Kernel>
std::int64_t fused_lo_shao(const Kernel& kernel, const NeighbourList<2>& neighbours, const fluid::RatesInput<2>& in,
                           const Vec<2>& gravity, std::span<Mat<2>> correction, const fluid::RatesOutput<2>& out) {
  const fluid::LaminarViscosity lo_shao{1e-6};
  const double min_reciprocal_condition = 0.05;
#ifndef IMPULSE_SCALAR_ONLY
  if constexpr (on_lanes) {
    const AnyKernel<2> any_kernel = kernel;
    const fluid::AnyViscosity viscosity = lo_shao;
    const fluid::AnyCorrection corrected = fluid::CorrectViscous{};
    const boundaries::AnySpace<2> space = boundaries::OpenSpace<2>{};
    const fluid::AnyDensityDiffusion diffusion = fluid::NoDensityDiffusion{};
    return fluid::vector::lo_shao_corrected_rates(
        fluid::vector::PairPassArguments<2>{any_kernel, viscosity, corrected, space, diffusion, neighbours, in},
        gravity, min_reciprocal_condition, correction, out);
  }
#endif
  return fluid::lo_shao_corrected_rates<2, fluid::CorrectViscous>(
      kernel, lo_shao, boundaries::OpenSpace<2>{}, neighbours, in, gravity, min_reciprocal_condition, correction, out);
}

template <bool on_lanes>
void pair_pass_laminar_corrected(benchmark::State& state) {
  std::vector<Mat<2>> correction(static_cast<std::size_t>(state.range(0)));
  time_pair_pass(state, [&](const Block& block, const auto& in, const auto& out) {
    correction.resize(in.position.size());
    benchmark::DoNotOptimize(
        fused_lo_shao<on_lanes>(block.kernel, block.neighbours, in, Vec<2>(0, -9.81), correction, out));
  });
}

// The same two passes in the drop's setting.
void drop_pair_pass_laminar(benchmark::State& state) {
  time_pair_pass<DropBlock>(state, [](const DropBlock& block, const auto& in, const auto& out) {
    fluid::continuity_and_momentum<2, fluid::NoCorrection>(block.kernel, fluid::LaminarViscosity{1e-6},
                                                           boundaries::OpenSpace<2>{}, block.neighbours, in,
                                                           Vec<2>(0, 0), out);
  });
}

template <bool on_lanes>
void drop_pair_pass_laminar_corrected(benchmark::State& state) {
  std::vector<Mat<2>> correction(static_cast<std::size_t>(state.range(0)));
  time_pair_pass<DropBlock>(state, [&](const DropBlock& block, const auto& in, const auto& out) {
    correction.resize(in.position.size());
    benchmark::DoNotOptimize(
        fused_lo_shao<on_lanes>(block.kernel, block.neighbours, in, Vec<2>(0, 0), correction, out));
  });
}

}  // namespace

// 10k, 100k and 1M particles, in milliseconds of wall time.
void three_sizes(benchmark::internal::Benchmark* b) {
  b->Arg(10'000)->Arg(100'000)->Arg(1'000'000)->Unit(benchmark::kMillisecond)->UseRealTime();
}
BENCHMARK(neighbour_rebuild<true>)->Apply(three_sizes);
BENCHMARK(neighbour_rebuild<false>)->Name("neighbour_rebuild_scalar")->Apply(three_sizes);
BENCHMARK(neighbour_rebuild<true, false>)->Name("neighbour_lists")->Apply(three_sizes);
BENCHMARK(neighbour_rebuild<false, false>)->Name("neighbour_lists_scalar")->Apply(three_sizes);
BENCHMARK(pair_pass)->Apply(three_sizes);
#ifndef IMPULSE_SCALAR_ONLY
BENCHMARK(pair_pass_vector<Precision::double_precision>)->Apply(three_sizes);
BENCHMARK(pair_pass_vector<Precision::single_precision>)->Apply(three_sizes);
#define IMPULSE_PAIR_PASS_MODEL(KERNEL, MODEL)                                       \
  BENCHMARK(pair_pass_model<Lanes::scalar, kernels::KERNEL<2>, fluid::MODEL>)        \
      ->Arg(100'000)                                                                 \
      ->Unit(benchmark::kMillisecond)                                                \
      ->UseRealTime();                                                               \
  BENCHMARK(pair_pass_model<Lanes::vector, kernels::KERNEL<2>, fluid::MODEL>)        \
      ->Arg(100'000)                                                                 \
      ->Unit(benchmark::kMillisecond)                                                \
      ->UseRealTime();                                                               \
  BENCHMARK(pair_pass_model<Lanes::vector_single, kernels::KERNEL<2>, fluid::MODEL>) \
      ->Arg(100'000)                                                                 \
      ->Unit(benchmark::kMillisecond)                                                \
      ->UseRealTime()
IMPULSE_PAIR_PASS_MODEL(WendlandC2, ArtificialViscosity);
IMPULSE_PAIR_PASS_MODEL(WendlandC2, LaminarViscosity);
IMPULSE_PAIR_PASS_MODEL(WendlandC2, CentralViscosity);
IMPULSE_PAIR_PASS_MODEL(CubicSpline, ArtificialViscosity);
IMPULSE_PAIR_PASS_MODEL(CubicSpline, LaminarViscosity);
IMPULSE_PAIR_PASS_MODEL(CubicSpline, CentralViscosity);
IMPULSE_PAIR_PASS_MODEL(Quadratic, ArtificialViscosity);
IMPULSE_PAIR_PASS_MODEL(Quadratic, LaminarViscosity);
IMPULSE_PAIR_PASS_MODEL(Quadratic, CentralViscosity);
#endif
BENCHMARK(pair_pass_laminar)->Arg(40'000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(pair_pass_laminar_corrected<false>)
    ->Name("pair_pass_laminar_corrected")
    ->Arg(40'000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(drop_pair_pass_laminar)->Arg(25'600)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(drop_pair_pass_laminar_corrected<false>)
    ->Name("drop_pair_pass_laminar_corrected")
    ->Arg(25'600)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
#ifndef IMPULSE_SCALAR_ONLY
BENCHMARK(pair_pass_laminar_corrected<true>)
    ->Name("pair_pass_laminar_corrected_vector")
    ->Arg(40'000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(drop_pair_pass_laminar_corrected<true>)
    ->Name("drop_pair_pass_laminar_corrected_vector")
    ->Arg(25'600)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
#endif

int main(int argc, char** argv) {
#ifndef IMPULSE_SCALAR_ONLY
  if (const char* name = std::getenv("IMPULSE_BENCH_SIMD")) {
    const std::string asked = name;
    const std::int64_t target = asked == "sse4"   ? HWY_SSE4
                                : asked == "avx2" ? HWY_AVX2
                                : asked == "avx3" ? HWY_AVX3
                                                  : 0;
    if (target == 0 || (hwy::SupportedTargets() & impulse::fluid::vector::compiled_instruction_sets() & target) == 0) {
      std::fprintf(stderr,
                   "impulse_microbench: IMPULSE_BENCH_SIMD=%s: expected sse4, avx2 or avx3, one this CPU has and "
                   "this build compiled\n",
                   name);
      return 2;
    }
    hwy::SetSupportedTargetsForTest(target);
  }
  std::printf("vector passes: %s\n", impulse::fluid::vector::instruction_set().c_str());
#endif
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
