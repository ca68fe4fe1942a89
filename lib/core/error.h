#pragma once
/// Misuse and bad input are exceptions; expected planning failures are results (DESIGN.md §3).
#include <stdexcept>
#include <string>

namespace anthroplan {

/// Bad input: a file that cannot be read or does not say what it must. The message names the file, the line
/// (when known, 1-based) or key, and what was expected: "scene.yaml:12: unknown key 'primitve' ...".
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, int line, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

}  // namespace anthroplan
