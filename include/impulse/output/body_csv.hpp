#pragma once
// bodies/<name>.csv: a body's kinematics and the fluid's load on it, one row per output time;
// the header names every column with its unit (2D: loads per metre of depth; 3D: the orientation
// as a unit quaternion qw, qx, qy, qz, rotating the body frame, the scene's axes at t = 0, to the
// world's). With a still-water
// level, a column gives the penetration: that level minus the body's lowest point. With a load
// reference (speed V, length L), two more give the force coefficients F / (rho0 V^2 L / 2).
#include <optional>
#include <string>

#include "impulse/bodies/body.hpp"
#include "impulse/output/csv_file.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse::output {

// rho0 V^2 / 2, Pa: the dynamic pressure of a load reference.
inline double dynamic_pressure(const BodyLoadsOutput& loads, double reference_density) {
  return 0.5 * reference_density * *loads.reference_speed * *loads.reference_speed;
}

template <int Dim>
class BodyCsv {
 public:
  // `loads`: the body's entry of OutputSettings::body_loads, if it has one.
  BodyCsv(const std::string& path, std::optional<double> still_water_level, const BodyLoadsOutput* loads,
          double reference_density, std::optional<double> resume_at = {});
  void write(double time, const bodies::Body<Dim>& body);

 private:
  std::optional<double> still_water_level_;
  std::optional<double> force_scale_;  // rho0 V^2 L / 2, N per metre of depth (2D)
  CsvFile file_;
};

}  // namespace impulse::output
