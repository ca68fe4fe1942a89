#pragma once
/// The motion as an animated glTF 2.0 binary (.glb), for standard viewers, Blender and the web viewer:
/// every link of the figure a node whose world transform is keyframed over the trajectory, the obstacles
/// static nodes, all in the world frame W (z up, as the scene: viewers that want y up rotate the scene).
#include <string>
#include <vector>

#include <Eigen/Core>

#include "scene/problem.h"

namespace anthroplan {

struct GltfSummary {
  int link_nodes = 0;      ///< one per link of the figure, named as the link
  int obstacle_nodes = 0;  ///< one per obstacle, named as its id
  int keyframes = 0;       ///< trajectory points kept (those where time advances), one per point otherwise
  double duration_s = 0.0; ///< the animation's length: the trajectory at the joints' velocity limits
};

/// Writes `trajectory` (configurations of problem.figure, at least one) of `problem` to `path` as GLB,
/// atomically. Shapes are shown as their circumscribing polyhedra (geometry/shape.h). Keyframe times are
/// timestamps_at_velocity_limits (metrics/path_metrics.h); points where no joint moves are dropped, since
/// glTF times must increase. @throws std::runtime_error when the file cannot be written.
GltfSummary export_gltf(const Problem& problem, const std::vector<Eigen::VectorXd>& trajectory, const std::string& path);

}  // namespace anthroplan
