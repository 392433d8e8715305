#pragma once
// The per-particle sums before the pair pass on SIMD lanes, one neighbour pair per lane: the
// velocity gradient (velocity_gradient.hpp) and the Bonet-Lok matrices (bonet_lok.hpp), apart or
// in one sweep (src/fluid/vector_gradients.cpp; the same instruction sets and dispatch as the
// vector pair passes, fluid/vector_rates.hpp). The pairs inside the support are packed by the pair
// passes' first sweep; a neighbour's velocity and volume m_b / rho_b are one record, so one load.
// Sums are kept per lane and added at the end, so they agree with the scalar passes to round-off
// (tests/unit/vector_rates_test.cpp) and do not depend on the thread count. The inversion of M_a
// and its fallback are the scalar passes' own (invert_or_fall_back).
#include <cstdint>
#include <span>

#include "impulse/boundaries/periodic.hpp"
#include "impulse/kernels.hpp"
#include "impulse/neighbours/neighbour_list.hpp"
#include "impulse/particles.hpp"

namespace impulse::fluid::vector {

// What the sums read.
template <int Dim>
struct GradientArguments {
  const AnyKernel<Dim>& kernel;
  const boundaries::AnySpace<Dim>& space;
  const NeighbourList<Dim>& neighbours;
  std::span<const Vec<Dim>> position, velocity;
  std::span<const double> mass, density;
  std::span<const Kind> kind;
};

// velocity_gradient of velocity_gradient.hpp, uncorrected.
void velocity_gradient(const GradientArguments<2>& args, std::span<Mat<2>> gradient);
void velocity_gradient(const GradientArguments<3>& args, std::span<Mat<3>> gradient);
// corrected_velocity_gradient of velocity_gradient.hpp: L_a and the corrected gradient in one
// sweep; returns the number of fluid particles that fell back to the uncorrected gradient.
std::int64_t corrected_velocity_gradient(const GradientArguments<2>& args, double min_reciprocal_condition,
                                         std::span<Mat<2>> correction, std::span<Mat<2>> gradient);
std::int64_t corrected_velocity_gradient(const GradientArguments<3>& args, double min_reciprocal_condition,
                                         std::span<Mat<3>> correction, std::span<Mat<3>> gradient);
// bonet_lok_matrices of bonet_lok.hpp; returns the number of fallbacks likewise.
std::int64_t bonet_lok_matrices(const GradientArguments<2>& args, double min_reciprocal_condition,
                                std::span<Mat<2>> correction);
std::int64_t bonet_lok_matrices(const GradientArguments<3>& args, double min_reciprocal_condition,
                                std::span<Mat<3>> correction);

namespace detail {
// Which sums a sweep adds: the velocity gradient G_a, the Bonet-Lok matrix M_a, or both.
enum class GradientSums { gradient, matrices, both };
}  // namespace detail

}  // namespace impulse::fluid::vector
