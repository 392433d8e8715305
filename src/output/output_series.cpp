#include "impulse/output/output_series.hpp"

#include <cmath>
#include <cstdio>
#include <array>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <utility>

#include "impulse/diagnostics/conservation.hpp"
#include "impulse/errors.hpp"
#include "impulse/scene/options.hpp"

namespace impulse {

template <int Dim>
std::vector<PipelinePass> output_pipeline(const OutputSettings<Dim>& output) {
  std::vector<PipelinePass> out;
  std::ostringstream frames;
  frames << "every " << output.interval << " s of simulated time, "
         << options::compression.choice_of(output.compression).description << " .vtp";
  out.push_back({"output", frames.str()});
  bool sensors = false;
  for (const auto& [name, loads] : output.body_loads) sensors = sensors || !loads.sensors.empty();
  std::string what;
  for (const auto& [asked, name] : {std::pair{output.free_surface.has_value(), "free surface"},
                                    std::pair{output.vorticity_grid.has_value(), "vorticity grid"},
                                    std::pair{output.pressure_probes.has_value(), "pressure probes"},
                                    std::pair{sensors, "pressure sensors on bodies"}})
    if (asked) what += (what.empty() ? "" : ", ") + std::string(name);
  if (!what.empty()) out.push_back({"measurements", what});
  if (output.vorticity || output.vorticity_grid)
    out.push_back({"vorticity", output.vorticity ? "at output times (a particle field)" : "at the grid's times"});
  return out;
}

template std::vector<PipelinePass> output_pipeline(const OutputSettings<2>&);
template std::vector<PipelinePass> output_pipeline(const OutputSettings<3>&);

}  // namespace impulse

namespace impulse::output {

std::string prepare_output_directory(const std::string& directory, const std::string& scene_file) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error || !std::filesystem::is_directory(directory))
    throw InputError(scene_file, "/output/directory",
                     "cannot create the output directory \"" + directory + "\": " + error.message());
  const std::string probe = directory + "/.impulse-write-test";
  if (std::FILE* f = std::fopen(probe.c_str(), "w")) {
    std::fclose(f);
    std::filesystem::remove(probe, error);
  } else {
    throw InputError(scene_file, "/output/directory", "the output directory \"" + directory + "\" is not writable");
  }
  return directory;
}

