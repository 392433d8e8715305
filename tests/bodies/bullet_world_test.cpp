// Bullet alone, through the adapter: the exact solution of its integrator in free fall, and
// Coulomb friction on a dry slope.
#include "impulse/bodies/bullet_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "../geometry/stl_files.hpp"
#include "impulse/geometry/prism.hpp"

using namespace impulse;
using namespace impulse::bodies;

namespace {

// The section of the solid below y = 2 - x (a 45-degree slope), counter-clockwise.
const std::vector<Vec<2>> slope_section{{-1.0, -1.5}, {3.0, -1.5}, {3.0, -1.0}, {-1.0, 3.0}};

Shape<2> box(double width, double height) {
  Shape<2> s;
  s.type = Shape<2>::Type::box;
  s.min = Vec<2>(-0.5 * width, -0.5 * height);
  s.max = Vec<2>(0.5 * width, 0.5 * height);
  return s;
}

// The mean acceleration along `down` from step 100 to step 400 (after the start has settled).
template <int Dim>
double sliding_acceleration(BulletWorld<Dim>& world, int body, const Vec<Dim>& down, double dt) {
  double speed_early = 0.0;
  for (int n = 1; n <= 400; ++n) {
    world.step(dt);
    if (n == 100) speed_early = world.state(body).velocity.dot(down);
  }
  return (world.state(body).velocity.dot(down) - speed_early) / (300 * dt);
}

Coupled<2> properties(double mass, double friction) {
  Coupled<2> c;
  c.mass = mass;
  c.inertia = mass * 0.01;
  c.friction = friction;
  return c;
}

}  // namespace

// Semi-implicit Euler (v += g dt, then y += v dt) after N steps: y0 - g t^2 (1 + 1/N) / 2.
TEST(BulletWorld, FreeFallMatchesSemiImplicitEulerExactly) {
  const double g = 9.81, dt = 1e-3;
  const int N = 500;
  BulletWorld<2> world(Vec<2>(0.0, -g), 1e-3);
  const int body =
      world.add_body(box(0.1, 0.1), BodyState<2>{Vec<2>(0.0, 10.0), 0.0, Vec<2>::Zero(), 0.0}, properties(1.0, 0.5));
  for (int n = 0; n < N; ++n) world.step(dt);
  const double t = N * dt;
  const double fallen = 10.0 - world.state(body).centre.y();
  const double semi_implicit = 0.5 * g * t * t * (1.0 + 1.0 / N);
  std::printf("free fall: relative error %.3e against g t^2 (1 + 1/N) / 2\n", fallen / semi_implicit - 1.0);
  EXPECT_NEAR(fallen / semi_implicit, 1.0, 1e-9);
  EXPECT_NEAR(fallen / (0.5 * g * t * t), 1.0, dt / t);  // and the continuous solution within dt/t
  EXPECT_NEAR(world.state(body).velocity.y(), -g * t, 1e-9 * g * t);
  EXPECT_EQ(world.state(body).centre.x(), 0.0);
}

// A flat block on a dry 45-degree slope slides with a = g (sin theta - mu cos theta).
TEST(BulletWorld, BlockOnSlopeSlidesWithCoulombFriction) {
  const double g = 9.81, mu = 0.3, theta = pi / 4.0, dt = 1e-3;
  BulletWorld<2> world(Vec<2>(0.0, -g), 1e-3);
  const std::vector<Vec<2>> slope{Vec<2>(-1.0, 3.0), Vec<2>(3.0, -1.0)};  // solid below
  for (const auto& slab : polyline_slabs(slope, true, 0.2))
    world.add_static_box(slab.centre, slab.angle, slab.half_size);
  const double height = 0.05;
  const Vec<2> normal(std::sin(theta), std::cos(theta));
  const Vec<2> on_slope(0.5, 1.5);
  const int body =
      world.add_body(box(0.2, height), BodyState<2>{on_slope + 0.5 * height * normal, -theta, Vec<2>::Zero(), 0.0},
                     properties(2.0, mu));
  const Vec<2> down(std::cos(theta), -std::sin(theta));
  const double acceleration = sliding_acceleration(world, body, down, dt);
  const double expected = g * (std::sin(theta) - mu * std::cos(theta));
  std::printf("slope: a = %.6f m/s^2, g (sin - mu cos) = %.6f m/s^2\n", acceleration, expected);
  EXPECT_NEAR(acceleration / expected, 1.0, 0.01) << "measured " << acceleration << " m/s^2, expected " << expected;
  // It stays on the slope: no bounce off, no sinking in (within the collision margin).
  const Vec<2> from_slope = world.state(body).centre - on_slope;
  EXPECT_NEAR(from_slope.dot(normal), 0.5 * height, 2e-3);
  EXPECT_NEAR(world.state(body).orientation, -theta, 1e-3);
}

