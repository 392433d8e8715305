#pragma once
// Plane geometry (2D): the predicates the loader validates polygons with, and boundary layers
// along a segment. The lattice of fluid and wall points is scene/lattice.hpp.
#include <vector>

#include "impulse/vector.hpp"

namespace impulse::scene {

using Point = Vec<2>;

bool point_in_polygon(const Point& x, const std::vector<Point>& polygon);
// True when two non-adjacent edges of the closed polygon cross or touch.
bool polygon_self_intersects(const std::vector<Point>& polygon);

// Rows k in [first_layer, end_layer) of boundary particles along the segment a-b, on its right
// (or left) side: row k lies (k + 1/2) dp from the line, with round(|ab| / dp) points spaced to fit.
void add_layered_segment(const Point& a, const Point& b, bool solid_on_right, int first_layer, int end_layer, double dp,
                         std::vector<Point>& out);

}  // namespace impulse::scene
