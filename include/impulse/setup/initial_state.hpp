#pragma once
// Set-up of a scene's initial state, apart from the stepping core: the fluid lattice and the
// wall and body particles with their hydrostatic start, the rigid bodies, and the Bullet world
// when a body is coupled (bodies/bullet_setup.hpp). Throws InputError for a scene that cannot
// start (an initial pressure the equation of state cannot give, a body that starts in a wall).
#include <memory>
#include <vector>

#include "impulse/bodies/body.hpp"
#include "impulse/bodies/bullet_world.hpp"
#include "impulse/fluid/eos_tait.hpp"
#include "impulse/particles.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse::setup {

template <int Dim>
struct InitialState {
  ParticleSet<Dim> particles;
  std::vector<bodies::Body<Dim>> bodies;
  std::unique_ptr<bodies::BulletWorld<Dim>> bullet;  // only when a body is coupled
};

template <int Dim>
InitialState<Dim> initial_state(const Settings<Dim>& settings);

// The axis of gravity's largest component among the axes that are not periodic (a periodic axis
// has no free surface to measure a depth from; the last axis when no component is non-zero) and
// the sign of "up" along it: depths for the hydrostatic start are measured along it.
template <int Dim>
std::pair<int, double> vertical_axis(const Vec<Dim>& gravity, const std::array<bool, Dim>& periodic);

}  // namespace impulse::setup
