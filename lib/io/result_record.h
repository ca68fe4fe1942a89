#pragma once
/// The result record of FORMATS.md ("anthroplan-result/1"), written as JSON.
#include <string>

#include "planner/planner.h"
#include "smoothing/smoothing.h"

namespace anthroplan {

/// The record for one planning run. `problem_label` is what the record names as the problem (its path).
/// `smoothing`: the settings of the smoothing stage that ran on the result (smooth_plan.h).
std::string result_record_json(const Problem& problem, const std::string& problem_label, const PlannerSettings& settings,
                               const PlanResult& result, const SmoothingSettings& smoothing);
/// The same for a result that was not smoothed.
std::string result_record_json(const Problem& problem, const std::string& problem_label, const PlannerSettings& settings,
                               const PlanResult& result);

/// Writes `text` to `path` atomically (a temporary file renamed into place): never a half-written file.
/// @throws std::runtime_error when the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace anthroplan
