#include "smoothing/smooth_plan.h"

#include <chrono>

namespace anthroplan {

void apply_smoother(const CollisionWorld& world, double certify_step, const std::string& name, const Smoother& smoother,
                    PlanResult& r) {
  r.smoothing = name;
  if (r.status != "solved" || !r.certified) return;
  const PathCertifier certifier(world, world.full_query(), certify_step);
  const SmoothingResult s = smoother(certifier, r.trajectory);
  r.time_smoothing_s = s.time_s;
  r.smoothing_shortcuts = s.shortcuts;
  r.smoothing_partial_shortcuts = s.partial_shortcuts;
  r.smoothing_evaluations = s.evaluations;
  r.smoothing_reverted = s.reverted_segments;
  r.smoothing_stop = s.nlopt_result;
  r.smoothing_straight_start = s.straight_start;
  if (s.trajectory == r.trajectory) {  // returned as it was: its certificate and its metrics stand
    r.time_total_s += s.time_s;
    r.raw_metrics = r.metrics;
    return;
  }
  const auto tc = std::chrono::steady_clock::now();
  // The smoother's own certificate where it has one (it checked every segment of the path it resampled).
  const TrajectoryCertificate c = s.certificate ? *s.certificate : certify_trajectory(certifier, s.trajectory);
  const double certify_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - tc).count();
  r.time_certify_s += certify_s;
  // The whole time counts the smoothing and its certificate, whether the smoothed path is kept or not; measuring
  // the path it returns is not part of it.
  r.time_total_s += s.time_s + certify_s;
  if (!c.certified) {  // keep the planner's certified trajectory (its metrics are the raw path's)
    r.smoothing += " (rejected: " + c.contact + ")";
    r.raw_metrics = r.metrics;
    return;
  }
  r.raw_metrics = r.metrics;
  r.trajectory = s.trajectory;
  r.certified_continuous = c.continuous;
  r.certified_max_step = c.max_discrete_step;
  r.metrics = measure_path(world, r.trajectory);
}

void smooth_plan(const CollisionWorld& world, double certify_step, const SmoothingSettings& settings, PlanResult& r) {
  if (settings.method == SmoothingSettings::Method::none) {
    r.smoothing = "none";
    return;
  }
  apply_smoother(world, certify_step, smoothing_method_name(settings.method),
                 [&](const PathCertifier& c, const std::vector<Eigen::VectorXd>& t) { return smooth_trajectory(c, t, settings); },
                 r);
}

}  // namespace anthroplan
