// The leak check: which points count as inside a wall.
#include "impulse/boundaries/wall_leaks.hpp"

#include <gtest/gtest.h>

using namespace impulse;

namespace {
constexpr std::array<bool, 2> open{};
}  // namespace

TEST(WallLeaks, TankFloorAndSidesBeyondTheFirstRow) {
  WallSpec<2> tank;
  tank.tank = Box<2>{Vec<2>(0.0, 0.0), Vec<2>(1.0, 0.5)};
  tank.layers = 3;
  const double dp = 0.01;
  EXPECT_FALSE(boundaries::inside_wall<2>(tank, open, dp, {0.5, 0.2}));  // in the water
  EXPECT_FALSE(
      boundaries::inside_wall<2>(tank, open, dp, {0.5, -0.003}));  // pressed against the floor, not past its first row
  EXPECT_TRUE(boundaries::inside_wall<2>(tank, open, dp, {0.5, -0.012}));   // past it
  EXPECT_TRUE(boundaries::inside_wall<2>(tank, open, dp, {1.015, 0.3}));    // in the right side
  EXPECT_TRUE(boundaries::inside_wall<2>(tank, open, dp, {-0.02, -0.02}));  // in the corner
  EXPECT_FALSE(boundaries::inside_wall<2>(tank, open, dp, {1.2, 0.3}));     // beyond the wall: escaped, not inside
  EXPECT_FALSE(boundaries::inside_wall<2>(tank, open, dp, {1.015, 0.6}));   // above the side (open top)
}

TEST(WallLeaks, PolylineSolidSide) {
  WallSpec<2> slope;
  slope.polyline = {Vec<2>(0.0, 1.0), Vec<2>(1.0, 0.0), Vec<2>(3.0, 0.0)};
  slope.solid_on_right = true;  // walking down the slope, the ground is on the right
  const double dp = 0.02;
  EXPECT_FALSE(boundaries::inside_wall<2>(slope, open, dp, {0.6, 0.6}));      // above the slope: water
  EXPECT_TRUE(boundaries::inside_wall<2>(slope, open, dp, {0.48, 0.48}));     // 0.028 m into the slope
  EXPECT_FALSE(boundaries::inside_wall<2>(slope, open, dp, {0.495, 0.495}));  // 0.007 m: before the first row
  EXPECT_TRUE(boundaries::inside_wall<2>(slope, open, dp, {2.0, -0.03}));     // under the flat part
  const std::vector<Vec<2>> x{{0.6, 0.6}, {2.0, -0.03}, {2.0, -0.03}};
  const std::vector<Kind> kind{Kind::fluid, Kind::fluid, Kind::wall};
  EXPECT_EQ(boundaries::fluid_inside_walls<2>(std::span(&slope, 1), open, dp, x, kind),
            1u);  // walls' own particles do not count
}

// A block (a solid box): anywhere inside it deeper than its first row.
TEST(WallLeaks, BlockInsideBeyondTheFirstRow) {
  WallSpec<3> block;
  block.block = Box<3>{Vec<3>(0.4, 0.0, 0.3), Vec<3>(0.6, 0.16, 0.7)};
  block.layers = 3;
  const double dp = 0.01;
  const std::array<bool, 3> closed{};
  EXPECT_TRUE(boundaries::inside_wall<3>(block, closed, dp, {0.5, 0.08, 0.5}));     // its core
  EXPECT_TRUE(boundaries::inside_wall<3>(block, closed, dp, {0.59, 0.08, 0.5}));    // past the first row
  EXPECT_FALSE(boundaries::inside_wall<3>(block, closed, dp, {0.597, 0.08, 0.5}));  // before it
  EXPECT_FALSE(boundaries::inside_wall<3>(block, closed, dp, {0.62, 0.08, 0.5}));   // in front of the face
  EXPECT_FALSE(boundaries::inside_wall<3>(block, closed, dp, {0.5, 0.2, 0.5}));     // above it
}

// In 3D a tank has four side walls; the x walls reach over the z walls' layers, and along a
// periodic z there are no z walls.
TEST(WallLeaks, TankIn3dAndAlongAPeriodicAxis) {
  WallSpec<3> tank;
  tank.tank = Box<3>{Vec<3>(0.0, 0.0, 0.0), Vec<3>(1.0, 0.5, 0.2)};
  tank.layers = 3;
  const double dp = 0.01;
  const std::array<bool, 3> closed{}, periodic_z{false, false, true};
  EXPECT_FALSE(boundaries::inside_wall<3>(tank, closed, dp, {0.5, 0.2, 0.1}));        // in the water
  EXPECT_TRUE(boundaries::inside_wall<3>(tank, closed, dp, {0.5, -0.012, 0.1}));      // in the floor
  EXPECT_TRUE(boundaries::inside_wall<3>(tank, closed, dp, {0.5, 0.3, 0.215}));       // in the far z wall
  EXPECT_FALSE(boundaries::inside_wall<3>(tank, closed, dp, {0.5, 0.3, 0.203}));      // before its first row
  EXPECT_TRUE(boundaries::inside_wall<3>(tank, closed, dp, {-0.02, 0.3, -0.02}));     // in the corner column
  EXPECT_FALSE(boundaries::inside_wall<3>(tank, closed, dp, {0.5, 0.3, 0.4}));        // beyond: escaped
  EXPECT_FALSE(boundaries::inside_wall<3>(tank, periodic_z, dp, {0.5, 0.3, 0.215}));  // no z walls
  EXPECT_TRUE(boundaries::inside_wall<3>(tank, periodic_z, dp, {0.5, -0.012, 0.7}));  // the floor spans z
  EXPECT_TRUE(boundaries::inside_wall<3>(tank, periodic_z, dp, {1.015, 0.3, 0.1}));   // in an x wall
}
