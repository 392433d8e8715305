#pragma once
// The pose and velocity of a rigid body, and the rigid motion of its points. In 2D the body
// turns in the x-y plane: its orientation is an angle and its spin a rate about z. In 3D the
// orientation is a unit quaternion and the spin a vector (rad/s, world axes).
#include <Eigen/Geometry>
#include <cmath>

#include "impulse/vector.hpp"

namespace impulse::bodies {

template <int Dim>
using Orientation = std::conditional_t<Dim == 2, double, Eigen::Quaterniond>;  // rad ccw / unit quaternion

// Angular velocity, torque and angular acceleration: about z in 2D, a vector in 3D. Also the
// principal moments of inertia (2D: I_zz; 3D: about the body axes, the scene's at t = 0).
template <int Dim>
using Spin = Axial<Dim>;

template <int Dim>
Orientation<Dim> unrotated() {
  if constexpr (Dim == 2)
    return 0.0;
  else
    return Eigen::Quaterniond::Identity();
}

template <int Dim>
struct BodyState {
  Vec<Dim> centre = Vec<Dim>::Zero();               // the shape's centroid (centre of mass), m
  Orientation<Dim> orientation = unrotated<Dim>();  // from the shape as given
  Vec<Dim> velocity = Vec<Dim>::Zero();             // of the centre, m/s
  Spin<Dim> angular_velocity = zero_axial<Dim>();   // rad/s (2D: counter-clockwise)
};

inline Mat<2> rotation(double angle) {
  Mat<2> R;
  R << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  return R;
}
inline Mat<3> rotation(const Eigen::Quaterniond& q) { return q.toRotationMatrix(); }

// omega x r: the velocity of a point at r from the centre of a body spinning at omega.
inline Vec<2> spin_cross(double omega, const Vec<2>& r) { return omega * Vec<2>(-r.y(), r.x()); }
inline Vec<3> spin_cross(const Vec<3>& omega, const Vec<3>& r) { return omega.cross(r); }

// The orientation after turning at omega for dt (3D: the rotation by |omega| dt about omega).
inline double turned(double angle, double omega, double dt) { return angle + dt * omega; }
inline Eigen::Quaterniond turned(const Eigen::Quaterniond& q, const Vec<3>& omega, double dt) {
  const double rate = omega.norm();
  if (rate == 0.0) return q;
  return (Eigen::Quaterniond(Eigen::AngleAxisd(rate * dt, omega / rate)) * q).normalized();
}

// The angular acceleration a torque gives a body of these principal moments (body axes) at this
// orientation: I^-1 tau, with I = R diag(moments) R^T (3D; in 2D it is tau / I_zz).
inline Vec<3> angular_response(const Eigen::Quaterniond& q, const Vec<3>& moments, const Vec<3>& torque) {
  const Mat<3> R = rotation(q);
  return R * (R.transpose() * torque).cwiseQuotient(moments);
}

// x = c + R x0, x0 an offset in the body frame.
template <int Dim>
Vec<Dim> point_position(const BodyState<Dim>& s, const Vec<Dim>& body_frame_offset) {
  return s.centre + rotation(s.orientation) * body_frame_offset;
}

// v = v_c + omega x (x - c).
template <int Dim>
Vec<Dim> point_velocity(const BodyState<Dim>& s, const Vec<Dim>& x) {
  return s.velocity + spin_cross(s.angular_velocity, Vec<Dim>(x - s.centre));
}

}  // namespace impulse::bodies
