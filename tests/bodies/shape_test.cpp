// Body<2> shapes: mass properties against closed forms, and boundary particles that fill the
// requested layers at the requested spacing.
#include "impulse/bodies/shape.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace impulse;
using namespace impulse::bodies;

namespace {

Shape<2> wedge() {  // Heinrich's right triangle, legs 0.5 m
  Shape<2> s;
  s.type = Shape<2>::Type::polygon;
  s.vertices = {Vec<2>(0.0, 0.0), Vec<2>(0.5, 0.0), Vec<2>(0.0, 0.5)};
  return s;
}

double smallest_distance(const std::vector<Vec<2>>& points) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j) d = std::min(d, (points[i] - points[j]).norm());
  return d;
}

double distance_to_outline(const Vec<2>& x, const std::vector<Vec<2>>& v) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec<2> a = v[i], ab = v[(i + 1) % v.size()] - a;
    const double t = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    d = std::min(d, (x - a - t * ab).norm());
  }
  return d;
}

}  // namespace

TEST(Shape, TriangleMassProperties) {
  const Shape<2> s = wedge();
  EXPECT_NEAR(volume(s), 0.125, 1e-15);
  EXPECT_NEAR(centroid(s).x(), 0.5 / 3.0, 1e-15);
  EXPECT_NEAR(centroid(s).y(), 0.5 / 3.0, 1e-15);
  EXPECT_NEAR(inertia_per_mass(s), (0.25 + 0.25) / 18.0, 1e-15);  // (a^2 + b^2) / 18
  EXPECT_TRUE(is_convex(s));
}

TEST(Shape, BoxAndCircleMassProperties) {
  Shape<2> box;
  box.min = Vec<2>(1.0, 2.0);
  box.max = Vec<2>(1.3, 2.4);
  EXPECT_NEAR(volume(box), 0.12, 1e-15);
  EXPECT_NEAR(inertia_per_mass(box), (0.09 + 0.16) / 12.0, 1e-15);
  Shape<2> circle;
  circle.type = Shape<2>::Type::circle;
  circle.radius = 0.055;
  EXPECT_NEAR(inertia_per_mass(circle), 0.5 * 0.055 * 0.055, 1e-15);
}

TEST(Shape, BoxParticlesFillTheLayersOnAFittingLattice) {
  Shape<2> box;
  box.min = Vec<2>(0.0, 0.205);
  box.max = Vec<2>(0.3, 0.605);
  const double dp = 0.015;
  const auto points = body_points(box, 3, dp);
  // 20 x 27 lattice (0.4 / 0.015 rounds to 27) less its 14 x 21 interior.
  EXPECT_EQ(points.size(), 20u * 27u - 14u * 21u);
  for (const auto& x : points) {
    EXPECT_TRUE(contains(box, x));
    EXPECT_LT(distance_to_outline(x, outline(box, dp)), 3.0 * dp);
  }
  EXPECT_NEAR(smallest_distance(points), 0.4 / 27.0, 1e-12);
}

TEST(Shape, CircleParticlesSitOnRingsAtDp) {
  Shape<2> circle;
  circle.type = Shape<2>::Type::circle;
  circle.center = Vec<2>(0.5, 0.4);
  circle.radius = 0.055;
  const double dp = 0.005;
  const auto points = body_points(circle, 3, dp);
  for (const auto& x : points) {
    const double depth = circle.radius - (x - circle.center).norm();
    const double ring = depth / dp - 0.5;
    EXPECT_NEAR(ring, std::round(ring), 1e-12);  // on a ring (k + 1/2) dp inside
    EXPECT_LT(ring, 2.5);
  }
  EXPECT_GT(smallest_distance(points), 0.75 * dp);
  // The outer ring: about one particle per dp of circumference.
  const double outer = 2.0 * pi * (circle.radius - 0.5 * dp) / dp;
  std::size_t on_outer = 0;
  for (const auto& x : points) on_outer += std::abs((x - circle.center).norm() - (circle.radius - 0.5 * dp)) < 1e-12;
  EXPECT_EQ(on_outer, static_cast<std::size_t>(std::round(outer)));
}

TEST(Shape, PolygonParticlesCoverTheSurfaceWithoutCrowding) {
  const Shape<2> s = wedge();
  const double dp = 0.02;
  const auto points = body_points(s, 3, dp);
  EXPECT_GE(smallest_distance(points), 0.5 * dp);
  for (const auto& x : points) {
    EXPECT_TRUE(contains(s, x));
    EXPECT_LT(distance_to_outline(x, s.vertices), 3.0 * dp);
  }
  // Every point of the surface has a particle within one spacing: no holes for fluid to leak
  // through. Except the last bit of a 45-degree tip: the first particle that fits inside it,
  // dp/2 from both edges, is (dp/2)/sin(22.5 deg) = 1.31 dp from the vertex.
  const auto& v = s.vertices;
  const double tip = 0.5 * dp / std::sin(pi / 8.0);
  for (std::size_t e = 0; e < v.size(); ++e)
    for (double t = 0.0; t <= 1.0; t += 0.01) {
      const Vec<2> surface = v[e] + t * (v[(e + 1) % v.size()] - v[e]);
      if ((surface - v[1]).norm() < tip || (surface - v[2]).norm() < tip) continue;
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& x : points) nearest = std::min(nearest, (x - surface).norm());
      EXPECT_LT(nearest, 1.0 * dp) << "edge " << e << " at t = " << t;
    }
}

TEST(Shape, DepthInsideIsTheDistanceToTheSurface) {
  Shape<2> box;
  box.min = Vec<2>(1.0, 2.0);
  box.max = Vec<2>(1.3, 2.4);
  EXPECT_NEAR(depth_inside(box, Vec<2>(1.15, 2.2)), 0.15, 1e-15);  // centre: the nearer sides
  EXPECT_NEAR(depth_inside(box, Vec<2>(1.29, 2.2)), 0.01, 1e-15);
  EXPECT_EQ(depth_inside(box, Vec<2>(1.31, 2.2)), 0.0);  // outside
  Shape<2> circle;
  circle.type = Shape<2>::Type::circle;
  circle.center = Vec<2>(0.5, 0.5);
  circle.radius = 0.055;
  EXPECT_NEAR(depth_inside(circle, Vec<2>(0.5, 0.46)), 0.015, 1e-15);
  const Shape<2> triangle = wedge();
  // The incentre of the 0.5 m right triangle lies r = (a + b - c)/2 from every side.
  const double r = (0.5 + 0.5 - 0.5 * std::sqrt(2.0)) / 2.0;
  EXPECT_NEAR(depth_inside(triangle, Vec<2>(r, r)), r, 1e-12);
  EXPECT_NEAR(depth_inside(triangle, Vec<2>(0.1, 0.02)), 0.02, 1e-12);
  EXPECT_EQ(depth_inside(triangle, Vec<2>(0.4, 0.4)), 0.0);
}