// A dense block dropped onto a tank floor comes to rest on it.
TEST(BulletWorld, BodyRestsOnTankFloor) {
  BulletWorld<2> world(Vec<2>(0.0, -9.81), 1e-3);
  for (const auto& slab : tank_slabs(Vec<2>(0.0, 0.0), Vec<2>(1.0, 1.0), 0.1))
    world.add_static_box(slab.centre, slab.angle, slab.half_size);
  Shape<2> circle;
  circle.type = Shape<2>::Type::circle;
  circle.radius = 0.05;
  const int body =
      world.add_body(circle, BodyState<2>{Vec<2>(0.5, 0.3), 0.0, Vec<2>::Zero(), 0.0}, properties(1.0, 0.5));
  for (int n = 0; n < 2000; ++n) world.step(1e-3);
  EXPECT_NEAR(world.state(body).centre.y(), 0.05, 1e-3);
  EXPECT_NEAR(world.state(body).velocity.norm(), 0.0, 1e-3);
}

// Two bodies collide through Bullet: the contact impulses are equal and opposite (momentum kept),
// and the bodies do not pass through each other (contact surfaces `contact_offset` out).
TEST(BulletWorld, BodiesCollideAndKeepMomentum) {
  const double offset = 0.0025;
  BulletWorld<2> world(Vec<2>::Zero(), 1e-3, offset);
  Shape<2> circle;
  circle.type = Shape<2>::Type::circle;
  circle.radius = 0.05;
  const int a =
      world.add_body(circle, BodyState<2>{Vec<2>(0.0, 0.0), 0.0, Vec<2>(1.0, 0.0), 0.0}, properties(2.0, 0.0));
  const int b =
      world.add_body(box(0.1, 0.1), BodyState<2>{Vec<2>(0.3, 0.01), 0.0, Vec<2>::Zero(), 0.0}, properties(1.0, 0.0));
  double closest = 1e9;
  for (int n = 0; n < 1000; ++n) {
    world.step(1e-3);
    closest = std::min(closest, world.state(b).centre.x() - world.state(a).centre.x());
  }
  const Vec<2> momentum = 2.0 * world.state(a).velocity + 1.0 * world.state(b).velocity;
  std::printf("collision: momentum (%.15f, %.3e), closest centre distance %.5f m\n", momentum.x(), momentum.y(),
              closest);
  EXPECT_NEAR(momentum.x(), 2.0, 1e-9);
  EXPECT_NEAR(momentum.y(), 0.0, 1e-9);
  // No restitution: a plastic collision, both leave at about the common speed 2/3 m/s (Bullet's
  // penetration recovery separates them a little, within 5 %).
  EXPECT_NEAR(world.state(a).velocity.x(), 2.0 / 3.0, 0.05 * 2.0 / 3.0);
  EXPECT_NEAR(world.state(b).velocity.x(), 2.0 / 3.0, 0.05 * 2.0 / 3.0);
  EXPECT_GT(closest, 0.05 + 0.05 + 2.0 * offset - 2e-3);  // surfaces (offset out) never overlapped by more than 2 mm
}

namespace {

Shape<3> sphere(double radius) {
  Shape<3> s;
  s.type = Shape<3>::Type::sphere;
  s.radius = radius;
  return s;
}

Coupled<3> properties_3d(double mass, const Vec<3>& inertia) {
  Coupled<3> c;
  c.mass = mass;
  c.inertia = inertia;
  return c;
}

}  // namespace

