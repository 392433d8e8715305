// A hinged body with fluid (scenes/hinged_flap_2d.json): a buoyant board hinged under water
// turns until the buoyancy of its submerged part balances its weight about the hinge. The
// reference is that hydrostatic equilibrium, the angle at which rho_w g A_s (x_s - x_p) equals
// rho_b g A (x_c - x_p) (A_s, x_s the area and centroid of the board's part below the water
// level, A, x_c the whole board's, x_p the hinge), found by clipping the board's rectangle at
// the measured water level. SPH fluid at rest holds a small torque, so the board comes to rest
// short of that angle from either side: released above it and below it, it must stop on its
// own side, the two rest angles bracketing the equilibrium. A torque about the wrong point, or
// a hinge that does not hold the board to its pivot, moves the bracket off it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "free_surface.hpp"
#include "impulse/bodies/body_state.hpp"
#include "impulse/scene/load_scene.hpp"
#include "impulse/simulation.hpp"

using namespace impulse;

namespace {

const Vec<2> pivot(0.45, 0.05);
constexpr double length = 0.3, thickness = 0.04, body_density = 500.0, water_density = 1000.0;

// The board's corners at angle theta (rad from the horizontal), counter-clockwise.
std::vector<Vec<2>> board(double theta) {
  const Vec<2> u(std::cos(theta), std::sin(theta)), n(-std::sin(theta), std::cos(theta));
  const double w = 0.5 * thickness;
  return {pivot - w * n, pivot + length * u - w * n, pivot + length * u + w * n, pivot + w * n};
}

// The polygon's part below y = level (Sutherland-Hodgman against one half-plane).
std::vector<Vec<2>> below(const std::vector<Vec<2>>& polygon, double level) {
  std::vector<Vec<2>> out;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vec<2>& a = polygon[k];
    const Vec<2>& b = polygon[(k + 1) % polygon.size()];
    if (a.y() < level) out.push_back(a);
    if ((a.y() < level) != (b.y() < level)) out.push_back(a + (level - a.y()) / (b.y() - a.y()) * (b - a));
  }
  return out;
}

// A polygon's area and first moment about x = 0 (area times the centroid's x): the shoelace sums.
struct Moments {
  double area = 0.0, first_x = 0.0;
};
Moments moments(const std::vector<Vec<2>>& polygon) {
  Moments m;
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    const Vec<2>& a = polygon[k];
    const Vec<2>& b = polygon[(k + 1) % polygon.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    m.area += 0.5 * cross;
    m.first_x += (a.x() + b.x()) * cross / 6.0;
  }
  return m;
}

// Counter-clockwise torque about the hinge per unit g: buoyancy less weight.
double net_torque(double theta, double level) {
  const Moments whole = moments(board(theta)), submerged = moments(below(board(theta), level));
  return water_density * (submerged.first_x - pivot.x() * submerged.area) -
         body_density * (whole.first_x - pivot.x() * whole.area);
}

// The hydrostatic equilibrium angle by bisection: below it buoyancy turns the board up.
double equilibrium(double level) {
  double low = 5.0 * pi / 180.0, high = 85.0 * pi / 180.0;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (low + high);
    (net_torque(mid, level) > 0.0 ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

struct Rest {
  double angle = 0.0, level = 0.0, pivot_drift = 0.0;
  std::size_t inside = 0;
  std::int64_t removed = 0;
};

// Released at `start` (rad), the board's mean angle and the water level over the last 2 s of 8 s.
Rest released_at(double start) {
  std::string polygon = "/bodies/0/polygon=[";
  const auto corners = board(start);
  for (std::size_t k = 0; k < corners.size(); ++k)
    polygon += (k ? ", [" : "[") + std::to_string(corners[k].x()) + ", " + std::to_string(corners[k].y()) + "]";
  polygon += "]";
  Simulation<2> sim(load_scene<2>(IMPULSE_SOURCE_DIR "/scenes/hinged_flap_2d.json", {"/time/end=8", polygon}));
  const auto& flap = sim.bodies()[0];
  const Vec<2> arm = flap.state.centre - pivot;  // body frame: the centre's offset from the hinge at t = 0
  Rest rest;
  int samples = 0;
  while (sim.time() < 8.0) {
    sim.step();
    const Vec<2> hinge = flap.state.centre - bodies::rotation(flap.state.orientation) * arm;
    rest.pivot_drift = std::max(rest.pivot_drift, (hinge - pivot).norm());
    if (sim.time() < 6.0) continue;
    rest.angle += start + flap.state.orientation;
    rest.level += 0.5 * (validation::water_level(sim, 0.05, 0.35) + validation::water_level(sim, 0.85, 1.15));
    ++samples;
  }
  rest.angle /= samples;
  rest.level /= samples;
  rest.inside = sim.fluid_inside_bodies();
  rest.removed = sim.removed_particles();
  return rest;
}

}  // namespace

TEST(HingedFlap, RestAnglesBracketTheHydrostaticEquilibrium) {
  const Rest from_above = released_at(60.0 * pi / 180.0), from_below = released_at(35.0 * pi / 180.0);
  const double level = 0.5 * (from_above.level + from_below.level);
  const double reference = equilibrium(level);
  const double degrees = 180.0 / pi;
  std::printf(
      "hinged flap, dp = 0.01 m: released at 60 deg it rests at %.2f deg, at 35 deg at %.2f deg; hydrostatic "
      "equilibrium %.2f deg at the water level %.4f m (a thin board's %.2f deg); the hinge held to %.1e m; "
      "%zu and %zu fluid particles inside\n",
      from_above.angle * degrees, from_below.angle * degrees, reference * degrees, level,
      std::asin((level - pivot.y()) / (length * std::sqrt(body_density / water_density))) * degrees,
      std::max(from_above.pivot_drift, from_below.pivot_drift), from_above.inside, from_below.inside);
  EXPECT_GT(from_above.angle, reference);
  EXPECT_LT(from_below.angle, reference);
  // Each moved towards the equilibrium, and neither past it.
  EXPECT_LT(from_above.angle, 60.0 / degrees);
  EXPECT_GT(from_below.angle, 35.0 / degrees);
  EXPECT_LT(std::max(from_above.pivot_drift, from_below.pivot_drift), 1e-3);
  EXPECT_EQ(from_above.inside + from_below.inside, 0u);
  EXPECT_EQ(from_above.removed + from_below.removed, 0);
}
