#pragma once
// A leak check: fluid particles that have gone through a wall. A fluid particle counts as inside
// a wall when it lies deeper in the wall than the wall's first row of boundary particles (dp/2
// behind the surface): within the layers of a tank's floor and sides or on the solid side of a
// polyline segment, anywhere inside a block; for a closed surface (STL), whose first row lies
// between 0 and dp inside, anywhere more than dp inside. 0 in a sound run.
#include <array>
#include <cmath>
#include <cstddef>
#include <span>

#include "impulse/particles.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse::boundaries {

// Inside a tank's floor or side walls (none along a periodic axis, where the tank spans the domain).
template <int Dim>
bool inside_tank(const Box<Dim>& t, const std::array<bool, Dim>& periodic, double thickness, double first_row,
                 const Vec<Dim>& x) {
  constexpr int up = 1;
  auto within = [&](int d) { return periodic[d] || (x[d] >= t.min[d] - thickness && x[d] <= t.max[d] + thickness); };
  auto in_band = [&](int d) {
    return (x[d] < t.min[d] - first_row && x[d] >= t.min[d] - thickness) ||
           (x[d] > t.max[d] + first_row && x[d] <= t.max[d] + thickness);
  };
  bool under = true;
  for (int d = 0; d < Dim; ++d) under = under && (d == up || within(d));
  if (under && x[up] < t.min[up] - first_row && x[up] >= t.min[up] - thickness) return true;
  if (!(x[up] >= t.min[up] - thickness && x[up] <= t.max[up])) return false;
  for (int a = 0; a < Dim; ++a) {
    if (a == up || periodic[a]) continue;
    bool beside = true;
    for (int b = 0; b < Dim; ++b) beside = beside && (b == up || b == a || within(b));
    if (beside && in_band(a)) return true;
  }
  return false;
}

// Inside a block deeper than its first row: more than dp/2 from every face.
template <int Dim>
bool inside_block(const Box<Dim>& b, double first_row, const Vec<Dim>& x) {
  return (x.array() > b.min.array() + first_row).all() && (x.array() < b.max.array() - first_row).all();
}

template <int Dim>
bool inside_wall(const WallSpec<Dim>& wall, const std::array<bool, Dim>& periodic, double dp, const Vec<Dim>& x) {
  const double thickness = wall.layers * dp, first_row = 0.5 * dp;
  if (wall.tank) return inside_tank<Dim>(*wall.tank, periodic, thickness, first_row, x);
  if (wall.block) return inside_block<Dim>(*wall.block, first_row, x);
  if constexpr (Dim == 3)
    if (wall.solid)  // its first row lies 0 to dp in, as the surface meets the lattice: past it everywhere
      return wall.solid->inside_by(x, dp);
  if constexpr (Dim == 2)
    for (std::size_t i = 0; i + 1 < wall.polyline.size(); ++i) {
      const Vec<2> a = wall.polyline[i], along = wall.polyline[i + 1] - a;
      const double length = along.norm();
      if (length == 0.0) continue;
      const Vec<2> t = along / length;
      const Vec<2> solid = wall.solid_on_right ? Vec<2>(t.y(), -t.x()) : Vec<2>(-t.y(), t.x());
      const double s = (x - a).dot(t), depth = (x - a).dot(solid);
      if (s >= 0.0 && s <= length && depth > first_row && depth <= thickness) return true;
    }
  return false;
}

template <int Dim>
std::size_t fluid_inside_walls(std::span<const WallSpec<Dim>> walls, const std::array<bool, Dim>& periodic, double dp,
                               std::span<const Vec<Dim>> position, std::span<const Kind> kind) {
  std::size_t inside = 0;
  for (std::size_t i = 0; i < position.size(); ++i) {
    if (kind[i] != Kind::fluid) continue;
    for (const auto& wall : walls)
      if (inside_wall<Dim>(wall, periodic, dp, position[i])) {
        ++inside;
        break;
      }
  }
  return inside;
}

}  // namespace impulse::boundaries
