#include "impulse/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include "impulse/boundaries/dynamic_boundary.hpp"
#include "impulse/boundaries/wall_leaks.hpp"
#include "impulse/errors.hpp"
#include "impulse/fluid/lo_shao_corrected.hpp"
#include "impulse/fluid/particle_shifting.hpp"
#include "impulse/fluid/rates.hpp"
#include "impulse/fluid/velocity_gradient.hpp"
#include "impulse/integrators/time_step.hpp"
#include "impulse/scene/geometry.hpp"

namespace impulse {

namespace {

template <class... Fs>
struct overloaded : Fs... {
  using Fs::operator()...;
};

fluid::AnyViscosity make_viscosity(const Settings<2>& s) {
  const fluid::LaminarViscosity laminar{s.kinematic_viscosity, s.smoothing_length()};
  if (s.viscosity != fluid::ViscosityModel::artificial && s.laminar_form == fluid::LaminarForm::stress) {
    fluid::SpsConstants sps = s.sps;
    if (s.viscosity == fluid::ViscosityModel::laminar) sps.smagorinsky = sps.blin = 0.0;
    return fluid::StressViscosity{s.kinematic_viscosity, sps};
  }
  switch (s.viscosity) {
    case fluid::ViscosityModel::laminar: return laminar;
    case fluid::ViscosityModel::laminar_sps: return fluid::LaminarSpsViscosity{laminar, s.sps};
    case fluid::ViscosityModel::artificial: break;
  }
  return fluid::ArtificialViscosity{s.artificial_alpha, s.smoothing_length()};
}

std::variant<fluid::NoCorrection, fluid::CorrectViscous, fluid::CorrectAll> make_correction(const Settings<2>& s) {
  switch (s.correction) {
    case fluid::CorrectionMode::viscous: return fluid::CorrectViscous{};
    case fluid::CorrectionMode::all: return fluid::CorrectAll{};
    case fluid::CorrectionMode::none: break;
  }
  return fluid::NoCorrection{};
}

fluid::AnyDensityFilter make_density_filter(const Settings<2>& s) {
  if (s.density_filter == DensityFilterType::shepard) return fluid::ShepardFilter{s.density_filter_every};
  return fluid::NoDensityFilter{};
}

template <int Dim>
std::variant<integrators::PredictorCorrector, integrators::Verlet<Dim>, integrators::KickDriftKick> make_integrator(
    const Settings<Dim>& s) {
  if (s.integrator == IntegratorType::verlet) return integrators::Verlet<Dim>(s.verlet_euler_every);
  if (s.integrator == IntegratorType::kick_drift_kick) return integrators::KickDriftKick{};
  return integrators::PredictorCorrector{};
}

template <int Dim>
std::variant<boundaries::OpenSpace<Dim>, boundaries::PeriodicSpace<Dim>> make_space(const Settings<Dim>& s) {
  bool any = false;
  for (bool p : s.periodic) any = any || p;
  if (!any) return boundaries::OpenSpace<Dim>{};
  return boundaries::PeriodicSpace<Dim>{s.domain.min, s.domain.max - s.domain.min, s.periodic};
}

// The lowest index i < n with found(i), or n: searched on all threads, the same answer for any
// thread count (a min-reduction).
template <class Predicate>
std::size_t first_where(std::size_t n, Predicate&& found) {
  const auto count = static_cast<std::int64_t>(n);
  std::int64_t first = count;
#pragma omp parallel for reduction(min : first) schedule(static)
  for (std::int64_t i = 0; i < count; ++i)
    if (found(static_cast<std::size_t>(i))) first = std::min(first, i);
  return static_cast<std::size_t>(first);
}

}  // namespace

template <int Dim>
fluid::AnyDensityDiffusion make_diffusion(const Settings<Dim>& s) {
  using Diffusion = fluid::AnyDensityDiffusion;
  if (s.density_diffusion <= 0.0) return Diffusion(fluid::NoDensityDiffusion{});
  const double h = s.smoothing_length();
  const fluid::MolteniColagrossiDiffusion plain{s.density_diffusion * h * s.sound_speed};
  if (s.density_diffusion_form == DensityDiffusionForm::molteni_colagrossi) return Diffusion(plain);
  fluid::FourtakasDiffusion fourtakas{plain, s.reference_density,
                                      s.gamma / (s.sound_speed * s.sound_speed), 1.0 / s.gamma, {}};
  for (int d = 0; d < Dim; ++d) fourtakas.gravity[static_cast<std::size_t>(d)] = s.gravity[d];
  return Diffusion(fourtakas);
}

template <int Dim>
Simulation<Dim>::Simulation(const Settings<Dim>& settings)
    : settings_(settings),
      eos_{settings.reference_density, settings.sound_speed, settings.gamma, settings.background_pressure},
      kernel_(make_kernel<Dim>(settings.kernel, settings.smoothing_length())),
      viscosity_(make_viscosity(settings)),
      correction_(make_correction(settings)),
      space_(make_space(settings)),
      diffusion_(make_diffusion(settings)),
      density_filter_(make_density_filter(settings)),
      integrator_(make_integrator(settings)) {
  create_particles();
  Vec<Dim> lower = settings_.domain.min, upper = settings_.domain.max;
  for (const auto& x : particles_.position) {
    lower = lower.cwiseMin(x);
    upper = upper.cwiseMax(x);
  }
  const double support = std::visit([](const auto& k) { return k.support_radius(); }, kernel_);
  const double skin = settings_.neighbour_skin * settings_.smoothing_length();
  if (const auto* periodic = std::get_if<boundaries::PeriodicSpace<Dim>>(&space_)) {
    for (int d = 0; d < Dim; ++d)  // the period itself, not the walls' extent
      if (periodic->axis[d]) lower[d] = settings_.domain.min[d], upper[d] = settings_.domain.max[d];
    neighbours_ = NeighbourList<Dim>(*periodic, lower, upper, support, skin);
  } else {
    neighbours_ = NeighbourList<Dim>(lower, upper, support, skin);
  }
  fluid::apply_equation_of_state(eos_, particles_.density, particles_.pressure, particles_.sound_speed);
}

// Fluid on its lattice, walls around it; every particle starts at the hydrostatic density of
// its depth below the free surface of its column (gravity's vertical component), so still
// water starts still. Mass = initial density x dp^Dim: the lattice then sums to that density.
template <int Dim>
void Simulation<Dim>::create_particles() {
  const double dp = settings_.particle_spacing;
  const auto walls = scene::wall_points(settings_);
  const auto fluid = scene::fluid_points(settings_, walls);

  auto column = [&](double x) { return static_cast<long long>(std::floor((x - settings_.domain.min.x()) / dp)); };
  std::map<long long, double> surface;  // column -> free-surface height
  for (const auto& x : fluid.position) {
    auto [it, fresh] = surface.try_emplace(column(x.x()), x.y() + 0.5 * dp);
    if (!fresh) it->second = std::max(it->second, x.y() + 0.5 * dp);
  }
  int widest = 0;
  for (const auto& w : settings_.walls) widest = std::max(widest, w.layers);
  const double g = std::max(0.0, -settings_.gravity.y());
  auto hydrostatic_density = [&](const Vec<2>& x, int window) {
    double level = -std::numeric_limits<double>::infinity();
    for (long long c = column(x.x()) - window; c <= column(x.x()) + window; ++c)
      if (auto it = surface.find(c); it != surface.end()) level = std::max(level, it->second);
    const double p = std::isfinite(level) ? std::max(0.0, settings_.reference_density * g * (level - x.y())) : 0.0;
    return eos_.density_at(eos_.background_pressure + p);
  };
  const double cell_volume = std::pow(dp, Dim);
  for (std::size_t i = 0; i < fluid.position.size(); ++i) {
    const double given = fluid.pressure[i];
    const double rho = std::isnan(given) ? hydrostatic_density(fluid.position[i], 0)
                                         : eos_.density_at(eos_.background_pressure + given);
    if (!(rho > 0.0))
      throw InputError(settings_.file, "/fluid", "the initial pressure " + std::to_string(given) + " Pa at (" +
                                                     std::to_string(fluid.position[i].x()) + ", " +
                                                     std::to_string(fluid.position[i].y()) +
                                                     ") is below what the equation of state can give (-B)");
    particles_.add(fluid.position[i], fluid.velocity[i], rho, rho * cell_volume, Kind::fluid);
  }
  for (const auto& x : walls) {
    const double rho = hydrostatic_density(x, widest + 2);
    particles_.add(x, Vec<Dim>::Zero(), rho, rho * cell_volume, Kind::wall);
  }
  for (const auto& spec : settings_.bodies) {
    bodies_.push_back(bodies::make_body(spec, dp, static_cast<std::int64_t>(particles_.size())));
    const auto& body = bodies_.back();
    for (const auto& offset : body.particle_offsets) {
      const Vec<Dim> x = bodies::point_position(body.state, offset);
      const double rho = hydrostatic_density(x, spec.layers + 2);
      particles_.add(x, bodies::point_velocity(body.state, x), rho, rho * cell_volume, Kind::body);
    }
  }
  create_bullet_world();
}

// Bullet only when a body is coupled: the walls become static slabs, coupled bodies dynamic
// prisms. Collision margin 0.1 dp; contact surfaces dp/2 out from the geometric ones (see
// BulletWorld), so a body resting on a wall leaves one row of fluid room between them.
template <int Dim>
void Simulation<Dim>::create_bullet_world() {
  bool any_coupled = false;
  for (const auto& body : bodies_) any_coupled = any_coupled || body.coupled();
  if (!any_coupled) return;
  const double dp = settings_.particle_spacing;
  bullet_ = std::make_unique<bodies::BulletWorld>(settings_.gravity, 0.1 * dp, 0.5 * dp);
  for (const auto& wall : settings_.walls) {
    const double thickness = std::max(0.05, wall.layers * dp);
    const auto slabs = wall.tank ? bodies::tank_slabs(wall.tank->min, wall.tank->max, thickness)
                                 : bodies::polyline_slabs(wall.polyline, wall.solid_on_right, thickness);
    for (const auto& slab : slabs) bullet_->add_static_box(slab.centre, slab.angle, slab.half_size);
  }
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    if (const auto* coupled = std::get_if<bodies::Coupled>(&bodies_[b].motion))
      bodies_[b].bullet_index = bullet_->add_body(settings_.bodies[b].shape, bodies_[b].state, *coupled);
  // A coupled body that starts inside a contact surface is thrown out by Bullet at the first
  // step and crushes the fluid around it: refuse it with the room it needs.
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    if (!bodies_[b].coupled()) continue;
    const double overlap = bullet_->deepest_overlap(bodies_[b].bullet_index);
    if (overlap > 0.05 * dp) {
      char what[400];
      std::snprintf(what, sizeof what,
                    "body \"%s\" starts %.4g m too close to a wall or another body: coupled bodies touch a spacing "
                    "(dp = %g m) short of walls and of each other (their contact surfaces lie dp/2 out), so "
                    "move it at least %.4g m further away",
                    bodies_[b].name.c_str(), overlap, dp, overlap);
      throw InputError(settings_.file, "/bodies/" + std::to_string(b), what);
    }
  }
}

