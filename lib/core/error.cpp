#include "core/error.h"

#include <algorithm>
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

void reject_nul_bytes(const std::string& file, const std::string& text, const std::string& kind) {
  const size_t nul = text.find('\0');
  if (nul == std::string::npos) return;
  const auto end = text.begin() + static_cast<std::ptrdiff_t>(nul);
  throw InputError(file, 1 + static_cast<int>(std::count(text.begin(), end, '\n')), "a NUL byte: expected " + kind);
}

InputError::InputError(const std::string& file, int line, const std::string& what)
    : std::runtime_error(compose(file, line, what)), file_(file), line_(line) {}

}  // namespace anthroplan
