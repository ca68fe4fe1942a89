#include "collision/exact_replay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "collision/path_certificate.h"
#include "core/parallel.h"

namespace anthroplan {

namespace {

/// What one segment's configurations showed (the first point's own check counts on segment 0).
struct SegmentReplay {
  size_t configurations = 0, colliding = 0;
  size_t first_colliding = kNone;  // j of the first colliding configuration
  static constexpr size_t kNone = ~size_t{0};
};

}  // namespace

ReplayReport replay_exactly(const CollisionWorld& world, const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                            const std::vector<Eigen::VectorXd>& trajectory, const ReplaySettings& settings) {
  const Figure& figure = world.figure();
  const Eigen::Index dofs = figure.dof_count();
  if (!(settings.step > 0)) throw std::invalid_argument("replay step must be positive");
  for (size_t k = 0; k < trajectory.size(); ++k)
    if (trajectory[k].size() != dofs)
      throw std::invalid_argument("trajectory point " + std::to_string(k) + " has " +
                                  std::to_string(trajectory[k].size()) + " values; the figure has " +
                                  std::to_string(dofs) + " degrees of freedom");
    else if (!trajectory[k].allFinite())
      throw std::invalid_argument("trajectory point " + std::to_string(k) + " is not finite");
  if (start.size() != dofs || goal.size() != dofs) throw std::invalid_argument("start or goal of the wrong size");
  ReplayReport report;
  report.points = trajectory.size();
  if (trajectory.empty()) return report;
  report.start_error = (trajectory.front() - start).cwiseAbs().maxCoeff();
  report.goal_error = (trajectory.back() - goal).cwiseAbs().maxCoeff();
  report.length = path_length(trajectory);
  const LimitViolations limits = limit_violations(figure, trajectory, settings.tolerance);
  report.points_outside_limits = limits.points_outside;
  report.limit_point = limits.first_point;
  report.limit_dof = limits.first_dof;
  report.limit_excess = limits.first_excess;

  // Segment k checks the configurations at fractions j / n of it, j = 1..n (segment 0 also j = 0: the first
  // point); a trajectory of one point is that point alone.
  const size_t segments = trajectory.size() - 1;
  std::vector<size_t> pieces(segments);
  double total = 1;
  for (size_t k = 0; k < segments; ++k) {
    pieces[k] = segment_pieces(trajectory[k], trajectory[k + 1], settings.step);
    total += static_cast<double>(pieces[k]);
  }
  if (total > settings.max_configurations) {
    if (report.points_outside_limits > 0) {
      report.collisions_skipped = true;
      return report;
    }
    char text[160];
    std::snprintf(text, sizeof text, "replaying the trajectory at a step of %g takes %.4g configurations, more than %.4g",
                  settings.step, total, settings.max_configurations);
    throw std::invalid_argument(text);
  }
  auto collides = [&](const Eigen::VectorXd& q, std::vector<Contact>* contacts) {
    FigureState state;
    forward_kinematics(figure, q, state);
    return world.in_collision_exact(state, world.full_query(), contacts);
  };
  // Configuration j of segment k: its ends exactly, between them a + (j / n) (b - a).
  auto configuration = [&](size_t k, size_t j) -> Eigen::VectorXd {
    if (j == 0) return trajectory[k];
    if (j == pieces[k]) return trajectory[k + 1];
    const double u = static_cast<double>(j) / static_cast<double>(pieces[k]);
    return trajectory[k] + u * (trajectory[k + 1] - trajectory[k]);
  };
  std::vector<SegmentReplay> replayed(std::max<size_t>(1, segments));
  parallel_for(replayed.size(), [&](size_t k) {
    SegmentReplay& r = replayed[k];
    const size_t first = k == 0 ? 0 : 1, last = segments == 0 ? 0 : pieces[k];
    for (size_t j = first; j <= last; ++j) {
      ++r.configurations;
      if (!collides(configuration(k, j), nullptr)) continue;
      ++r.colliding;
      if (r.first_colliding == SegmentReplay::kNone) r.first_colliding = j;
    }
  }, settings.threads);
  for (size_t k = 0; k < replayed.size(); ++k) {
    const SegmentReplay& r = replayed[k];
    report.configurations += r.configurations;
    report.colliding_configurations += r.colliding;
    if (r.first_colliding == SegmentReplay::kNone || report.collision_segment >= 0) continue;
    report.collision_segment = static_cast<int>(k);
    report.collision_at = segments == 0 ? 0.0 : static_cast<double>(r.first_colliding) / static_cast<double>(pieces[k]);
    collides(configuration(k, r.first_colliding), &report.contacts);
  }
  return report;
}

}  // namespace anthroplan
