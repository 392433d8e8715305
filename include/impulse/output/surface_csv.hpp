#pragma once
// Free-surface measurements as CSV, in the output directory (method: diagnostics/fluid_sampler.hpp):
//   surface_profiles.csv  time_s, x_m, surface_y_m (fluid fraction 1/2), highest_particle_y_m
//                         one row per point of each profile, at the scene's profile times
//   surface_gauges.csv    time_s, then for each gauge x: gauge_<x>_y_m and gauge_<x>_highest_y_m
//                         (3D: for each gauge (x, z): gauge_<x>_<z>_y_m and gauge_<x>_<z>_highest_y_m)
// y is the height above y = 0 (the tank floor in the shipped scenes); NaN where a column holds no fluid.
#include <memory>
#include <optional>
#include <string>

#include "impulse/diagnostics/fluid_sampler.hpp"
#include "impulse/output/csv_file.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse::output {

// Profiles are 2D.
template <int Dim>
class SurfaceCsv {
 public:
  SurfaceCsv(const std::string& directory, const FreeSurfaceOutput<Dim>& settings, double particle_spacing,
             std::optional<double> resume_at = {});
  void write_profile(double time, const diagnostics::FluidSampler<Dim>& sampler);
  void write_gauges(double time, const diagnostics::FluidSampler<Dim>& sampler);

 private:
  FreeSurfaceOutput<Dim> settings_;
  double particle_spacing_;
  std::unique_ptr<CsvFile> profiles_, gauges_;  // only those the settings ask for
};

extern template class SurfaceCsv<2>;
extern template class SurfaceCsv<3>;

}  // namespace impulse::output
