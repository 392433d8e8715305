#pragma once
// How a body moves: a prescribed law (kinematic body) or two-way coupling with the fluid
// through Bullet (coupled body). A prescribed body still feels, and reports, the fluid's force.
#include <array>
#include <optional>
#include <variant>
#include <vector>

#include "impulse/bodies/body_state.hpp"
#include "impulse/scene/expression.hpp"

namespace impulse::bodies {

struct Fixed {};

// Velocity given by formulas of t and the body's own state, integrated each step (midpoint
// rule). Variables: t (s), x, y (, z) (centre, m), angle (rad, 2D), bottom, top (lowest and
// highest y of the outline, m). E.g. the Scott Russell box, paper eq. (14). `stop_when`: the body
// stops for good (becomes fixed) after the first step at whose end the formula is non-zero.
// 3D laws translate the body only.
template <int Dim>
struct VelocityLaw {
  std::array<scene::SharedExpression, Dim> velocity;
  scene::SharedExpression angular_velocity;  // none: no rotation (2D)
  scene::SharedExpression stop_when;         // none: never stops
};

// x(t) = x0 + A (sin(2 pi t / T + phase) - sin(phase)): a piston paddle.
template <int Dim>
struct SinusoidalTranslation {
  Vec<Dim> amplitude = Vec<Dim>::Zero();
  double period = 1.0;
  double phase = 0.0;
};

// Rotation at a constant rate about a fixed point (3D: about the axis through it along the
// angular velocity vector).
template <int Dim>
struct RotationAbout {
  Vec<Dim> pivot = Vec<Dim>::Zero();
  Spin<Dim> angular_velocity = zero_axial<Dim>();  // rad/s
};

// A table of displacements (of the centre from where the shape puts it) and rotations (about
// the centre, from the orientation the shape gives) against time, interpolated linearly; the
// velocity is that of the segment. Before the first time the body sits at the first entry,
// after the last at the last one, at rest (stopped). A rotation is an angle about z in 2D and a
// rotation vector in 3D (axis times angle, rad); between two entries a 3D body turns at the one
// angular velocity that takes the first rotation to the next.
template <int Dim>
struct TableMotion {
  std::vector<double> time;
  std::vector<Vec<Dim>> displacement;
  std::vector<Orientation<Dim>> rotation;
};

// Along which directions a coupled body may move. 2D: vertical is y only, horizontal x only.
// 3D: vertical is y only, horizontal the x-z plane, xy_plane the x-y plane with turns about z
// only, as a 2D body moves (a body spanning a slab periodic along z). In 2D xy_plane is none.
enum class Constraint { none, vertical, horizontal, xy_plane };

// Two-way coupled: Bullet integrates the body under gravity, the fluid's force and contacts.
// 2D convention: the body is 1 m deep, so its mass (kg) equals the mass per metre of depth.
template <int Dim>
struct Coupled {
  double mass = 0.0;                      // kg (2D: per metre of depth)
  Spin<Dim> inertia = zero_axial<Dim>();  // kg m^2 about the centroid (2D: I_zz per metre; 3D: principal)
  Constraint constraint = Constraint::none;
  bool rotation = true;   // false: the orientation stays fixed
  double friction = 0.5;  // Coulomb coefficient against walls (against bodies: the product)
  Vec<Dim> velocity = Vec<Dim>::Zero();
  Spin<Dim> angular_velocity = zero_axial<Dim>();
  // A slider: the body moves along this unit direction only, without turning (a block sliding
  // down a slope); `constraint` is none then.
  std::optional<Vec<Dim>> slide_direction;
  // A hinge: the body only turns, about the axis through `pivot` (a flap gate); no slider or
  // `constraint` then. 2D: the axis is z (1); 3D: a unit vector.
  struct Hinge {
    Vec<Dim> pivot = Vec<Dim>::Zero();
    Spin<Dim> axis = zero_axial<Dim>();
  };
  std::optional<Hinge> hinge;

  // The part of an acceleration (or velocity) the body may take.
  Vec<Dim> free_part(const Vec<Dim>& a) const {
    return slide_direction ? Vec<Dim>(a.dot(*slide_direction) * *slide_direction)
                           : Vec<Dim>(a.cwiseProduct(linear_factor()));
  }
  Vec<Dim> linear_factor() const {
    Vec<Dim> free = Vec<Dim>::Ones();
    if (constraint == Constraint::vertical)
      free = Vec<Dim>::Unit(1);
    else if (constraint == Constraint::horizontal)
      free[1] = 0.0;
    else if (constraint == Constraint::xy_plane && Dim == 3)
      free[Dim - 1] = 0.0;
    return free;
  }
  Spin<Dim> angular_factor() const {
    const bool turns = rotation && !slide_direction;
    if constexpr (Dim == 2)
      return turns ? 1.0 : 0.0;
    else if (constraint == Constraint::xy_plane)
      return turns ? Vec<3>(Vec<3>::Unit(2)) : Vec<3>(Vec<3>::Zero());
    else
      return turns ? Vec<3>::Ones() : Vec<3>::Zero();
  }
};

template <int Dim>
struct MotionOf;
template <>
struct MotionOf<2> {
  using type =
      std::variant<Fixed, VelocityLaw<2>, SinusoidalTranslation<2>, RotationAbout<2>, TableMotion<2>, Coupled<2>>;
};
template <>
struct MotionOf<3> {
  using type =
      std::variant<Fixed, VelocityLaw<3>, SinusoidalTranslation<3>, RotationAbout<3>, TableMotion<3>, Coupled<3>>;
};
template <int Dim>
using Motion = typename MotionOf<Dim>::type;

}  // namespace impulse::bodies
