#pragma once
// The validation tests' scenes, loaded as load_scene does. With IMPULSE_VALIDATION_PAIR_PRECISION=single
// in the environment the pair terms run in single precision wherever the scene's viscosity
// allows it (scene key /limits/pair_precision), so that one run of the validation label measures
// that option's accuracy cost on every case (docs/performance.md); elsewhere the scene is kept.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "impulse/errors.hpp"
#include "impulse/scene/load_scene.hpp"

namespace impulse::validation {

template <int Dim = 2>
Settings<Dim> load(const std::string& path, const std::vector<std::string>& overrides = {}) {
  const char* precision = std::getenv("IMPULSE_VALIDATION_PAIR_PRECISION");
  if (precision == nullptr || std::string(precision) != "single") return load_scene<Dim>(path, overrides);
  std::ifstream in(path);
  const bool has_limits = nlohmann::json::parse(in).contains("limits");
  std::vector<std::string> single = overrides;
  single.push_back(has_limits ? "/limits/pair_precision=\"single\"" : "/limits={\"pair_precision\": \"single\"}");
  try {
    Settings<Dim> settings = load_scene<Dim>(path, single);
    std::printf("%s: pair terms in single precision\n", path.c_str());
    return settings;
  } catch (const InputError& e) {
    std::printf("%s: pair terms in double precision (single not available: %s)\n", path.c_str(), e.what());
    return load_scene<Dim>(path, overrides);
  }
}

}  // namespace impulse::validation
