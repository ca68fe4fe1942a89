#include "collision/path_certificate.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace anthroplan {

PathCertifier::PathCertifier(const CollisionWorld& world, const CollisionQuery& query, double discrete_step)
    : world_(world), query_(query), bound_(world), discrete_step_(discrete_step) {}

SegmentCertificate PathCertifier::segment(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  SegmentCertificate out;
  const Eigen::VectorXd delta = b - a;
  const Eigen::VectorXd abs_delta = delta.cwiseAbs();
  const double full_step = abs_delta.maxCoeff();
  FigureState state;
  LinkMargins margins;
  auto at = [&](double u) {
    forward_kinematics(world_.figure(), a + u * delta, state);
  };
  auto collides = [&](double u) {
    at(u);
    return world_.in_collision(state, query_);
  };
  // Depth-first over pieces [u0, u1], in order along the segment, so that the first collision found is
  // the first along it among those checked.
  std::vector<std::pair<double, double>> stack{{0.0, 1.0}};
  while (!stack.empty()) {
    const auto [u0, u1] = stack.back();
    stack.pop_back();
    const double mid = 0.5 * (u0 + u1);
    const double half = 0.5 * (u1 - u0);
    bound_.link_margins(abs_delta * half, margins);
    at(mid);
    if (world_.clear_by(state, query_, margins)) continue;
    if (world_.in_collision(state, query_)) {
      out.free = false;
      out.collision_at = mid;
      return out;
    }
    if (full_step * (u1 - u0) <= discrete_step_) {
      out.continuous = false;
      out.max_discrete_step = std::max(out.max_discrete_step, full_step * half);
      for (double u : {u0, u1})
        if (collides(u)) {
          out.free = false;
          out.collision_at = u;
          return out;
        }
      continue;
    }
    stack.emplace_back(mid, u1);
    stack.emplace_back(u0, mid);
  }
  return out;
}

TrajectoryCertificate certify_trajectory(const PathCertifier& certifier, const std::vector<Eigen::VectorXd>& points) {
  TrajectoryCertificate out;
  out.certified = !points.empty();
  out.continuous = true;
  for (size_t i = 0; i + 1 < points.size() || (points.size() == 1 && i == 0); ++i) {
    const Eigen::VectorXd& a = points[i];
    const Eigen::VectorXd& b = points.size() == 1 ? points[i] : points[i + 1];
    const SegmentCertificate s = certifier.segment(a, b);
    out.continuous = out.continuous && s.continuous;
    out.max_discrete_step = std::max(out.max_discrete_step, s.max_discrete_step);
    if (!s.free) {
      out.certified = false;
      out.continuous = false;
      out.failed_segment = static_cast<int>(i);
      out.collision_at = s.collision_at;
      FigureState state;
      forward_kinematics(certifier.world().figure(), a + s.collision_at * (b - a), state);
      std::vector<Contact> contacts;
      certifier.world().in_collision_exact(state, certifier.query(), &contacts);
      if (!contacts.empty()) out.contact = certifier.world().describe(contacts.front());
      return out;
    }
    if (points.size() == 1) break;
  }
  return out;
}

std::vector<Eigen::VectorXd> resample_path(const std::vector<Eigen::VectorXd>& path, double step, bool euclidean) {
  if (path.empty()) return {};
  std::vector<Eigen::VectorXd> out{path.front()};
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::VectorXd d = path[i] - path[i - 1];
    const double len = euclidean ? d.norm() : d.cwiseAbs().maxCoeff();
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / step - 1e-12)));
    for (int k = 1; k <= pieces; ++k) out.push_back(path[i - 1] + d * (static_cast<double>(k) / pieces));
    out.back() = path[i];
  }
  return out;
}

int shortcut_path(const PathCertifier& certifier, std::vector<Eigen::VectorXd>& path, int tries, Rng& rng) {
  int taken = 0;
  for (int t = 0; t < tries && path.size() > 2; ++t) {
    const int n = static_cast<int>(path.size());
    int i = static_cast<int>(rng.uniform() * n), j = static_cast<int>(rng.uniform() * n);
    if (i > j) std::swap(i, j);
    if (j - i < 2) continue;
    if (certifier.segment(path[i], path[j]).free) {
      path.erase(path.begin() + i + 1, path.begin() + j);
      ++taken;
    }
  }
  return taken;
}

}  // namespace anthroplan
