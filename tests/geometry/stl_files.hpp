#pragma once
// STL files for the tests: a mesh written as ASCII STL (the facet normals from the vertex order,
// as the format asks; the reader ignores them).
#include <fstream>
#include <string>
#include <vector>

#include "impulse/bodies/shape.hpp"

namespace impulse::test_stl {

inline void write_ascii_stl(const std::string& path, const geometry::SurfaceMesh& mesh) {
  std::ofstream out(path);
  out.precision(17);
  out << "solid test\n";
  for (const auto& t : mesh.triangles) {
    const Vec<3>& a = mesh.vertices[static_cast<std::size_t>(t[0])];
    const Vec<3>& b = mesh.vertices[static_cast<std::size_t>(t[1])];
    const Vec<3>& c = mesh.vertices[static_cast<std::size_t>(t[2])];
    const Vec<3> n = (b - a).cross(c - a).normalized();
    out << "facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n outer loop\n";
    for (const Vec<3>* v : {&a, &b, &c}) out << "  vertex " << v->x() << ' ' << v->y() << ' ' << v->z() << '\n';
    out << " endloop\nendfacet\n";
  }
  out << "endsolid test\n";
}

// The surface of the box [min, max], 12 triangles facing out.
inline geometry::SurfaceMesh box_mesh(const Vec<3>& min, const Vec<3>& max) {
  bodies::Shape<3> box;
  box.type = bodies::Shape<3>::Type::box;
  box.min = min;
  box.max = max;
  return bodies::surface(box, (max - min).maxCoeff());
}

// The prism over a convex polygon (counter-clockwise in x-y) from z0 to z1, facing out.
inline geometry::SurfaceMesh prism_mesh(const std::vector<Vec<2>>& polygon, double z0, double z1) {
  geometry::SurfaceMesh mesh;
  const int n = static_cast<int>(polygon.size());
  for (const double z : {z0, z1})
    for (const auto& p : polygon) mesh.vertices.emplace_back(p.x(), p.y(), z);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.push_back({i, j, n + j});
    mesh.triangles.push_back({i, n + j, n + i});
  }
  for (int k = 1; k + 1 < n; ++k) {
    mesh.triangles.push_back({0, k + 1, k});          // the bottom, facing -z
    mesh.triangles.push_back({n, n + k, n + k + 1});  // the top, facing +z
  }
  return mesh;
}

}  // namespace impulse::test_stl
