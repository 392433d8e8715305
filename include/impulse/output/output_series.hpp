#pragma once
// The output of a run in one directory:
//   fluid.pvd, fluid_NNNNNN.vtp          the fluid particles at every output time
//   boundary.pvd, boundary_NNNNNN.vtp    the wall particles, when the scene writes boundaries
//   walls.vtp                            the surfaces of STL walls (3D), once
//   diagnostics.csv                      one row per output time (diagnostics_csv.hpp)
//   bodies/<name>.csv                    each body's kinematics and loads (body_csv.hpp)
//   bodies/<name>.pvd, <name>_NNNNNN.vtp its particles
//   bodies/<name>_outline.pvd, <name>_outline_NNNNNN.vtp   its outline
//   bodies/<name>_pressure.csv           its pressure sensors, at their own times (body_pressure_csv.hpp)
// and the measurements at their own times (schedule.hpp):
//   surface_profiles.csv, surface_gauges.csv   the free surface (surface_csv.hpp)
//   vorticity_grid.pvd, vorticity_grid_NNNNNN.vti
//   probes.csv                                 pressure at fixed points
// Resumed at a checkpoint's time, every file keeps what it held up to that time.
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "impulse/diagnostics/fluid_sampler.hpp"
#include "impulse/output/body_csv.hpp"
#include "impulse/output/body_pressure_csv.hpp"
#include "impulse/output/csv_file.hpp"
#include "impulse/output/diagnostics_csv.hpp"
#include "impulse/output/schedule.hpp"
#include "impulse/output/surface_csv.hpp"
#include "impulse/output/vtk_writer.hpp"
#include "impulse/simulation.hpp"

namespace impulse {

// The passes the run adds to the step's (Simulation::pipeline): frames at output times, the
// measurements a scene asks for, and the vorticity only when a field or the grid needs it.
template <int Dim>
std::vector<PipelinePass> output_pipeline(const OutputSettings<Dim>& output);

}  // namespace impulse

namespace impulse::output {

// Creates `directory` (with its parents) and checks that it takes a file; InputError at the
// scene's /output/directory if not. Returns `directory`.
std::string prepare_output_directory(const std::string& directory, const std::string& scene_file);

// Surface profiles, the vorticity grid and body pressure sensors are 2D: a 3D series writes the
// particle frames, diagnostics.csv, the bodies' CSVs and surfaces, the surface gauges and the probes.
template <int Dim>
class OutputSeries {
 public:
  // `resume_at`: the time of the checkpoint a run restarts from; none for a new run.
  OutputSeries(const std::string& directory, const Settings<Dim>& scene, const std::vector<bodies::Body<Dim>>& bodies,
               std::optional<double> resume_at);

  // Does the scene ask for measurements at their own times?
  bool measures() const {
    return settings_.free_surface || settings_.vorticity_grid || settings_.pressure_probes || senses_bodies_;
  }

  // Measurements at their own times (free surface, vorticity grid, probes, body sensors); called
  // after every step.
  void measure(Simulation<Dim>& sim);

  // A frame: the particle files, each body's row and files, and a row of diagnostics.csv.
  void write(Simulation<Dim>& sim);

 private:
  void write_body(Simulation<Dim>& sim, std::size_t b);
  void write_vorticity_grid(double time, const diagnostics::FluidSampler<Dim>& sampler, std::span<const double> omega);

  struct BodySeries {
    BodyCsv<Dim> csv;
    PvdCollection particles;
    PvdCollection outline;
    std::unique_ptr<BodyPressureCsv> pressure;  // with sensors
    Schedule sensor_times;
  };
  std::vector<BodySeries> body_series_;
  std::string directory_;
  OutputSettings<Dim> settings_;
  PvdCollection fluid_;
  PvdCollection boundary_;
  DiagnosticsCsv<Dim> diagnostics_;
  int frame_;
  std::unique_ptr<SurfaceCsv<Dim>> surface_;
  Schedule profile_times_, gauge_times_, grid_times_, probe_times_;
  std::unique_ptr<CsvFile> probes_;
  std::unique_ptr<PvdCollection> grid_;
  int grid_frame_ = 0;
  bool senses_bodies_ = false;
};

extern template class OutputSeries<2>;
extern template class OutputSeries<3>;

}  // namespace impulse::output
