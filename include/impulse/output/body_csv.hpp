#pragma once
// bodies/<name>.csv: a body's kinematics and the fluid's load on it, one row per output time;
// the header names every column with its unit (2D: loads per metre of depth).
#include <fstream>
#include <string>

#include "impulse/bodies/body.hpp"

namespace impulse::output {

class BodyCsv {
 public:
  explicit BodyCsv(const std::string& path);
  void write(double time, const bodies::Body& body);

 private:
  std::ofstream out_;
  std::string path_;
};

}  // namespace impulse::output
