#pragma once
// Closed triangle surfaces in 3D: walls, fluid regions and bodies given as STL files. A surface
// is checked when it is made (not empty, closed, every edge shared by two triangles that run it
// in opposite directions, the normals outward), and answers the one question the lattice, the leak
// check and the bodies ask of it: the signed distance of a point (negative inside).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "impulse/vector.hpp"

namespace impulse::geometry {

// A surface of triangles, counter-clockwise seen from outside.
struct SurfaceMesh {
  std::vector<Vec<3>> vertices;
  std::vector<std::array<int, 3>> triangles;
};

// The volume the mesh encloses, m^3 (divergence theorem: the sum over triangles of
// v0 . (v1 x v2) / 6); negative when the triangles run clockwise seen from outside.
double enclosed_volume(const SurfaceMesh& mesh);
// The centroid of the enclosed solid (uniform density), m.
Vec<3> enclosed_centroid(const SurfaceMesh& mesh);
// The inertia tensor of the enclosed solid about its centroid per unit mass, m^2 (uniform
// density; each triangle's tetrahedron with the origin, by the closed-form second moments of a
// tetrahedron).
Mat<3> enclosed_inertia_per_mass(const SurfaceMesh& mesh);

// The mesh with every face moved `distance` (m) along its outward normal: each vertex goes to the
// point whose distances to the moved planes of its faces are least in the least-squares sense
// (exact where at most three distinct planes meet, as at a box's corners).
SurfaceMesh offset_mesh(const SurfaceMesh& mesh, double distance);

// What is wrong with the mesh as the surface of a solid, in words; empty if nothing.
std::string mesh_defects(const SurfaceMesh& mesh);

class ClosedSurface {
 public:
  // The mesh must have no defects (mesh_defects); throws std::invalid_argument otherwise.
  explicit ClosedSurface(SurfaceMesh mesh);
  ~ClosedSurface();
  ClosedSurface(const ClosedSurface&) = delete;
  ClosedSurface& operator=(const ClosedSurface&) = delete;

  // Distance to the nearest point of the surface, m: negative inside, positive outside (the
  // sign of the angle-weighted pseudonormal there). Not safe to call from several threads.
  double signed_distance(const Vec<3>& x) const;
  // Whether x lies more than `depth` (m) inside; the bounding box is tried first.
  bool inside_by(const Vec<3>& x, double depth) const {
    return (x.array() >= lower_.array()).all() && (x.array() <= upper_.array()).all() && signed_distance(x) < -depth;
  }
  bool contains(const Vec<3>& x) const { return inside_by(x, 0.0); }
  // The cell centres of the lattice of spacing dp with a corner at `origin` that lie inside and
  // at most `depth` (m) from the surface: the boundary layers of a wall or a body.
  std::vector<Vec<3>> lattice_points_within(const Vec<3>& origin, double dp, double depth) const;
  const SurfaceMesh& mesh() const { return mesh_; }
  const Vec<3>& lower() const { return lower_; }  // bounding box, m
  const Vec<3>& upper() const { return upper_; }

 private:
  struct Distance;
  SurfaceMesh mesh_;
  Vec<3> lower_, upper_;
  std::unique_ptr<Distance> distance_;
};

using SharedSurface = std::shared_ptr<const ClosedSurface>;

// Reads an STL file (ASCII or binary; the facets' stored normals are ignored, the vertex order
// counts, as the format specifies), scales it about the origin and translates it, and checks it.
// Throws std::runtime_error with a message naming the file when it cannot be read or is no
// closed, outward surface.
SharedSurface read_stl(const std::string& path, double scale, const Vec<3>& translate);

}  // namespace impulse::geometry