template <int Dim>
Simulation<Dim>::~Simulation() = default;

template <int Dim>
std::size_t Simulation<Dim>::fluid_inside_walls() const {
  return boundaries::fluid_inside_walls(settings_.walls, settings_.particle_spacing, particles_.position,
                                        particles_.kind);
}

template <int Dim>
std::size_t Simulation<Dim>::fluid_inside_bodies() const {
  std::size_t inside = 0;
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    inside += bodies::fluid_inside(bodies_[b], settings_.bodies[b].shape, particles_.position, particles_.kind,
                                   0.5 * settings_.particle_spacing);
  return inside;
}

template <int Dim>
double Simulation<Dim>::initial_time_step_estimate() const {
  const double h = settings_.smoothing_length();
  double dt = h / settings_.sound_speed;
  if (settings_.gravity.norm() > 0.0) dt = std::min(dt, std::sqrt(h / settings_.gravity.norm()));
  return settings_.fixed_time_step ? *settings_.fixed_time_step : settings_.cfl * dt;
}

// ---------------------------------------------------------------------------------------
// One time step.
template <int Dim>
void Simulation<Dim>::step() {
  timers_.time(pass::neighbours, [&] { refresh_neighbours(); });
  step_start_.save(particles_);
  for (auto& body : bodies_) body.start = body.state;
  if (!rates_current_) compute_rates();  // rates at t^n (and the fluid's load on the bodies)
  const double dt = next_time_step();
  std::visit(overloaded{[&](integrators::PredictorCorrector&) { advance_predictor_corrector(dt); },
                        [&](integrators::Verlet<Dim>& verlet) { advance_verlet(verlet, dt); },
                        [&](integrators::KickDriftKick&) { advance_kick_drift_kick(dt); }},
             integrator_);
  check_health(dt);  // rolls back and throws on NaN or density out of band
  time_ += dt;
  last_dt_ = dt;
  ++steps_;
  for (auto& body : bodies_) bodies::apply_stop_condition(body, time_);
  bool filtered = false;
  timers_.time(pass::density_filter, [&] { filtered = filter_density_if_due(); });
  if (settings_.particle_shifting > 0.0) timers_.time(pass::particle_shifting, [&] { shift_particles(dt); });
  if (filtered || settings_.particle_shifting > 0.0) rates_current_ = false;
  timers_.time(pass::removal, [&] { remove_escaped_particles(); });
}

