#include "io/recorded_plan.h"

#include <filesystem>

#include "core/error.h"
#include "scene/yaml_reader.h"

namespace anthroplan {

/// The largest result record read: yaml-cpp keeps a node per number, about 200 bytes for each byte of JSON,
/// and a record of 100,000 points of 14 joints is about 10 MB.
constexpr std::uintmax_t kMaxRecordBytes = 16u << 20;

RecordedPlan read_result_record(const std::string& path) {
  std::error_code error;
  if (const std::uintmax_t bytes = std::filesystem::file_size(path, error); !error && bytes > kMaxRecordBytes)
    throw InputError(path, 0, "a result record of " + std::to_string(bytes >> 20) + " MB: larger than the " +
                                  std::to_string(kMaxRecordBytes >> 20) + " MB anthroplan reads (about 150,000 trajectory points)");
  const yaml::File file(path);  // JSON is YAML: the same validated reader, with line numbers
  const YAML::Node& root = file.root();
  if (!root.IsMap()) file.fail(root, "expected a result record (a JSON object with format anthroplan-result/1)");
  RecordedPlan plan;
  plan.path = path;
  const std::string format = file.string(file.required(root, "format", "result record"), "format");
  if (format != "anthroplan-result/1") file.fail(root["format"], "format: expected anthroplan-result/1, got '" + format + "'");
  plan.problem = file.string(file.required(root, "problem", "result record"), "problem");
  plan.status = file.string(file.required(root, "status", "result record"), "status");
  if (plan.status != "solved" && plan.status != "no_path" && plan.status != "start_in_collision" &&
      plan.status != "goal_in_collision" && plan.status != "timeout")
    file.fail(root["status"], "status '" + plan.status + "': expected solved, no_path, start_in_collision, "
                              "goal_in_collision or timeout");
  const YAML::Node jt = file.required(root, "joint_trajectory", "result record");
  if (!jt.IsMap()) file.fail(jt, "joint_trajectory: expected a map of joint_names and points");
  plan.joint_names = file.strings(file.required(jt, "joint_names", "joint_trajectory"), "joint_trajectory.joint_names");
  const YAML::Node points = file.required(jt, "points", "joint_trajectory");
  file.expect_sequence(points, "joint_trajectory.points");
  double last_time = 0;
  for (const YAML::Node& p : points) {
    if (!p.IsMap()) file.fail(p, "trajectory point: expected a map of positions and time_from_start");
    const std::vector<double> q = file.numbers(file.required(p, "positions", "trajectory point"), "positions",
                                               static_cast<int>(plan.joint_names.size()));
    plan.points.push_back(Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size())));
    if (const YAML::Node t = p["time_from_start"]) {
      const double time = file.number(t, "time_from_start");
      if (time < last_time) file.fail(t, "time_from_start " + std::to_string(time) + ": before the point before it, or negative");
      last_time = time;
    }
  }
  // A solved record says its length (FORMATS.md), which verify checks: a misspelt or missing key is bad input.
  const YAML::Node metrics = root["metrics"];
  if (plan.status == "solved" || (metrics && !metrics.IsNull())) {
    const YAML::Node m = file.required(root, "metrics", "result record");
    if (!m.IsMap()) file.fail(m, "metrics: expected a map (length_rad, min_clearance_m, ...)");
    if (plan.status == "solved" || (m["length_rad"] && !m["length_rad"].IsNull()))
      plan.length_rad = file.number(file.required(m, "length_rad", "metrics"), "metrics.length_rad");
  }
  return plan;
}

std::vector<Eigen::VectorXd> trajectory_for(const RecordedPlan& plan, const Figure& figure) {
  std::vector<int> dof_of_column;
  std::vector<char> seen(figure.dof_count(), 0);
  for (const std::string& name : plan.joint_names) {
    const int d = figure.find_dof(name);
    if (d < 0) throw InputError(plan.path, 0, "joint_trajectory names joint '" + name + "', which the figure does not have");
    dof_of_column.push_back(d);
    seen[d] = 1;
  }
  for (int d = 0; d < figure.dof_count(); ++d)
    if (!seen[d]) throw InputError(plan.path, 0, "joint_trajectory lacks the figure's joint '" + figure.dof_names()[d] + "'");
  std::vector<Eigen::VectorXd> out;
  for (const Eigen::VectorXd& p : plan.points) {
    Eigen::VectorXd q(figure.dof_count());
    for (size_t c = 0; c < dof_of_column.size(); ++c) q[dof_of_column[c]] = p[static_cast<Eigen::Index>(c)];
    out.push_back(q);
  }
  return out;
}

}  // namespace anthroplan
