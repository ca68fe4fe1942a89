#pragma once
/// The planners people use instead, on the same footing: OMPL's geometric planners on the figure's joint
/// space (base joints included, continuous joints without wrap-around, as the result record interpolates),
/// with the same CollisionWorld as state validity checker (OMPL's discrete motion check, set up as MoveIt
/// does), the same certificate on the path it returns (path_certificate.h), and the same metrics. No OMPL type
/// appears here.
#include <string>
#include <vector>

#include "planner/planner.h"
#include "smoothing/smoothing.h"

namespace anthroplan {

/// The OMPL planners anthroplan runs, by the names `--planner ompl:NAME` takes. QRRT (OMPL's quotient-space
/// RRT) takes the figure's grouping as its level sequence: one level per branch in planning order, each the
/// DOFs of every group up to that branch's end, checking only the links those DOFs place.
/// BiTRRT tries to connect its trees only within 10 motion-check segments (OMPL's fixed connection range):
/// with MoveIt's check resolution that is 5% of the space's extent, which it rarely reaches with 40 DOFs.
const std::vector<std::string>& ompl_planner_names();

struct OmplSettings {
  std::string planner = "RRTConnect";  ///< one of ompl_planner_names()
  double time_limit_s = 10.0;          ///< anytime planners (RRTstar) use all of it; others stop at a solution
  uint64_t seed = 1;                   ///< OMPL's global seed: set once per process (the first OMPL call sets it)
  double certify_step = 0.01;          ///< the certificate's discrete fallback step (rad, or m)
  /// OMPL's discrete motion check during the search, as a fraction of the space's extent (MoveIt's default
  /// longest_valid_segment_fraction).
  double motion_check_fraction = 0.005;
  double point_step = 0.05;            ///< the path is resampled so that no joint moves more between points
  /// QRRT only: the grouping whose branches make its level sequence (the problem's groups file, if any, wins).
  GroupingSettings grouping;
};

/// Plans `problem` in `world` with an OMPL planner. The result is a PlanResult like the Cspace-group
/// planner's (status, certified trajectory, metrics, times), with planner "ompl:NAME".
/// @throws std::invalid_argument for an unknown planner name.
PlanResult plan_with_ompl(const Problem& problem, const OmplSettings& settings, const CollisionWorld& world);

/// OMPL's PathSimplifier (simplifyMax: shortcuts, B-spline smoothing, vertex collapsing) on a certified
/// trajectory, as the baseline for anthroplan's smoothing; the output is resampled at `point_step`. For
/// apply_smoother (smoothing/smooth_plan.h). `seed` is OMPL's global seed, as OmplSettings::seed. Where OMPL
/// returns a longer path than its input (its repair step can), the input is returned and `nlopt_result` (the
/// record's optimizer_stop) says "longer_than_input". With keep_m > 0 its validity checker also requires of
/// each link the clearance that anthroplan's smoother keeps at the least (clearance_requirements' kept, with
/// keep_m as the safety distance: keep_m, or the input's least where that is less), for the comparison at
/// equal clearance.
SmoothingResult simplify_with_ompl(const PathCertifier& certifier, const std::vector<Eigen::VectorXd>& trajectory,
                                   double point_step, uint64_t seed, double keep_m = 0);

}  // namespace anthroplan
