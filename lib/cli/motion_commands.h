#pragma once
/// The commands that read a result record: `anthroplan render` and `anthroplan export` (its motion as pictures
/// and as animated glTF) and `anthroplan verify` (its claims replayed by the exact backend).
#include <string>
#include <vector>

namespace anthroplan::cli {

int render_command(const std::vector<std::string>& args);
int export_command(const std::vector<std::string>& args);
int verify_command(const std::vector<std::string>& args);

}  // namespace anthroplan::cli
