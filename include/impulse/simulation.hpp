#pragma once
// A WCSPH simulation: particles, their neighbour list, the scene's chosen methods, and one
// step() that reads like the algorithm (see src/simulation.cpp).
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <memory>
#include <variant>
#include <vector>

#include "impulse/bodies/body.hpp"
#include "impulse/bodies/bullet_world.hpp"
#include "impulse/boundaries/periodic.hpp"
#include "impulse/fluid/density_diffusion.hpp"
#include "impulse/fluid/density_filter.hpp"
#include "impulse/fluid/eos_tait.hpp"
#include "impulse/fluid/viscosity.hpp"
#include "impulse/integrators/kick_drift_kick.hpp"
#include "impulse/integrators/predictor_corrector.hpp"
#include "impulse/integrators/verlet.hpp"
#include "impulse/kernels.hpp"
#include "impulse/neighbours/neighbour_list.hpp"
#include "impulse/output/pass_timers.hpp"
#include "impulse/particles.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse {

// The names of the step's passes: the timers report under them and pipeline() lists them.
namespace pass {
inline constexpr const char* neighbours = "neighbours";
inline constexpr const char* equation_of_state = "equation of state";
inline constexpr const char* wall_velocity = "wall velocity";
inline constexpr const char* boundary_pressure = "boundary pressure";
inline constexpr const char* correction_matrices = "Bonet-Lok matrices";
inline constexpr const char* viscous_stress = "viscous stress";
inline constexpr const char* corrected_viscous_stress = "Bonet-Lok + viscous stress";
inline constexpr const char* rates = "density rate + forces";
inline constexpr const char* continuity = "density rate";
inline constexpr const char* corrected_rates = "density rate + forces (with Bonet-Lok)";
inline constexpr const char* body_force = "body force";
inline constexpr const char* bodies = "bodies";
inline constexpr const char* integration = "integration";
inline constexpr const char* density_filter = "density filter";
inline constexpr const char* particle_shifting = "particle shifting";
inline constexpr const char* removal = "removal";
inline constexpr const char* vorticity = "vorticity";  // on demand, for output
}  // namespace pass

// One pass of the step as the scene compiled it: its name and the variant chosen at load.
struct PipelinePass {
  std::string name;
  std::string variant;
};

template <int Dim>
class Simulation {
 public:
  explicit Simulation(const Settings<Dim>& settings);
  ~Simulation();

  // Advances by one time step. On a NaN or a density out of the scene's band the particles are
  // rolled back to the start of the step (the last good state) and SimulationError is thrown.
  void step();

  double time() const { return time_; }
  double last_time_step() const { return last_dt_; }
  std::int64_t step_count() const { return steps_; }
  std::int64_t removed_particles() const { return removed_; }
  std::int64_t rate_evaluations() const { return rate_evaluations_; }
  const ParticleSet<Dim>& particles() const { return particles_; }
  const Settings<Dim>& settings() const { return settings_; }
  const fluid::TaitEquationOfState& equation_of_state() const { return eos_; }
  const NeighbourList<Dim>& neighbours() const { return neighbours_; }
  const PassTimers& timers() const { return timers_; }
  PassTimers& timers() { return timers_; }
  // dt of the first step, before any force acts: CFL min(h / c0, sqrt(h / |g|)).
  double initial_time_step_estimate() const;
  // Fluid particles that used the uncorrected gradient at the last rate evaluation (Bonet-Lok
  // matrix ill-conditioned); 0 without the correction.
  std::int64_t correction_fallbacks() const { return correction_fallbacks_; }
  // Rigid bodies, in scene order: state, fluid load (of the last rate evaluation), particle ids.
  const std::vector<bodies::Body>& bodies() const { return bodies_; }
  // Fluid particles inside any body (bodies::fluid_inside) or a wall (boundaries/wall_leaks.hpp)
  // deeper than the first row of its boundary particles, dp/2; 0 in a sound run.
  std::size_t fluid_inside_bodies() const;
  std::size_t fluid_inside_walls() const;
  // The passes step() runs, in order, each with the compiled variant the scene selected
  // (src/pipeline.cpp); the timers report under the same names.
  std::vector<PipelinePass> pipeline() const;
  bool has_bullet_world() const { return bullet_ != nullptr; }
  // Vorticity of every particle now (zero for walls), s^-1; computed on demand, for output.
  std::vector<double> vorticity();

