#pragma once
// The shape of a rigid body, its mass properties, its surface, and the boundary particles that
// represent it in the fluid. 2D: a box, a circle or a polygon (src/bodies/shape.cpp). 3D: a box, a
// sphere, a cylinder along z or a closed surface from an STL file (src/bodies/solid.cpp).
#include <array>
#include <vector>

#include "impulse/bodies/body_state.hpp"
#include "impulse/geometry/closed_surface.hpp"
#include "impulse/vector.hpp"

namespace impulse::bodies {

using Point = Vec<2>;

template <int Dim>
struct Shape;

template <>
struct Shape<2> {
  enum class Type { box, circle, polygon };
  Type type = Type::box;
  Point min = Point::Zero(), max = Point::Zero();  // box
  Point center = Point::Zero();                    // circle
  double radius = 0.0;
  std::vector<Point> vertices;  // polygon, counter-clockwise
};

template <>
struct Shape<3> {
  enum class Type { box, sphere, cylinder, mesh };
  Type type = Type::box;
  Vec<3> min = Vec<3>::Zero(), max = Vec<3>::Zero();  // box
  Vec<3> center = Vec<3>::Zero();                     // sphere, cylinder
  double radius = 0.0;                                // sphere, cylinder
  double length = 0.0;                                // cylinder, along z
  geometry::SharedSurface surface;                    // mesh: a closed surface (an STL file)
  Vec<3> lattice_origin = Vec<3>::Zero();             // mesh: a corner of its particles' lattice
};

using geometry::SurfaceMesh;

// m^Dim (2D: m^3 per metre of depth).
double volume(const Shape<2>& shape);
double volume(const Shape<3>& shape);
Point centroid(const Shape<2>& shape);
Vec<3> centroid(const Shape<3>& shape);
// The principal moments of inertia about the centroid per unit mass, m^2 (uniform density):
// I_zz / m in 2D, the moments about the x, y, z axes through the centroid in 3D (for a mesh, the
// diagonal of its inertia tensor: principal moments when its products of inertia vanish, which
// the loader requires of a coupled mesh that turns).
double inertia_per_mass(const Shape<2>& shape);
Vec<3> inertia_per_mass(const Shape<3>& shape);
bool contains(const Shape<2>& shape, const Point& x);
bool contains(const Shape<3>& shape, const Vec<3>& x);
// How far inside the shape x lies (distance to its surface), m; 0 or less outside.
double depth_inside(const Shape<2>& shape, const Point& x);
double depth_inside(const Shape<3>& shape, const Vec<3>& x);
// How far x lies from the shape's surface, inside or outside, m.
double distance_to_surface(const Shape<2>& shape, const Point& x);
double distance_to_surface(const Shape<3>& shape, const Vec<3>& x);
bool is_convex(const Shape<2>& shape);
bool is_convex(const Shape<3>& shape);

// The closed outline (counter-clockwise vertices; a circle as a polygon with about one
// vertex per dp, at least 32).
std::vector<Point> outline(const Shape<2>& shape, double dp);
// The surface as triangles, curved faces with about one vertex per dp (at least 24 around).
SurfaceMesh surface(const Shape<3>& shape, double dp);

// Dynamic boundary particles of the body: `layers` rows inside the surface, the first dp/2
// in, so the fluid's first row (dp/2 outside) is dp away. Boxes use a lattice whose spacing
// fits the sides (w / round(w/dp)); circles use rings at dp with about dp between particles;
// polygons use rows parallel to each edge, spaced to fit it, thinned where rows of
// neighbouring edges meet at a corner, with one more particle in each acute corner. Spheres
// use shells at dp with about dp between particles (Fibonacci points); cylinders rings at dp on
// slices dp apart, the end slices filled. Meshes use the cell centres of a lattice of spacing dp
// with a corner at `lattice_origin` (the loader sets the scene's, so that the body's particles
// line up with the fluid's) inside the surface and within `layers` dp of it.
std::vector<Point> body_points(const Shape<2>& shape, int layers, double dp);
std::vector<Vec<3>> body_points(const Shape<3>& shape, int layers, double dp);

}  // namespace impulse::bodies
