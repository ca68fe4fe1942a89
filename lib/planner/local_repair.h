#pragma once
/// Local repair of a trajectory that failed its certificate: the points around the colliding segment are
/// replaced by a certified detour found by a bidirectional RRT (RRT-Connect) in a box of joint space around
/// that stretch of the trajectory, then shortened by shortcuts. Deterministic for a given seed.
#include <Eigen/Core>
#include <chrono>
#include <vector>

#include "collision/path_certificate.h"
#include "core/rng.h"

namespace anthroplan {

struct RepairSettings {
  int iterations = 1500;         ///< RRT-Connect extensions per window
  double extend_step = 0.1;      ///< largest joint change of one extension (rad, or m for translations)
  double box_margin = 0.35;      ///< the sampling box: the window's joint range grown by this (same units)
  int shortcut_tries = 60;
  double max_point_step = 0.05;  ///< the detour is resampled so that no joint moves more between points
  /// Windows tried in turn: this many points on each side of the failed segment (grown to free points).
  std::vector<int> windows = {2, 6, 16, 40};
  /// The repair gives up (returns false) once this time has passed.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// Replaces trajectory[i0..i1] (i0 <= failed_segment < i1) by a certified detour between two collision-free
/// points, trying wider windows until one works. `active` marks the DOFs the detour may move (others keep
/// their values along the window, which must then be constant). True when a detour was spliced in; the
/// trajectory is unchanged otherwise.
bool repair_segment(const PathCertifier& certifier, std::vector<Eigen::VectorXd>& trajectory, int failed_segment,
                    const std::vector<char>& active, const RepairSettings& settings, Rng& rng);

}  // namespace anthroplan
