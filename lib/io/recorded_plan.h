#pragma once
/// Reading a result record (FORMATS.md, "anthroplan-result/1") back: what pictures and exports need of it.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/figure.h"

namespace anthroplan {

struct RecordedPlan {
  std::string path;     ///< the record file
  std::string problem;  ///< the problem as the record names it (a path, relative to where plan ran)
  std::string status;
  std::vector<std::string> joint_names;
  std::vector<Eigen::VectorXd> points;  ///< joint_trajectory positions, in joint_names order
  std::optional<double> length_rad;     ///< metrics.length_rad, where the record has it
};

/// Reads the record at `path`. Fields other than format, problem, status, joint_trajectory and
/// metrics.length_rad are not read (records may carry more). @throws InputError naming the file, line and key for a record that is
/// not one: wrong format, a point with the wrong number of positions, a non-number.
RecordedPlan read_result_record(const std::string& path);

/// The record's trajectory in `figure`'s DOF order. @throws InputError when the record names a joint the
/// figure lacks or lacks one of its DOFs (the record was made with another figure).
std::vector<Eigen::VectorXd> trajectory_for(const RecordedPlan& plan, const Figure& figure);

}  // namespace anthroplan
