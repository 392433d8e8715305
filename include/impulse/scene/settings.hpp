#pragma once
// A scene after loading: every value typed, in SI units, validated, defaults filled in.
// Produced by load_scene (scene/load_scene.hpp); docs/scene-format.md lists every key.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "impulse/bodies/body.hpp"
#include "impulse/boundaries/pressure_extrapolation.hpp"
#include "impulse/fluid/bonet_lok.hpp"
#include "impulse/fluid/density_filter.hpp"
#include "impulse/fluid/viscosity.hpp"
#include "impulse/geometry/closed_surface.hpp"
#include "impulse/kernels.hpp"
#include "impulse/scene/expression.hpp"

namespace impulse {

enum class IntegratorType { predictor_corrector, verlet, kick_drift_kick };
enum class DensityFilterType { none, shepard };
enum class DensityDiffusionForm { fourtakas, molteni_colagrossi };

template <int Dim>
struct Box {
  Vec<Dim> min;
  Vec<Dim> max;
  bool contains(const Vec<Dim>& x) const {
    return (x.array() >= min.array()).all() && (x.array() <= max.array()).all();
  }
};

template <int Dim>
struct Circle {
  Vec<Dim> center;
  double radius;
};

template <int Dim>
struct FluidRegion {
  std::string json_path;        // where it was declared, for messages
  std::optional<Box<Dim>> box;  // a box, a circle or a polygon (2D)
  std::optional<Circle<Dim>> circle;
  std::vector<Vec<Dim>> polygon;
  geometry::SharedSurface surface;       // or, in 3D, the inside of a closed surface (an STL file)
  Vec<Dim> velocity = Vec<Dim>::Zero();  // initial velocity, m/s, where no formula is given
  std::array<scene::SharedExpression, Dim> velocity_formula{};  // of x, y: replaces a component
  scene::SharedExpression pressure_formula;                     // initial pressure of x, y (Pa); none: hydrostatic
};

template <int Dim>
struct WallSpec {
  std::string json_path;
  std::optional<Box<Dim>> tank;    // bottom and side walls around this box (open top)
  std::optional<Box<Dim>> block;   // or a solid box (an obstacle): layers inside its faces
  std::vector<Vec<Dim>> polyline;  // or a polyline, e.g. a slope
  geometry::SharedSurface solid;   // or, in 3D, a solid bounded by a closed surface (an STL file)
  bool solid_on_right = true;      // polyline: side of the travel direction the layers go
  int layers = 3;
};

// Free-surface measurements (diagnostics/fluid_sampler.hpp states the method). Profiles are 2D.
template <int Dim>
struct FreeSurfaceOutput {
  std::vector<double> profile_times;            // s, ascending: surface_profiles.csv
  double profile_from = 0.0, profile_to = 0.0;  // x range of a profile, m
  double profile_spacing = 0.0;                 // m between profile points
  std::vector<Horizontal<Dim>> gauges;          // x (3D: x, z) of fixed gauges, m: surface_gauges.csv
  double gauge_interval = 0.0;                  // s between gauge rows
};

// Vorticity interpolated onto a regular grid (.vti) at listed times.
template <int Dim>
struct VorticityGridOutput {
  std::vector<double> times;                                // s, ascending
  Vec<Dim> min = Vec<Dim>::Zero(), max = Vec<Dim>::Zero();  // m
  double spacing = 0.0;                                     // m between grid nodes
};

// Pressure at fixed points over time (probes.csv), Shepard-interpolated from the fluid.
template <int Dim>
struct PressureProbesOutput {
  std::vector<Vec<Dim>> points;  // m
  double interval = 0.0;         // s between rows
};

// Loads on one body beyond its force and torque (bodies/<name>.csv, bodies/<name>_pressure.csv).
struct BodyLoadsOutput {
  std::vector<Vec<2>> sensors;   // body frame: m from the body's centroid, in its axes (the scene's at t = 0)
  double sensor_interval = 0.0;  // s between rows of <name>_pressure.csv
  // With both: force coefficients F / (rho0 V^2 L / 2) and pressure coefficients p / (rho0 V^2 / 2).
  std::optional<double> reference_speed;   // V, m/s
  std::optional<double> reference_length;  // L, m (2D: the force is per metre of depth)
  bool coefficients() const { return reference_speed && reference_length; }
};

// How the .vtp/.vti data blocks are compressed. LZ4 writes a frame about three times faster than
// zlib for files about a third larger (docs/performance.md); VTK's XML readers have taken all
// three since 2016 (older ones need zlib).
enum class Compression { lz4, zlib, none };

// The vorticity grid and the bodies' pressure sensors and load references are 2D.
template <int Dim>
struct OutputSettings {
  std::string directory;
  Compression compression = Compression::lz4;
  double interval = 0.0;  // s of simulated time between frames
  bool velocity = true, pressure = true, density = true, id = true;
  bool vorticity = false;  // computed only when asked for
  bool write_boundaries = true;
  std::optional<FreeSurfaceOutput<Dim>> free_surface;
  std::optional<VorticityGridOutput<Dim>> vorticity_grid;
  std::optional<PressureProbesOutput<Dim>> pressure_probes;
  std::optional<double> still_water_level;            // m: body CSVs add penetration = level - lowest point
  std::map<std::string, BodyLoadsOutput> body_loads;  // by body name, for the bodies that ask

