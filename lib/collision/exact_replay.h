#pragma once
/// An exact replay of a trajectory: what a solved result record claims (FORMATS.md), checked by sampling and
/// the exact (CGAL) backend alone, independently of the fast path, the motion bounds and the certificate
/// (path_certificate.h) that made the claim. For `anthroplan verify` and for tests of whoever wrote the record.
#include <Eigen/Core>
#include <vector>

#include "collision/collision_world.h"

namespace anthroplan {

struct ReplaySettings {
  /// The largest change of any joint between consecutive configurations checked (rad; m for base
  /// translations and prismatic joints): each segment is cut into the fewest equal pieces that keep it.
  double step = 0.01;
  /// How far the first and last points may lie from the start and goal, and points outside the joint limits
  /// (rad or m; FORMATS.md's 1e-6).
  double tolerance = 1e-6;
  /// At most this many configurations are replayed: a trajectory that needs more at this step is refused
  /// (std::invalid_argument) rather than replayed for hours.
  double max_configurations = 1e8;
  size_t threads = 0;  ///< 0: all cores. The report does not depend on it.
};

struct ReplayReport {
  size_t points = 0;          ///< trajectory points
  size_t configurations = 0;  ///< configurations checked exactly: every point and the samples between them
  /// The largest difference on any joint between the first point and the start, and the last and the goal.
  double start_error = 0.0, goal_error = 0.0;
  /// Points with a joint outside its limits by more than the tolerance; the first one (-1: none), that joint
  /// (a DOF index) and by how much it lies outside.
  size_t points_outside_limits = 0;
  int limit_point = -1, limit_dof = -1;
  double limit_excess = 0.0;
  /// Configurations in collision (the figure's full query: every link with the environment but what the
  /// scene allows, and every self pair the figure and the scene check); the first one (-1: none) lies on
  /// the segment from point collision_segment to the next, at fraction collision_at of it (0 for a
  /// trajectory of one point), and these are its colliding pairs.
  size_t colliding_configurations = 0;
  int collision_segment = -1;
  double collision_at = 0.0;
  std::vector<Contact> contacts;
  double length = 0.0;  ///< joint-space length (FORMATS.md's length_rad)
  /// The collision replay was not made: the trajectory leaves the joint limits (refuted already) and is so
  /// long at the step that the replay would take more than settings.max_configurations configurations.
  bool collisions_skipped = false;

  /// Every claim holds: a trajectory, from the start to the goal, within the limits, free of collisions.
  bool valid(double tolerance) const {
    return points > 0 && start_error <= tolerance && goal_error <= tolerance && points_outside_limits == 0 &&
           colliding_configurations == 0 && !collisions_skipped;
  }
};

/// Replays `trajectory` (points in the figure's DOF order, joined by straight lines in joint space) in `world`:
/// every point and, on each segment, the configurations that cut it into equal pieces no longer than
/// settings.step on any joint, each checked by the exact backend; the ends against `start` and `goal`; every
/// point against the joint limits. @throws std::invalid_argument when a point has the wrong size or the
/// replay of a trajectory within the limits would take more than settings.max_configurations configurations
/// (one outside them is reported so, with collisions_skipped).
ReplayReport replay_exactly(const CollisionWorld& world, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                            const std::vector<Eigen::VectorXd>& trajectory, const ReplaySettings& settings = {});

}  // namespace anthroplan
