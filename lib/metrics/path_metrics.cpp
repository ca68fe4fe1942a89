#include "metrics/path_metrics.h"

#include <algorithm>
#include <cmath>

#include "collision/path_certificate.h"
#include "core/parallel.h"

namespace anthroplan {

namespace {

/// Links at the leaves of the tree (their body has no child body) that have geometry.
std::vector<int> end_effectors(const CollisionWorld& world) {
  const Figure& f = world.figure();
  std::vector<char> has_child(f.bodies().size(), 0);
  for (const Joint& j : f.joints())
    if (j.parent_body >= 0) has_child[j.parent_body] = 1;
  std::vector<int> out;
  for (size_t b = 0; b < f.bodies().size(); ++b) {
    if (has_child[b]) continue;
    for (int l : f.bodies()[b].links)
      if (world.has_geometry(l)) {
        out.push_back(l);
        break;
      }
  }
  return out;
}

}  // namespace

std::vector<double> timestamps_at_velocity_limits(const Figure& f, const std::vector<Eigen::VectorXd>& trajectory) {
  Eigen::VectorXd inv_v(f.dof_count());
  for (int d = 0; d < f.dof_count(); ++d) inv_v[d] = 1.0 / f.velocity_limit(d);
  std::vector<double> time(trajectory.size(), 0.0);
  for (size_t i = 1; i < trajectory.size(); ++i)
    time[i] = time[i - 1] + (trajectory[i] - trajectory[i - 1]).cwiseAbs().cwiseProduct(inv_v).maxCoeff();
  return time;
}

PathMetrics measure_path(const CollisionWorld& world, const std::vector<Eigen::VectorXd>& trajectory) {
  PathMetrics m;
  const Figure& f = world.figure();
  const int n = static_cast<int>(trajectory.size());
  const std::vector<int> effectors = end_effectors(world);
  std::vector<Vec3> previous(effectors.size());
  for (int l : effectors) m.end_effector_length_m.emplace_back(f.links()[l].name, 0.0);
  // Per point, on all cores (each point's values its own): the clearance, the costly part, and where the end
  // effectors are.
  std::vector<double> clearance(n);
  std::vector<std::vector<Vec3>> effector_at(n, std::vector<Vec3>(effectors.size()));
  parallel_for(static_cast<size_t>(n), [&](size_t i) {
    FigureState posed;
    forward_kinematics(f, trajectory[i], posed);
    clearance[i] = world.clearance(posed, world.full_query(), kClearanceTolerance_m, kClearanceBudget).lower_m;
    for (size_t e = 0; e < effectors.size(); ++e) effector_at[i][e] = link_pose(f, posed, effectors[e]).translation();
  });
  // The least clearance to a finer width: every point whose lower bound lies within the coarse width of the
  // least one may hold it (and its exact value lies below that least bound plus the width).
  const double coarse_min = n ? *std::min_element(clearance.begin(), clearance.end()) : 0.0;
  std::vector<int> near_min;
  for (int i = 0; i < n; ++i)
    if (clearance[i] < coarse_min + kClearanceTolerance_m) near_min.push_back(i);
  std::vector<double> fine(near_min.size());
  parallel_for(near_min.size(), [&](size_t k) {
    FigureState posed;
    forward_kinematics(f, trajectory[near_min[k]], posed);
    fine[k] = world.clearance(posed, world.full_query(), kMinClearanceTolerance_m, kMinClearanceBudget).lower_m;
  });
  std::vector<double> least = clearance;  // both are lower bounds: the larger counts
  for (size_t k = 0; k < near_min.size(); ++k) least[near_min[k]] = std::max(least[near_min[k]], fine[k]);
  double clearance_sum = 0;
  m.min_clearance_m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    for (size_t e = 0; e < effectors.size(); ++e) {
      const Vec3& p = effector_at[i][e];
      if (i > 0) m.end_effector_length_m[e].second += (p - previous[e]).norm();
      previous[e] = p;
    }
    m.min_clearance_m = std::min(m.min_clearance_m, least[i]);
    clearance_sum += clearance[i];
  }
  m.length_rad = path_length(trajectory);
  m.mean_clearance_m = n ? clearance_sum / n : 0.0;
  const std::vector<double> time = timestamps_at_velocity_limits(f, trajectory);
  m.duration_s = n ? time.back() : 0.0;
  // Uniform-time samples of the piecewise-linear motion.
  if (n >= 2 && m.duration_s > 0) {
    std::vector<Eigen::VectorXd> u(PathMetrics::kUniformSamples);
    int seg = 0;
    for (int k = 0; k < PathMetrics::kUniformSamples; ++k) {
      const double t = m.duration_s * k / (PathMetrics::kUniformSamples - 1);
      while (seg + 2 < n && time[seg + 1] < t) ++seg;
      const double span = time[seg + 1] - time[seg];
      const double a = span > 0 ? std::clamp((t - time[seg]) / span, 0.0, 1.0) : 1.0;
      u[k] = trajectory[seg] + a * (trajectory[seg + 1] - trajectory[seg]);
    }
    for (size_t k = 1; k + 1 < u.size(); ++k) m.smoothness += (u[k + 1] - 2 * u[k] + u[k - 1]).squaredNorm();
    for (size_t k = 1; k + 2 < u.size(); ++k) m.jerk += (u[k + 2] - 3 * u[k + 1] + 3 * u[k] - u[k - 1]).squaredNorm();
  }
  // Reversals: per joint, sign changes between consecutive non-zero steps.
  for (int d = 0; d < f.dof_count(); ++d) {
    int last_sign = 0;
    for (int i = 1; i < n; ++i) {
      const double step = trajectory[i][d] - trajectory[i - 1][d];
      if (std::abs(step) < 1e-6) continue;
      const int sign = step > 0 ? 1 : -1;
      if (last_sign != 0 && sign != last_sign) ++m.reversals;
      last_sign = sign;
    }
  }
  if (!std::isfinite(m.min_clearance_m)) m.min_clearance_m = 0.0;
  return m;
}

}  // namespace anthroplan
