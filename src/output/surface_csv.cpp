#include "impulse/output/surface_csv.hpp"

#include <cmath>
#include <iomanip>
#include <vector>

#include "impulse/errors.hpp"

namespace impulse::output {

namespace {

void check(std::ofstream& out, const std::string& path) {
  out.flush();
  if (!out) throw SimulationError("cannot write " + path);
}

}  // namespace

SurfaceCsv::SurfaceCsv(const std::string& directory, const FreeSurfaceOutput& settings, double particle_spacing)
    : settings_(settings),
      particle_spacing_(particle_spacing),
      profiles_path_(directory + "/surface_profiles.csv"),
      gauges_path_(directory + "/surface_gauges.csv") {
  if (!settings_.profile_times.empty()) {
    profiles_.open(profiles_path_);
    profiles_ << "time_s,x_m,surface_y_m,highest_particle_y_m\n";
    check(profiles_, profiles_path_);
  }
  if (!settings_.gauges.empty()) {
    gauges_.open(gauges_path_);
    gauges_ << "time_s";
    for (double x : settings_.gauges) gauges_ << ",gauge_" << x << "_y_m,gauge_" << x << "_highest_y_m";
    gauges_ << '\n';
    check(gauges_, gauges_path_);
  }
}

void SurfaceCsv::write_profile(double time, const diagnostics::FluidSampler& sampler) {
  const double from = settings_.profile_from, spacing = settings_.profile_spacing;
  const auto points = static_cast<std::size_t>(std::floor((settings_.profile_to - from) / spacing + 1e-9)) + 1;
  std::vector<double> surface(points), highest(points);
#pragma omp parallel for schedule(dynamic, 8)
  for (std::size_t k = 0; k < points; ++k) {
    const double x = from + static_cast<double>(k) * spacing;
    surface[k] = sampler.surface_by_fluid_fraction(x);
    highest[k] = sampler.surface_by_highest_particle(x, particle_spacing_, particle_spacing_);
  }
  profiles_ << std::setprecision(10);
  for (std::size_t k = 0; k < points; ++k)
    profiles_ << time << ',' << from + static_cast<double>(k) * spacing << ',' << surface[k] << ',' << highest[k]
              << '\n';
  check(profiles_, profiles_path_);
}

void SurfaceCsv::write_gauges(double time, const diagnostics::FluidSampler& sampler) {
  gauges_ << std::setprecision(10) << time;
  for (double x : settings_.gauges)
    gauges_ << ',' << sampler.surface_by_fluid_fraction(x) << ','
            << sampler.surface_by_highest_particle(x, particle_spacing_, particle_spacing_);
  gauges_ << '\n';
  check(gauges_, gauges_path_);
}

}  // namespace impulse::output
