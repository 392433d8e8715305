#pragma once
// bodies/<name>_pressure.csv: the fluid's pressure at points on a body's surface that move with
// it (pressure sensors), one row per sensor interval: time_s, then p_<dx>_<dy>_Pa for each sensor
// (dx, dy: its place in the body frame, m) and, with a load reference, cp_<dx>_<dy> =
// p / (rho0 V^2 / 2).
//
// A sensor reads the Shepard interpolation of the fluid particles' pressure at its point,
// sum_j V_j p_j W / sum_j V_j W (diagnostics/fluid_sampler.hpp): the body's own particles take no
// part, so the reading does not depend on the wall condition's body pressures. At a flat wetted
// surface the kernel sees fluid on one side only (fluid fraction about 1/2), so the reading is
// the pressure about 0.4 h into the fluid; a sensor whose fluid fraction is below
// diagnostics::wet_fraction is dry and reads 0, the pressure of the air.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "impulse/bodies/body.hpp"
#include "impulse/diagnostics/fluid_sampler.hpp"
#include "impulse/output/csv_file.hpp"
#include "impulse/scene/settings.hpp"

namespace impulse::output {

class BodyPressureCsv {
 public:
  BodyPressureCsv(const std::string& path, const BodyLoadsOutput& loads, double reference_density,
                  std::optional<double> resume_at = {});
  // `pressure`: the particles' pressure, indexed as the sampler's ParticleSet.
  void write(double time, const bodies::Body<2>& body, const diagnostics::FluidSampler<2>& sampler,
             std::span<const double> pressure);

 private:
  std::vector<Vec<2>> sensors_;
  std::vector<double> reading_;             // Pa, one per sensor: the row being written
  std::optional<double> dynamic_pressure_;  // rho0 V^2 / 2, Pa
  CsvFile file_;
};

}  // namespace impulse::output
