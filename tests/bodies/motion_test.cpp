// Prescribed motion laws evaluate as written; bad laws fail at load with a clear message.
#include <gtest/gtest.h>

#include <cmath>

#include "impulse/bodies/body.hpp"
#include "impulse/errors.hpp"
#include "impulse/scene/load_scene.hpp"

using namespace impulse;
using nlohmann::json;

namespace {

json scene_with_motion(const json& motion) {
  json scene = json::parse(R"J({
    "domain": { "min": [0, 0], "max": [2, 1] },
    "particle_spacing": 0.01,
    "fluid_properties": { "sound_speed": 15 },
    "time": { "end": 1 },
    "fluid": [ { "box": { "min": [0.3, 0], "max": [2, 0.21] } } ],
    "walls": [ { "tank": { "min": [0, 0], "max": [2, 1] } } ],
    "bodies": [ { "name": "box", "box": { "min": [0, 0.205], "max": [0.3, 0.605] } } ],
    "output": { "directory": "unused", "interval": 1 }
  })J");
  scene["bodies"][0]["motion"] = motion;
  return scene;
}

bodies::Body<2> body_with(const json& motion) {
  const auto settings = parse_scene(scene_with_motion(motion), "motion.json");
  return bodies::make_body(settings.bodies[0], settings.particle_spacing, 0);
}

