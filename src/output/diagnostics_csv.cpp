#include "impulse/output/diagnostics_csv.hpp"

#include <iomanip>
#include <ostream>
#include <string>
#include <type_traits>

namespace impulse::output {

namespace {

template <int Dim>
std::string header() {
  if constexpr (Dim == 2)
    return "time_s,dt_s,step,particles,removed_particles,fluid_particles,kinetic_energy_J_per_m,"
           "potential_energy_J_per_m,momentum_x_kg_m_per_s_per_m,momentum_y_kg_m_per_s_per_m,"
           "angular_momentum_z_kg_m2_per_s_per_m,angular_momentum_about_centre_of_mass_kg_m2_per_s_per_m,"
           "max_speed_m_per_s,max_density_deviation,correction_fallbacks,fluid_particles_inside_bodies,"
           "fluid_particles_inside_walls";
  else
    return "time_s,dt_s,step,particles,removed_particles,fluid_particles,kinetic_energy_J,potential_energy_J,"
           "momentum_x_kg_m_per_s,momentum_y_kg_m_per_s,momentum_z_kg_m_per_s,angular_momentum_x_kg_m2_per_s,"
           "angular_momentum_y_kg_m2_per_s,angular_momentum_z_kg_m2_per_s,"
           "angular_momentum_about_centre_of_mass_x_kg_m2_per_s,angular_momentum_about_centre_of_mass_y_kg_m2_per_s,"
           "angular_momentum_about_centre_of_mass_z_kg_m2_per_s,max_speed_m_per_s,max_density_deviation,"
           "correction_fallbacks,fluid_particles_inside_bodies,fluid_particles_inside_walls";
}

// The components of a vector (or the one value of a 2D angular momentum), comma-separated.
template <class T>
void components(std::ostream& out, const T& value) {
  if constexpr (std::is_arithmetic_v<T>) {
    out << value;
  } else {
    for (int d = 0; d < value.size(); ++d) out << (d ? "," : "") << value[d];
  }
}

}  // namespace

template <int Dim>
DiagnosticsCsv<Dim>::DiagnosticsCsv(const std::string& path, std::optional<double> resume_at)
    : file_(path, header<Dim>(), resume_at) {}

template <int Dim>
void DiagnosticsCsv<Dim>::write(const DiagnosticsRow<Dim>& r) {
  auto& out = file_.out();
  out << std::setprecision(12) << r.time << ',' << r.dt << ',' << r.step << ',' << r.particles << ',' << r.removed
      << ',' << r.fluid.fluid_particles << ',' << r.fluid.kinetic_energy << ',' << r.fluid.potential_energy << ',';
  components(out, r.fluid.momentum);
  out << ',';
  components(out, r.fluid.angular_momentum);
  out << ',';
  components(out, r.fluid.angular_momentum_about_centre);
  out << ',' << r.fluid.max_speed << ',' << r.fluid.max_density_deviation << ',' << r.correction_fallbacks << ','
      << r.fluid_inside_bodies << ',' << r.fluid_inside_walls;
  file_.end_row();
}

template class DiagnosticsCsv<2>;
template class DiagnosticsCsv<3>;

}  // namespace impulse::output
