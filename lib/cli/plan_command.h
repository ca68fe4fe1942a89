#pragma once
#include <string>
#include <vector>

namespace anthroplan::cli {

/// `anthroplan plan`: plans a problem and writes its result record. Exit codes: 0 solved (certified),
/// 1 not solved (the record says why), 2 bad input.
int plan_command(const std::vector<std::string>& args);

}  // namespace anthroplan::cli
