#include "impulse/bodies/body.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace impulse::bodies {

namespace {

template <class... Fs>
struct overloaded : Fs... {
  using Fs::operator()...;
};

// The values of a VelocityLaw's variables (scene/load_bodies.cpp): t, x, y, angle, bottom, top
// in 2D; t, x, y, z, bottom, top in 3D.
template <int Dim>
std::array<double, 6> law_arguments(const Body<Dim>& body, const BodyState<Dim>& s, double t) {
  const auto [bottom, top] = body.vertical_extent(s);
  if constexpr (Dim == 2)
    return {t, s.centre.x(), s.centre.y(), s.orientation, bottom, top};
  else
    return {t, s.centre.x(), s.centre.y(), s.centre.z(), bottom, top};
}

// The velocity a VelocityLaw gives in state s at time t.
template <int Dim>
BodyState<Dim> law_rates(const Body<Dim>& body, const VelocityLaw<Dim>& law, const BodyState<Dim>& s, double t) {
  const auto arguments = law_arguments(body, s, t);
  BodyState<Dim> rates = s;
  for (int d = 0; d < Dim; ++d) rates.velocity[d] = law.velocity[d] ? law.velocity[d]->evaluate(arguments) : 0.0;
  if constexpr (Dim == 2)
    rates.angular_velocity = law.angular_velocity ? law.angular_velocity->evaluate(arguments) : 0.0;
  return rates;
}

template <int Dim>
BodyState<Dim> at_rest(BodyState<Dim> s) {
  s.velocity.setZero();
  s.angular_velocity = zero_axial<Dim>();
  return s;
}

// The rotation from entry k's to entry k + 1's over `span`, as an angular velocity (3D: in the
// scene's frame).
inline double segment_spin(double from, double to, double span) { return (to - from) / span; }
inline Vec<3> segment_spin(const Eigen::Quaterniond& from, const Eigen::Quaterniond& to, double span) {
  const Eigen::AngleAxisd turn(to * from.inverse());
  return turn.angle() * turn.axis() / span;
}
inline double composed(double rotation, double orientation) { return rotation + orientation; }
inline Eigen::Quaterniond composed(const Eigen::Quaterniond& rotation, const Eigen::Quaterniond& orientation) {
  return (rotation * orientation).normalized();
}

template <int Dim>
BodyState<Dim> table_state(const Body<Dim>& body, const TableMotion<Dim>& table, double t) {
  BodyState<Dim> s = body.initial;
  const auto& times = table.time;
  if (t <= times.front() || t >= times.back()) {
    const std::size_t k = t <= times.front() ? 0 : times.size() - 1;
    s.centre += table.displacement[k];
    s.orientation = composed(table.rotation[k], body.initial.orientation);
    return at_rest(s);
  }
  const std::size_t k = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  const double span = times[k + 1] - times[k];
  const double w = (t - times[k]) / span;
  s.centre += (1.0 - w) * table.displacement[k] + w * table.displacement[k + 1];
  s.velocity = (table.displacement[k + 1] - table.displacement[k]) / span;
  s.angular_velocity = segment_spin(table.rotation[k], table.rotation[k + 1], span);
  if constexpr (Dim == 2)
    s.orientation += (1.0 - w) * table.rotation[k] + w * table.rotation[k + 1];
  else
    s.orientation = composed(turned(table.rotation[k], s.angular_velocity, t - times[k]), body.initial.orientation);
  return s;
}

// The state `from` turned at omega for dt about the axis through `pivot` (2D: about z): its
// orientation and centre; velocities as they were.
template <int Dim>
BodyState<Dim> turned_about(BodyState<Dim> s, const Vec<Dim>& pivot, const Spin<Dim>& omega, double dt) {
  s.centre = pivot + rotation(turned(unrotated<Dim>(), omega, dt)) * (s.centre - pivot);
  s.orientation = turned(s.orientation, omega, dt);
  return s;
}

template <int Dim>
BodyState<Dim> rotation_state(const Body<Dim>& body, const RotationAbout<Dim>& law, double t) {
  BodyState<Dim> s = turned_about(body.initial, law.pivot, law.angular_velocity, t);
  if constexpr (Dim == 2)
    s.velocity = point_velocity(BodyState<2>{law.pivot, 0.0, Vec<2>::Zero(), law.angular_velocity}, s.centre);
  else
    s.velocity = spin_cross(law.angular_velocity, Vec<3>(s.centre - law.pivot));
  s.angular_velocity = law.angular_velocity;
  return s;
}

// The predictor's estimate for a hinged body: it turns about the hinge's axis a through the
// pivot p under the torque there of the fluid's load and its weight, alpha = tau_p . a / I_p,
// with I_p = a . (R I R^T) a + m |r_perp|^2 its moment of inertia about that axis (the
// parallel-axis theorem; r = c - p, r_perp its part across a). Positions with the spin at the
// start of the step, as for the other bodies.
template <int Dim>
BodyState<Dim> predicted_hinged_state(const Body<Dim>& body, const Coupled<Dim>& c, const Vec<Dim>& gravity,
                                      double dt) {
  const auto& hinge = *c.hinge;
  const BodyState<Dim>& start = body.start;
  const Vec<Dim> r = start.centre - hinge.pivot;
  const Spin<Dim> torque = body.fluid_torque + cross<Dim>(r, Vec<Dim>(body.fluid_force + c.mass * gravity));
  double along = 0.0, inertia = 0.0, spin = 0.0;
  if constexpr (Dim == 2) {
    along = torque;
    inertia = c.inertia + c.mass * r.squaredNorm();
    spin = start.angular_velocity;
  } else {
    const Vec<3>& a = hinge.axis;
    const Mat<3> R = rotation(start.orientation);
    const Vec<3> across = r - r.dot(a) * a;
    along = torque.dot(a);
    inertia = a.dot(R * c.inertia.asDiagonal() * R.transpose() * a) + c.mass * across.squaredNorm();
    spin = start.angular_velocity.dot(a);
  }
  BodyState<Dim> s = turned_about(start, hinge.pivot, Spin<Dim>(spin * hinge.axis), dt);
  s.angular_velocity = (spin + dt * along / inertia) * hinge.axis;
  s.velocity = spin_cross(s.angular_velocity, Vec<Dim>(s.centre - hinge.pivot));
  return s;
}

}  // namespace