template <int Dim>
void Simulation<Dim>::advance_predictor_corrector(double dt) {
  using integrators::PredictorCorrector;
  timers_.time(pass::integration, [&] {
    PredictorCorrector::predict<Dim>(step_start_, particles_.kind, density_rate_, acceleration_, dt,
                                     particles_.position, particles_.velocity, particles_.density);
    boundaries::clamp_wall_density(particles_.kind, eos_.reference_density, particles_.density);
    wrap_periodic_positions();
  });
  move_bodies(0.5 * dt, BodyStage::predictor);
  compute_rates();  // rates at t^{n+1/2}
  timers_.time(pass::integration, [&] {
    PredictorCorrector::correct<Dim>(step_start_, particles_.kind, density_rate_, acceleration_, dt,
                                     particles_.position, particles_.velocity, particles_.density);
    boundaries::clamp_wall_density(particles_.kind, eos_.reference_density, particles_.density);
    wrap_periodic_positions();
  });
  move_bodies(dt, BodyStage::final);  // with the load at t^{n+1/2}, as the fluid's corrector
}

// Kick, drift half, continuity at the half step, drift half, then the momentum sweep at the end
// of the step, whose accelerations finish this step and start the next (integrators/kick_drift_kick.hpp).
// The bodies move with the load of the step's start: half a step (explicit estimate) before the
// continuity sweep, the full step (Bullet) before the momentum sweep.
template <int Dim>
void Simulation<Dim>::advance_kick_drift_kick(double dt) {
  using integrators::KickDriftKick;
  timers_.time(pass::integration, [&] {
    KickDriftKick::kick_and_drift<Dim>(particles_.kind, acceleration_, dt, particles_.position, particles_.velocity);
    wrap_periodic_positions();
  });
  move_bodies(0.5 * dt, BodyStage::predictor);
  compute_density_rate();
  timers_.time(pass::integration, [&] {
    KickDriftKick::density_and_drift<Dim>(particles_.kind, density_rate_, dt, particles_.density, particles_.position,
                                          particles_.velocity);
    boundaries::clamp_wall_density(particles_.kind, eos_.reference_density, particles_.density);
    wrap_periodic_positions();
  });
  move_bodies(dt, BodyStage::final);
  compute_rates();  // a^{n+1} with v^{n+1/2}, and the fluid's load on the bodies
  timers_.time(pass::integration, [&] { KickDriftKick::kick<Dim>(particles_.kind, acceleration_, dt, particles_.velocity); });
  rates_current_ = true;
}

