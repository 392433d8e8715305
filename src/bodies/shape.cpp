#include "impulse/bodies/shape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>

#include "impulse/scene/geometry.hpp"
#include "impulse/scene/lattice.hpp"

namespace impulse::bodies {

namespace {

double cross(const Point& a, const Point& b) { return a.x() * b.y() - a.y() * b.x(); }

std::vector<Point> box_vertices(const Shape<2>& s) {
  return {s.min, Point(s.max.x(), s.min.y()), s.max, Point(s.min.x(), s.max.y())};
}

// Area, first and second moments of a polygon about the origin (shoelace sums).
struct PolygonMoments {
  double area = 0.0;
  Point first = Point::Zero();  // integral of x over the polygon
  double polar = 0.0;           // integral of |x|^2
};

PolygonMoments moments(const std::vector<Point>& v) {
  PolygonMoments m;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point& a = v[i];
    const Point& b = v[(i + 1) % v.size()];
    const double c = cross(a, b);
    m.area += 0.5 * c;
    m.first += c * (a + b) / 6.0;
    m.polar += c * (a.squaredNorm() + a.dot(b) + b.squaredNorm()) / 12.0;
  }
  return m;
}

double distance_to_segment(const Point& x, const Point& a, const Point& b) {
  const Point ab = b - a;
  const double t = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (x - (a + t * ab)).norm();
}

double distance_to_outline(const Point& x, const std::vector<Point>& v) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) d = std::min(d, distance_to_segment(x, v[i], v[(i + 1) % v.size()]));
  return d;
}

}  // namespace

double volume(const Shape<2>& s) {
  switch (s.type) {
    case Shape<2>::Type::box:
      return (s.max - s.min).prod();
    case Shape<2>::Type::circle:
      return pi * s.radius * s.radius;
    case Shape<2>::Type::polygon:
      return moments(s.vertices).area;
  }
  return 0.0;
}

Point centroid(const Shape<2>& s) {
  switch (s.type) {
    case Shape<2>::Type::box:
      return 0.5 * (s.min + s.max);
    case Shape<2>::Type::circle:
      return s.center;
    case Shape<2>::Type::polygon: {
      const auto m = moments(s.vertices);
      return m.first / m.area;
    }
  }
  return Point::Zero();
}

double inertia_per_mass(const Shape<2>& s) {
  switch (s.type) {
    case Shape<2>::Type::box:
      return (s.max - s.min).squaredNorm() / 12.0;
    case Shape<2>::Type::circle:
      return 0.5 * s.radius * s.radius;
    case Shape<2>::Type::polygon: {
      const auto m = moments(s.vertices);
      const Point c = m.first / m.area;
      return m.polar / m.area - c.squaredNorm();  // parallel-axis theorem
    }
  }
  return 0.0;
}

bool contains(const Shape<2>& s, const Point& x) {
  switch (s.type) {
    case Shape<2>::Type::box:
      return (x.array() >= s.min.array()).all() && (x.array() <= s.max.array()).all();
    case Shape<2>::Type::circle:
      return (x - s.center).norm() <= s.radius;
    case Shape<2>::Type::polygon:
      return scene::point_in_polygon(x, s.vertices);
  }
  return false;
}

namespace {

// Distance from x to the closed polygon through v.
double distance_to_polygon(std::span<const Point> v, const Point& x) {
  double distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point a = v[i], edge = v[(i + 1) % v.size()] - a;
    const double along = std::clamp((x - a).dot(edge) / edge.squaredNorm(), 0.0, 1.0);
    distance = std::min(distance, (x - (a + along * edge)).norm());
  }
  return distance;
}

}  // namespace

double depth_inside(const Shape<2>& s, const Point& x) {
  if (!contains(s, x)) return 0.0;
  switch (s.type) {
    case Shape<2>::Type::box:
      return std::min({x.x() - s.min.x(), s.max.x() - x.x(), x.y() - s.min.y(), s.max.y() - x.y()});
    case Shape<2>::Type::circle:
      return s.radius - (x - s.center).norm();
    case Shape<2>::Type::polygon:
      return distance_to_polygon(s.vertices, x);
  }
  return 0.0;
}

