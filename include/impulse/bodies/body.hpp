#pragma once
// A rigid body in the simulation: its shape, its motion law, its state, the ids of the
// boundary particles that represent it, and the load the fluid puts on it.
#include <array>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "impulse/bodies/motion.hpp"
#include "impulse/bodies/shape.hpp"
#include "impulse/boundaries/periodic.hpp"
#include "impulse/particles.hpp"

namespace impulse::bodies {

// As the scene gives it (validated by the loader).
template <int Dim>
struct BodySpec {
  std::string name;
  std::string json_path;
  Shape<Dim> shape;
  int layers = 3;
  Motion<Dim> motion;
};

template <int Dim>
struct Body {
  std::string name;
  Motion<Dim> motion;
  BodyState<Dim> initial;                  // t = 0
  BodyState<Dim> start;                    // the start of the current step
  BodyState<Dim> state;                    // now
  std::int64_t first_id = 0, end_id = 0;   // its particles have ids in [first_id, end_id)
  std::vector<Vec<Dim>> particle_offsets;  // body frame, from the centre
  // The surface in the body frame: 2D the outline's vertices, 3D a mesh's with its triangles.
  std::vector<Vec<Dim>> outline_offsets;
  std::vector<std::array<int, 3>> outline_triangles;
  double round_radius = 0.0;                   // circles and spheres: their extent is exact, not the outline's
  Vec<Dim> fluid_force = Vec<Dim>::Zero();     // N (2D: per metre of depth)
  Spin<Dim> fluid_torque = zero_axial<Dim>();  // N m about the centre (2D: per metre of depth)
  // The last step's mean accelerations, (v^{n+1} - v^n) / dt: what extrapolated boundary
  // pressure uses as the body's acceleration at the coming rate evaluations.
  Vec<Dim> acceleration = Vec<Dim>::Zero();            // of the centre, m/s^2
  Spin<Dim> angular_acceleration = zero_axial<Dim>();  // rad/s^2
  bool stopped = false;
  int bullet_index = -1;  // coupled bodies only

  bool coupled() const { return std::holds_alternative<Coupled<Dim>>(motion); }
  // Lowest and highest y of the outline in a state, m.
  std::pair<double, double> vertical_extent(const BodyState<Dim>& s) const;
};

// The body at t = 0: state from the law (velocity at t = 0), particle offsets from body_points.
template <int Dim>
Body<Dim> make_body(const BodySpec<Dim>& spec, double dp, std::int64_t first_id);

// A prescribed body's state at t0 + dt, stepping from body.start at t0 (laws of t alone are
// evaluated directly).
template <int Dim>
BodyState<Dim> prescribed_state(const Body<Dim>& body, double t0, double dt);

// A coupled body's state at t0 + dt by an explicit step from body.start with the current fluid
// load and gravity, without contacts: the predictor stage's estimate (Bullet takes the real step).
template <int Dim>
BodyState<Dim> predicted_coupled_state(const Body<Dim>& body, const Vec<Dim>& gravity, double dt);

// After a step that ended at t: a prescribed body whose law says stop becomes fixed.
template <int Dim>
void apply_stop_condition(Body<Dim>& body, double t);

// Whether a motion may turn the body about an axis other than axis d (2D: every turn, about z,
// is off the plane's axes). The loader refuses it for a body spanning a period along d.
template <int Dim>
bool turns_off_axis(const Motion<Dim>& motion, int d);

// Index into `bodies` of the body that owns particle `id`, -1 if none.
template <int Dim>
int body_of(std::span<const Body<Dim>> bodies, std::int64_t id);

// Pass: body particles take x = c + R x0 and v = v_c + omega x (x - c) from their body's state.
template <int Dim>
void place_body_particles(std::span<const Body<Dim>> bodies, std::span<const std::int64_t> id,
                          std::span<const Kind> kind, std::span<Vec<Dim>> position, std::span<Vec<Dim>> velocity);

// Pass: the acceleration of every particle as a point of its rigid body,
//   a = a_c + alpha x (x - c) + omega x (omega x (x - c)),
// from the body's last-step accelerations; zero for walls and fluid. In a periodic space the
// particles are wrapped into the period, so x - c is the minimum image (the arm is below half
// a period: the loader keeps a body within one period).
template <int Dim>
void body_particle_accelerations(const boundaries::AnySpace<Dim>& space, std::span<const Body<Dim>> bodies,
                                 std::span<const std::int64_t> id, std::span<const Kind> kind,
                                 std::span<const Vec<Dim>> position, std::span<Vec<Dim>> acceleration);

// Pass: the fluid's force and torque on every body, sum_a m_a a_a over its particles, a_a the
// acceleration its fluid neighbours give it (the same pair terms the fluid feels, so action
// equals reaction). Serial in particle order: the same bits for any thread count. The torque's
// arms are minimum images in a periodic space, as above.
template <int Dim>
void sum_fluid_loads(const boundaries::AnySpace<Dim>& space, std::span<const std::int64_t> id,
                     std::span<const Kind> kind, std::span<const Vec<Dim>> position, std::span<const double> mass,
                     std::span<const Vec<Dim>> acceleration, std::span<Body<Dim>> bodies);

// Fluid particles inside a body's shape (as given at t = 0, moved with the body) deeper than
// `depth` (m): a check for leaks through the body's boundary particles, 0 in a sound run. The
// run's check takes dp/2, the body's first row of particles, as for walls.
template <int Dim>
std::size_t fluid_inside(const Body<Dim>& body, const Shape<Dim>& shape, std::span<const Vec<Dim>> position,
                         std::span<const Kind> kind, double depth = 0.0,
                         const boundaries::AnySpace<Dim>& space = boundaries::OpenSpace<Dim>{});

}  // namespace impulse::bodies
