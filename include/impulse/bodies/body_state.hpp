#pragma once
// The pose and velocity of a planar rigid body, and the rigid motion of its points.
#include <cmath>

#include "impulse/vector.hpp"

namespace impulse::bodies {

struct BodyState {
  Vec<2> centre = Vec<2>::Zero();    // the shape's centroid (centre of mass), m
  double angle = 0.0;                // rad, counter-clockwise from the shape as given
  Vec<2> velocity = Vec<2>::Zero();  // of the centre, m/s
  double angular_velocity = 0.0;     // rad/s, counter-clockwise
};

inline Mat<2> rotation(double angle) {
  Mat<2> R;
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return R;
}

// x = c + R(angle) x0, x0 an offset in the body frame.
inline Vec<2> point_position(const BodyState& s, const Vec<2>& body_frame_offset) {
  return s.centre + rotation(s.angle) * body_frame_offset;
}

// v = v_c + omega x (x - c).
inline Vec<2> point_velocity(const BodyState& s, const Vec<2>& x) {
  const Vec<2> r = x - s.centre;
  return s.velocity + s.angular_velocity * Vec<2>(-r.y(), r.x());
}

}  // namespace impulse::bodies