// 3D: free fall along -y by semi-implicit Euler exactly, as in 2D; x and z untouched.
TEST(BulletWorld3d, FreeFallMatchesSemiImplicitEulerExactly) {
  const double g = 9.81, dt = 1e-3;
  const int N = 500;
  BulletWorld<3> world(Vec<3>(0.0, -g, 0.0), 1e-3);
  BodyState<3> start;
  start.centre = Vec<3>(0.2, 10.0, -0.3);
  const int body = world.add_body(sphere(0.05), start, properties_3d(1.0, Vec<3>::Constant(1e-3)));
  for (int n = 0; n < N; ++n) world.step(dt);
  const double t = N * dt;
  EXPECT_NEAR((10.0 - world.state(body).centre.y()) / (0.5 * g * t * t * (1.0 + 1.0 / N)), 1.0, 1e-9);
  EXPECT_EQ(world.state(body).centre.x(), 0.2);
  EXPECT_EQ(world.state(body).centre.z(), -0.3);
}

// A constant torque about y on a body with principal moments (Ix, Iy, Iz): omega = tau t / Iy
// (semi-implicit Euler is exact for a constant rate), and the orientation the rotation by the
// angle Bullet integrated, sum_n omega_n dt = tau dt^2 N (N + 1) / (2 Iy), about y.
TEST(BulletWorld3d, TorqueAboutAPrincipalAxisSpinsItUp) {
  const double dt = 1e-3, tau = 0.02;
  const Vec<3> inertia(0.01, 0.004, 0.02);
  const int N = 400;
  BulletWorld<3> world(Vec<3>::Zero(), 1e-3);
  Shape<3> brick;
  brick.min = Vec<3>(-0.1, -0.05, -0.2);
  brick.max = -brick.min;
  const int body = world.add_body(brick, BodyState<3>{}, properties_3d(1.0, inertia));
  for (int n = 0; n < N; ++n) {
    world.apply_load(body, Vec<3>::Zero(), Vec<3>(0.0, tau, 0.0));
    world.step(dt);
  }
  const BodyState<3> s = world.state(body);
  EXPECT_NEAR(s.angular_velocity.y(), tau * N * dt / inertia.y(), 1e-9);
  EXPECT_NEAR(s.angular_velocity.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.angular_velocity.z(), 0.0, 1e-12);
  const Eigen::AngleAxisd turned(s.orientation);
  const double expected = tau * dt * dt * N * (N + 1) / (2.0 * inertia.y());
  EXPECT_NEAR(turned.angle(), expected, 1e-6 * expected);
  EXPECT_NEAR(std::abs(turned.axis().y()), 1.0, 1e-9);
}

// A dense sphere dropped into a 3D tank comes to rest on its floor, its contact surface (the
// offset) on the floor's.
TEST(BulletWorld3d, SphereRestsOnTankFloor) {
  const double offset = 0.005;
  BulletWorld<3> world(Vec<3>(0.0, -9.81, 0.0), 1e-3, offset);
  for (const auto& slab : tank_slabs<3>(Vec<3>::Zero(), Vec<3>(1.0, 1.0, 0.5), 0.1))
    world.add_static_box(slab.centre, slab.angle, slab.half_size);
  BodyState<3> start;
  start.centre = Vec<3>(0.5, 0.3, 0.25);
  const int body = world.add_body(sphere(0.05), start, properties_3d(1.0, Vec<3>::Constant(1e-3)));
  EXPECT_EQ(world.deepest_overlap(body), 0.0);
  for (int n = 0; n < 2000; ++n) world.step(1e-3);
  EXPECT_NEAR(world.state(body).centre.y(), 0.05 + 2.0 * offset, 1e-3);
  EXPECT_NEAR(world.state(body).centre.x(), 0.5, 1e-9);
  EXPECT_NEAR(world.state(body).velocity.norm(), 0.0, 1e-3);
}

