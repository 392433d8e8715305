#include "impulse/output/csv_file.hpp"

#include <cstdlib>
#include <sstream>
#include <vector>

#include "impulse/errors.hpp"

namespace impulse::output {

namespace {

// The rows of an existing file up to `time` (inclusive, to round-off), header first.
std::vector<std::string> rows_until(const std::string& path, const std::string& header, double time) {
  std::ifstream in(path);
  std::vector<std::string> kept{header};
  std::string line;
  if (!std::getline(in, line)) return kept;
  if (line != header) throw SimulationError("cannot resume " + path + ": its header is not this run's");
  const double last = time + 1e-12 * std::max(1.0, std::abs(time));
  while (std::getline(in, line)) {
    char* end = nullptr;
    const double t = std::strtod(line.c_str(), &end);
    if (end == line.c_str() || t > last) break;  // rows are in time order
    kept.push_back(line);
  }
  return kept;
}

}  // namespace

CsvFile::CsvFile(std::string path, const std::string& header, std::optional<double> resume_at)
    : path_(std::move(path)) {
  const std::vector<std::string> kept = resume_at ? rows_until(path_, header, *resume_at) : std::vector{header};
  out_.open(path_, std::ios::trunc);
  for (const auto& row : kept) out_ << row << '\n';
  out_.flush();
  if (!out_) throw SimulationError("cannot write " + path_);
}

void CsvFile::end_row() {
  out_ << '\n';
  out_.flush();
  if (!out_) throw SimulationError("cannot write " + path_);
}

}  // namespace impulse::output