template <int Dim>
void Simulation<Dim>::advance_verlet(integrators::Verlet<Dim>& verlet, double dt) {
  timers_.time(pass::integration, [&] {
    verlet.advance(step_start_, particles_.kind, density_rate_, acceleration_, dt, particles_.position,
                   particles_.velocity, particles_.density);
    boundaries::clamp_wall_density(particles_.kind, eos_.reference_density, particles_.density);
    wrap_periodic_positions();
  });
  move_bodies(dt, BodyStage::final);
}

// Prescribed bodies follow their laws. Coupled bodies: the predictor stage estimates the
// half-step state explicitly from the load at t^n (no contacts); the final stage gives Bullet
// the load of the last rate evaluation (t^{n+1/2} with the predictor-corrector, so the body
// gets exactly the opposite of what the fluid got) plus gravity, and takes one Bullet step of
// dt from the state at t^n. Then the body particles follow their bodies.
template <int Dim>
void Simulation<Dim>::move_bodies(double dt, BodyStage stage) {
  if (bodies_.empty()) return;
  timers_.time(pass::bodies, [&] {
    for (auto& body : bodies_) {
      if (!body.coupled())
        body.state = bodies::prescribed_state(body, time_, dt);
      else if (stage == BodyStage::predictor)
        body.state = bodies::predicted_coupled_state(body, settings_.gravity, dt);
      else
        bullet_->apply_load(body.bullet_index, body.fluid_force, body.fluid_torque);
    }
    if (bullet_ && stage == BodyStage::final) {
      bullet_->step(dt);
      for (auto& body : bodies_)
        if (body.coupled()) body.state = bullet_->state(body.bullet_index);
    }
    if (stage == BodyStage::final && dt > 0.0)
      for (auto& body : bodies_) {
        body.acceleration = (body.state.velocity - body.start.velocity) / dt;
        body.angular_acceleration = (body.state.angular_velocity - body.start.angular_velocity) / dt;
      }
    bodies::place_body_particles(bodies_, particles_.id, particles_.kind, particles_.position, particles_.velocity);
  });
}

