#pragma once
// diagnostics.csv: one row per output time; the header names every column with its unit.
#include <cstdint>
#include <optional>
#include <string>

#include "impulse/diagnostics/conservation.hpp"
#include "impulse/output/csv_file.hpp"

namespace impulse::output {

template <int Dim>
struct DiagnosticsRow {
  double time = 0.0;
  double dt = 0.0;
  std::int64_t step = 0;
  std::size_t particles = 0;
  std::int64_t removed = 0;
  std::int64_t correction_fallbacks = 0;
  diagnostics::Conservation<Dim> fluid;
  std::size_t fluid_inside_bodies = 0;  // leak checks: 0 in a sound run
  std::size_t fluid_inside_walls = 0;
};

// 2D: energies and momenta per metre of depth, the angular momentum's z component; 3D: totals,
// the angular momentum's three components.
template <int Dim>
class DiagnosticsCsv {
 public:
  explicit DiagnosticsCsv(const std::string& path, std::optional<double> resume_at = {});
  void write(const DiagnosticsRow<Dim>& row);

 private:
  CsvFile file_;
};

extern template class DiagnosticsCsv<2>;
extern template class DiagnosticsCsv<3>;

}  // namespace impulse::output