template <int Dim>
std::pair<double, double> Body<Dim>::vertical_extent(const BodyState<Dim>& s) const {
  if (round_radius > 0.0) return {s.centre.y() - round_radius, s.centre.y() + round_radius};
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const auto& offset : outline_offsets) {
    const double y = point_position(s, offset).y();
    low = std::min(low, y);
    high = std::max(high, y);
  }
  return {low, high};
}

template <int Dim>
Body<Dim> make_body(const BodySpec<Dim>& spec, double dp, std::int64_t first_id) {
  Body<Dim> body;
  body.name = spec.name;
  body.motion = spec.motion;
  const Vec<Dim> c = centroid(spec.shape);
  for (const auto& x : body_points(spec.shape, spec.layers, dp)) body.particle_offsets.push_back(x - c);
  if constexpr (Dim == 2) {
    for (const auto& x : outline(spec.shape, dp)) body.outline_offsets.push_back(x - c);
    if (spec.shape.type == Shape<2>::Type::circle) body.round_radius = spec.shape.radius;
  } else {
    const SurfaceMesh mesh = surface(spec.shape, dp);
    for (const auto& x : mesh.vertices) body.outline_offsets.push_back(x - c);
    body.outline_triangles = mesh.triangles;
    if (spec.shape.type == Shape<3>::Type::sphere) body.round_radius = spec.shape.radius;
  }
  body.first_id = first_id;
  body.end_id = first_id + static_cast<std::int64_t>(body.particle_offsets.size());
  body.initial.centre = c;
  if (const auto* coupled = std::get_if<Coupled<Dim>>(&body.motion)) {
    body.initial.velocity = coupled->free_part(coupled->velocity);
    if constexpr (Dim == 2)
      body.initial.angular_velocity = coupled->angular_velocity * coupled->angular_factor();
    else
      body.initial.angular_velocity = coupled->angular_velocity.cwiseProduct(coupled->angular_factor());
  }
  // `initial` stays the pose the shape gives (tables and closed-form laws are relative to it);
  // a prescribed body starts where its law puts it at t = 0.
  body.start = body.state = body.initial;
  if (!body.coupled()) body.state = body.start = prescribed_state(body, 0.0, 0.0);
  return body;
}