template <int Dim>
void Simulation<Dim>::restore_bodies() {
  for (auto& body : bodies_) {
    body.state = body.start;
    if (body.coupled()) bullet_->set_state(body.bullet_index, body.start);
  }
}
// ---------------------------------------------------------------------------------------

template <int Dim>
void Simulation<Dim>::refresh_neighbours() {
  double speed2 = 0.0, accel2 = 0.0;
  const auto n = static_cast<std::int64_t>(particles_.size());
  const bool have_rates = acceleration_.size() == particles_.size();
#pragma omp parallel for reduction(max : speed2, accel2) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    speed2 = std::max(speed2, particles_.velocity[i].squaredNorm());
    if (have_rates) accel2 = std::max(accel2, acceleration_[i].squaredNorm());
  }
  // Bound on the coming step's displacement, with room for dt to grow by half.
  const double dt = 1.5 * last_dt_;
  // Shifting moves a particle by at most A h U_max dt |grad C|, with h |grad C| below 2.
  const double coming = dt * std::sqrt(speed2) * (1.0 + 2.0 * settings_.particle_shifting) + 0.5 * dt * dt * std::sqrt(accel2);
  if (neighbours_.needs_rebuild(particles_.position, coming)) rebuild_neighbours();
}

template <int Dim>
void Simulation<Dim>::rebuild_neighbours() {
  const auto order = neighbours_.cell_order(particles_.position);
  permute(order);
  neighbours_.build(particles_.position);
}

template <int Dim>
void Simulation<Dim>::wrap_periodic_positions() {
  if (const auto* periodic = std::get_if<boundaries::PeriodicSpace<Dim>>(&space_))
    boundaries::wrap_positions<Dim>(*periodic, particles_.kind, particles_.position);
}

template <int Dim>
void Simulation<Dim>::permute(std::span<const std::uint32_t> order) {
  particles_.permute(order);
  if (auto* verlet = std::get_if<integrators::Verlet<Dim>>(&integrator_)) verlet->permute(order);
  if (rates_current_) {  // kick-drift-kick carries the accelerations (and the time-step signal) into the next step
    ParticleSet<Dim>::apply(acceleration_, order);
    ParticleSet<Dim>::apply(viscous_signal_, order);
  }
}

