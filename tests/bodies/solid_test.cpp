// 3D body shapes (src/bodies/solid.cpp): mass properties against closed forms and a brute-force
// lattice sum, surface meshes closed and facing out (their volume by the divergence theorem),
// boundary particles in their layers without crowding.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>

#include "impulse/bodies/shape.hpp"
#include "impulse/geometry/prism.hpp"

using namespace impulse;
using namespace impulse::bodies;

namespace {

Shape<3> box() {
  Shape<3> s;
  s.type = Shape<3>::Type::box;
  s.min = Vec<3>(0.1, 0.2, 0.3);
  s.max = Vec<3>(0.3, 0.5, 0.7);
  return s;
}

Shape<3> round(Shape<3>::Type type) {
  Shape<3> s;
  s.type = type;
  s.center = Vec<3>(0.5, 0.4, 0.3);
  s.radius = 0.1;
  s.length = 0.25;
  return s;
}

// Volume and principal moments per mass by summing the cells of an n^3 lattice over the
// bounding box whose centres lie inside.
std::pair<double, Vec<3>> lattice_sums(const Shape<3>& s, const Vec<3>& lo, const Vec<3>& hi, int n) {
  const Vec<3> h = (hi - lo) / n, c = centroid(s);
  double volume = 0.0;
  Vec<3> second = Vec<3>::Zero();  // integrals of x^2, y^2, z^2 about the centroid
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec<3> x = lo + Vec<3>(i + 0.5, j + 0.5, k + 0.5).cwiseProduct(h);
        if (!contains(s, x)) continue;
        volume += 1.0;
        second += (x - c).cwiseAbs2();
      }
  second /= volume;
  volume *= h.prod();
  return {volume, Vec<3>(second.y() + second.z(), second.x() + second.z(), second.x() + second.y())};
}

double smallest_distance(const std::vector<Vec<3>>& points) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j) d = std::min(d, (points[i] - points[j]).norm());
  return d;
}

}  // namespace

TEST(Solid, MassPropertiesMatchClosedFormsAndALatticeSum) {
  const Shape<3> b = box(), sphere = round(Shape<3>::Type::sphere), cylinder = round(Shape<3>::Type::cylinder);
  EXPECT_NEAR(volume(b), 0.2 * 0.3 * 0.4, 1e-15);
  EXPECT_NEAR(volume(sphere), 4.0 / 3.0 * pi * 1e-3, 1e-15);
  EXPECT_NEAR(volume(cylinder), pi * 0.01 * 0.25, 1e-15);
  EXPECT_TRUE(inertia_per_mass(b).isApprox(Vec<3>(0.09 + 0.16, 0.04 + 0.16, 0.04 + 0.09) / 12.0, 1e-14));
  EXPECT_TRUE(inertia_per_mass(sphere).isApprox(Vec<3>::Constant(0.4 * 0.01), 1e-14));
  // A lattice of 120^3 cells: the sums converge at second order in the cell size for smooth
  // shapes; 0.5 % is well above that error (about (1/120)^2 relative, plus the staircase surface).
  for (const Shape<3>* s : {&sphere, &cylinder}) {
    const Vec<3> half(s->radius, s->radius, s->type == Shape<3>::Type::sphere ? s->radius : 0.5 * s->length);
    const auto [v, moments] = lattice_sums(*s, s->center - half, s->center + half, 120);
    EXPECT_NEAR(v / volume(*s), 1.0, 5e-3);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(moments[d] / inertia_per_mass(*s)[d], 1.0, 5e-3) << d;
  }
}

TEST(Solid, SurfacesAreClosedAndFaceOutward) {
  const double dp = 0.01;
  for (const Shape<3>& s : {box(), round(Shape<3>::Type::sphere), round(Shape<3>::Type::cylinder)}) {
    const SurfaceMesh mesh = surface(s, dp);
    // Closed, every edge shared by two triangles once in each direction, facing out.
    EXPECT_EQ(geometry::mesh_defects(mesh), "");
    // An inscribed polyhedron: its volume a little below the shape's (the box's exactly), and
    // every triangle facing away from the centroid.
    const double v = geometry::enclosed_volume(mesh);
    EXPECT_LE(v, volume(s) * (1.0 + 1e-12));
    EXPECT_GT(v, volume(s) * 0.97);
    for (const auto& t : mesh.triangles) {
      const Vec<3>& a = mesh.vertices[t[0]];
      EXPECT_GT((mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).dot(a - centroid(s)), 0.0);
    }
    for (const auto& x : mesh.vertices) EXPECT_LT(distance_to_surface(s, x), 1e-12);
  }
}

