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

/// Text files are text: a NUL byte (binary data, a file cut in a copy) would be read as something else.
/// @throws InputError at the line of the first NUL in `text` (read from `file`), saying it expected `kind`
/// ("YAML text", "XML text").
void reject_nul_bytes(const std::string& file, const std::string& text, const std::string& kind);

}  // namespace anthroplan
