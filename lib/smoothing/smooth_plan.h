#pragma once
/// The smoothing stage on a planner's result: smooths a solved, certified trajectory, certifies the result
/// again, and records the metrics before and after in the PlanResult.
#include "planner/planner.h"
#include "smoothing/smoothing.h"

namespace anthroplan {

/// @pre `world` is the one the result was planned in. Unsolved or uncertified results are left as they are.
/// The smoothed trajectory replaces the planner's only when it is certified (it always should be: every
/// segment the smoother keeps passed the certifier).
void smooth_plan(const CollisionWorld& world, double certify_step, const SmoothingSettings& settings, PlanResult& r);

}  // namespace anthroplan
