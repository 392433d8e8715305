#include "impulse/output/surface_csv.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <vector>

namespace impulse::output {

namespace {

// How a gauge names its columns: its x (3D: x_z).
std::string place(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}
std::string place(const Vec<2>& xz) { return place(xz.x()) + '_' + place(xz.y()); }

}  // namespace

template <int Dim>
SurfaceCsv<Dim>::SurfaceCsv(const std::string& directory, const FreeSurfaceOutput<Dim>& settings,
                            double particle_spacing, std::optional<double> resume_at)
    : settings_(settings), particle_spacing_(particle_spacing) {
  if (!settings_.profile_times.empty())
    profiles_ = std::make_unique<CsvFile>(directory + "/surface_profiles.csv",
                                          "time_s,x_m,surface_y_m,highest_particle_y_m", resume_at);
  if (!settings_.gauges.empty()) {
    std::ostringstream header;
    header << "time_s";
    for (const auto& at : settings_.gauges)
      header << ",gauge_" << place(at) << "_y_m,gauge_" << place(at) << "_highest_y_m";
    gauges_ = std::make_unique<CsvFile>(directory + "/surface_gauges.csv", header.str(), resume_at);
  }
}

template <int Dim>
void SurfaceCsv<Dim>::write_profile(double time, const diagnostics::FluidSampler<Dim>& sampler) {
  if constexpr (Dim == 2) {
    const double from = settings_.profile_from, spacing = settings_.profile_spacing;
    const auto points = static_cast<std::size_t>(std::floor((settings_.profile_to - from) / spacing + 1e-9)) + 1;
    std::vector<double> surface(points), highest(points);
#pragma omp parallel for schedule(dynamic, 8)
    for (std::size_t k = 0; k < points; ++k) {
      const double x = from + static_cast<double>(k) * spacing;
      surface[k] = sampler.surface_by_fluid_fraction(x);
      highest[k] = sampler.surface_by_highest_particle(x, particle_spacing_, particle_spacing_);
    }
    for (std::size_t k = 0; k < points; ++k) {
      if (k > 0) profiles_->out() << '\n';
      profiles_->out() << std::setprecision(10) << time << ',' << from + static_cast<double>(k) * spacing << ','
                       << surface[k] << ',' << highest[k];
    }
    profiles_->end_row();
  }
}

template <int Dim>
void SurfaceCsv<Dim>::write_gauges(double time, const diagnostics::FluidSampler<Dim>& sampler) {
  auto& out = gauges_->out();
  out << std::setprecision(10) << time;
  for (const auto& at : settings_.gauges)
    out << ',' << sampler.surface_by_fluid_fraction(at) << ','
        << sampler.surface_by_highest_particle(at, particle_spacing_, particle_spacing_);
  gauges_->end_row();
}

template class SurfaceCsv<2>;
template class SurfaceCsv<3>;

}  // namespace impulse::output