std::string error_of(const json& motion) {
  try {
    parse_scene(scene_with_motion(motion), "motion.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Steps a prescribed body as the simulation does: from the state at the start of each step.
void advance(bodies::Body<2>& body, double& t, double dt, int steps) {
  for (int n = 0; n < steps; ++n) {
    body.start = body.state;
    body.state = bodies::prescribed_state(body, t, dt);
    t += dt;
    bodies::apply_stop_condition(body, t);
  }
}

// A 3D box, 0.2 x 0.1 x 0.1 m, in a 1 m tank, with this motion.
bodies::Body<3> paddle_3d_with(const json& motion) {
  json scene = json::parse(R"J({
    "dimension": 3,
    "domain": { "min": [0, 0, 0], "max": [1, 1, 1] },
    "particle_spacing": 0.02,
    "fluid_properties": { "sound_speed": 15 },
    "time": { "end": 1 },
    "fluid": [ { "box": { "min": [0, 0, 0], "max": [1, 0.2, 1] } } ],
    "walls": [ { "tank": { "min": [0, 0, 0], "max": [1, 1, 1] } } ],
    "bodies": [ { "name": "paddle", "box": { "min": [0.4, 0.4, 0.45], "max": [0.6, 0.5, 0.55] } } ],
    "output": { "directory": "unused", "interval": 1 }
  })J");
  scene["bodies"][0]["motion"] = motion;
  const auto settings = parse_scene<3>(scene, "motion_3d.json");
  return bodies::make_body(settings.bodies[0], settings.particle_spacing, 0);
}

}  // namespace

// Paper eq. (14), dY/dt = -1.03 sqrt(g D) (Y/D) sqrt(1 - Y/D), has the closed form
// Y = D sech^2(k t / (2D) + atanh(sqrt(1 - Y0/D))), k = 1.03 sqrt(g D).
TEST(MotionLaw, ScottRussellVelocityLawMatchesItsExactSolution) {
  auto body = body_with(json::parse(R"J({ "type": "velocity",
      "velocity": [0, "-1.03*sqrt(g*D)*(bottom/D)*sqrt(1-bottom/D)"], "constants": { "g": 9.81, "D": 0.21 } })J"));
  const double D = 0.21, k = 1.03 * std::sqrt(9.81 * D), Y0 = 0.205;
  double t = 0.0;
  advance(body, t, 1e-4, 5000);
  const double exact = D / std::pow(std::cosh(k * t / (2.0 * D) + std::atanh(std::sqrt(1.0 - Y0 / D))), 2);
  const double bottom = body.vertical_extent(body.state).first;
  EXPECT_NEAR(bottom / exact, 1.0, 1e-6) << "Y(" << t << ") = " << bottom << ", exact " << exact;
  EXPECT_NEAR(body.state.centre.x(), 0.15, 1e-15);
  const double speed = k * (exact / D) * std::sqrt(1.0 - exact / D);
  EXPECT_NEAR(-body.state.velocity.y() / speed, 1.0, 1e-5);
}

TEST(MotionLaw, StopConditionFreezesTheBody) {
  auto body =
      body_with(json::parse(R"J({ "type": "velocity", "velocity": [0, "-2*t"], "stop_when": "bottom < 0.1" })J"));
  double t = 0.0;
  advance(body, t, 1e-3, 1000);
  // y = y0 - t^2 (the midpoint rule is exact for a velocity linear in t) until bottom < 0.1.
  const double stop_time = std::ceil(std::sqrt(0.105) / 1e-3) * 1e-3;
  EXPECT_NEAR(body.vertical_extent(body.state).first, 0.205 - stop_time * stop_time, 1e-12);
  EXPECT_TRUE(body.stopped);
  EXPECT_EQ(body.state.velocity.norm(), 0.0);
}

TEST(MotionLaw, TableIsInterpolatedLinearlyAndEndsAtRest) {
  auto body = body_with(
      json::parse(R"J({ "type": "table", "t": [0, 0.1, 0.3], "dy": [0, -0.02, -0.1], "angle": [0, 0.1, 0.1] })J"));
  double t = 0.0;
  advance(body, t, 0.05, 1);
  EXPECT_NEAR(body.state.centre.y(), 0.405 - 0.01, 1e-15);
  EXPECT_NEAR(body.state.velocity.y(), -0.2, 1e-12);
  EXPECT_NEAR(body.state.orientation, 0.05, 1e-15);
  advance(body, t, 0.05, 3);  // t = 0.2
  EXPECT_NEAR(body.state.centre.y(), 0.405 - 0.06, 1e-15);
  EXPECT_NEAR(body.state.velocity.y(), -0.4, 1e-12);
  advance(body, t, 0.05, 4);  // past the end
  EXPECT_NEAR(body.state.centre.y(), 0.405 - 0.1, 1e-15);
  EXPECT_TRUE(body.stopped);
  EXPECT_EQ(body.state.velocity.norm(), 0.0);
}

TEST(MotionLaw, SinusoidalAndRotationLaws) {
  auto paddle = body_with(json::parse(R"J({ "type": "sinusoidal", "amplitude": [0.05, 0], "period": 2 })J"));
  double t = 0.0;
  advance(paddle, t, 0.25, 1);
  EXPECT_NEAR(paddle.state.centre.x(), 0.15 + 0.05 * std::sin(pi / 4.0), 1e-15);
  EXPECT_NEAR(paddle.state.velocity.x(), 0.05 * pi * std::cos(pi / 4.0), 1e-15);
  auto flap = body_with(json::parse(R"J({ "type": "rotation", "pivot": [0.15, 0.205], "angular_velocity": 1.5 })J"));
  t = 0.0;
  advance(flap, t, 0.1, 2);
  const double angle = 0.3;
  EXPECT_NEAR(flap.state.orientation, angle, 1e-15);
  EXPECT_NEAR(flap.state.centre.x(), 0.15 - 0.2 * std::sin(angle), 1e-15);
  EXPECT_NEAR(flap.state.centre.y(), 0.205 + 0.2 * std::cos(angle), 1e-15);
  EXPECT_NEAR(flap.state.velocity.x(), -1.5 * 0.2 * std::cos(angle), 1e-14);
}

TEST(MotionLaw, BadLawsFailAtLoad) {
  EXPECT_NE(
      error_of(
          json::parse(
              R"J({ "type": "velocity", "velocity": [0, "-1.03*sqrt(g*D"], "constants": { "g": 9.81, "D": 0.21 } })J"))
          .find("motion.json: /bodies/0/motion/velocity/1: cannot parse the formula \"-1.03*sqrt(g*D\""),
      std::string::npos);
  EXPECT_NE(error_of(json::parse(R"J({ "type": "velocity", "velocity": [0, "-depth*t"] })J"))
                .find("names available: t, x, y, angle, bottom, top"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"J({ "type": "table", "t": [0, 0.2, 0.1], "dy": [0, 1, 2] })J"))
                .find("/bodies/0/motion: the times of a motion table must increase; entry 2"),
            std::string::npos);
  EXPECT_NE(error_of(json::parse(R"J({ "type": "coupled" })J")).find("exactly one of \"density\""), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"J({ "type": "falling" })J")).find("/bodies/0/motion/type"), std::string::npos);
  EXPECT_NE(error_of(json::parse(R"J({ "type": "fixed", "speed": 1 })J")).find("speed"), std::string::npos);
}

