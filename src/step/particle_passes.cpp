// The passes over the particles after the update: time step, health check, clock, density
// filter, shifting, removal.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "impulse/errors.hpp"
#include "impulse/fluid/particle_shifting.hpp"
#include "impulse/integrators/time_step.hpp"
#include "impulse/parallel.hpp"
#include "impulse/step/passes.hpp"

namespace impulse::passes {

using parallel::first_where;

template <int Dim>
double next_time_step(const State<Dim>& s, const Methods<Dim>& m) {
  const auto& p = s.particles;
  return integrators::time_step<Dim>(m.settings, p.kind, p.acceleration, p.sound_speed, p.viscous_signal);
}

template <int Dim>
void check_health(State<Dim>& s, const Methods<Dim>& m) {
  auto& p = s.particles;
  const double rho0 = m.eos.reference_density;
  const auto& domain = m.settings.domain;
  auto finite = [&](std::size_t i) {
    return p.position[i].allFinite() && p.velocity[i].allFinite() && std::isfinite(p.density[i]);
  };
  auto deviation = [&](std::size_t i) { return std::abs(p.density[i] / rho0 - 1.0); };
  auto unhealthy = [&](std::size_t i) {
    const bool fluid_in_domain = p.kind[i] == Kind::fluid && domain.contains(p.position[i]);
    return !finite(i) || (fluid_in_domain && deviation(i) > m.settings.density_band);
  };
  const std::size_t i = first_where(p.size(), unhealthy);
  if (i == p.size()) return;
  std::ostringstream message;
  message << "step " << s.steps + 1 << " (t = " << s.time + s.dt << " s): particle id " << p.id[i] << " ("
          << kind_name(p.kind[i]) << ") at (" << p.position[i].transpose() << ") m ";
  if (!finite(i))
    message << "has a non-finite position, velocity or density";
  else
    message << "has density " << p.density[i] << " kg/m^3, " << deviation(i) * 100.0 << " % from rho0 = " << rho0
            << " (limit /limits/density_band = " << m.settings.density_band * 100.0 << " %)";
  message << "; the particles are left at the start of the step";
  s.step_start.restore(p);
  restore_bodies(s);
  throw SimulationError(message.str());
}

template <int Dim>
void advance_clock(State<Dim>& s) {
  s.time += s.dt;
  s.last_dt = s.dt;
  ++s.steps;
  for (auto& body : s.bodies) bodies::apply_stop_condition(body, s.time);
}

template <int Dim>
void filter_density_if_due(State<Dim>& s, const Methods<Dim>& m) {
  const auto* shepard = std::get_if<fluid::ShepardFilter>(&m.density_filter);
  if (!shepard || s.steps % shepard->every != 0) return;
  auto& p = s.particles;
  auto& filtered = s.scratch.filtered_density;
  filtered.resize(p.size());
  std::visit(
      [&](const auto& kernel, const auto& space) {
        fluid::shepard_filter<Dim>(kernel, space, s.neighbours, p.position, p.mass, p.kind, p.density, filtered);
      },
      m.kernel, m.space);
  p.density.swap(filtered);
  s.rates_current = false;
}

template <int Dim>
void shift_particles(State<Dim>& s, const Methods<Dim>& m) {
  auto& p = s.particles;
  double largest_speed2 = 0.0;
  const auto n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for reduction(max : largest_speed2) schedule(static)
  for (std::int64_t a = 0; a < n; ++a)
    if (p.kind[a] == Kind::fluid) largest_speed2 = std::max(largest_speed2, p.velocity[a].squaredNorm());
  const double diffusion_length2 =
      m.settings.particle_shifting * m.settings.smoothing_length() * std::sqrt(largest_speed2) * s.dt;
  auto& shift = s.scratch.shift;
  shift.resize(p.size());
  std::visit(
      [&](const auto& kernel, const auto& space) {
        fluid::particle_shifts<Dim>(kernel, space, s.neighbours, p.position, p.mass, p.density, p.kind,
                                    diffusion_length2, shift);
      },
      m.kernel, m.space);
#pragma omp parallel for schedule(static)
  for (std::int64_t a = 0; a < n; ++a) p.position[a] += shift[a];
  wrap_periodic_positions(s, m);
  s.rates_current = false;
}

template <int Dim>
void remove_escaped_particles(State<Dim>& s, const Methods<Dim>& m) {
  const auto& p = s.particles;
  auto escaped = [&](std::size_t i) { return p.kind[i] == Kind::fluid && !m.settings.domain.contains(p.position[i]); };
  if (first_where(p.size(), escaped) == p.size()) return;  // the common case: nothing allocated
  // The kept particles in their order: each one's new index is the number kept before it.
  const auto n = static_cast<std::int64_t>(p.size());
  std::vector<std::uint32_t> kept_through(p.size());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) kept_through[i] = escaped(static_cast<std::size_t>(i)) ? 0 : 1;
  parallel::inclusive_scan(std::span<std::uint32_t>(kept_through));
  const std::uint32_t kept = kept_through.back();
  std::vector<std::uint32_t> order(kept);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i)
    if (!escaped(static_cast<std::size_t>(i))) order[kept_through[i] - 1] = static_cast<std::uint32_t>(i);
  s.removed += static_cast<std::int64_t>(p.size() - kept);
  s.particles.permute(order);  // every reordered field of the registry (particles.hpp)
}

template double next_time_step(const State<2>&, const Methods<2>&);
template void check_health(State<2>&, const Methods<2>&);
template void advance_clock(State<2>&);
template void filter_density_if_due(State<2>&, const Methods<2>&);
template void shift_particles(State<2>&, const Methods<2>&);
template void remove_escaped_particles(State<2>&, const Methods<2>&);
template double next_time_step(const State<3>&, const Methods<3>&);
template void check_health(State<3>&, const Methods<3>&);
template void advance_clock(State<3>&);
template void filter_density_if_due(State<3>&, const Methods<3>&);
template void shift_particles(State<3>&, const Methods<3>&);
template void remove_escaped_particles(State<3>&, const Methods<3>&);

}  // namespace impulse::passes
