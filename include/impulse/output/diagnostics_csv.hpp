#pragma once
// diagnostics.csv: one row per output time; the header names every column with its unit.
#include <cstdint>
#include <optional>
#include <string>

#include "impulse/diagnostics/conservation.hpp"
#include "impulse/output/csv_file.hpp"

namespace impulse::output {

struct DiagnosticsRow {
  double time = 0.0;
  double dt = 0.0;
  std::int64_t step = 0;
  std::size_t particles = 0;
  std::int64_t removed = 0;
  std::int64_t correction_fallbacks = 0;
  diagnostics::Conservation<2> fluid;
  std::size_t fluid_inside_bodies = 0;  // leak checks: 0 in a sound run
  std::size_t fluid_inside_walls = 0;
};

class DiagnosticsCsv {
 public:
  explicit DiagnosticsCsv(const std::string& path, std::optional<double> resume_at = {});
  void write(const DiagnosticsRow& row);

 private:
  CsvFile file_;
};

}  // namespace impulse::output
