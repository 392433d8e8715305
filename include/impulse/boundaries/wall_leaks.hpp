#pragma once
// A leak check: fluid particles that have gone through a wall. A fluid particle counts as inside
// a wall when it lies deeper in the wall than the wall's first row of boundary particles (dp/2
// behind the surface) and within the wall's layers: a tank's floor and sides, or the solid side
// of a polyline segment. 0 in a sound run.
#include <cmath>
#include <cstddef>
#include <span>

#include "impulse/particles.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse::boundaries {

inline bool inside_wall(const WallSpec<2>& wall, double dp, const Vec<2>& x) {
  const double thickness = wall.layers * dp, first_row = 0.5 * dp;
  if (wall.tank) {
    const Box<2>& t = *wall.tank;
    const bool within_x = x.x() >= t.min.x() - thickness && x.x() <= t.max.x() + thickness;
    const bool below_floor = within_x && x.y() < t.min.y() - first_row && x.y() >= t.min.y() - thickness;
    const bool in_side = x.y() >= t.min.y() - thickness && x.y() <= t.max.y() &&
                         ((x.x() < t.min.x() - first_row && x.x() >= t.min.x() - thickness) ||
                          (x.x() > t.max.x() + first_row && x.x() <= t.max.x() + thickness));
    return below_floor || in_side;
  }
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

inline std::size_t fluid_inside_walls(std::span<const WallSpec<2>> walls, double dp, std::span<const Vec<2>> position,
                                      std::span<const Kind> kind) {
  std::size_t inside = 0;
  for (std::size_t i = 0; i < position.size(); ++i) {
    if (kind[i] != Kind::fluid) continue;
    for (const auto& wall : walls)
      if (inside_wall(wall, dp, position[i])) {
        ++inside;
        break;
      }
  }
  return inside;
}

}  // namespace impulse::boundaries
