#pragma once
// One CSV output file: a header line, then rows whose first column is the time (s). A run
// restarted from a checkpoint at time t resumes the file: the header and the rows up to t stay,
// later rows (written after that checkpoint by the interrupted run) are dropped, new rows follow.
#include <fstream>
#include <optional>
#include <string>

namespace impulse::output {

class CsvFile {
 public:
  CsvFile(std::string path, const std::string& header, std::optional<double> resume_at = {});
  std::ofstream& out() { return out_; }
  void end_row();  // '\n', flush, and a SimulationError if the disk refused it

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace impulse::output
