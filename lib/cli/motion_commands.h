#pragma once
/// `anthroplan render` and `anthroplan export`: a result record's motion as pictures and as animated glTF.
#include <string>
#include <vector>

namespace anthroplan::cli {

int render_command(const std::vector<std::string>& args);
int export_command(const std::vector<std::string>& args);

}  // namespace anthroplan::cli