double distance_to_surface(const Shape<2>& s, const Point& x) {
  switch (s.type) {
    case Shape<2>::Type::box: {
      const Point corners[] = {s.min, Point(s.max.x(), s.min.y()), s.max, Point(s.min.x(), s.max.y())};
      return distance_to_polygon(corners, x);
    }
    case Shape<2>::Type::circle:
      return std::abs((x - s.center).norm() - s.radius);
    case Shape<2>::Type::polygon:
      return distance_to_polygon(s.vertices, x);
  }
  return 0.0;
}

bool is_convex(const Shape<2>& s) {
  if (s.type != Shape<2>::Type::polygon) return true;
  const auto& v = s.vertices;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (cross(v[(i + 1) % v.size()] - v[i], v[(i + 2) % v.size()] - v[(i + 1) % v.size()]) < 0.0) return false;
  return true;
}

std::vector<Point> outline(const Shape<2>& s, double dp) {
  switch (s.type) {
    case Shape<2>::Type::box:
      return box_vertices(s);
    case Shape<2>::Type::circle: {
      const int n = std::max(32, static_cast<int>(std::round(2.0 * pi * s.radius / dp)));
      std::vector<Point> v;
      for (int i = 0; i < n; ++i) {
        const double angle = 2.0 * pi * i / n;
        v.push_back(s.center + s.radius * Point(std::cos(angle), std::sin(angle)));
      }
      return v;
    }
    case Shape<2>::Type::polygon:
      return s.vertices;
  }
  return {};
}

std::vector<Point> body_points(const Shape<2>& s, int layers, double dp) {
  std::vector<Point> points;
  if (s.type == Shape<2>::Type::box) {
    const Point size = s.max - s.min;
    const int nx = std::max(1, static_cast<int>(std::round(size.x() / dp)));
    const int ny = std::max(1, static_cast<int>(std::round(size.y() / dp)));
    const Point spacing(size.x() / nx, size.y() / ny);
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const int depth = std::min({i, j, nx - 1 - i, ny - 1 - j});  // row, counted from the surface
        if (depth < layers) points.push_back(s.min + Point((i + 0.5) * spacing.x(), (j + 0.5) * spacing.y()));
      }
    return points;
  }
  if (s.type == Shape<2>::Type::circle) {
    for (int k = 0; k < layers; ++k) {
      const double r = s.radius - (k + 0.5) * dp;
      if (r < 0.25 * dp) {
        if (r > -0.5 * dp) points.push_back(s.center);  // the last ring has shrunk to the centre
        break;
      }
      const int n = std::max(3, static_cast<int>(std::round(2.0 * pi * r / dp)));
      const double offset = (k % 2) * pi / n;  // stagger alternate rings
      for (int i = 0; i < n; ++i) {
        const double angle = offset + 2.0 * pi * i / n;
        points.push_back(s.center + r * Point(std::cos(angle), std::sin(angle)));
      }
    }
    return points;
  }
  // Polygon: rows parallel to each (counter-clockwise) edge, inward on its left. A row point
  // is kept when no other edge is nearer than its own row depth allows (corners), and when no
  // kept point lies within dp/2.
  const auto& v = s.vertices;
  // An acute corner first: one particle on its bisector, dp/2 from both edges, so the tip
  // (where edge rows are thinned away) is not left open.
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point to_previous = (v[(i + v.size() - 1) % v.size()] - v[i]).normalized();
    const Point to_next = (v[(i + 1) % v.size()] - v[i]).normalized();
    const double angle = std::acos(std::clamp(to_previous.dot(to_next), -1.0, 1.0));
    if (angle < 0.5 * pi)
      points.push_back(v[i] + (0.5 * dp / std::sin(0.5 * angle)) * (to_previous + to_next).normalized());
  }
  for (int k = 0; k < layers; ++k)
    for (std::size_t e = 0; e < v.size(); ++e) {
      std::vector<Point> row;
      scene::add_layered_segment(v[e], v[(e + 1) % v.size()], false, k, k + 1, dp, row);  // left: inside
      for (const Point& x : row)
        if (scene::point_in_polygon(x, v) && distance_to_outline(x, v) >= (k + 0.5) * dp - 0.25 * dp)
          points.push_back(x);
    }
  return scene::keep_apart(points, 0.5 * dp);
}

}  // namespace impulse::bodies
