#pragma once
// A 2D shape extruded along z, as a closed surface: walls, fluid regions and bodies in 3D given by
// a polygon in the x-y plane and a z range (scene key "prism").
#include <span>

#include "impulse/geometry/closed_surface.hpp"

namespace impulse::geometry {

// The surface of the prism over a simple polygon (either orientation, convex or not; x-y, m) from
// z0 to z1 > z0, facing out: a quad of two triangles per edge and caps by ear clipping.
// Throws std::invalid_argument for fewer than 3 vertices, no area or no ear to clip (a polygon
// that intersects itself).
SurfaceMesh prism_mesh(std::span<const Vec<2>> polygon, double z0, double z1);

}  // namespace impulse::geometry
