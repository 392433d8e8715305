#pragma once
// The one adapter to Bullet (double precision): every bt* type stays in bullet_world.cpp; the
// rest of the code sees plain body states. 2D: bodies and walls are prisms 1 m deep along z,
// moving in the x-y plane only (linear factor (1,1,0), angular factor (0,0,1)). 3D: Bullet's
// bodies as they are.
#include <array>
#include <memory>
#include <span>
#include <vector>

#include "impulse/bodies/body_state.hpp"
#include "impulse/bodies/motion.hpp"
#include "impulse/bodies/shape.hpp"

namespace impulse::bodies {

template <int Dim>
class BulletWorld {
 public:
  // `margin`: Bullet's collision margin (m), kept inside boxes and circles. `contact_offset`
  // (m): every collision surface, walls' and bodies', lies this far out from the geometric one
  // (a polygon's hull is rounded out by it, with at least `margin`). In the SPH scene it is
  // dp/2: bodies then stop a spacing short of walls and of each other, the room one row of fluid
  // particles needs between the boundary particles' rows, which sit dp/2 inside each surface;
  // with no room, fluid caught under a landing body is crushed.
  BulletWorld(const Vec<Dim>& gravity, double margin, double contact_offset = 0.0);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  // A fixed box, e.g. a slab of wall: centre, angle (rad, about z), half sizes. Its friction
  // coefficient is 1, so a body's own coefficient is the one that acts against walls.
  void add_static_box(const Vec<Dim>& centre, double angle, const Vec<Dim>& half_size);
  // A fixed triangle mesh (3D), e.g. a slope from an STL file; friction 1 as a box's. Its contact
  // surface lies the contact offset out from each triangle, on both sides.
  void add_static_mesh(const SurfaceMesh& mesh);

  // A dynamic body of this shape (world coordinates at t = 0; convex), in `state`. Returns
  // its index. A body with a slide direction is joined to the world by a joint that lets it
  // move along that direction only, without turning.
  int add_body(const Shape<Dim>& shape, const BodyState<Dim>& state, const Coupled<Dim>& properties);

  // How far (m) a body's collision surface reaches into a wall's or another body's now, along
  // the directions it may move in; 0 when clear or just touching. Runs collision detection.
  double deepest_overlap(int body);

  // A force (N) through the centre and a torque (N m) for the next step only.
  void apply_load(int body, const Vec<Dim>& force, const Spin<Dim>& torque);
  // One step of dt: Bullet's semi-implicit Euler (v += dt a; x += dt v), with contacts.
  void step(double dt);
  BodyState<Dim> state(int body) const;
  // Puts a body back to a state (a rolled-back step), clearing its pending loads.
  void set_state(int body, const BodyState<Dim>& state);
  // Bullet's own state of a body, every bit (pose matrix, velocities, unwrapped angle), for
  // checkpoints: set_raw_state(raw_state()) continues exactly as before (the unwrapped angle
  // is 0 in 3D).
  static constexpr std::size_t raw_state_size = 19;
  std::vector<double> raw_state(int body) const;
  void set_raw_state(int body, std::span<const double> raw);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

extern template class BulletWorld<2>;
extern template class BulletWorld<3>;

// The walls of a scene as static Bullet boxes: a tank as its floor and its sides (two in 2D,
// four in 3D; none across a periodic axis, along which the floor reaches a period further each
// way, as Bullet does not know the period), a polyline as one slab per segment on its solid
// side, `thickness` thick.
template <int Dim>
struct WallSlab {
  Vec<Dim> centre;
  double angle;  // about z, rad (0 in 3D)
  Vec<Dim> half_size;
};
template <int Dim>
std::vector<WallSlab<Dim>> tank_slabs(const Vec<Dim>& min, const Vec<Dim>& max, double thickness,
                                      const std::array<bool, Dim>& periodic = {});
std::vector<WallSlab<2>> polyline_slabs(const std::vector<Vec<2>>& polyline, bool solid_on_right, double thickness);

}  // namespace impulse::bodies
