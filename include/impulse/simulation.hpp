#pragma once
// A WCSPH simulation: the state (step/state.hpp), the scene's compiled methods
// (step/methods.hpp) and the step as a list of stages (integrators/sequences.hpp) that step()
// walks. Set-up (particles, bodies, the Bullet world) is done by setup/initial_state.hpp.
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <vector>

#include "impulse/output/pass_timers.hpp"
#include "impulse/scene/settings.hpp"
#include "impulse/setup/initial_state.hpp"
#include "impulse/step/methods.hpp"
#include "impulse/step/stage.hpp"
#include "impulse/step/state.hpp"

namespace impulse {

template <int Dim>
class Simulation {
 public:
  // The scene's particles, bodies and Bullet world from its settings (setup/initial_state.hpp;
  // throws InputError for a scene that cannot start), then the given initial state.
  explicit Simulation(const Settings<Dim>& settings);
  Simulation(const Settings<Dim>& settings, setup::InitialState<Dim> initial);
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Advances by one time step: runs the stages of pipeline() in order. On a NaN or a density out
  // of the scene's band the particles are rolled back to the start of the step (the last good
  // state) and SimulationError is thrown.
  void step();
  // The stages of a step, in order, each with the variant the scene compiled it into; the timers
  // report under the same names.
  std::vector<PipelinePass> pipeline() const { return list_stages(stages_); }
  // Every stage that runs appends its name to `trace` (none when null), for tests.
  void trace_stages(std::vector<std::string>* trace) { trace_ = trace; }

  double time() const { return state_.time; }
  double last_time_step() const { return state_.last_dt; }
  std::int64_t step_count() const { return state_.steps; }
  std::int64_t removed_particles() const { return state_.removed; }
  std::int64_t rate_evaluations() const { return state_.rate_evaluations; }
  // Fluid particles that used the uncorrected gradient at the last rate evaluation (Bonet-Lok
  // matrix ill-conditioned); 0 without the correction.
  std::int64_t correction_fallbacks() const { return state_.correction_fallbacks; }
  const ParticleSet<Dim>& particles() const { return state_.particles; }
  const Settings<Dim>& settings() const { return settings_; }
  const fluid::TaitEquationOfState& equation_of_state() const { return methods_.eos; }
  const NeighbourList<Dim>& neighbours() const { return state_.neighbours; }
  const PassTimers& timers() const { return timers_; }
  PassTimers& timers() { return timers_; }
  // Rigid bodies, in scene order: state, fluid load (of the last rate evaluation), particle ids.
  const std::vector<bodies::Body<Dim>>& bodies() const { return state_.bodies; }
  bool has_bullet_world() const { return state_.bullet != nullptr; }
  // dt of the first step, before any force acts (integrators/time_step.hpp).
  double initial_time_step_estimate() const;
  // Fluid particles inside any body (bodies::fluid_inside) or a wall (boundaries/wall_leaks.hpp)
  // deeper than the first row of its boundary particles, dp/2; 0 in a sound run.
  std::size_t fluid_inside_bodies() const;
  std::size_t fluid_inside_walls() const;
  // Vorticity of every particle now (zero for walls), s^-1; computed on demand, for output.
  std::vector<double> vorticity();

  // Checkpoints (src/checkpoint.cpp): every checkpointed field of the registry, the clocks and
  // the bodies, in binary. Saving first rebuilds the neighbour list (as loading does), so a run
  // that writes checkpoints and a run restarted from one take the same steps, bit for bit on one
  // thread. Bullet's contact cache is not kept: a restart while bodies touch may differ in the
  // last bits. Loading checks that the checkpoint belongs to this scene and throws InputError
  // naming `source` if not.
  void save_checkpoint(std::ostream& out);
  void load_checkpoint(std::istream& in, const std::string& source);

 private:
  Settings<Dim> settings_;
  Methods<Dim> methods_;  // refers to settings_
  State<Dim> state_;
  std::vector<Stage> stages_;  // refer to state_ and methods_
  PassTimers timers_;
  std::vector<std::string>* trace_ = nullptr;
};

extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace impulse