// A slab periodic along z: the tank's Bullet walls have no z sides, so a box spanning the period
// starts clear of every wall, and held to the x-y plane it falls to the floor and rests there
// as a 2D body would, neither moving along z nor turning.
TEST(BulletWorld3d, BoxSpanningAPeriodicSlabRestsOnTheFloor) {
  const double offset = 0.005, period = 0.5;
  BulletWorld<3> world(Vec<3>(0.0, -9.81, 0.0), 1e-3, offset);
  const auto slabs = tank_slabs<3>(Vec<3>::Zero(), Vec<3>(1.0, 1.0, period), 0.1, {false, false, true});
  ASSERT_EQ(slabs.size(), 3u);  // the floor and the two x sides
  EXPECT_NEAR(slabs[0].half_size.z(), 1.5 * period, 1e-15);
  for (const auto& slab : slabs) world.add_static_box(slab.centre, slab.angle, slab.half_size);
  Shape<3> box;
  box.type = Shape<3>::Type::box;
  box.min = Vec<3>(0.4, 0.2, 0.0);
  box.max = Vec<3>(0.6, 0.3, period);
  BodyState<3> start;
  start.centre = Vec<3>(0.5, 0.25, 0.5 * period);
  auto properties = properties_3d(1.0, Vec<3>::Constant(1e-3));
  properties.constraint = Constraint::xy_plane;
  const int body = world.add_body(box, start, properties);
  EXPECT_EQ(world.deepest_overlap(body), 0.0);
  for (int n = 0; n < 1000; ++n) world.step(1e-3);
  const auto end = world.state(body);
  EXPECT_NEAR(end.centre.y(), 0.05 + 2.0 * offset, 1e-3);
  EXPECT_NEAR(end.centre.z(), 0.5 * period, 1e-12);
  EXPECT_NEAR(end.angular_velocity.norm(), 0.0, 1e-12);
  EXPECT_NEAR(end.velocity.norm(), 0.0, 1e-3);
}

// The 2D slope test in 3D with meshes: a block given as a mesh (its convex hull in Bullet) on a
// slope given as a static triangle mesh slides with a = g (sin theta - mu cos theta), its
// contact surface (the offset, on the hull and on the triangles) on the slope's. Between side
// walls that it spans (a landslide across a flume), held to the x-y plane without turning, it
// slides the same: the walls' contacts, along z, can push it nowhere, so they add no friction.
void mesh_block_slides_on_mesh_slope(bool between_side_walls) {
  const double g = 9.81, mu = 0.3, theta = pi / 4.0, dt = 1e-3, offset = 0.005, height = 0.05;
  BulletWorld<3> world(Vec<3>(0.0, -g, 0.0), 1e-3, offset);
  // The solid below y = 2 - x, 2 m deep along z.
  world.add_static_mesh(geometry::prism_mesh(slope_section, -1.0, 1.0));
  if (between_side_walls)  // faces at z = -0.1 and 0.1 m, the block's: their contact surfaces overlap by 2 offsets
    for (const double side : {-1.0, 1.0})
      world.add_static_box(Vec<3>(0.5, 1.5, side * 0.15), 0.0, Vec<3>(2.0, 2.0, 0.05));
  const Vec<3> normal(std::sin(theta), std::cos(theta), 0.0), down(std::cos(theta), -std::sin(theta), 0.0);
  const Vec<3> on_slope(0.5, 1.5, 0.0), centre = on_slope + (0.5 * height + 2.0 * offset) * normal;
  // A 0.2 x 0.05 x 0.2 m block turned to lie on the slope.
  geometry::SurfaceMesh block = test_stl::box_mesh(Vec<3>(-0.1, -0.5 * height, -0.1), Vec<3>(0.1, 0.5 * height, 0.1));
  const Mat<3> turn = Eigen::AngleAxisd(-theta, Vec<3>::UnitZ()).toRotationMatrix();
  for (auto& v : block.vertices) v = centre + turn * v;
  Shape<3> shape;
  shape.type = Shape<3>::Type::mesh;
  shape.surface = std::make_shared<const geometry::ClosedSurface>(block);
  ASSERT_TRUE(centroid(shape).isApprox(centre, 1e-12));
  BodyState<3> start;
  start.centre = centre;
  Coupled<3> c = properties_3d(2.0, Vec<3>::Constant(2.0 * 0.01));
  c.friction = mu;
  c.rotation = false;
  if (between_side_walls) c.constraint = Constraint::xy_plane;
  const int body = world.add_body(shape, start, c);
  EXPECT_LT(world.deepest_overlap(body), 1e-6);
  const double acceleration = sliding_acceleration(world, body, down, dt);
  const double expected = g * (std::sin(theta) - mu * std::cos(theta));
  std::printf("mesh on mesh slope%s: a = %.6f m/s^2, g (sin - mu cos) = %.6f m/s^2\n",
              between_side_walls ? " between side walls" : "", acceleration, expected);
  EXPECT_NEAR(acceleration / expected, 1.0, 0.01);
  EXPECT_NEAR((world.state(body).centre - on_slope).dot(normal), 0.5 * height + 2.0 * offset, 2e-3);
  EXPECT_NEAR(world.state(body).centre.z(), 0.0, 1e-9);
}

