#include "impulse/simulation.hpp"

#include "impulse/boundaries/wall_leaks.hpp"
#include "impulse/fluid/velocity_gradient.hpp"
#include "impulse/integrators/sequences.hpp"
#include "impulse/integrators/time_step.hpp"
#include "impulse/step/passes.hpp"

namespace impulse {

template <int Dim>
Simulation<Dim>::Simulation(const Settings<Dim>& settings) : Simulation(settings, setup::initial_state(settings)) {}

// The neighbour list covers the domain and every particle; periodic axes span the period itself,
// not the walls' extent. Its reach is the kernel's support plus the skin.
template <int Dim>
Simulation<Dim>::Simulation(const Settings<Dim>& settings, setup::InitialState<Dim> initial)
    : settings_(settings), methods_(make_methods(settings_)) {
  state_.particles = std::move(initial.particles);
  state_.bodies = std::move(initial.bodies);
  state_.bullet = std::move(initial.bullet);
  Vec<Dim> lower = settings_.domain.min, upper = settings_.domain.max;
  for (const auto& x : state_.particles.position) {
    lower = lower.cwiseMin(x);
    upper = upper.cwiseMax(x);
  }
  const double support = settings_.support_radius();
  const double skin = settings_.neighbour_skin_width();
  if (const auto* periodic = methods_.periodic()) {
    for (int d = 0; d < Dim; ++d)
      if (periodic->axis[d]) lower[d] = settings_.domain.min[d], upper[d] = settings_.domain.max[d];
    state_.neighbours = NeighbourList<Dim>(*periodic, lower, upper, support, skin);
  } else {
    state_.neighbours = NeighbourList<Dim>(lower, upper, support, skin);
  }
  state_.neighbours.use_vector_search(settings_.vector_pair_passes);
  auto& p = state_.particles;
  fluid::apply_equation_of_state(methods_.eos, p.density, p.pressure, p.sound_speed);
  stages_ = integrators::step_stages(state_, methods_);
}

template <int Dim>
void Simulation<Dim>::step() {
  run_stages(stages_, timers_, trace_);
}

template <int Dim>
double Simulation<Dim>::initial_time_step_estimate() const {
  return integrators::first_time_step_estimate(settings_);
}

template <int Dim>
std::size_t Simulation<Dim>::fluid_inside_walls() const {
  const auto& p = state_.particles;
  return boundaries::fluid_inside_walls<Dim>(settings_.walls, settings_.periodic, settings_.particle_spacing,
                                             p.position, p.kind);
}

template <int Dim>
std::size_t Simulation<Dim>::fluid_inside_bodies() const {
  const auto& p = state_.particles;
  std::size_t inside = 0;
  for (std::size_t b = 0; b < state_.bodies.size(); ++b)
    inside += bodies::fluid_inside<Dim>(state_.bodies[b], settings_.bodies[b].shape, p.position, p.kind,
                                        0.5 * settings_.particle_spacing, methods_.space);
  return inside;
}

template <int Dim>
std::vector<double> Simulation<Dim>::vorticity() {
  return timers_.time("vorticity", [&] {
    passes::refresh_neighbours(state_, methods_);  // the list may be stale after the last step's motion
    passes::velocity_gradient<Dim>(state_, methods_, state_.particles.velocity, methods_.corrected());
    std::vector<double> omega(state_.particles.size());
    if constexpr (Dim == 2)
      fluid::vorticity_2d(state_.scratch.velocity_gradient, omega);
    else
      fluid::vorticity_magnitude_3d(state_.scratch.velocity_gradient, omega);
    return omega;
  });
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace impulse
