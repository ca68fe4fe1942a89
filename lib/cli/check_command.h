#pragma once
/// `anthroplan check`: loads a problem and reports whether its start and goal are valid.
#include <string>
#include <vector>

namespace anthroplan::cli {

/// Exit codes: 0 both valid, 1 start or goal invalid, 2 bad input (message on stderr).
int check_command(const std::vector<std::string>& args);

}  // namespace anthroplan::cli