TEST(BulletWorld3d, MeshBlockOnMeshSlopeSlidesWithCoulombFriction) { mesh_block_slides_on_mesh_slope(false); }
TEST(BulletWorld3d, MeshBlockAcrossAFlumeSlidesAsWithoutSideWalls) { mesh_block_slides_on_mesh_slope(true); }

// A slider along a direction d: under gravity alone the body moves along d with a = g . d (the
// joint's constraint force takes the rest), by semi-implicit Euler, and does not turn.
template <int Dim>
void slides_along(const Vec<Dim>& direction) {
  const double g = 9.81, dt = 1e-3;
  const int N = 500;
  Vec<Dim> gravity = Vec<Dim>::Zero();
  gravity.y() = -g;
  BulletWorld<Dim> world(gravity, 1e-3);
  Coupled<Dim> c;
  c.mass = 2.0;
  c.inertia = zero_axial<Dim>();
  if constexpr (Dim == 2)
    c.inertia = 0.01;
  else
    c.inertia = Vec<3>(0.01, 0.02, 0.03);
  c.slide_direction = direction.normalized();
  Shape<Dim> brick;
  brick.min = Vec<Dim>::Constant(-0.05);
  brick.max = Vec<Dim>::Constant(0.05);
  BodyState<Dim> start;
  start.centre = Vec<Dim>::Constant(1.0);
  const int body = world.add_body(brick, start, c);
  for (int n = 0; n < N; ++n) world.step(dt);
  const double t = N * dt, along = gravity.dot(*c.slide_direction);
  const Vec<Dim> moved = world.state(body).centre - start.centre;
  const double expected = 0.5 * along * t * t * (1.0 + 1.0 / N);
  std::printf(
      "%dD slider: moved %.9f m along d (semi-implicit Euler %.9f m), %.2e m across, speed across %.2e\n", Dim,
      moved.dot(*c.slide_direction), expected, (moved - moved.dot(*c.slide_direction) * *c.slide_direction).norm(),
      (world.state(body).velocity - world.state(body).velocity.dot(*c.slide_direction) * *c.slide_direction).norm());
  EXPECT_NEAR(moved.dot(*c.slide_direction) / expected, 1.0, 1e-6);
  EXPECT_LT((moved - moved.dot(*c.slide_direction) * *c.slide_direction).norm(), 1e-6 * std::abs(expected));
  if constexpr (Dim == 2)
    EXPECT_NEAR(world.state(body).orientation, 0.0, 1e-9);
  else
    EXPECT_NEAR(Eigen::AngleAxisd(world.state(body).orientation).angle(), 0.0, 1e-9);
}

TEST(BulletWorld, SliderMovesAlongItsDirectionOnly) { slides_along<2>(Vec<2>(2.0, -1.0)); }
TEST(BulletWorld3d, SliderMovesAlongItsDirectionOnly) { slides_along<3>(Vec<3>(2.0, -1.0, 0.5)); }

