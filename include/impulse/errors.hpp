#pragma once
// The two kinds of failure a user can meet. The library throws; only `main` decides to exit.
#include <stdexcept>
#include <string>

namespace impulse {

// A scene file (or an override) that cannot be run: names the file, the JSON path, what was
// expected and what was found.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& json_path, const std::string& message);
  const std::string& file() const { return file_; }
  const std::string& json_path() const { return json_path_; }

 private:
  std::string file_;
  std::string json_path_;
};

// A run that went wrong (NaN, density out of its band): names step, time and particle.
class SimulationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace impulse
