#include "impulse/scene/geometry.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "impulse/errors.hpp"

namespace impulse::scene {

namespace {

double cross(const Point& a, const Point& b) { return a.x() * b.y() - a.y() * b.x(); }

bool segments_touch(const Point& p1, const Point& p2, const Point& q1, const Point& q2) {
  const double d1 = cross(q2 - q1, p1 - q1), d2 = cross(q2 - q1, p2 - q1);
  const double d3 = cross(p2 - p1, q1 - p1), d4 = cross(p2 - p1, q2 - p1);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on_segment = [](const Point& a, const Point& b, const Point& c, double d) {
    return d == 0.0 && std::min(a.x(), b.x()) <= c.x() && c.x() <= std::max(a.x(), b.x()) &&
           std::min(a.y(), b.y()) <= c.y() && c.y() <= std::max(a.y(), b.y());
  };
  return on_segment(q1, q2, p1, d1) || on_segment(q1, q2, p2, d2) || on_segment(p1, p2, q1, d3) ||
         on_segment(p1, p2, q2, d4);
}

}  // namespace

void add_layered_segment(const Point& a, const Point& b, bool solid_on_right, int first_layer, int end_layer, double dp,
                         std::vector<Point>& out) {
  const Point along = b - a;
  const double length = along.norm();
  if (length == 0.0) return;
  const Point t = along / length;
  const Point right(t.y(), -t.x());
  const Point outward = solid_on_right ? right : Point(-right);
  const int n = std::max(1, static_cast<int>(std::round(length / dp)));
  const double spacing = length / n;
  for (int k = first_layer; k < end_layer; ++k)
    for (int i = 0; i < n; ++i) out.push_back(a + (i + 0.5) * spacing * t + (k + 0.5) * dp * outward);
}

bool point_in_polygon(const Point& x, const std::vector<Point>& polygon) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Point& a = polygon[i];
    const Point& b = polygon[j];
    if ((a.y() > x.y()) != (b.y() > x.y()) && x.x() < (b.x() - a.x()) * (x.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

bool polygon_self_intersects(const std::vector<Point>& polygon) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (j == i + 1 || (i == 0 && j == n - 1)) continue;  // adjacent edges share a vertex
      if (segments_touch(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n])) return true;
    }
  return false;
}

}  // namespace impulse::scene