template <int Dim>
BodyState<Dim> prescribed_state(const Body<Dim>& body, double t0, double dt) {
  const double t = t0 + dt;
  if (body.stopped) return at_rest(body.start);
  return std::visit(overloaded{
                        [&](const Fixed&) { return at_rest(body.initial); },
                        [&](const VelocityLaw<Dim>& law) {
                          // Midpoint rule: second order, like the fluid's predictor-corrector.
                          const BodyState<Dim> k1 = law_rates(body, law, body.start, t0);
                          BodyState<Dim> mid = body.start;
                          mid.centre += 0.5 * dt * k1.velocity;
                          mid.orientation = turned(mid.orientation, k1.angular_velocity, 0.5 * dt);
                          const BodyState<Dim> k2 = law_rates(body, law, mid, t0 + 0.5 * dt);
                          BodyState<Dim> end = body.start;
                          end.centre += dt * k2.velocity;
                          end.orientation = turned(end.orientation, k2.angular_velocity, dt);
                          const BodyState<Dim> rates = law_rates(body, law, end, t);
                          end.velocity = rates.velocity;
                          end.angular_velocity = rates.angular_velocity;
                          return end;
                        },
                        [&](const SinusoidalTranslation<Dim>& law) {
                          const double omega = 2.0 * pi / law.period;
                          BodyState<Dim> s = body.initial;
                          s.centre += law.amplitude * (std::sin(omega * t + law.phase) - std::sin(law.phase));
                          s.velocity = law.amplitude * omega * std::cos(omega * t + law.phase);
                          s.angular_velocity = zero_axial<Dim>();
                          return s;
                        },
                        [&](const RotationAbout<Dim>& law) { return rotation_state(body, law, t); },
                        [&](const TableMotion<Dim>& table) { return table_state(body, table, t); },
                        [&](const Coupled<Dim>&) { return body.start; },
                    },
                    body.motion);
}

template <int Dim>
BodyState<Dim> predicted_coupled_state(const Body<Dim>& body, const Vec<Dim>& gravity, double dt) {
  const auto& c = std::get<Coupled<Dim>>(body.motion);
  if (c.hinge) return predicted_hinged_state(body, c, gravity, dt);
  BodyState<Dim> s = body.start;
  // Positions with the velocity at the start of the step, as the fluid's predictor does.
  s.centre += dt * body.start.velocity;
  s.orientation = turned(s.orientation, body.start.angular_velocity, dt);
  s.velocity += dt * c.free_part(body.fluid_force / c.mass + gravity);
  if constexpr (Dim == 2)
    s.angular_velocity += dt * c.angular_factor() * body.fluid_torque / c.inertia;
  else
    s.angular_velocity +=
        dt * angular_response(body.start.orientation, c.inertia, body.fluid_torque).cwiseProduct(c.angular_factor());
  return s;
}

template <int Dim>
void apply_stop_condition(Body<Dim>& body, double t) {
  if (body.stopped) return;
  if (const auto* table = std::get_if<TableMotion<Dim>>(&body.motion)) body.stopped = t >= table->time.back();
  if (const auto* law = std::get_if<VelocityLaw<Dim>>(&body.motion); law && law->stop_when)
    body.stopped = law->stop_when->evaluate(law_arguments(body, body.state, t)) != 0.0;
  if (body.stopped) body.state = at_rest(body.state);
}

template <int Dim>
int body_of(std::span<const Body<Dim>> bodies, std::int64_t id) {
  for (std::size_t b = 0; b < bodies.size(); ++b)
    if (id >= bodies[b].first_id && id < bodies[b].end_id) return static_cast<int>(b);
  return -1;
}

template <int Dim>
void place_body_particles(std::span<const Body<Dim>> bodies, std::span<const std::int64_t> id,
                          std::span<const Kind> kind, std::span<Vec<Dim>> position, std::span<Vec<Dim>> velocity) {
  const auto n = static_cast<std::int64_t>(id.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (kind[i] != Kind::body) continue;
    const Body<Dim>& body = bodies[body_of(bodies, id[i])];
    position[i] = point_position(body.state, body.particle_offsets[id[i] - body.first_id]);
    velocity[i] = point_velocity(body.state, position[i]);
  }
}

template <int Dim>
void body_particle_accelerations(const boundaries::AnySpace<Dim>& space, std::span<const Body<Dim>> bodies,
                                 std::span<const std::int64_t> id, std::span<const Kind> kind,
                                 std::span<const Vec<Dim>> position, std::span<Vec<Dim>> acceleration) {
  const auto n = static_cast<std::int64_t>(id.size());
  std::visit(
      [&](const auto& sp) {
#pragma omp parallel for schedule(static)
        for (std::int64_t i = 0; i < n; ++i) {
          acceleration[i].setZero();
          if (kind[i] != Kind::body) continue;
          const Body<Dim>& body = bodies[body_of(bodies, id[i])];
          const Vec<Dim> r = sp.displacement(position[i], body.state.centre);
          const auto& omega = body.state.angular_velocity;
          if constexpr (Dim == 2)  // omega x (omega x r) = -omega^2 r in the plane
            acceleration[i] = body.acceleration + spin_cross(body.angular_acceleration, r) - omega * omega * r;
          else
            acceleration[i] =
                body.acceleration + spin_cross(body.angular_acceleration, r) + spin_cross(omega, spin_cross(omega, r));
        }
      },
      space);
}

