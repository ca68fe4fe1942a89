#include "core/error.h"

namespace anthroplan {

namespace {
std::string compose(const std::string& file, int line, const std::string& what) {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (line > 0) s += ":" + std::to_string(line);
  return s + ": " + what;
}
}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& what)
    : std::runtime_error(compose(file, line, what)), file_(file), line_(line) {}

}  // namespace anthroplan
