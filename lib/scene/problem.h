#pragma once
/// A planning problem: figure, scene, start and goal (FORMATS.md "Problem: anthroplan YAML").
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "model/urdf_loader.h"
#include "scene/planning_scene.h"

namespace anthroplan {

/// One Cspace group as a groups file names it (anthroplan-groups/1): its branch label and joint names.
struct NamedGroup {
  std::string branch;
  std::vector<std::string> joints;
};

/// Reads a groups file: `format: anthroplan-groups/1` and `groups: [{branch: b, joints: [j, ...]}, ...]`, in
/// planning order. Every joint must be a DOF of `figure`, named once, 1 to 3 per group (4 in the first).
/// @throws InputError with file and line.
std::vector<NamedGroup> load_groups(const std::string& path, const Figure& figure);

struct Problem {
  std::string source;               ///< the problem file, or "" when assembled from parts
  std::string name;
  FigureSource figure_source;
  std::string scene_path, request_path, groups_path;
  std::shared_ptr<const Figure> figure;
  PlanningScene scene;
  Eigen::VectorXd start, goal;      ///< full configurations (Figure::dof_names order)
  std::vector<NamedGroup> groups;   ///< from the groups file; empty: derive from the tree
  std::vector<std::string> warnings;  ///< e.g. request joints the figure does not have
};

/// Reads an anthroplan problem file and everything it names. @throws InputError (file, line, expected).
Problem load_problem(const std::string& path, const std::vector<std::string>& package_paths = {});

/// A problem from published parts (MotionBenchMaker): URDF, optional SRDF, scene, request; fixed base.
Problem assemble_problem(const FigureSource& figure, const std::string& scene_path, const std::string& request_path);

/// The configuration that sets the named joints and leaves every other DOF at 0 clamped into its limits.
/// A name the figure lacks, or a value outside its limits, is an error (InputError at `file`, `line`) when
/// `strict`; otherwise the name is skipped with a warning and the value clamped (within 1e-6) or rejected.
Eigen::VectorXd configuration_from_names(const Figure& figure, const std::vector<std::pair<std::string, double>>& named,
                                         bool strict, const std::string& file, int line,
                                         std::vector<std::string>& warnings);

}  // namespace anthroplan
