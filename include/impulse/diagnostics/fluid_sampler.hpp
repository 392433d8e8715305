#pragma once
// SPH interpolation of the fluid at points that are not particles (gauges, profiles, grids).
//
//   fluid fraction   phi(x) = sum_j V_j W(|x - x_j|),  V_j = m_j / rho_j   (fluid particles only)
//   a field          f(x)   = sum_j V_j f_j W(|x - x_j|) / phi(x)          (Shepard-normalised)
//
// phi is 1 inside the fluid and falls through 1/2 across a free surface. The free surface on the
// vertical line at x (3D: at x, z) is taken as the highest y where phi = 1/2 (Lee et al. 2008 use the same
// kernel-sum criterion): an isolated droplet has phi = V W(0) < 1/2 (0.28 for Wendland C2 at
// h = 1.41 dp) and is not counted. Next to a wall or body, whose particles are not fluid, phi
// of the fluid is about halved, so near solids the highest fluid particle of a column is the
// better surface measure; both are provided.
//
// The sampler copies the fluid particles into cells of one kernel support once; each query is a
// serial sum over the 3x3 (3D: 3x3x3) cells around it, so the results do not depend on the thread count.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <type_traits>
#include <vector>

#include "impulse/kernels.hpp"
#include "impulse/particles.hpp"

namespace impulse::diagnostics {

// Below this fluid fraction a point is dry: probes write no pressure there, body sensors that of
// the air (0). A tenth of a full neighbourhood: a point the fluid only touches.
inline constexpr double wet_fraction = 0.1;

template <int Dim>
class FluidSampler {
 public:
  // `kernel`: the scene's, Settings::smoothing_kernel(), so the samples weigh particles as the step does.
  FluidSampler(const ParticleSet<Dim>& particles, const AnyKernel<Dim>& kernel);

  bool empty() const { return position_.empty(); }
  double fluid_fraction(const Vec<Dim>& x) const;
  // f(x) of a per-particle field (indexed like the ParticleSet); 0 where phi < min_fraction.
  double interpolate(const Vec<Dim>& x, std::span<const double> field, double min_fraction) const;
  // The highest y with phi = 1/2 on the vertical line at `at` (to 1e-6 h); NaN if the line meets no fluid.
  double surface_by_fluid_fraction(const Horizontal<Dim>& at) const;
  // The highest fluid particle within width/2 of the vertical line at `at` (in x, and in z in 3D),
  // plus half a particle spacing; NaN if none.
  double surface_by_highest_particle(const Horizontal<Dim>& at, double width, double particle_spacing) const;

 private:
  using Cell = std::array<int, Dim>;
  // fn(k, r) for the sorted fluid particles k within one support of x.
  template <class Kernel, class Fn>
  void for_each_near(const Kernel& kernel, const Vec<Dim>& x, Fn&& fn) const;
  // fn(k) for the sorted fluid particles k within half_width of the line at `at` (half_width <= one support).
  template <class Fn>
  void for_each_in_column(const Horizontal<Dim>& at, double half_width, Fn&& fn) const;
  int index_along(int d, double x) const;
  std::size_t cell(const Cell& c) const {
    std::size_t k = 0;
    for (int d = Dim - 1; d >= 0; --d) k = k * static_cast<std::size_t>(cells_[d]) + static_cast<std::size_t>(c[d]);
    return k;
  }
  // The point on the vertical line at `at`, at height y.
  static Vec<Dim> on_line(const Horizontal<Dim>& at, double y);

  AnyKernel<Dim> kernel_;
  double support_ = 0.0;
  Cell cells_{};                           // along each axis
  std::vector<std::uint32_t> cell_start_;  // particles of cell c: [cell_start_[c], cell_start_[c+1])
  std::vector<Vec<Dim>> position_;         // fluid particles, sorted by cell
  std::vector<double> volume_;
  std::vector<std::uint32_t> source_;  // index in the ParticleSet
  Vec<Dim> lower_ = Vec<Dim>::Zero();
};

extern template class FluidSampler<2>;
extern template class FluidSampler<3>;

}  // namespace impulse::diagnostics
