#include "impulse/setup/initial_state.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "impulse/bodies/bullet_setup.hpp"
#include "impulse/errors.hpp"
#include "impulse/grid_index.hpp"
#include "impulse/scene/lattice.hpp"

namespace impulse::setup {

template <int Dim>
std::pair<int, double> vertical_axis(const Vec<Dim>& gravity, const std::array<bool, Dim>& periodic) {
  int axis = Dim - 1;
  double largest = 0.0;
  for (int d = 0; d < Dim; ++d)
    if (!periodic[d] && std::abs(gravity[d]) > largest) axis = d, largest = std::abs(gravity[d]);
  return {axis, gravity[axis] > 0.0 ? -1.0 : 1.0};
}

namespace {

// Fluid on its lattice, walls around it; every particle starts at the hydrostatic density of
// its depth below the free surface of its column (along gravity), so still water starts still.
// Mass = initial density x dp^Dim: the lattice then sums to that density.
template <int Dim>
ParticleSet<Dim> create_particles(const Settings<Dim>& s, const fluid::TaitEquationOfState& eos,
                                  std::vector<bodies::Body<Dim>>& bodies) {
  const double dp = s.particle_spacing;
  const auto walls = scene::wall_points(s);
  const auto fluid = scene::fluid_points(s, walls);
  const auto [vertical, up] = vertical_axis<Dim>(s.gravity, s.periodic);
  const double g = std::max(0.0, -up * s.gravity[vertical]);
  auto height = [&, vertical = vertical, up = up](const Vec<Dim>& x) { return up * x[vertical]; };

  // A column is a cell of the lattice across gravity (a strip in 2D, a square prism in 3D).
  using Column = std::array<long long, Dim - 1>;
  auto column = [&, vertical = vertical](const Vec<Dim>& x) {
    Column c{};
    for (int d = 0, k = 0; d < Dim; ++d)
      if (d != vertical) c[k++] = static_cast<long long>(std::floor((x[d] - s.domain.min[d]) / dp));
    return c;
  };
  std::map<Column, double> surface;  // column -> free-surface height
  for (const auto& x : fluid.position) {
    auto [it, fresh] = surface.try_emplace(column(x), height(x) + 0.5 * dp);
    if (!fresh) it->second = std::max(it->second, height(x) + 0.5 * dp);
  }
  int widest = 0;
  for (const auto& w : s.walls) widest = std::max(widest, w.layers);
  // The highest surface among the columns within `window` of x's (wall and body particles
  // stand beside the water, not under it).
  auto hydrostatic_density = [&](const Vec<Dim>& x, int window) {
    double level = -std::numeric_limits<double>::infinity();
    Column first = column(x), last = first;
    for (int d = 0; d < Dim - 1; ++d) first[d] -= window, last[d] += window;
    Column c = first;
    do {
      if (auto it = surface.find(c); it != surface.end()) level = std::max(level, it->second);
    } while (next_index(c, first, last));
    const double p = std::isfinite(level) ? std::max(0.0, s.reference_density * g * (level - height(x))) : 0.0;
    return eos.density_at(eos.background_pressure + p);
  };

  ParticleSet<Dim> particles;
  const double cell_volume = std::pow(dp, Dim);
  for (std::size_t i = 0; i < fluid.position.size(); ++i) {
    const double given = fluid.pressure[i];
    const double rho =
        std::isnan(given) ? hydrostatic_density(fluid.position[i], 0) : eos.density_at(eos.background_pressure + given);
    if (!(rho > 0.0))
      throw InputError(s.file, "/fluid",
                       "the initial pressure " + std::to_string(given) + " Pa at " +
                           scene::coordinates(fluid.position[i]) +
                           " is below what the equation of state can give (-B)");
    particles.add(fluid.position[i], fluid.velocity[i], rho, rho * cell_volume, Kind::fluid);
  }
  for (const auto& x : walls) {
    const double rho = hydrostatic_density(x, widest + 2);
    particles.add(x, Vec<Dim>::Zero(), rho, rho * cell_volume, Kind::wall);
  }
  for (const auto& spec : s.bodies) {
    bodies.push_back(bodies::make_body(spec, dp, static_cast<std::int64_t>(particles.size())));
    const auto& body = bodies.back();
    for (const auto& offset : body.particle_offsets) {
      const Vec<Dim> x = bodies::point_position(body.state, offset);
      const double rho = hydrostatic_density(x, spec.layers + 2);
      particles.add(x, bodies::point_velocity(body.state, x), rho, rho * cell_volume, Kind::body);
    }
  }
  return particles;
}

}  // namespace

template <int Dim>
InitialState<Dim> initial_state(const Settings<Dim>& settings) {
  const fluid::TaitEquationOfState eos{settings.reference_density, settings.sound_speed, settings.gamma,
                                       settings.background_pressure};
  InitialState<Dim> out;
  out.particles = create_particles(settings, eos, out.bodies);
  out.bullet = bodies::make_bullet_world(settings, out.bodies);
  return out;
}

template std::pair<int, double> vertical_axis<2>(const Vec<2>&, const std::array<bool, 2>&);
template std::pair<int, double> vertical_axis<3>(const Vec<3>&, const std::array<bool, 3>&);
template InitialState<2> initial_state(const Settings<2>&);
template InitialState<3> initial_state(const Settings<3>&);

}  // namespace impulse::setup
