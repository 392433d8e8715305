#include "impulse/diagnostics/fluid_sampler.hpp"

#include <algorithm>

#include "impulse/grid_index.hpp"

namespace impulse::diagnostics {

template <int Dim>
FluidSampler<Dim>::FluidSampler(const ParticleSet<Dim>& p, const AnyKernel<Dim>& kernel) : kernel_(kernel) {
  support_ = std::visit([](const auto& k) { return k.support_radius(); }, kernel_);
  std::vector<std::uint32_t> fluid;
  Vec<Dim> upper = Vec<Dim>::Constant(-std::numeric_limits<double>::infinity());
  lower_ = Vec<Dim>::Constant(std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    fluid.push_back(static_cast<std::uint32_t>(i));
    lower_ = lower_.cwiseMin(p.position[i]);
    upper = upper.cwiseMax(p.position[i]);
  }
  if (fluid.empty()) return;
  std::size_t total = 1;
  for (int d = 0; d < Dim; ++d) {
    cells_[d] = static_cast<int>(std::floor((upper[d] - lower_[d]) / support_)) + 1;
    total *= static_cast<std::size_t>(cells_[d]);
  }
  // Counting sort by cell; within a cell the ParticleSet order is kept.
  cell_start_.assign(total + 1, 0);
  std::vector<std::size_t> cell_of(fluid.size());
  for (std::size_t n = 0; n < fluid.size(); ++n) {
    const Vec<Dim>& x = p.position[fluid[n]];
    Cell c;
    for (int d = 0; d < Dim; ++d) c[d] = index_along(d, x[d]);
    cell_of[n] = cell(c);
    ++cell_start_[cell_of[n] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  std::vector<std::uint32_t> next(cell_start_.begin(), cell_start_.end() - 1);
  position_.resize(fluid.size());
  volume_.resize(fluid.size());
  source_.resize(fluid.size());
  for (std::size_t n = 0; n < fluid.size(); ++n) {
    const std::uint32_t k = next[cell_of[n]]++;
    const std::uint32_t i = fluid[n];
    position_[k] = p.position[i];
    volume_[k] = p.mass[i] / p.density[i];
    source_[k] = i;
  }
}

template <int Dim>
int FluidSampler<Dim>::index_along(int d, double x) const {
  return std::clamp(static_cast<int>(std::floor((x - lower_[d]) / support_)), 0, cells_[d] - 1);
}

template <int Dim>
Vec<Dim> FluidSampler<Dim>::on_line(const Horizontal<Dim>& at, double y) {
  if constexpr (Dim == 2)
    return Vec<2>(at, y);
  else
    return Vec<3>(at.x(), y, at.y());
}

template <int Dim>
template <class Kernel, class Fn>
void FluidSampler<Dim>::for_each_near(const Kernel& kernel, const Vec<Dim>& x, Fn&& fn) const {
  // Points beyond the fluid's box by more than a support see no particle.
  for (int d = 0; d < Dim; ++d)
    if (x[d] < lower_[d] - support_ || x[d] > lower_[d] + cells_[d] * support_ + support_) return;
  Cell first, last;
  for (int d = 0; d < Dim; ++d) {
    const int centre = index_along(d, x[d]);
    first[d] = std::max(0, centre - 1);
    last[d] = std::min(cells_[d] - 1, centre + 1);
  }
  // x fastest, the last axis slowest: the same order of the sum for every query of a cell.
  Cell c = first;
  do {
    const std::size_t n = cell(c);
    for (std::uint32_t k = cell_start_[n]; k < cell_start_[n + 1]; ++k) {
      const double distance = (x - position_[k]).norm();
      if (distance < kernel.support_radius()) fn(k, distance);
    }
  } while (next_index(c, first, last));
}

template <int Dim>
template <class Fn>
void FluidSampler<Dim>::for_each_in_column(const Horizontal<Dim>& at, double half_width, Fn&& fn) const {
  if (empty()) return;
  constexpr int up = 1;
  const Vec<Dim> centre = on_line(at, 0.0);
  Cell first{}, last{};
  for (int d = 0; d < Dim; ++d) {
    first[d] = d == up ? 0 : index_along(d, centre[d] - half_width);
    last[d] = d == up ? cells_[d] - 1 : index_along(d, centre[d] + half_width);
  }
  Cell c = first;
  do {
    const std::size_t n = cell(c);
    for (std::uint32_t k = cell_start_[n]; k < cell_start_[n + 1]; ++k) {
      bool inside = true;
      for (int d = 0; d < Dim; ++d) inside = inside && (d == up || std::abs(position_[k][d] - centre[d]) <= half_width);
      if (inside) fn(k);
    }
  } while (next_index(c, first, last));
}

template <int Dim>
double FluidSampler<Dim>::fluid_fraction(const Vec<Dim>& x) const {
  if (empty()) return 0.0;
  return std::visit(
      [&](const auto& kernel) {
        double phi = 0.0;
        for_each_near(kernel, x, [&](std::uint32_t k, double r) { phi += volume_[k] * kernel.value(r); });
        return phi;
      },
      kernel_);
}

template <int Dim>
double FluidSampler<Dim>::interpolate(const Vec<Dim>& x, std::span<const double> field, double min_fraction) const {
  if (empty()) return 0.0;
  return std::visit(
      [&](const auto& kernel) {
        double phi = 0.0, sum = 0.0;
        for_each_near(kernel, x, [&](std::uint32_t k, double r) {
          const double weight = volume_[k] * kernel.value(r);
          phi += weight;
          sum += weight * field[source_[k]];
        });
        return phi >= min_fraction ? sum / phi : 0.0;
      },
      kernel_);
}

template <int Dim>
double FluidSampler<Dim>::surface_by_fluid_fraction(const Horizontal<Dim>& at) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  // The highest particle within one support of the line bounds the search from above.
  double top = -std::numeric_limits<double>::infinity(), bottom = std::numeric_limits<double>::infinity();
  for_each_in_column(at, support_, [&](std::uint32_t k) {
    top = std::max(top, position_[k].y());
    bottom = std::min(bottom, position_[k].y());
  });
  if (!(top >= bottom)) return nan;
  // March down from where phi = 0 in steps of h/4 (phi varies on the scale h), then bisect.
  const double step = support_ / 8.0;
  double above = top + support_;
  for (double y = above - step; y >= bottom - support_; above = y, y -= step) {
    if (fluid_fraction(on_line(at, y)) < 0.5) continue;
    double below = y;
    while (above - below > 1e-6 * support_) {
      const double middle = 0.5 * (above + below);
      (fluid_fraction(on_line(at, middle)) >= 0.5 ? below : above) = middle;
    }
    return 0.5 * (above + below);
  }
  return nan;
}

template <int Dim>
double FluidSampler<Dim>::surface_by_highest_particle(const Horizontal<Dim>& at, double width,
                                                      double particle_spacing) const {
  double top = -std::numeric_limits<double>::infinity();
  // A hair wider than width/2, so a gauge midway between two lattice columns sees both.
  for_each_in_column(at, 0.5 * width * (1.0 + 1e-9), [&](std::uint32_t k) { top = std::max(top, position_[k].y()); });
  return std::isfinite(top) ? top + 0.5 * particle_spacing : std::numeric_limits<double>::quiet_NaN();
}

template class FluidSampler<2>;
template class FluidSampler<3>;

}  // namespace impulse::diagnostics
