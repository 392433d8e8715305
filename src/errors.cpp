#include "impulse/errors.hpp"

namespace impulse {

static std::string compose(const std::string& file, const std::string& json_path, const std::string& message) {
  std::string text = file.empty() ? std::string("scene") : file;
  if (!json_path.empty()) text.append(": ").append(json_path);
  return text.append(": ").append(message);
}

InputError::InputError(const std::string& file, const std::string& json_path, const std::string& message)
    : std::runtime_error(compose(file, json_path, message)), file_(file), json_path_(json_path) {}

}  // namespace impulse
