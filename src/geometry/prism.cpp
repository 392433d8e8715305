#include "impulse/geometry/prism.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

namespace impulse::geometry {

namespace {

double twice_signed_area(std::span<const Vec<2>> p) {
  double area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec<2>& a = p[i];
    const Vec<2>& b = p[(i + 1) % p.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  return area;
}

// > 0 when a, b, c turn counter-clockwise.
double turn(const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

bool inside_triangle(const Vec<2>& p, const Vec<2>& a, const Vec<2>& b, const Vec<2>& c) {
  return turn(a, b, p) >= 0.0 && turn(b, c, p) >= 0.0 && turn(c, a, p) >= 0.0;
}

// Triangles of a counter-clockwise simple polygon (indices into it), counter-clockwise.
std::vector<std::array<int, 3>> ear_clip(std::span<const Vec<2>> p) {
  std::vector<int> left(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) left[i] = static_cast<int>(i);
  std::vector<std::array<int, 3>> triangles;
  while (left.size() > 3) {
    bool clipped = false;
    for (std::size_t k = 0; k < left.size() && !clipped; ++k) {
      const int i = left[(k + left.size() - 1) % left.size()], j = left[k], l = left[(k + 1) % left.size()];
      const auto at = [&](int v) -> const Vec<2>& { return p[static_cast<std::size_t>(v)]; };
      if (!(turn(at(i), at(j), at(l)) > 0.0)) continue;  // a reflex or straight corner is no ear
      bool empty = true;
      for (const int m : left)
        if (m != i && m != j && m != l && inside_triangle(at(m), at(i), at(j), at(l))) empty = false;
      if (!empty) continue;
      triangles.push_back({i, j, l});
      left.erase(left.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) throw std::invalid_argument("the polygon intersects itself (no ear left to clip)");
  }
  triangles.push_back({left[0], left[1], left[2]});
  return triangles;
}

}  // namespace

SurfaceMesh prism_mesh(std::span<const Vec<2>> polygon, double z0, double z1) {
  if (polygon.size() < 3) throw std::invalid_argument("a prism needs a polygon of at least 3 vertices");
  if (!(z1 > z0)) throw std::invalid_argument("a prism needs z1 > z0");
  std::vector<Vec<2>> p(polygon.begin(), polygon.end());
  const double area = twice_signed_area(p);
  if (area == 0.0) throw std::invalid_argument("the polygon encloses no area");
  if (area < 0.0) std::reverse(p.begin(), p.end());  // counter-clockwise
  const int n = static_cast<int>(p.size());
  SurfaceMesh mesh;
  for (const double z : {z0, z1})
    for (const auto& v : p) mesh.vertices.emplace_back(v.x(), v.y(), z);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.push_back({i, j, n + j});
    mesh.triangles.push_back({i, n + j, n + i});
  }
  for (const auto& [a, b, c] : ear_clip(p)) {
    mesh.triangles.push_back({a, c, b});              // the bottom, facing -z
    mesh.triangles.push_back({n + a, n + b, n + c});  // the top, facing +z
  }
  return mesh;
}

}  // namespace impulse::geometry
