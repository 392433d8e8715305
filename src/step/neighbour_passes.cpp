#include <algorithm>
#include <cmath>

#include "impulse/boundaries/periodic.hpp"
#include "impulse/step/passes.hpp"

namespace impulse::passes {

template <int Dim>
void refresh_neighbours(State<Dim>& s, const Methods<Dim>& m) {
  const auto& p = s.particles;
  double speed2 = 0.0, accel2 = 0.0;
  const auto n = static_cast<std::int64_t>(p.size());
  const bool have_rates = p.acceleration.size() == p.size();
#pragma omp parallel for reduction(max : speed2, accel2) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    speed2 = std::max(speed2, p.velocity[i].squaredNorm());
    if (have_rates) accel2 = std::max(accel2, p.acceleration[i].squaredNorm());
  }
  // Bound on the coming step's displacement, with room for dt to grow by half.
  const double dt = 1.5 * s.last_dt;
  // Shifting moves a particle by at most A h U_max dt |grad C|, with h |grad C| below 2.
  const double shifting = m.settings.particle_shifting;
  const double coming = dt * std::sqrt(speed2) * (1.0 + 2.0 * shifting) + 0.5 * dt * dt * std::sqrt(accel2);
  if (s.neighbours.needs_rebuild(p.position, coming)) rebuild_neighbours(s);
}

template <int Dim>
void rebuild_neighbours(State<Dim>& s) {
  const auto order = s.neighbours.cell_order(s.particles.position);
  s.particles.permute(order);
  s.neighbours.build(s.particles.position);
}

template <int Dim>
void wrap_periodic_positions(State<Dim>& s, const Methods<Dim>& m) {
  if (const auto* periodic = m.periodic())
    boundaries::wrap_positions<Dim>(*periodic, Kind::fluid, s.particles.kind, s.particles.position);
}

template void refresh_neighbours(State<2>&, const Methods<2>&);
template void rebuild_neighbours(State<2>&);
template void wrap_periodic_positions(State<2>&, const Methods<2>&);
template void refresh_neighbours(State<3>&, const Methods<3>&);
template void rebuild_neighbours(State<3>&);
template void wrap_periodic_positions(State<3>&, const Methods<3>&);

}  // namespace impulse::passes
