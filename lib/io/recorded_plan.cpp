#include "io/recorded_plan.h"

#include "core/error.h"
#include "scene/yaml_reader.h"

namespace anthroplan {

RecordedPlan read_result_record(const std::string& path) {
  const yaml::File file(path);  // JSON is YAML: the same validated reader, with line numbers
  const YAML::Node& root = file.root();
  if (!root.IsMap()) file.fail(root, "expected a result record (a JSON object with format anthroplan-result/1)");
  RecordedPlan plan;
  plan.path = path;
  const std::string format = file.string(file.required(root, "format", "result record"), "format");
  if (format != "anthroplan-result/1") file.fail(root["format"], "format: expected anthroplan-result/1, got '" + format + "'");
  plan.problem = file.string(file.required(root, "problem", "result record"), "problem");
  plan.status = file.string(file.required(root, "status", "result record"), "status");
  const YAML::Node jt = file.required(root, "joint_trajectory", "result record");
  plan.joint_names = file.strings(file.required(jt, "joint_names", "joint_trajectory"), "joint_trajectory.joint_names");
  const YAML::Node points = file.required(jt, "points", "joint_trajectory");
  file.expect_sequence(points, "joint_trajectory.points");
  for (const YAML::Node& p : points) {
    const std::vector<double> q = file.numbers(file.required(p, "positions", "trajectory point"), "positions",
                                               static_cast<int>(plan.joint_names.size()));
    plan.points.push_back(Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size())));
  }
  if (const YAML::Node metrics = root["metrics"]; metrics && metrics.IsMap() && metrics["length_rad"])
    plan.length_rad = file.number(metrics["length_rad"], "metrics.length_rad");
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
