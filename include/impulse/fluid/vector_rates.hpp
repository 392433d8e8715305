#pragma once
// The pair passes of rates.hpp vectorised across neighbour pairs: one SIMD lane per pair, as many
// lanes as the CPU's widest instruction set offers (Highway's run-time dispatch picks AVX-512,
// AVX2 or SSE4 once, at the first call). The scalar passes of rates.hpp stay the reference: the
// vector passes compute the same terms (the unit test compares them to round-off) and cover the
// options `covers` names; the step runs the scalar pass otherwise.
//
// Per particle a the pass runs twice over its neighbour list: the first sweep loads the
// neighbours' positions, measures r_ab and keeps, packed, the pairs inside the support (a Verlet
// list with a skin of 0.8 h lists about twice as many); the second computes the pair terms on
// full vectors of kept pairs. What a pair reads of b is copied, before the pass, into records of
// four numbers per particle, so that a neighbour is one load (src/fluid/vector_lanes-inl.hpp).
// Sums over b are kept per lane and added at the end, so the bits depend on the lane count (the
// instruction set), not on the thread count.
#include <cstdint>
#include <span>
#include <string>

#include "impulse/boundaries/periodic.hpp"
#include "impulse/fluid/bonet_lok.hpp"
#include "impulse/fluid/density_diffusion.hpp"
#include "impulse/fluid/rates.hpp"
#include "impulse/fluid/viscosity.hpp"
#include "impulse/kernels.hpp"

namespace impulse::fluid::vector {

// The precision of a vector pass's pair terms. `single`: each neighbour's fields and r_ab
// (measured in double) are rounded to float, the terms and their sums per particle are float,
// on twice the lanes; the rates are stored back as double, and everything outside the pair
// passes stays double.
enum class Precision { double_precision, single_precision };

// What a pair pass reads and writes, with the scene's options as their variants.
template <int Dim>
struct PairPassArguments {
  const AnyKernel<Dim>& kernel;
  const AnyViscosity& viscosity;
  const AnyCorrection& correction;
  const boundaries::AnySpace<Dim>& space;
  const AnyDensityDiffusion& diffusion;
  const NeighbourList<Dim>& neighbours;
  const RatesInput<Dim>& in;
  Precision precision = Precision::double_precision;
};

// The instruction set the vector passes use on this CPU ("AVX2", ...) and its lanes of the
// precision; lanes() is 0 where none is available, and the scalar passes run.
std::string instruction_set();
int lanes(Precision precision = Precision::double_precision);

// Whether a vector pass exists for these options: every model and correction the scalar pass
// continuity_and_momentum is compiled for (all but the corrected Lo & Shao term, which has a
// fused pass), with any kernel, space and density diffusion, where the CPU has lanes; in single
// precision only the models whose pair term needs only the pair (artificial, Lo & Shao, central).
bool covers(const AnyViscosity& viscosity, const AnyCorrection& correction,
            Precision precision = Precision::double_precision);

// continuity_and_momentum of rates.hpp; call only where covers() is true.
void continuity_and_momentum(const PairPassArguments<2>& args, const Vec<2>& gravity, const RatesOutput<2>& out);
void continuity_and_momentum(const PairPassArguments<3>& args, const Vec<3>& gravity, const RatesOutput<3>& out);
// lo_shao_corrected_rates of lo_shao_corrected.hpp (the corrected Lo & Shao model's fused pass, L_a
// in the same sweep), in double precision whatever args.precision says; writes L_a to
// `correction` and returns the number of fallbacks. Call only where lanes() > 0, with
// args.viscosity the Lo & Shao model and args.correction one that corrects the viscous term.
std::int64_t lo_shao_corrected_rates(const PairPassArguments<2>& args, const Vec<2>& gravity,
                                     double min_reciprocal_condition, std::span<Mat<2>> correction,
                                     const RatesOutput<2>& out);
std::int64_t lo_shao_corrected_rates(const PairPassArguments<3>& args, const Vec<3>& gravity,
                                     double min_reciprocal_condition, std::span<Mat<3>> correction,
                                     const RatesOutput<3>& out);
// continuity of rates.hpp (args.viscosity and args.correction unused); call only where
// lanes(args.precision) > 0.
void continuity(const PairPassArguments<2>& args, std::span<double> density_rate);
void continuity(const PairPassArguments<3>& args, std::span<double> density_rate);

namespace detail {
// The models with a stress or eddy viscosity per particle (vector_rates_stress.cpp).
void stress_pair_pass(const PairPassArguments<2>& args, const Vec<2>& gravity, const RatesOutput<2>& out);
void stress_pair_pass(const PairPassArguments<3>& args, const Vec<3>& gravity, const RatesOutput<3>& out);
// Single precision (vector_rates_single.cpp).
int single_lanes();
void single_pair_pass(const PairPassArguments<2>& args, const Vec<2>& gravity, const RatesOutput<2>& out);
void single_pair_pass(const PairPassArguments<3>& args, const Vec<3>& gravity, const RatesOutput<3>& out);
void single_continuity(const PairPassArguments<2>& args, std::span<double> density_rate);
void single_continuity(const PairPassArguments<3>& args, std::span<double> density_rate);
}  // namespace detail

}  // namespace impulse::fluid::vector