TEST(Solid, BoundaryParticlesFillTheirLayersWithoutCrowding) {
  const double dp = 0.01;
  const int layers = 3;
  for (const Shape<3>& s : {box(), round(Shape<3>::Type::sphere), round(Shape<3>::Type::cylinder)}) {
    const auto points = body_points(s, layers, dp);
    for (const auto& x : points) {
      ASSERT_TRUE(contains(s, x));
      const double depth = depth_inside(s, x);
      EXPECT_GT(depth, 0.45 * dp);  // the first row dp/2 in (a box's lattice fits its sides, so a little off)
      EXPECT_LT(depth, layers * dp);
    }
    EXPECT_GT(smallest_distance(points), 0.7 * dp) << static_cast<int>(s.type);
    // Covered: no point of the surface further than dp from a boundary particle.
    for (const auto& y : surface(s, 0.5 * dp).vertices) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& x : points) nearest = std::min(nearest, (x - y).norm());
      EXPECT_LT(nearest, dp) << static_cast<int>(s.type);
    }
  }
  // The sphere's outer shell: about one particle per dp^2 of its area.
  const Shape<3> sphere = round(Shape<3>::Type::sphere);
  const double r = sphere.radius - 0.5 * dp;
  std::size_t outer = 0;
  for (const auto& x : body_points(sphere, layers, dp)) outer += std::abs((x - sphere.center).norm() - r) < 1e-12;
  EXPECT_EQ(outer, static_cast<std::size_t>(std::round(4.0 * pi * r * r / (dp * dp))));
}

// A body given as a closed mesh: the mesh of the box shape makes the same body as the box,
// point for point (the box's lattice fits it, and the mesh's lattice is anchored at its corner).
TEST(Solid, MeshOfABoxIsTheBox) {
  const Shape<3> b = box();
  Shape<3> mesh;
  mesh.type = Shape<3>::Type::mesh;
  mesh.surface = std::make_shared<const geometry::ClosedSurface>(surface(b, 0.01));
  EXPECT_NEAR(volume(mesh), volume(b), 1e-15);
  EXPECT_TRUE(centroid(mesh).isApprox(centroid(b), 1e-14));
  EXPECT_TRUE(inertia_per_mass(mesh).isApprox(inertia_per_mass(b), 1e-13));
  EXPECT_TRUE(is_convex(mesh));
  const double dp = 0.01;
  auto sorted = [](std::vector<Vec<3>> points) {
    std::sort(points.begin(), points.end(), [](const Vec<3>& p, const Vec<3>& q) {
      return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
    });
    return points;
  };
  const auto expected = sorted(body_points(b, 3, dp)), points = sorted(body_points(mesh, 3, dp));
  ASSERT_EQ(points.size(), expected.size());
  for (std::size_t i = 0; i < points.size(); ++i) ASSERT_LT((points[i] - expected[i]).norm(), 1e-12);
  for (double x = 0.05; x < 0.4; x += 0.031)
    for (double y = 0.15; y < 0.6; y += 0.029)
      for (double z = 0.25; z < 0.8; z += 0.037) {
        const Vec<3> p(x, y, z);
        EXPECT_EQ(contains(mesh, p), contains(b, p)) << p.transpose();
        EXPECT_NEAR(depth_inside(mesh, p), depth_inside(b, p), 1e-12) << p.transpose();
        EXPECT_NEAR(distance_to_surface(mesh, p), distance_to_surface(b, p), 1e-12) << p.transpose();
      }
  EXPECT_EQ(surface(mesh, dp).triangles.size(), 12u);
}

// An L-shaped prism is not convex; its mass properties are the sum of its two boxes'.
TEST(Solid, NonConvexMeshIsSaidSo) {
  Shape<3> l;
  l.type = Shape<3>::Type::mesh;
  const std::vector<Vec<2>> outline{{0, 0}, {0.3, 0}, {0.3, 0.1}, {0.1, 0.1}, {0.1, 0.3}, {0, 0.3}};
  const geometry::SurfaceMesh mesh = geometry::prism_mesh(outline, 0.0, 0.2);
  ASSERT_EQ(geometry::mesh_defects(mesh), "");
  l.surface = std::make_shared<const geometry::ClosedSurface>(mesh);
  EXPECT_FALSE(is_convex(l));
  EXPECT_NEAR(volume(l), (0.3 * 0.1 + 0.1 * 0.2) * 0.2, 1e-15);
  EXPECT_TRUE(
      centroid(l).isApprox(Vec<3>((0.03 * 0.15 + 0.02 * 0.05) / 0.05, (0.03 * 0.05 + 0.02 * 0.2) / 0.05, 0.1), 1e-13));
}