// 3D: a box turning at a constant rate about a tilted axis through a pivot. Its centre and every
// particle follow Rodrigues' rotation of their start offsets from the pivot, and the velocities
// are omega x (x - pivot), against a central difference of the positions.
TEST(MotionLaw, RotationAboutATiltedAxisIn3d) {
  const auto body = paddle_3d_with(
      json::parse(R"J({ "type": "rotation", "pivot": [0.5, 0.7, 0.5], "angular_velocity": [0.6, 0.8, 1.2] })J"));
  const Vec<3> pivot(0.5, 0.7, 0.5), omega(0.6, 0.8, 1.2);
  const double rate = omega.norm();
  const Vec<3> k = omega / rate;
  // x - pivot after turning by angle a about k (Rodrigues).
  auto rodrigues = [&](const Vec<3>& r, double a) {
    return Vec<3>(r * std::cos(a) + k.cross(r) * std::sin(a) + k * k.dot(r) * (1.0 - std::cos(a)));
  };
  const double t = 0.7, h = 1e-6;
  auto state_at = [&](double time) { return bodies::prescribed_state(body, time, 0.0); };
  const auto s = state_at(t);
  const Vec<3> c0 = body.initial.centre;
  EXPECT_LT((s.centre - (pivot + rodrigues(c0 - pivot, rate * t))).norm(), 1e-14);
  for (const Vec<3>& offset : body.particle_offsets) {
    const Vec<3> x = bodies::point_position(s, offset);
    EXPECT_LT((x - (pivot + rodrigues(c0 + offset - pivot, rate * t))).norm(), 1e-14);
    const Vec<3> central =
        (bodies::point_position(state_at(t + h), offset) - bodies::point_position(state_at(t - h), offset)) / (2.0 * h);
    EXPECT_LT((bodies::point_velocity(s, x) - omega.cross(x - pivot)).norm(), 1e-14);
    EXPECT_LT((central - omega.cross(x - pivot)).norm(), 1e-8);
  }
}

// 3D: a table of displacements and rotation vectors. At the entries the body is at the table's
// pose exactly (a rotation vector r turns by |r| about r / |r|, Rodrigues); between them the
// centre moves linearly and the body turns at the constant angular velocity that takes one
// entry's rotation to the next, which a central difference of a particle's position confirms.
TEST(MotionLaw, TableWithRotationVectorsIn3d) {
  const auto body = paddle_3d_with(json::parse(R"J({ "type": "table", "t": [0, 0.5, 1.0], "dx": [0, 0.1, 0.1],
    "dz": [0, 0, -0.05], "rx": [0, 0.3, 0.3], "ry": [0, 0, 0.4], "rz": [0, 0.2, 0.2] })J"));
  auto rodrigues = [](const Vec<3>& r, const Vec<3>& x) {
    const double a = r.norm();
    const Vec<3> k = r / a;
    return Vec<3>(x * std::cos(a) + k.cross(x) * std::sin(a) + k * k.dot(x) * (1.0 - std::cos(a)));
  };
  auto state_at = [&](double time) { return bodies::prescribed_state(body, time, 0.0); };
  const Vec<3> c0 = body.initial.centre, offset = body.particle_offsets.front();
  const std::vector<Vec<3>> rotations{Vec<3>(0.3, 0.0, 0.2), Vec<3>(0.3, 0.4, 0.2)};
  const std::vector<Vec<3>> moves{Vec<3>(0.1, 0.0, 0.0), Vec<3>(0.1, 0.0, -0.05)};
  for (std::size_t k = 0; k < 2; ++k) {
    const auto s = state_at(0.5 * static_cast<double>(k + 1) - 1e-12 * static_cast<double>(k));
    EXPECT_LT((s.centre - (c0 + moves[k])).norm(), 1e-12);
    EXPECT_LT((bodies::point_position(s, offset) - (s.centre + rodrigues(rotations[k], offset))).norm(), 1e-10);
  }
  const double t = 0.7, h = 1e-6;
  const auto s = state_at(t);
  EXPECT_LT((s.velocity - Vec<3>(0.0, 0.0, -0.1)).norm(), 1e-12);
  const Vec<3> x = bodies::point_position(s, offset);
  const Vec<3> central =
      (bodies::point_position(state_at(t + h), offset) - bodies::point_position(state_at(t - h), offset)) / (2.0 * h);
  EXPECT_LT((central - bodies::point_velocity(s, x)).norm(), 1e-8);
  EXPECT_GT(s.angular_velocity.norm(), 0.5);  // it turns: (0.4 rad about y, composed) over 0.5 s
}
