#pragma once
// bodies/<name>.csv: a body's kinematics and the fluid's load on it, one row per output time;
// the header names every column with its unit (2D: loads per metre of depth). With a still-water
// level, a last column gives the penetration: that level minus the body's lowest point.
#include <optional>
#include <string>

#include "impulse/bodies/body.hpp"
#include "impulse/output/csv_file.hpp"

namespace impulse::output {

class BodyCsv {
 public:
  BodyCsv(const std::string& path, std::optional<double> still_water_level, std::optional<double> resume_at = {});
  void write(double time, const bodies::Body& body);

 private:
  std::optional<double> still_water_level_;
  CsvFile file_;
};

}  // namespace impulse::output
