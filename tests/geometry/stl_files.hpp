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

}  // namespace impulse::test_stl
