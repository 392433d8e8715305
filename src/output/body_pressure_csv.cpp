#include "impulse/output/body_pressure_csv.hpp"

#include <iomanip>
#include <sstream>

#include "impulse/output/body_csv.hpp"

namespace impulse::output {

namespace {

std::string header(const BodyLoadsOutput& loads) {
  std::ostringstream out;
  out << "time_s";
  for (const auto& x : loads.sensors) out << ",p_" << x.x() << '_' << x.y() << "_Pa";
  if (loads.coefficients())
    for (const auto& x : loads.sensors) out << ",cp_" << x.x() << '_' << x.y();
  return out.str();
}

}  // namespace

BodyPressureCsv::BodyPressureCsv(const std::string& path, const BodyLoadsOutput& loads, double reference_density,
                                 std::optional<double> resume_at)
    : sensors_(loads.sensors), reading_(sensors_.size()), file_(path, header(loads), resume_at) {
  if (loads.coefficients()) dynamic_pressure_ = dynamic_pressure(loads, reference_density);
}

void BodyPressureCsv::write(double time, const bodies::Body<2>& body, const diagnostics::FluidSampler<2>& sampler,
                            std::span<const double> pressure) {
  for (std::size_t k = 0; k < sensors_.size(); ++k)
    reading_[k] =
        sampler.interpolate(bodies::point_position(body.state, sensors_[k]), pressure, diagnostics::wet_fraction);
  auto& out = file_.out();
  out << std::setprecision(10) << time;
  for (const double value : reading_) out << ',' << value;
  if (dynamic_pressure_)
    for (const double value : reading_) out << ',' << value / *dynamic_pressure_;
  file_.end_row();
}

}  // namespace impulse::output
