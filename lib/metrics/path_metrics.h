#pragma once
/// How good a trajectory is, whichever planner made it: lengths, clearance, smoothness, back-up motions,
/// duration. The trajectory is a list of configurations joined by straight joint-space segments.
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "collision/collision_world.h"

namespace anthroplan {

struct PathMetrics {
  double length_rad = 0.0;        ///< sum of the Euclidean norms of the joint-space steps (translations in m)
  /// Workspace path length (m) of each end effector: the links at the leaves of the kinematic tree that
  /// have geometry, with their names. Measured at the trajectory's points.
  std::vector<std::pair<std::string, double>> end_effector_length_m;
  double min_clearance_m = 0.0;   ///< figure to environment, smallest over the points (a lower bound,
                                  ///< within kMinClearanceTolerance_m of the exact value unless the budget ran out)
  double mean_clearance_m = 0.0;  ///< mean over the points (each within kClearanceTolerance_m)
  /// Sum of squared second (smoothness) and third (jerk) differences of the trajectory timed at the joint
  /// velocity limits and resampled at kUniformSamples equal time steps (rad^2).
  double smoothness = 0.0;
  double jerk = 0.0;
  int reversals = 0;              ///< sign changes of a joint's velocity, summed over joints (back-ups)
  double duration_s = 0.0;        ///< each segment at the speed of its slowest joint against its limit
  static constexpr int kUniformSamples = 200;
};

/// The time (s) at which each point is reached when every segment runs at the speed of its slowest joint
/// against that joint's velocity limit (Figure::velocity_limit); 0 at the first point. Non-decreasing.
std::vector<double> timestamps_at_velocity_limits(const Figure& figure, const std::vector<Eigen::VectorXd>& trajectory);

/// The clearance metrics' interval width (m) and point-query budget per link (CollisionWorld::clearance).
constexpr double kClearanceTolerance_m = 5e-4;
constexpr int kClearanceBudget = 3000;
/// The points that may hold the least clearance (within kClearanceTolerance_m of the least lower bound) are
/// measured again to this width, with this budget: the minimum a path keeps is what targets are stated in.
constexpr double kMinClearanceTolerance_m = 1e-5;
constexpr int kMinClearanceBudget = 20000;

/// Measures `trajectory` (at least one point). Clearance uses CollisionWorld::clearance at every point.
PathMetrics measure_path(const CollisionWorld& world, const std::vector<Eigen::VectorXd>& trajectory);

}  // namespace anthroplan
