#include "core/error.h"

#include <sstream>

namespace anthroplan {

namespace {
std::string compose(const std::string& file, int line, const std::string& what) {
  std::ostringstream s;
  s << (file.empty() ? std::string("<input>") : file);
  if (line > 0) s << ":" << line;
  s << ": " << what;
  return s.str();
}
}  // namespace

InputError::InputError(const std::string& file, int line, const std::string& what)
    : std::runtime_error(compose(file, line, what)), file_(file), line_(line) {}

}  // namespace anthroplan
