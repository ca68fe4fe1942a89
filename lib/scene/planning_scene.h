#pragma once
/// MoveIt planning scenes and motion-plan requests (FORMATS.md), as MoveIt and MotionBenchMaker write them.
#include <string>
#include <utility>
#include <vector>

#include "collision/environment.h"

namespace anthroplan {

struct PlanningScene {
  std::string source;
  Environment environment;
  AllowedCollisions allowed;
  /// robot_state.joint_state, in file order (may be empty).
  std::vector<std::pair<std::string, double>> robot_state;
  /// The names the allowed collision matrix gives (entries and default entries, in file order), and the
  /// matrix's line: a problem warns of those that are neither links nor objects.
  std::vector<std::string> allowed_names;
  int allowed_line = 0;
};

/// Where obstacles whose header.frame_id names the figure's root link are placed.
struct SceneFrames {
  std::string root_link;            ///< frame_id that means "the figure's root"
  Pose X_W_root = Pose::Identity(); ///< the root's pose with every base joint at 0
};

/// Reads a planning scene YAML. Paths of mesh resources are relative to the file.
/// @throws InputError (file, line, what was expected) on a missing file, malformed YAML, an unknown key,
///         a non-finite number, a non-positive dimension, an unsupported shape or an unknown frame.
PlanningScene load_planning_scene(const std::string& path, const SceneFrames& frames);

struct MotionRequest {
  std::string source;
  std::vector<std::pair<std::string, double>> start;  ///< start_state.joint_state
  std::vector<std::pair<std::string, double>> goal;   ///< goal_constraints[0].joint_constraints
  int start_line = 0, goal_line = 0;                   ///< where each is in the file (0: not given)
};

/// Reads a MoveIt/MotionBenchMaker motion-plan request YAML. @throws InputError as above; goal constraints
/// other than joint constraints are an error (anthroplan plans to joint goals), and so are more than one
/// entry of goal_constraints (MoveIt's "any of these": anthroplan plans to one) and none of joint_constraints.
MotionRequest load_motion_request(const std::string& path);

}  // namespace anthroplan
