#pragma once
// Scene geometry -> particle positions on a lattice of spacing dp, in 2D and 3D: the fluid
// regions' points and the walls' boundary layers.
#include <string>
#include <vector>

#include "impulse/scene/settings.hpp"

namespace impulse::scene {

// "(x, y)" or "(x, y, z)", for messages.
template <int Dim>
std::string coordinates(const Vec<Dim>& x) {
  std::string text = "(";
  for (int d = 0; d < Dim; ++d) text += (d ? ", " : "") + std::to_string(x[d]);
  return text + ")";
}

// Fluid lattice points: cell centres of the lattice anchored at the domain's lower corner
// (so regions line up with each other, with tank walls and with a period), inside any region,
// without duplicates, not closer than dp/2 to a wall or body particle, and not inside a body.
template <int Dim>
struct FluidPoints {
  std::vector<Vec<Dim>> position;
  std::vector<Vec<Dim>> velocity;
  std::vector<double> pressure;  // initial pressure, Pa; NaN where the region gives none (hydrostatic)
};
template <int Dim>
FluidPoints<Dim> fluid_points(const Settings<Dim>& settings, const std::vector<Vec<Dim>>& walls);
// Whether fluid_points would keep a point: it stops at the first, and evaluates no formula.
template <int Dim>
bool any_fluid_point(const Settings<Dim>& settings, const std::vector<Vec<Dim>>& walls);

// The candidates in order, less any closer than `distance` to one kept before it.
template <int Dim>
std::vector<Vec<Dim>> keep_apart(const std::vector<Vec<Dim>>& candidates, double distance);

// Boundary particles of every wall: layer k sits (k + 1/2) dp outside the wall's face, so the
// fluid's first row, dp/2 inside, is dp from the walls' first row. A tank's floor is its lowest y,
// its side walls face the other axes but the periodic ones; floor layers reach under the side
// walls' layers, so corners are filled. A block's layers lie inside its faces, on a lattice of
// its own that fits the box (round(size / dp) cells per axis).
template <int Dim>
std::vector<Vec<Dim>> wall_points(const Settings<Dim>& settings);

}  // namespace impulse::scene