// Equation of state, then what the pair pass needs beyond the particle state (only what the
// scene's options use), then the pair pass itself.
template <int Dim>
void Simulation<Dim>::compute_rates() {
  const std::size_t n = particles_.size();
  density_rate_.resize(n);
  acceleration_.resize(n);
  viscous_signal_.resize(n);
  timers_.time(pass::equation_of_state, [&] {
    fluid::apply_equation_of_state(eos_, particles_.density, particles_.pressure, particles_.sound_speed);
  });
  if (settings_.boundary_pressure == boundaries::BoundaryPressure::extrapolated)
    timers_.time(pass::boundary_pressure, [&] { extrapolate_boundary_pressure(); });
  const RatePasses passes = rate_passes();
  const std::span<const Vec<Dim>> viscous_velocity = velocity_seen_by_viscosity();
  const auto* sps = std::get_if<fluid::LaminarSpsViscosity>(&viscosity_);
  const auto* stress = std::get_if<fluid::StressViscosity>(&viscosity_);
  if (passes.matrices_first) timers_.time(pass::correction_matrices, [&] { compute_correction_matrices(); });
  if (passes.viscous_stress) {
    timers_.time(passes.corrected ? pass::corrected_viscous_stress : pass::viscous_stress, [&] {
      correction_fallbacks_ = compute_velocity_gradient(viscous_velocity, passes.corrected);
      sps_stress_.resize(n);
      if (sps) fluid::viscous_stress<Dim>(0.0, sps->sps, particles_.kind, velocity_gradient_, sps_stress_);
      if (stress)
        fluid::viscous_stress<Dim>(stress->kinematic_viscosity, stress->sps, particles_.kind, velocity_gradient_,
                                   sps_stress_);
    });
  }
  if (passes.fused_lo_shao) correction_matrices_.resize(n);  // before the spans below are taken
  fluid::RatesInput<Dim> in{particles_.position, particles_.velocity, particles_.density, particles_.pressure,
                            particles_.sound_speed, particles_.mass, particles_.kind, viscous_velocity};
  in.correction = correction_matrices_;
  in.sps_stress = sps_stress_;
  const fluid::RatesOutput<Dim> out{density_rate_, acceleration_, viscous_signal_};
  if (passes.fused_lo_shao) {
    const auto& lo_shao = std::get<fluid::LaminarViscosity>(viscosity_);
    timers_.time(pass::corrected_rates, [&] {
      std::visit([&](const auto& kernel, const auto& correction, const auto& space, const auto& diffusion) {
        using Correction = std::decay_t<decltype(correction)>;
        if constexpr (Correction::viscous)
          correction_fallbacks_ = fluid::lo_shao_corrected_rates<Dim, Correction>(
              kernel, lo_shao, space, neighbours_, in, settings_.gravity,
              settings_.correction_min_reciprocal_condition, correction_matrices_, out, diffusion);
      }, kernel_, correction_, space_, diffusion_);
    });
  } else {
    timers_.time(pass::rates, [&] {
      std::visit([&](const auto& kernel, const auto& viscosity, const auto& correction, const auto& space,
                     const auto& diffusion) {
        using Correction = std::decay_t<decltype(correction)>;
        fluid::continuity_and_momentum<Dim, Correction>(kernel, viscosity, space, neighbours_, in, settings_.gravity,
                                                        out, diffusion);
      }, kernel_, viscosity_, correction_, space_, diffusion_);
    });
  }
  if (settings_.body_force[0]) timers_.time(pass::body_force, [&] { add_body_force(); });
  if (!bodies_.empty())
    timers_.time(pass::bodies, [&] {
      bodies::sum_fluid_loads(particles_.id, particles_.kind, particles_.position, particles_.mass, acceleration_,
                              bodies_);
    });
  ++rate_evaluations_;
}

// Wall and body particles take the pressure of the fluid beside them (Adami et al. 2012), with
// the body particles' rigid-body accelerations when there are bodies.
template <int Dim>
void Simulation<Dim>::extrapolate_boundary_pressure() {
  std::span<const Vec<Dim>> acceleration;
  if (!bodies_.empty()) {
    boundary_acceleration_.resize(particles_.size());
    bodies::body_particle_accelerations(bodies_, particles_.id, particles_.kind, particles_.position,
                                        boundary_acceleration_);
    acceleration = boundary_acceleration_;
  }
  std::visit([&](const auto& kernel, const auto& space) {
    boundaries::extrapolate_boundary_pressure<Dim>(kernel, space, neighbours_, eos_, settings_.gravity,
                                                   particles_.position, particles_.kind, acceleration,
                                                   particles_.density, particles_.pressure, particles_.sound_speed);
  }, kernel_, space_);
}

