#pragma once
/// Post-processing of a certified trajectory (the paper's future work): shortcuts in the full configuration
/// space, partial shortcuts of one joint at a time, shortcuts again, then an NLopt optimization of the interior waypoints of the whole-body trajectory, then
/// re-certification, where a segment that fails goes back to its unsmoothed form. Every trajectory it returns
/// is certified by the PathCertifier it is given and lies within the joint limits. Deterministic for a seed.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "collision/path_certificate.h"

namespace anthroplan {

struct SmoothingSettings {
  enum class Method { none, shortcut, nlopt } method = Method::nlopt;
  /// NLopt: gradient-based (CCSAQ, of the MMA family, with analytic gradients) or derivative-free (COBYLA), for
  /// the ablation.
  enum class Algorithm { gradient, derivative_free } algorithm = Algorithm::gradient;
  /// Every waypoint and segment midpoint (and every point between them where the path was found to dip)
  /// keeps at least this clearance (m) from the environment, or where the input came nearer, the least
  /// clearance of the input's start and goal (measured by sphere covers and face planes: lower bounds; see
  /// smooth_trajectory for what happens where that cannot be met). 1 cm: at 2 cm, more than the shipped
  /// problems' starts and goals keep, links the input kept farther had to stay farther, and the paths came out
  /// longer at the same least clearance (two_apertures 12.5 against 9.4 rad, box_reach 5.8 against 4.9).
  double safety_distance_m = 0.01;
  int shortcut_tries = 300;
  /// Partial shortcuts (one joint at a time, path_certificate.h) on the shortcut path split into about
  /// `partial_points` pieces, each over at most `partial_window` of them; 0 tries: none.
  int partial_shortcut_tries = 300;
  int partial_points = 64;
  int partial_window = 16;
  int waypoints = 16;              ///< about this many segments in the optimized trajectory
  int max_evaluations = 120;      ///< NLopt evaluations (a count, not a time: results stay deterministic)
  double max_point_step = 0.05;    ///< the output is resampled so that no joint moves more between points
  uint64_t seed = 1;
};

struct SmoothingResult {
  std::vector<Eigen::VectorXd> trajectory;
  int shortcuts = 0;               ///< shortcuts taken
  int partial_shortcuts = 0;       ///< partial (one-joint) shortcuts taken
  int evaluations = 0;             ///< NLopt objective evaluations (both starts)
  int reverted_segments = 0;       ///< optimized segments that failed certification and went back
  int repaired_segments = 0;       ///< shortcut segments that failed certification and were repaired locally
  /// NLopt's return code, when it ran (of the start that gave the path; where the problem was optimized in parts
  /// whose codes differ, each part's, "/" between).
  std::string nlopt_result;
  /// The path came from the optimizer's straight start (the straight motion from the first point to the last,
  /// pushed out of the obstacles) rather than from the shortcut path's waypoints.
  bool straight_start = false;
  /// The certificate of `trajectory` (certify_trajectory's, with every segment proven by the motion bound),
  /// where the smoother's own checks proved it so: its points are those of a path whose every segment it
  /// certified, resampled along the same segments. Absent otherwise: the caller certifies.
  std::optional<TrajectoryCertificate> certificate;
  double time_s = 0.0;
};

/// Smooths `trajectory` (certified by `certifier`, first and last points fixed), within the figure's joint limits.
/// A straight trajectory (its points in order on the segment from its first to its last) is returned as it is.
SmoothingResult smooth_trajectory(const PathCertifier& certifier, const std::vector<Eigen::VectorXd>& trajectory,
                                  const SmoothingSettings& settings);

/// What the smoother requires of each environment link of `query` (m), measured by the links' clearance lower
/// bounds (CollisionWorld::link_clearance_lower_bounds at cutoff_m >= safety_m) on `trajectory` resampled at
/// `step`. `kept`: the least of safety_m and the link's least clearance along it, less 1e-6 (a link the input
/// ran nearer an obstacle need not come farther). `required`: at least the least clearance that any link
/// keeps at the trajectory's ends (at most safety_m, less 1e-6), where the link kept less: no path keeps more
/// than its start and goal have, and links the input ran nearer are pushed out to that where the geometry
/// allows. The smoother asks for `required` and falls back to `kept` (smooth_trajectory); OMPL's
/// PathSimplifier is given `required` for the comparison at equal clearance (baselines/ompl_planner.h).
/// How far beyond the safety distance the smoother's clearance queries look (m): their cutoff is the safety
/// distance plus this (a shorter reach made the smoother's results erratic: docs/measurements.md).
constexpr double kClearanceReach_m = 0.05;
struct ClearanceRequirements {
  std::vector<double> kept, required;
};
ClearanceRequirements clearance_requirements(const CollisionWorld& world, const CollisionQuery& query,
                                             const std::vector<Eigen::VectorXd>& trajectory, double safety_m,
                                             double step, double cutoff_m);

/// "none", "shortcut", "nlopt"; and back (throws std::invalid_argument for anything else).
const char* smoothing_method_name(SmoothingSettings::Method m);
SmoothingSettings::Method parse_smoothing_method(const std::string& name);

}  // namespace anthroplan
