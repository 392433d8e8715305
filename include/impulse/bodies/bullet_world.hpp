#pragma once
// The one adapter to Bullet (double precision): every bt* type stays in bullet_world.cpp; the
// rest of the code sees plain body states. 2D: bodies and walls are prisms 1 m deep along z,
// moving in the x-y plane only (linear factor (1,1,0), angular factor (0,0,1)).
#include <memory>
#include <span>
#include <vector>

#include "impulse/bodies/body_state.hpp"
#include "impulse/bodies/motion.hpp"
#include "impulse/bodies/shape.hpp"

namespace impulse::bodies {

class BulletWorld {
 public:
  // `margin`: Bullet's collision margin (m), kept inside boxes and circles. `contact_offset`
  // (m): every collision surface, walls' and bodies', lies this far out from the geometric one
  // (a polygon's hull is rounded out by it, with at least `margin`). In the SPH scene it is
  // dp/2: bodies then stop a spacing short of walls and of each other, the room one row of fluid
  // particles needs between the boundary particles' rows, which sit dp/2 inside each surface;
  // with no room, fluid caught under a landing body is crushed.
  BulletWorld(const Vec<2>& gravity, double margin, double contact_offset = 0.0);
  ~BulletWorld();
  BulletWorld(const BulletWorld&) = delete;
  BulletWorld& operator=(const BulletWorld&) = delete;

  // A fixed rectangle, e.g. a slab of wall: centre, angle (rad), half sizes. Its friction
  // coefficient is 1, so a body's own coefficient is the one that acts against walls.
  void add_static_box(const Vec<2>& centre, double angle, const Vec<2>& half_size);

  // A dynamic body of this shape (world coordinates at t = 0; convex), in `state`. Returns
  // its index.
  int add_body(const Shape& shape, const BodyState& state, const Coupled& properties);

  // How far (m) a body's collision surface reaches into a wall's or another body's now, along
  // the directions it may move in; 0 when clear or just touching. Runs collision detection.
  double deepest_overlap(int body);

  // A force (N) through the centre and a torque (N m) for the next step only.
  void apply_load(int body, const Vec<2>& force, double torque);
  // One step of dt: Bullet's semi-implicit Euler (v += dt a; x += dt v), with contacts.
  void step(double dt);
  BodyState state(int body) const;
  // Puts a body back to a state (a rolled-back step), clearing its pending loads.
  void set_state(int body, const BodyState& state);
  // Bullet's own state of a body, every bit (pose matrix, velocities, unwrapped angle), for
  // checkpoints: set_raw_state(raw_state()) continues exactly as before.
  static constexpr std::size_t raw_state_size = 19;
  std::vector<double> raw_state(int body) const;
  void set_raw_state(int body, std::span<const double> raw);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The walls of a scene as static Bullet boxes: a tank as its floor and two sides, a polyline
// as one slab per segment on its solid side, `thickness` thick.
struct WallSlab {
  Vec<2> centre;
  double angle;
  Vec<2> half_size;
};
std::vector<WallSlab> tank_slabs(const Vec<2>& min, const Vec<2>& max, double thickness);
std::vector<WallSlab> polyline_slabs(const std::vector<Vec<2>>& polyline, bool solid_on_right, double thickness);

}  // namespace impulse::bodies
