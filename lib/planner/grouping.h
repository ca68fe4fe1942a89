#pragma once
/// The grouping scheme (DESIGN.md §3): the figure's DOFs split into Cspace groups in depth-first order —
/// the base, the spine, then the branches (right arm, left arm, head, legs by default) — N joints per group.
/// Every group after the first has, as its first axis, the parameter of the group planned just before it.
#include <string>
#include <vector>

#include "model/figure.h"

namespace anthroplan {

struct GroupSpec {
  std::vector<int> dofs;            ///< the group's own joints (DOF indices), 1 to 3
  bool has_parameter = true;        ///< axis 0 is the preceding group's parameter t
  std::vector<int> links;           ///< links with geometry whose pose depends on these DOFs and no later group's
  std::string branch;               ///< "base", "spine", "right_arm", "left_arm", "head", "right_leg", ...
};

struct GroupingSettings {
  int joints_per_group = 2;  ///< 1, 2 or 3
  /// Branch order after the spine; branches not named come after, in depth-first order.
  std::vector<std::string> branch_order = {"right_arm", "left_arm", "head", "right_leg", "left_leg"};
};

/// Derives the grouping from the kinematic tree. The base joints (base_x, base_y, base_yaw) form the first
/// group; base_z, when present, joins the first spine group as an extra joint. A group whose joints move no
/// geometry of their own joins the next group of its branch (up to 3 joints). Links fixed to the world (no
/// DOF above them) belong to no group: every group checks against them.
/// @throws std::invalid_argument for joints_per_group outside 1..3.
std::vector<GroupSpec> derive_groups(const Figure& figure, const GroupingSettings& settings);

/// Groups as a groups file names them (scene/problem.h), in planning order; links assigned as above.
std::vector<GroupSpec> groups_from_names(const Figure& figure, const std::vector<std::pair<std::string, std::vector<std::string>>>& named);

/// The branch a joint or link name suggests: right_arm, left_arm, head, right_leg, left_leg, or "".
std::string branch_label(const std::string& name);

}  // namespace anthroplan
