#pragma once
// The space particles live in: open, or periodic along some axes (the paper names periodic
// boundaries as missing future work). Passes take it as a template parameter, so an open
// scene pays nothing: r_ab is a subtraction. In a periodic space r_ab is the minimum image,
// and positions that leave through one side re-enter through the other.
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <variant>

#include "impulse/particles.hpp"

namespace impulse::boundaries {

template <int Dim>
struct OpenSpace {
  static constexpr const char* name = "open space";
  Vec<Dim> displacement(const Vec<Dim>& a, const Vec<Dim>& b) const { return a - b; }
};

template <int Dim>
struct PeriodicSpace {
  static constexpr const char* name = "periodic space";
  Vec<Dim> lower = Vec<Dim>::Zero();   // domain corner
  Vec<Dim> length = Vec<Dim>::Ones();  // domain size
  std::array<bool, Dim> axis{};        // periodic along d?

  // Minimum image of a - b: valid while the kernel reach is below half a period.
  Vec<Dim> displacement(const Vec<Dim>& a, const Vec<Dim>& b) const {
    Vec<Dim> r = a - b;
    for (int d = 0; d < Dim; ++d)
      if (axis[d]) r[d] -= length[d] * std::round(r[d] / length[d]);
    return r;
  }

  void wrap(Vec<Dim>& x) const {
    for (int d = 0; d < Dim; ++d)
      if (axis[d]) x[d] = lower[d] + (x[d] - lower[d]) - length[d] * std::floor((x[d] - lower[d]) / length[d]);
  }
};

template <int Dim>
using AnySpace = std::variant<OpenSpace<Dim>, PeriodicSpace<Dim>>;

// Pass: brings the particles of one kind that crossed a periodic side back into the domain
// (the fluid after each drift, body particles after they follow their bodies).
template <int Dim>
void wrap_positions(const PeriodicSpace<Dim>& space, Kind which, std::span<const Kind> kind,
                    std::span<Vec<Dim>> position) {
  const auto n = static_cast<std::int64_t>(position.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    if (kind[i] == which) space.wrap(position[i]);
}

}  // namespace impulse::boundaries
