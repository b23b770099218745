#include "gouge/error.hpp"

namespace gouge {

std::string SourceLoc::str() const {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    s.append(":").append(std::to_string(line));
    if (column > 0) s.append(":").append(std::to_string(column));
  }
  return s;
}

static std::string compose(const SourceLoc& loc, const std::string& key, const std::string& msg) {
  std::string s = loc.str();
  s.append(": ");
  if (!key.empty()) s.append("'").append(key).append("': ");
  return s.append(msg);
}

InputError::InputError(SourceLoc loc, std::string key, std::string message)
    : Error(compose(loc, key, message)),
      loc_(std::move(loc)),
      key_(std::move(key)),
      message_(std::move(message)) {}

}  // namespace gouge