  // Does the scene ask for the particle field `name` (the registry's, particles.hpp) in the frames?
  bool selected(std::string_view name) const {
    return name == "velocity"    ? velocity
           : name == "pressure"  ? pressure
           : name == "density"   ? density
           : name == "id"        ? id
           : name == "vorticity" ? vorticity
                                 : false;
  }
};

template <int Dim>
struct Settings {
  std::string file;  // where it came from, for messages
  std::string name;
  std::string description;
  Box<Dim> domain;
  std::array<bool, Dim> periodic{};     // periodic along x (and y)?
  double particle_spacing = 0.0;        // dp, m
  double smoothing_length_ratio = 1.3;  // h / dp
  KernelType kernel = KernelType::quadratic;
  double reference_density = 1000.0;  // rho0, kg/m^3
  double sound_speed = 0.0;           // c0, m/s
  double gamma = 7.0;
  double background_pressure = 0.0;     // Pa, added to the Tait pressure
  Vec<Dim> gravity = Vec<Dim>::Zero();  // m/s^2
  // An extra body acceleration of the fluid, a formula of x, y per component (m/s^2), added to
  // gravity; none when empty. E.g. a central field -k (x, y), which exerts no torque about 0.
  std::array<scene::SharedExpression, Dim> body_force{};
  fluid::ViscosityModel viscosity = fluid::ViscosityModel::artificial;
  double artificial_alpha = 0.01;
  double kinematic_viscosity = 1e-6;  // nu0, m^2/s (laminar, laminar_sps)
  fluid::LaminarForm laminar_form = fluid::LaminarForm::lo_shao;
  bool isotropic_weights = false;       // the central form's pair weights (fluid/isotropic_weights.hpp)
  bool mirrored_wall_velocity = false;  // laminar models: Adami et al. (2012) no-slip walls
  // How wall and body particles get their pressure: the continuity equation (dynamic, Crespo et
  // al. 2007) or extrapolation from the fluid (Adami et al. 2012).
  boundaries::BoundaryPressure boundary_pressure = boundaries::BoundaryPressure::dynamic;
  fluid::SpsConstants sps;  // laminar_sps; filter width defaults to dp
  fluid::CorrectionMode correction = fluid::CorrectionMode::none;
  double correction_min_reciprocal_condition = 0.1;  // Bonet-Lok fallback criterion
  DensityFilterType density_filter = DensityFilterType::shepard;
  int density_filter_every = 30;
  double density_diffusion = 0.0;  // delta of the delta-SPH term; 0: off
  DensityDiffusionForm density_diffusion_form = DensityDiffusionForm::fourtakas;
  IntegratorType integrator = IntegratorType::predictor_corrector;
  double cfl = 0.2;
  std::optional<double> fixed_time_step;  // s
  int verlet_euler_every = 40;
  double end_time = 0.0;  // s
  std::vector<FluidRegion<Dim>> fluid;
  std::vector<WallSpec<Dim>> walls;
  std::vector<bodies::BodySpec<Dim>> bodies;  // rigid bodies
  OutputSettings<Dim> output;
  double particle_shifting = 0.0;       // A of D = A h U_max dt; 0: off
  double density_band = 0.1;            // stop when |rho/rho0 - 1| exceeds this (fluid)
  double neighbour_skin = 0.25;         // Verlet-list skin, in units of h
  bool vector_pair_passes = true;       // SIMD pair passes where they cover the options (fluid/vector_rates.hpp)
  bool single_precision_pairs = false;  // their pair terms in single precision (vector_rates.hpp, Precision)

  double smoothing_length() const { return smoothing_length_ratio * particle_spacing; }
  // The kernel the scene chose, at its smoothing length.
  AnyKernel<Dim> smoothing_kernel() const { return make_kernel<Dim>(kernel, smoothing_length()); }
  double support_radius() const {
    return std::visit([](const auto& k) { return k.support_radius(); }, smoothing_kernel());
  }
  double neighbour_skin_width() const { return neighbour_skin * smoothing_length(); }  // m
  // How far the neighbour list reaches: the kernel's support plus the skin.
  double neighbour_reach() const { return support_radius() + neighbour_skin_width(); }
};

}  // namespace impulse
