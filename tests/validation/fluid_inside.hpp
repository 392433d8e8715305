#pragma once
// Validation helper: how many fluid particles lie inside a body's shape now.
#include "impulse/simulation.hpp"

namespace impulse::validation {

inline std::size_t fluid_inside(const Simulation<2>& sim, const bodies::Body& body, const bodies::Shape& shape) {
  std::size_t inside = 0;
  const auto& p = sim.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != Kind::fluid) continue;
    // Back to the body frame, then test against the shape as given at t = 0.
    const Vec<2> local = bodies::rotation(-body.state.angle) * (p.position[i] - body.state.centre) + body.initial.centre;
    inside += bodies::contains(shape, local);
  }
  return inside;
}

}  // namespace impulse::validation
