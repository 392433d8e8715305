#include "impulse/output/body_csv.hpp"

#include <iomanip>

namespace impulse::output {

namespace {

std::optional<double> force_scale(const BodyLoadsOutput* loads, double reference_density) {
  if (loads == nullptr || !loads->coefficients()) return {};
  return dynamic_pressure(*loads, reference_density) * *loads->reference_length;
}

template <int Dim>
std::string kinematics_header() {
  if constexpr (Dim == 2)
    return "time_s,x_m,y_m,angle_rad,u_m_per_s,v_m_per_s,omega_rad_per_s,fluid_force_x_N_per_m,"
           "fluid_force_y_N_per_m,fluid_torque_N_m_per_m";
  else
    return "time_s,x_m,y_m,z_m,qw,qx,qy,qz,u_m_per_s,v_m_per_s,w_m_per_s,omega_x_rad_per_s,omega_y_rad_per_s,"
           "omega_z_rad_per_s,fluid_force_x_N,fluid_force_y_N,fluid_force_z_N,fluid_torque_x_N_m,"
           "fluid_torque_y_N_m,fluid_torque_z_N_m";
}

template <class T>
void columns(std::ostream& out, const T& v) {
  if constexpr (std::is_arithmetic_v<T>)
    out << ',' << v;
  else
    for (int k = 0; k < v.size(); ++k) out << ',' << v[k];
}

void columns(std::ostream& out, const Eigen::Quaterniond& q) {
  out << ',' << q.w() << ',' << q.x() << ',' << q.y() << ',' << q.z();
}

}  // namespace

template <int Dim>
BodyCsv<Dim>::BodyCsv(const std::string& path, std::optional<double> still_water_level, const BodyLoadsOutput* loads,
                      double reference_density, std::optional<double> resume_at)
    : still_water_level_(still_water_level),
      force_scale_(force_scale(loads, reference_density)),
      file_(path,
            kinematics_header<Dim>() + ",bottom_m,top_m,stopped" + (still_water_level ? ",penetration_m" : "") +
                (force_scale_ ? ",force_coefficient_x,force_coefficient_y" : ""),
            resume_at) {}

template <int Dim>
void BodyCsv<Dim>::write(double time, const bodies::Body<Dim>& body) {
  const auto& s = body.state;
  const auto [bottom, top] = body.vertical_extent(s);
  auto& out = file_.out();
  out << std::setprecision(12) << time;
  columns(out, s.centre);
  columns(out, s.orientation);
  columns(out, s.velocity);
  columns(out, s.angular_velocity);
  columns(out, body.fluid_force);
  columns(out, body.fluid_torque);
  out << ',' << bottom << ',' << top << ',' << (body.stopped ? 1 : 0);
  if (still_water_level_) out << ',' << *still_water_level_ - bottom;
  if (force_scale_) out << ',' << body.fluid_force.x() / *force_scale_ << ',' << body.fluid_force.y() / *force_scale_;
  file_.end_row();
}

template class BodyCsv<2>;
template class BodyCsv<3>;

}  // namespace impulse::output