// The continuity sweep of the kick-drift-kick scheme: the density rate at the half step.
template <int Dim>
void Simulation<Dim>::compute_density_rate() {
  density_rate_.resize(particles_.size());
  timers_.time(pass::continuity, [&] {
    const fluid::RatesInput<Dim> in{particles_.position, particles_.velocity, particles_.density, particles_.pressure,
                                    particles_.sound_speed, particles_.mass, particles_.kind, particles_.velocity};
    std::visit([&](const auto& kernel, const auto& space, const auto& diffusion) {
      fluid::continuity<Dim>(kernel, space, neighbours_, in, density_rate_, diffusion);
    }, kernel_, space_, diffusion_);
  });
}

// Serial: a formula object holds its variables, so it is evaluated by one thread.
template <int Dim>
void Simulation<Dim>::add_body_force() {
  formula_arguments_.resize(Dim);
  for (std::size_t a = 0; a < particles_.size(); ++a) {
    if (particles_.kind[a] != Kind::fluid) continue;
    for (int d = 0; d < Dim; ++d) formula_arguments_[d] = particles_.position[a][d];
    for (int d = 0; d < Dim; ++d) acceleration_[a][d] += settings_.body_force[d]->evaluate(formula_arguments_);
  }
}

// The walls' velocity as the viscous terms see it: mirrored through the wall (no slip at its
// surface) when the scene asks for it, the particles' own velocity otherwise (no copy).
template <int Dim>
std::span<const Vec<Dim>> Simulation<Dim>::velocity_seen_by_viscosity() {
  if (!settings_.mirrored_wall_velocity) return particles_.velocity;
  viscous_velocity_.resize(particles_.size());
  timers_.time(pass::wall_velocity, [&] {
    std::visit([&](const auto& kernel, const auto& space) {
      boundaries::mirrored_wall_velocity<Dim>(kernel, space, neighbours_, particles_.position, particles_.velocity,
                                              particles_.kind, viscous_velocity_);
    }, kernel_, space_);
  });
  return viscous_velocity_;
}

template <int Dim>
void Simulation<Dim>::compute_correction_matrices() {
  correction_matrices_.resize(particles_.size());
  correction_fallbacks_ = std::visit([&](const auto& kernel, const auto& space) {
    return fluid::bonet_lok_matrices<Dim>(kernel, space, neighbours_, particles_.position, particles_.mass,
                                          particles_.density, particles_.kind,
                                          settings_.correction_min_reciprocal_condition, correction_matrices_);
  }, kernel_, space_);
}

template <int Dim>
std::vector<double> Simulation<Dim>::vorticity() {
  static_assert(Dim == 2, "vorticity output is 2D (a scalar) so far");
  return timers_.time(pass::vorticity, [&] {
    refresh_neighbours();  // the list may be stale after the last step's motion
    compute_velocity_gradient(particles_.velocity, !std::holds_alternative<fluid::NoCorrection>(correction_));
    std::vector<double> omega(particles_.size());
    fluid::vorticity_2d(velocity_gradient_, omega);
    return omega;
  });
}

// The (corrected) velocity gradient of every particle into velocity_gradient_; returns the
// correction's fallbacks (0 uncorrected).
template <int Dim>
std::int64_t Simulation<Dim>::compute_velocity_gradient(std::span<const Vec<Dim>> velocity, bool corrected) {
  velocity_gradient_.resize(particles_.size());
  if (corrected) correction_matrices_.resize(particles_.size());
  return std::visit([&](const auto& kernel, const auto& space) -> std::int64_t {
    if (corrected)
      return fluid::corrected_velocity_gradient<Dim>(kernel, space, neighbours_, particles_.position, velocity,
                                                     particles_.mass, particles_.density, particles_.kind,
                                                     settings_.correction_min_reciprocal_condition,
                                                     correction_matrices_, velocity_gradient_);
    fluid::velocity_gradient<Dim>(kernel, space, neighbours_, particles_.position, velocity, particles_.mass,
                                  particles_.density, particles_.kind, {}, velocity_gradient_);
    return 0;
  }, kernel_, space_);
}