template <int Dim>
std::size_t fluid_inside(const Body<Dim>& body, const Shape<Dim>& shape, std::span<const Vec<Dim>> position,
                         std::span<const Kind> kind, double depth, const boundaries::AnySpace<Dim>& space) {
  std::size_t inside = 0;
  const Mat<Dim> to_body_frame = rotation(body.state.orientation).transpose();
  std::visit(
      [&](const auto& sp) {
        for (std::size_t i = 0; i < position.size(); ++i) {
          if (kind[i] != Kind::fluid) continue;
          const Vec<Dim> local = to_body_frame * sp.displacement(position[i], body.state.centre) + body.initial.centre;
          inside += depth <= 0.0 ? contains(shape, local) : depth_inside(shape, local) > depth;
        }
      },
      space);
  return inside;
}

template <int Dim>
void sum_fluid_loads(const boundaries::AnySpace<Dim>& space, std::span<const std::int64_t> id,
                     std::span<const Kind> kind, std::span<const Vec<Dim>> position, std::span<const double> mass,
                     std::span<const Vec<Dim>> acceleration, std::span<Body<Dim>> bodies) {
  for (auto& body : bodies) {
    body.fluid_force.setZero();
    body.fluid_torque = zero_axial<Dim>();
  }
  std::visit(
      [&](const auto& sp) {
        for (std::size_t i = 0; i < id.size(); ++i) {
          if (kind[i] != Kind::body) continue;
          Body<Dim>& body = bodies[body_of(std::span<const Body<Dim>>(bodies), id[i])];
          const Vec<Dim> f = mass[i] * acceleration[i];
          body.fluid_force += f;
          body.fluid_torque += cross<Dim>(sp.displacement(position[i], body.state.centre), f);
        }
      },
      space);
}

template <int Dim>
bool turns_off_axis(const Motion<Dim>& motion, int d) {
  const auto off = [d](const Spin<Dim>& spin) {
    if constexpr (Dim == 2) {
      return spin != 0.0;
    } else {
      Vec<3> across = spin;
      across[d] = 0.0;
      return across.norm() > 1e-12 * spin.norm();
    }
  };
  return std::visit(overloaded{
                        [](const Fixed&) { return false; },
                        [](const SinusoidalTranslation<Dim>&) { return false; },
                        [](const VelocityLaw<Dim>& law) { return Dim == 2 && law.angular_velocity; },
                        [&](const RotationAbout<Dim>& law) { return off(law.angular_velocity); },
                        [&](const TableMotion<Dim>& table) {
                          for (const auto& r : table.rotation) {
                            if constexpr (Dim == 2) {
                              if (r != 0.0) return true;
                            } else if (off(Vec<3>(r.vec()))) {
                              return true;
                            }
                          }
                          return false;
                        },
                        [&](const Coupled<Dim>& c) { return c.hinge ? off(c.hinge->axis) : off(c.angular_factor()); },
                    },
                    motion);
}

#define IMPULSE_BODY_FUNCTIONS(Dim)                                                                                    \
  template struct Body<Dim>;                                                                                           \
  template Body<Dim> make_body(const BodySpec<Dim>&, double, std::int64_t);                                            \
  template BodyState<Dim> prescribed_state(const Body<Dim>&, double, double);                                          \
  template BodyState<Dim> predicted_coupled_state(const Body<Dim>&, const Vec<Dim>&, double);                          \
  template void apply_stop_condition(Body<Dim>&, double);                                                              \
  template bool turns_off_axis<Dim>(const Motion<Dim>&, int);                                                          \
  template int body_of(std::span<const Body<Dim>>, std::int64_t);                                                      \
  template void place_body_particles(std::span<const Body<Dim>>, std::span<const std::int64_t>, std::span<const Kind>, \
                                     std::span<Vec<Dim>>, std::span<Vec<Dim>>);                                        \
  template void body_particle_accelerations(const boundaries::AnySpace<Dim>&, std::span<const Body<Dim>>,              \
                                            std::span<const std::int64_t>, std::span<const Kind>,                      \
                                            std::span<const Vec<Dim>>, std::span<Vec<Dim>>);                           \
  template std::size_t fluid_inside(const Body<Dim>&, const Shape<Dim>&, std::span<const Vec<Dim>>,                    \
                                    std::span<const Kind>, double, const boundaries::AnySpace<Dim>&);                  \
  template void sum_fluid_loads(const boundaries::AnySpace<Dim>&, std::span<const std::int64_t>,                       \
                                std::span<const Kind>, std::span<const Vec<Dim>>, std::span<const double>,             \
                                std::span<const Vec<Dim>>, std::span<Body<Dim>>);
IMPULSE_BODY_FUNCTIONS(2)
IMPULSE_BODY_FUNCTIONS(3)

}  // namespace impulse::bodies
