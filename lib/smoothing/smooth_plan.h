#pragma once
/// The smoothing stage on a planner's result: smooths a solved, certified trajectory, certifies the result
/// again, and records the metrics before and after in the PlanResult.
#include <functional>
#include <string>

#include "planner/planner.h"
#include "smoothing/smoothing.h"

namespace anthroplan {

/// A smoothing stage: a certified trajectory in, a smoother one out (SmoothingResult::trajectory).
using Smoother = std::function<SmoothingResult(const PathCertifier&, const std::vector<Eigen::VectorXd>&)>;

/// Runs `smoother` on a solved, certified result, certifies its output again, and records it under `name`
/// with the metrics before and after; an output that fails the certificate is rejected (the record says so).
/// An output identical to its input keeps the input's certificate and metrics.
void apply_smoother(const CollisionWorld& world, double certify_step, const std::string& name, const Smoother& smoother,
                    PlanResult& r);

/// apply_smoother with smooth_trajectory (smoothing.h).
/// @pre `world` is the one the result was planned in. Unsolved or uncertified results are left as they are.
/// The smoothed trajectory replaces the planner's only when it is certified (it always should be: every
/// segment the smoother keeps passed the certifier).
void smooth_plan(const CollisionWorld& world, double certify_step, const SmoothingSettings& settings, PlanResult& r);

}  // namespace anthroplan