template <int Dim>
double Simulation<Dim>::next_time_step() const {
  if (settings_.fixed_time_step) return *settings_.fixed_time_step;
  const double nu = settings_.viscosity == fluid::ViscosityModel::artificial ? 0.0 : settings_.kinematic_viscosity;
  return integrators::monaghan_kos_time_step<Dim>(settings_.cfl, settings_.smoothing_length(), particles_.kind,
                                                  acceleration_, particles_.sound_speed, viscous_signal_, nu);
}

template <int Dim>
bool Simulation<Dim>::filter_density_if_due() {
  const auto* shepard = std::get_if<fluid::ShepardFilter>(&density_filter_);
  if (!shepard || steps_ % shepard->every != 0) return false;
  scratch_.resize(particles_.size());
  std::visit([&](const auto& kernel, const auto& space) {
    fluid::shepard_filter<Dim>(kernel, space, neighbours_, particles_.position, particles_.mass, particles_.kind,
                               particles_.density, scratch_);
  }, kernel_, space_);
  particles_.density.swap(scratch_);
  return true;
}

template <int Dim>
void Simulation<Dim>::shift_particles(double dt) {
  double largest_speed2 = 0.0;
  for (std::size_t a = 0; a < particles_.size(); ++a)
    if (particles_.kind[a] == Kind::fluid) largest_speed2 = std::max(largest_speed2, particles_.velocity[a].squaredNorm());
  const double diffusion_length2 = settings_.particle_shifting * settings_.smoothing_length() * std::sqrt(largest_speed2) * dt;
  scratch_shift_.resize(particles_.size());
  std::visit([&](const auto& kernel, const auto& space) {
    fluid::particle_shifts<Dim>(kernel, space, neighbours_, particles_.position, particles_.mass, particles_.density,
                                particles_.kind, diffusion_length2, scratch_shift_);
  }, kernel_, space_);
  for (std::size_t a = 0; a < particles_.size(); ++a) particles_.position[a] += scratch_shift_[a];
  wrap_periodic_positions();
}

template <int Dim>
void Simulation<Dim>::remove_escaped_particles() {
  auto escaped = [&](std::size_t i) {
    return particles_.kind[i] == Kind::fluid && !settings_.domain.contains(particles_.position[i]);
  };
  if (first_where(particles_.size(), escaped) == particles_.size()) return;  // the common case: nothing allocated
  std::vector<std::uint32_t> order;
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (escaped(i))
      ++removed_;
    else
      order.push_back(static_cast<std::uint32_t>(i));
  permute(order);
}

template <int Dim>
void Simulation<Dim>::check_health(double dt) {
  const double rho0 = eos_.reference_density;
  auto finite = [&](std::size_t i) {
    return particles_.position[i].allFinite() && particles_.velocity[i].allFinite() &&
           std::isfinite(particles_.density[i]);
  };
  auto deviation = [&](std::size_t i) { return std::abs(particles_.density[i] / rho0 - 1.0); };
  auto unhealthy = [&](std::size_t i) {
    const bool fluid_in_domain =
        particles_.kind[i] == Kind::fluid && settings_.domain.contains(particles_.position[i]);
    return !finite(i) || (fluid_in_domain && deviation(i) > settings_.density_band);
  };
  const std::size_t i = first_where(particles_.size(), unhealthy);
  if (i == particles_.size()) return;
  std::ostringstream message;
  message << "step " << steps_ + 1 << " (t = " << time_ + dt << " s): particle id "
          << particles_.id[i] << " (" << kind_name(particles_.kind[i]) << ") at ("
          << particles_.position[i].transpose() << ") m ";
  if (!finite(i))
    message << "has a non-finite position, velocity or density";
  else
    message << "has density " << particles_.density[i] << " kg/m^3, " << deviation(i) * 100.0
            << " % from rho0 = " << rho0 << " (limit /limits/density_band = " << settings_.density_band * 100.0
            << " %)";
  message << "; the particles are left at the start of the step";
  step_start_.restore(particles_);
  restore_bodies();
  throw SimulationError(message.str());
}

template class Simulation<2>;

}  // namespace impulse