// A hinged body under gravity alone is a compound pendulum: its period is
// 2 pi sqrt(I_p / (m g d)) (1 + theta0^2 / 16 + ...), I_p its moment of inertia about the hinge's
// axis, d the distance from the axis to its centre and theta0 = 0.05 rad the amplitude, and the
// centre stays d from the axis. The next term of the series is 2e-8; semi-implicit Euler
// changes the period by about (omega dt)^2 / 24 = 2e-6; the bound 1e-5 is five times that.
template <int Dim>
void swings_about_its_hinge(const Spin<Dim>& axis) {
  const double g = 9.81, dt = 1e-3, d = 0.15, theta0 = 0.05, m = 2.0;
  Vec<Dim> gravity = Vec<Dim>::Zero();
  gravity.y() = -g;
  BulletWorld<Dim> world(gravity, 1e-3);
  Coupled<Dim> c;
  c.mass = m;
  Vec<Dim> pivot = Vec<Dim>::Zero(), hanging = Vec<Dim>::Zero();
  pivot.y() = 1.0;
  hanging.y() = -d;
  double about_axis = 0.0;  // the centroidal moment about the axis
  BodyState<Dim> start;
  Shape<Dim> shape;
  shape.type = Shape<Dim>::Type::box;
  if constexpr (Dim == 2) {
    shape.min = Vec<2>(-0.05, -0.2);
    shape.max = Vec<2>(0.05, 0.2);
    c.inertia = m * (0.01 + 0.16) / 12.0;
    about_axis = c.inertia;
    start.centre = pivot + rotation(theta0) * hanging;
    start.orientation = theta0;
  } else {
    shape.min = Vec<3>(-0.05, -0.2, -0.08);
    shape.max = Vec<3>(0.05, 0.2, 0.08);
    c.inertia = m * Vec<3>(0.16 + 0.0256, 0.01 + 0.0256, 0.01 + 0.16) / 12.0;
    about_axis = axis.dot(c.inertia.asDiagonal() * axis);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(theta0, axis));
    start.centre = pivot + q.toRotationMatrix() * hanging;
    start.orientation = q;
  }
  c.hinge = typename Coupled<Dim>::Hinge{pivot, axis};
  const int body = world.add_body(shape, start, c);
  const double period = 2.0 * pi * std::sqrt((about_axis + m * d * d) / (m * g * d)) * (1.0 + theta0 * theta0 / 16.0);
  // Upward crossings of the centre through the lowest point: the sign of its offset across.
  auto across = [&](const BodyState<Dim>& s) {
    if constexpr (Dim == 2)
      return s.centre.x() - pivot.x();
    else
      return (s.centre - pivot).dot(axis.cross(Vec<3>::UnitY()));
  };
  std::vector<double> crossings;
  double before = across(world.state(body)), largest_gap = 0.0;
  for (int n = 1; n <= static_cast<int>(3.5 * period / dt); ++n) {
    world.step(dt);
    const BodyState<Dim> s = world.state(body);
    const double now = across(s);
    if (before < 0.0 && now >= 0.0) crossings.push_back((n - 1 + before / (before - now)) * dt);
    before = now;
    Vec<Dim> r = s.centre - pivot;
    if constexpr (Dim == 3) r -= r.dot(axis) * axis;
    largest_gap = std::max(largest_gap, std::abs(r.norm() - d));
  }
  ASSERT_GE(crossings.size(), 3u);
  const double measured = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  std::printf("%dD hinge: period %.6f s, compound pendulum %.6f s (%+.2e); centre off its circle by at most %.1e m\n",
              Dim, measured, period, measured / period - 1.0, largest_gap);
  EXPECT_NEAR(measured / period, 1.0, 1e-5);
  EXPECT_LT(largest_gap, 1e-6);
}

TEST(BulletWorld, HingedBodySwingsAsACompoundPendulum) { swings_about_its_hinge<2>(1.0); }
TEST(BulletWorld3d, HingedBodySwingsAsACompoundPendulum) {
  swings_about_its_hinge<3>(Vec<3>(1.0, 0.0, 1.0).normalized());
}