  // Checkpoints (src/checkpoint.cpp): the complete state in binary. Saving first rebuilds the
  // neighbour list (as loading does), so a run that writes checkpoints and a run restarted from
  // one take the same steps, bit for bit on one thread. Bullet's contact cache is not kept: a
  // restart while bodies touch may differ in the last bits. Loading checks that the checkpoint
  // belongs to this scene and throws InputError naming `source` if not.
  void save_checkpoint(std::ostream& out);
  void load_checkpoint(std::istream& in, const std::string& source);

 private:
  using Integrator =
      std::variant<integrators::PredictorCorrector, integrators::Verlet<Dim>, integrators::KickDriftKick>;
  using Correction = std::variant<fluid::NoCorrection, fluid::CorrectViscous, fluid::CorrectAll>;
  using Space = std::variant<boundaries::OpenSpace<Dim>, boundaries::PeriodicSpace<Dim>>;
  using Diffusion = fluid::AnyDensityDiffusion;

  // Which passes the rate evaluation runs before and as its pair pass (from the scene's options).
  struct RatePasses {
    bool corrected;            // a Bonet-Lok correction is on
    bool matrices_first;       // L_a in a pass of its own (artificial viscosity, every gradient corrected)
    bool viscous_stress;       // velocity gradient and tau/rho before the pair pass (SPS, stress form)
    bool fused_lo_shao;        // the paper's corrected Lo & Shao term sums L_a inside the pair pass
  };
  RatePasses rate_passes() const;

  void create_particles();
  void refresh_neighbours();
  void compute_rates();
  void compute_correction_matrices();
  std::int64_t compute_velocity_gradient(std::span<const Vec<Dim>> velocity, bool corrected);
  void add_body_force();
  std::span<const Vec<Dim>> velocity_seen_by_viscosity();
  void extrapolate_boundary_pressure();
  double next_time_step() const;
  void advance_predictor_corrector(double dt);
  void advance_verlet(integrators::Verlet<Dim>& verlet, double dt);
  void advance_kick_drift_kick(double dt);
  void compute_density_rate();
  bool filter_density_if_due();  // true when it filtered
  void shift_particles(double dt);
  void remove_escaped_particles();
  void check_health(double dt);
  void permute(std::span<const std::uint32_t> order);
  void wrap_periodic_positions();
  void create_bullet_world();
  // Bodies to the state at time_ + dt: the predictor's estimate, or the step's end (Bullet).
  enum class BodyStage { predictor, final };
  void move_bodies(double dt, BodyStage stage);
  void restore_bodies();
  void rebuild_neighbours();  // sort by cell and rebuild now

  Settings<Dim> settings_;
  fluid::TaitEquationOfState eos_;
  AnyKernel<Dim> kernel_;
  fluid::AnyViscosity viscosity_;
  Correction correction_;
  Space space_;
  Diffusion diffusion_;
  fluid::AnyDensityFilter density_filter_;
  Integrator integrator_;

  ParticleSet<Dim> particles_;
  NeighbourList<Dim> neighbours_;
  Snapshot<Dim> step_start_;
  std::vector<double> density_rate_;
  std::vector<Vec<Dim>> acceleration_;
  // Kick-drift-kick: the rates of the last step's end are those of this step's start, unless
  // something changed the particles since (filter, shifting, a restart).
  bool rates_current_ = false;
  std::vector<double> viscous_signal_;
  std::vector<double> scratch_;
  std::vector<double> formula_arguments_;      // x, y for the body-force formulas
  std::vector<Vec<Dim>> scratch_shift_;        // only with particle shifting
  std::vector<Vec<Dim>> viscous_velocity_;     // only with mirrored walls; else the velocity itself
  std::vector<Vec<Dim>> boundary_acceleration_;  // only with extrapolated boundary pressure and bodies
  std::vector<Mat<Dim>> correction_matrices_;  // L_a, only with a correction
  std::vector<Mat<Dim>> velocity_gradient_;    // only with SPS (or for vorticity output)
  std::vector<Mat<Dim>> sps_stress_;           // tau/rho, only with SPS
  std::int64_t correction_fallbacks_ = 0;
  std::vector<bodies::Body> bodies_;
  std::unique_ptr<bodies::BulletWorld> bullet_;  // only when a body is coupled

  double time_ = 0.0;
  double last_dt_ = 0.0;
  std::int64_t steps_ = 0;
  std::int64_t removed_ = 0;
  std::int64_t rate_evaluations_ = 0;
  PassTimers timers_;
};

extern template class Simulation<2>;

}  // namespace impulse