namespace {

// walls.vtp: the surfaces of the scene's STL walls (3D), one triangle mesh for all, written once
// (they do not move); none without such a wall.
void write_wall_surfaces(const std::string& directory, const Settings<3>& scene) {
  std::vector<Vec<3>> vertices;
  std::vector<std::array<int, 3>> triangles;
  for (const auto& wall : scene.walls) {
    if (!wall.solid) continue;
    const auto& mesh = wall.solid->mesh();
    const int first = static_cast<int>(vertices.size());
    vertices.insert(vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
    for (const auto& t : mesh.triangles) triangles.push_back({first + t[0], first + t[1], first + t[2]});
  }
  if (!triangles.empty()) write_surface_vtp(directory + "/walls.vtp", vertices, triangles, scene.output.compression);
}

}  // namespace

template <int Dim>
OutputSeries<Dim>::OutputSeries(const std::string& directory, const Settings<Dim>& scene,
                                const std::vector<bodies::Body<Dim>>& bodies, std::optional<double> resume_at)
    : directory_(directory),
      settings_(scene.output),
      fluid_(directory + "/fluid.pvd", resume_at),
      boundary_(directory + "/boundary.pvd", resume_at),
      diagnostics_(directory + "/diagnostics.csv", resume_at),
      frame_(static_cast<int>(fluid_.size())) {
  if constexpr (Dim == 3) write_wall_surfaces(directory, scene);
  if (!bodies.empty()) std::filesystem::create_directories(directory + "/bodies");
  for (const auto& body : bodies) {
    const std::string base = directory + "/bodies/" + body.name;
    const auto loads = settings_.body_loads.find(body.name);
    const BodyLoadsOutput* asked = loads == settings_.body_loads.end() ? nullptr : &loads->second;
    body_series_.push_back(
        {BodyCsv<Dim>(base + ".csv", settings_.still_water_level, asked, scene.reference_density, resume_at),
         PvdCollection(base + ".pvd", resume_at), PvdCollection(base + "_outline.pvd", resume_at), nullptr,
         Schedule()});
    if (asked && !asked->sensors.empty()) {
      auto& series = body_series_.back();
      series.pressure =
          std::make_unique<BodyPressureCsv>(base + "_pressure.csv", *asked, scene.reference_density, resume_at);
      series.sensor_times = Schedule::every(asked->sensor_interval, scene.end_time);
      senses_bodies_ = true;
    }
  }
  if (const auto& surface = settings_.free_surface) {
    surface_ = std::make_unique<SurfaceCsv<Dim>>(directory, *surface, scene.particle_spacing, resume_at);
    profile_times_ = Schedule(surface->profile_times);
    if (!surface->gauges.empty()) gauge_times_ = Schedule::every(surface->gauge_interval, scene.end_time);
  }
  if (settings_.vorticity_grid) {
    grid_times_ = Schedule(settings_.vorticity_grid->times);
    grid_ = std::make_unique<PvdCollection>(directory + "/vorticity_grid.pvd", resume_at);
    grid_frame_ = static_cast<int>(grid_->size());
  }
  if (const auto& probes = settings_.pressure_probes) {
    std::ostringstream header;
    header << "time_s";
    for (const auto& x : probes->points) {
      header << ",p";
      for (int d = 0; d < Dim; ++d) header << '_' << x[d];
      header << "_Pa";
    }
    probes_ = std::make_unique<CsvFile>(directory + "/probes.csv", header.str(), resume_at);
    probe_times_ = Schedule::every(probes->interval, scene.end_time);
  }
  if (resume_at) {  // what was due up to then was written before the checkpoint
    probe_times_.due(*resume_at);
    profile_times_.due(*resume_at);
    gauge_times_.due(*resume_at);
    grid_times_.due(*resume_at);
    for (auto& series : body_series_) series.sensor_times.due(*resume_at);
  }
}

template <int Dim>
void OutputSeries<Dim>::measure(Simulation<Dim>& sim) {
  const double t = sim.time();
  const bool profile = profile_times_.due(t), gauge = gauge_times_.due(t), grid = grid_times_.due(t);
  const bool probe = probe_times_.due(t);
  std::vector<std::size_t> sensing;  // bodies whose sensors are due
  for (std::size_t b = 0; b < body_series_.size(); ++b)
    if (body_series_[b].pressure && body_series_[b].sensor_times.due(t)) sensing.push_back(b);
  if (!profile && !gauge && !grid && !probe && sensing.empty()) return;
  // Vorticity first: it refreshes the neighbour list, which may reorder the particles.
  const std::vector<double> omega = grid ? sim.vorticity() : std::vector<double>{};
  const diagnostics::FluidSampler<Dim> sampler(sim.particles(), sim.settings().smoothing_kernel());
  if (profile) surface_->write_profile(t, sampler);
  if (gauge) surface_->write_gauges(t, sampler);
  if (grid) write_vorticity_grid(t, sampler, omega);
  if (probe) {
    // A dry point (fluid fraction below diagnostics::wet_fraction) has no pressure.
    probes_->out() << std::setprecision(10) << t;
    for (const auto& x : settings_.pressure_probes->points) {
      const bool wet = sampler.fluid_fraction(x) >= diagnostics::wet_fraction;
      probes_->out() << ','
                     << (wet ? sampler.interpolate(x, sim.particles().pressure, diagnostics::wet_fraction)
                             : std::nan(""));
    }
    probes_->end_row();
  }
  if constexpr (Dim == 2)
    for (const std::size_t b : sensing)
      body_series_[b].pressure->write(t, sim.bodies()[b], sampler, sim.particles().pressure);
}

template <int Dim>
void OutputSeries<Dim>::write(Simulation<Dim>& sim) {
  const std::vector<double> vorticity = settings_.vorticity ? sim.vorticity() : std::vector<double>{};
  char name[64];
  std::snprintf(name, sizeof name, "fluid_%06d.vtp", frame_);
  write_particles_vtp(directory_ + "/" + name, sim.particles(), Kind::fluid, settings_, vorticity);
  fluid_.add(sim.time(), name);
  if (settings_.write_boundaries) {
    std::snprintf(name, sizeof name, "boundary_%06d.vtp", frame_);
    write_particles_vtp(directory_ + "/" + name, sim.particles(), Kind::wall, settings_);
    boundary_.add(sim.time(), name);
  }
  for (std::size_t b = 0; b < body_series_.size(); ++b) write_body(sim, b);
  diagnostics_.write(
      {sim.time(), sim.last_time_step(), sim.step_count(), sim.particles().size(), sim.removed_particles(),
       sim.correction_fallbacks(),
       diagnostics::measure_fluid(sim.particles(), sim.settings().gravity, sim.settings().reference_density),
       sim.fluid_inside_bodies(), sim.fluid_inside_walls()});
  ++frame_;
}

// bodies/<name>.csv, and bodies/<name>_NNNNNN.vtp (particles) and _outline_NNNNNN.vtp.
template <int Dim>
void OutputSeries<Dim>::write_body(Simulation<Dim>& sim, std::size_t b) {
  const auto& body = sim.bodies()[b];
  auto& series = body_series_[b];
  series.csv.write(sim.time(), body);
  char name[64];
  std::snprintf(name, sizeof name, "_%06d.vtp", frame_);
  write_particles_vtp(directory_ + "/bodies/" + body.name + name, sim.particles(), Kind::body, settings_, {},
                      {body.first_id, body.end_id});
  series.particles.add(sim.time(), body.name + name);
  std::vector<Vec<Dim>> outline;
  for (const auto& offset : body.outline_offsets) outline.push_back(bodies::point_position(body.state, offset));
  std::snprintf(name, sizeof name, "_outline_%06d.vtp", frame_);
  if constexpr (Dim == 2)
    write_outline_vtp(directory_ + "/bodies/" + body.name + name, outline, settings_.compression);
  else
    write_surface_vtp(directory_ + "/bodies/" + body.name + name, outline, body.outline_triangles,
                      settings_.compression);
  series.outline.add(sim.time(), body.name + name);
}

// vorticity_grid_NNNNNN.vti: omega (2D; |omega| in 3D) interpolated from the fluid (s^-1; 0 where
// the fluid fraction is below 1/2, i.e. outside the fluid) and the fluid fraction itself.
template <int Dim>
void OutputSeries<Dim>::write_vorticity_grid(double time, const diagnostics::FluidSampler<Dim>& sampler,
                                             std::span<const double> omega) {
  const auto& grid = *settings_.vorticity_grid;
  std::array<int, Dim> nodes{};
  std::size_t count = 1;
  for (int d = 0; d < Dim; ++d) {
    nodes[d] = static_cast<int>(std::floor((grid.max[d] - grid.min[d]) / grid.spacing + 1e-9)) + 1;
    count *= static_cast<std::size_t>(nodes[d]);
  }
  std::vector<double> vorticity(count), fraction(count);
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t k = 0; k < count; ++k) {
    Vec<Dim> x = grid.min;  // node (i, j[, l]) of index k = i + nodes[0] (j + nodes[1] l)
    std::size_t rest = k;
    for (int d = 0; d < Dim; ++d) {
      x[d] += grid.spacing * static_cast<double>(rest % static_cast<std::size_t>(nodes[d]));
      rest /= static_cast<std::size_t>(nodes[d]);
    }
    fraction[k] = sampler.fluid_fraction(x);
    vorticity[k] = sampler.interpolate(x, omega, 0.5);
  }
  char name[64];
  std::snprintf(name, sizeof name, "vorticity_grid_%06d.vti", grid_frame_++);
  const GridField fields[] = {{"vorticity", vorticity}, {"fluid_fraction", fraction}};
  write_grid_vti<Dim>(directory_ + "/" + name, grid.min, grid.spacing, nodes, fields, settings_.compression);
  grid_->add(time, name);
}

template class OutputSeries<2>;
template class OutputSeries<3>;

}  // namespace impulse::output
