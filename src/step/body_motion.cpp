// Prescribed bodies follow their laws. Coupled bodies: the predictor stage estimates the
// half-step state explicitly from the load at t^n (no contacts); the final stage gives Bullet
// the load of the last rate evaluation (t^{n+1/2} with the predictor-corrector, so the body
// gets exactly the opposite of what the fluid got) plus gravity, and takes one Bullet step of
// dt from the state at t^n. Then the body particles follow their bodies (wrapped into the
// period in a periodic space, their velocities from the unwrapped positions).
#include "impulse/step/passes.hpp"

namespace impulse::passes {

template <int Dim>
void move_bodies(State<Dim>& s, const Methods<Dim>& m, double dt, BodyStage stage) {
  for (auto& body : s.bodies) {
    if (!body.coupled())
      body.state = bodies::prescribed_state(body, s.time, dt);
    else if (stage == BodyStage::predictor)
      body.state = bodies::predicted_coupled_state(body, m.settings.gravity, dt);
    else
      s.bullet->apply_load(body.bullet_index, body.fluid_force, body.fluid_torque);
  }
  if (s.bullet && stage == BodyStage::final) {
    s.bullet->step(dt);
    for (auto& body : s.bodies)
      if (body.coupled()) body.state = s.bullet->state(body.bullet_index);
  }
  if (stage == BodyStage::final && dt > 0.0)
    for (auto& body : s.bodies) {
      body.acceleration = (body.state.velocity - body.start.velocity) / dt;
      body.angular_acceleration = (body.state.angular_velocity - body.start.angular_velocity) / dt;
    }
  auto& p = s.particles;
  bodies::place_body_particles<Dim>(s.bodies, p.id, p.kind, p.position, p.velocity);
  if (const auto* periodic = m.periodic()) boundaries::wrap_positions<Dim>(*periodic, Kind::body, p.kind, p.position);
}

template <int Dim>
void restore_bodies(State<Dim>& s) {
  for (auto& body : s.bodies) {
    body.state = body.start;
    if (body.coupled()) s.bullet->set_state(body.bullet_index, body.start);
  }
}

template void move_bodies(State<2>&, const Methods<2>&, double, BodyStage);
template void restore_bodies(State<2>&);
template void move_bodies(State<3>&, const Methods<3>&, double, BodyStage);
template void restore_bodies(State<3>&);

}  // namespace impulse::passes
