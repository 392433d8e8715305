#include "impulse/integrators/sequences.hpp"

#include <string>

#include "impulse/boundaries/wall_condition.hpp"
#include "impulse/fluid/vector_rates.hpp"
#include "impulse/integrators/kick_drift_kick.hpp"
#include "impulse/integrators/predictor_corrector.hpp"
#include "impulse/integrators/time_step.hpp"
#include "impulse/integrators/verlet.hpp"
#include "impulse/step/passes.hpp"
#include "impulse/step/variant_name.hpp"

namespace impulse::integrators {

namespace {

using passes::BodyStage;

template <int Dim>
using Wall = boundaries::WallCondition<Dim>;

template <int Dim>
Stage rates_at(const std::string& when, State<Dim>& s, const Methods<Dim>& m, const Wall<Dim>& wall) {
  return Stage::group("rates at " + when, passes::rate_evaluation(s, m, wall));
}

template <int Dim>
Stage time_step_stage(State<Dim>& s, const Methods<Dim>& m) {
  const Settings<Dim>& settings = m.settings;
  std::string how = "Monaghan & Kos (1999), CFL " + number(settings.cfl);
  if (diffusion_limited_viscosity(settings) > 0.0) how += ", at most 0.125 h^2 / nu0";
  if (settings.fixed_time_step) how = "fixed, " + number(*settings.fixed_time_step) + " s";
  return {"time step", how, [&s, &m] { s.dt = passes::next_time_step(s, m); }};
}

template <int Dim>
Stage bodies_to(const std::string& when, State<Dim>& s, const Methods<Dim>& m, double fraction, BodyStage stage) {
  std::size_t coupled = 0;
  for (const auto& body : s.bodies) coupled += body.coupled() ? 1 : 0;
  const std::string how = stage == BodyStage::predictor ? "coupled ones by an explicit estimate from the load at t^n"
                                                        : "coupled ones by one Bullet step with the last load";
  return {"bodies to " + when,
          std::to_string(s.bodies.size() - coupled) + " prescribed, " + std::to_string(coupled) + " coupled" +
              (coupled ? " (" + how + ")" : "") + (m.periodic() ? "; their particles wrapped into the period" : ""),
          [&s, &m, fraction, stage] { passes::move_bodies(s, m, fraction * s.dt, stage); }};
}

// The update of a scheme: the integrator's own loop, then what every update ends with (the wall
// condition's hook when the update changed the density, periodic wrapping).
template <int Dim, class Update>
Stage update(const std::string& name, const std::string& variant, State<Dim>& s, const Methods<Dim>& m,
             const Wall<Dim>& wall, bool updates_density, Update&& fn) {
  const auto after = updates_density ? wall.after_update : std::function<void()>{};
  const std::string then = after && !wall.after_update_name.empty() ? "; then " + wall.after_update_name : "";
  return {name, variant + then, [&s, &m, after, fn] {
            fn();
            if (after) after();
            passes::wrap_periodic_positions(s, m);
          }};
}

// Predictor-corrector (integrators/predictor_corrector.hpp): two rate evaluations a step.
template <int Dim>
void predictor_corrector(std::vector<Stage>& step, State<Dim>& s, const Methods<Dim>& m, const Wall<Dim>& wall) {
  auto& p = s.particles;
  step.push_back(rates_at("t^n", s, m, wall));
  step.push_back(time_step_stage(s, m));
  step.push_back(
      update("predictor", "rho, v with the rates at t^n, x with v^n, to t^{n+1/2}", s, m, wall, true, [&s, &p] {
        PredictorCorrector::predict<Dim>(s.step_start, p.kind, p.density_rate, p.acceleration, s.dt, p.position,
                                         p.velocity, p.density);
      }));
  if (!s.bodies.empty()) step.push_back(bodies_to("t^{n+1/2}", s, m, 0.5, BodyStage::predictor));
  step.push_back(rates_at("t^{n+1/2}", s, m, wall));
  step.push_back(update("corrector", "from t^n with the rates at t^{n+1/2}, to t^{n+1}", s, m, wall, true, [&s, &p] {
    PredictorCorrector::correct<Dim>(s.step_start, p.kind, p.density_rate, p.acceleration, s.dt, p.position, p.velocity,
                                     p.density);
  }));
  if (!s.bodies.empty()) step.push_back(bodies_to("t^{n+1}", s, m, 1.0, BodyStage::final));
}

// Verlet (integrators/verlet.hpp): one rate evaluation a step.
template <int Dim>
void verlet(std::vector<Stage>& step, State<Dim>& s, const Methods<Dim>& m, const Wall<Dim>& wall) {
  auto& p = s.particles;
  const Verlet scheme{m.settings.verlet_euler_every};
  step.push_back(rates_at("t^n", s, m, wall));
  step.push_back(time_step_stage(s, m));
  step.push_back(
      update("Verlet update",
             "from t^{n-1} and t^n to t^{n+1}, forward Euler every " + std::to_string(scheme.euler_every) + " steps", s,
             m, wall, true, [&s, &p, scheme] {
               scheme.advance<Dim>(s.steps, s.step_start, p.kind, p.density_rate, p.acceleration, s.dt, p.position,
                                   p.velocity, p.density, p.previous_velocity, p.previous_density);
             }));
  if (!s.bodies.empty()) step.push_back(bodies_to("t^{n+1}", s, m, 1.0, BodyStage::final));
}

// Kick-drift-kick (integrators/kick_drift_kick.hpp): one momentum and one continuity sweep a
// step; the accelerations at the step's end start the next step. The bodies move with the load
// of the step's start: half a step (explicit estimate) before the continuity sweep, the full
// step (Bullet) before the momentum sweep.
template <int Dim>
void kick_drift_kick(std::vector<Stage>& step, State<Dim>& s, const Methods<Dim>& m, const Wall<Dim>& wall) {
  auto& p = s.particles;
  Stage start = rates_at("t^n", s, m, wall);
  start.when = [&s] { return !s.rates_current; };
  start.condition = "only when the last step's are not current (density filter, shifting, restart)";
  step.push_back(std::move(start));
  step.push_back(time_step_stage(s, m));
  step.push_back(
      update("kick and drift", "v^{n+1/2} = v^n + dt/2 a^n, x^{n+1/2} = x^n + dt/2 v^{n+1/2}", s, m, wall, false,
             [&s, &p] { KickDriftKick::kick_and_drift<Dim>(p.kind, p.acceleration, s.dt, p.position, p.velocity); }));
  if (!s.bodies.empty()) step.push_back(bodies_to("t^{n+1/2}", s, m, 0.5, BodyStage::predictor));
  step.push_back({"density rate", passes::continuity_variant(m) + ", at the half step",
                  [&s, &m] { passes::continuity_sweep(s, m); }});
  step.push_back(update("density and drift", "rho^{n+1} = rho^n + dt D^{n+1/2}, x^{n+1} = x^{n+1/2} + dt/2 v^{n+1/2}",
                        s, m, wall, true, [&s, &p] {
                          KickDriftKick::density_and_drift<Dim>(p.kind, p.density_rate, s.dt, p.density, p.position,
                                                                p.velocity);
                        }));
  if (!s.bodies.empty()) step.push_back(bodies_to("t^{n+1}", s, m, 1.0, BodyStage::final));
  step.push_back(rates_at("t^{n+1}", s, m, wall));
  step.push_back({"kick", "v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}; a^{n+1} starts the next step", [&s, &p] {
                    KickDriftKick::kick<Dim>(p.kind, p.acceleration, s.dt, p.velocity);
                    s.rates_current = true;
                  }});
}

}  // namespace

template <int Dim>
std::vector<Stage> step_stages(State<Dim>& s, const Methods<Dim>& m) {
  const Settings<Dim>& settings = m.settings;
  const Wall<Dim> wall = boundaries::wall_condition(s, m);
  std::vector<Stage> step;
  step.push_back({"neighbours",
                  "cell-sorted Verlet list (support + " + number(s.neighbours.skin()) +
                      " m skin), rebuilt when a particle may have moved half the skin; " +
                      (s.neighbours.vector_search() && fluid::vector::lanes() > 0
                           ? "SIMD " + fluid::vector::instruction_set() + ", " +
                                 std::to_string(fluid::vector::lanes()) + " candidates a time"
                           : std::string("scalar")),
                  [&s, &m] { passes::refresh_neighbours(s, m); }});
  step.push_back(
      {"step start", s.bodies.empty() ? "the integrated fields" : "the integrated fields and the bodies", [&s] {
         s.step_start.save(s.particles);
         for (auto& body : s.bodies) body.start = body.state;
       }});
  switch (settings.integrator) {
    case IntegratorType::predictor_corrector:
      predictor_corrector(step, s, m, wall);
      break;
    case IntegratorType::verlet:
      verlet(step, s, m, wall);
      break;
    case IntegratorType::kick_drift_kick:
      kick_drift_kick(step, s, m, wall);
      break;
  }
  step.push_back(
      {"health check",
       "no NaN, fluid density within " + number(100.0 * settings.density_band) + " % of rho0; else roll back and stop",
       [&s, &m] { passes::check_health(s, m); }});
  step.push_back({"clock", "t += dt; prescribed bodies' stop conditions", [&s] { passes::advance_clock(s); }});
  if (const auto* shepard = std::get_if<fluid::ShepardFilter>(&m.density_filter))
    step.push_back({"density filter", "Shepard every " + std::to_string(shepard->every) + " steps",
                    [&s, &m] { passes::filter_density_if_due(s, m); }});
  if (settings.particle_shifting > 0.0)
    step.push_back({"particle shifting", "coefficient " + number(settings.particle_shifting),
                    [&s, &m] { passes::shift_particles(s, m); }});
  step.push_back(
      {"removal", "fluid particles that left the domain", [&s, &m] { passes::remove_escaped_particles(s, m); }});
  return step;
}

template std::vector<Stage> step_stages(State<2>&, const Methods<2>&);
template std::vector<Stage> step_stages(State<3>&, const Methods<3>&);

}  // namespace impulse::integrators
