#pragma once
/// The optimization problem of the NLopt stage (smoothing.h), exposed for its tests: the interior waypoints of
/// a trajectory in its active DOFs, an objective of squared second differences plus squared steps, and one
/// clearance constraint per waypoint, per segment midpoint and per extra point on a segment (where the path
/// was found to dip between those). Gradients are analytic.
#include <Eigen/Core>
#include <algorithm>
#include <initializer_list>
#include <utility>
#include <vector>

#include "collision/motion_bound.h"
#include "collision/path_certificate.h"

namespace anthroplan {

/// Variables: x[(k - 1) * active.size() + a] is DOF active[a] of waypoint k (1 <= k <= P.size() - 2).
struct WaypointProblem {
  const PathCertifier* certifier;
  CollisionQuery moving;             // environment links that the active DOFs move
  std::vector<Eigen::VectorXd> P;    // the waypoints (first and last fixed)
  std::vector<int> active;           // DOF indices optimized
  std::vector<double> required;      // clearance required of each moving link, everywhere
  double cutoff = 0.1;               // clearances are exact below this
  /// More constraint points: (k, u) is the point a fraction u (0 < u < 1) of the way along segment k.
  std::vector<std::pair<int, double>> extra;
  int evaluations = 0;

  int interior() const { return static_cast<int>(P.size()) - 2; }
  int vars() const { return interior() * static_cast<int>(active.size()); }
  int points() const { return interior() + static_cast<int>(P.size()) - 1 + static_cast<int>(extra.size()); }
  int constraints() const { return points(); }

  /// Waypoint k (0..P.size()-1) with the variables x written into the active DOFs of interior ones.
  Eigen::VectorXd waypoint(const double* x, int k) const {
    Eigen::VectorXd q = P[k];
    if (k == 0 || k + 1 == static_cast<int>(P.size())) return q;
    for (size_t a = 0; a < active.size(); ++a) q[active[a]] = x[(k - 1) * active.size() + a];
    return q;
  }

  /// Sum of squared second differences plus sum of squared steps, over the active DOFs.
  double objective(const double* x, double* grad) {
    ++evaluations;
    const int m = static_cast<int>(P.size()), A = static_cast<int>(active.size());
    if (grad) std::fill(grad, grad + vars(), 0.0);
    auto value = [&](int k, int a) { return (k == 0 || k == m - 1) ? P[k][active[a]] : x[(k - 1) * A + a]; };
    auto add_grad = [&](int k, int a, double g) {
      if (grad && k > 0 && k < m - 1) grad[(k - 1) * A + a] += g;
    };
    double f = 0;
    for (int a = 0; a < A; ++a) {
      for (int k = 1; k + 1 < m; ++k) {
        const double s = value(k + 1, a) - 2 * value(k, a) + value(k - 1, a);
        f += s * s;
        add_grad(k + 1, a, 2 * s);
        add_grad(k, a, -4 * s);
        add_grad(k - 1, a, 2 * s);
      }
      for (int k = 0; k + 1 < m; ++k) {
        const double s = value(k + 1, a) - value(k, a);
        f += s * s;
        add_grad(k + 1, a, 2 * s);
        add_grad(k, a, -2 * s);
      }
    }
    return f;
  }

  /// Per moving link, its clearance at q (a lower bound, m: CollisionWorld::link_clearance_lower_bounds) and, with `gradients`, its gradient
  /// over the active DOFs: the direction from the obstacle point to the link point of the witness,
  /// through that point's Jacobian. `cutoff` when nothing is nearer.
  void clearances(const Eigen::VectorXd& q, std::vector<double>& value, std::vector<Eigen::VectorXd>* gradients) const {
    FigureState state;
    std::vector<DistanceBound> b;
    bounds_at(q, state, b);
    value.resize(b.size());
    if (gradients) gradients->resize(b.size());
    for (size_t l = 0; l < b.size(); ++l) {
      value[l] = b[l].lower_m;
      if (gradients) (*gradients)[l] = gradient_of(state, b[l]);
    }
  }
  /// The moving links' clearance lower bounds with their witnesses at q (posed into `state`).
  void bounds_at(const Eigen::VectorXd& q, FigureState& state, std::vector<DistanceBound>& b) const {
    const CollisionWorld& world = certifier->world();
    forward_kinematics(world.figure(), q, state);
    world.link_clearance_lower_bounds(state, moving, cutoff, b);
  }
  /// The gradient of one link's bound over the active DOFs (zero without a witness).
  Eigen::VectorXd gradient_of(const FigureState& state, const DistanceBound& b) const {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(active.size()));
    const Vec3 d = b.link_point_W - b.obstacle_point_W;
    if (b.link < 0 || d.norm() < 1e-12) return out;
    const Figure& figure = certifier->world().figure();
    const Vec3 p_L = link_pose(figure, state, b.link).inverse() * b.link_point_W;
    Eigen::RowVectorXd g = d.normalized().transpose() * point_jacobian(figure, state, b.link, p_L);
    if (b.link_point_inside) g = -g;  // a sphere's centre inside: the distance grows towards the surface point
    for (size_t a = 0; a < active.size(); ++a) out[a] = g[active[a]];
    return out;
  }

  /// The largest shortfall max_l (required[l] - clearance_l) at q (m; -1 without links).
  double shortfall_at(const Eigen::VectorXd& q) const {
    FigureState state;
    std::vector<DistanceBound> b;
    bounds_at(q, state, b);
    double worst = -1.0;
    for (size_t l = 0; l < required.size(); ++l) worst = std::max(worst, required[l] - b[l].lower_m);
    return worst;
  }

  /// Constraint i, one per point (the interior waypoints, then the segments' midpoints, then the extra
  /// points): the largest shortfall max_l (required[l] - clearance_l) <= 0, with the gradient of the link that
  /// attains it.
  void constraint_values(const double* x, double* result, double* grad) const {
    const int m = static_cast<int>(P.size()), A = static_cast<int>(active.size()), n = vars();
    const int L = static_cast<int>(required.size());
    if (grad) std::fill(grad, grad + static_cast<size_t>(constraints()) * n, 0.0);
    FigureState state;
    std::vector<DistanceBound> b;
    auto emit = [&](int point, const Eigen::VectorXd& q, std::initializer_list<std::pair<int, double>> waypoints) {
      bounds_at(q, state, b);
      int worst = 0;
      for (int l = 1; l < L; ++l)
        if (required[l] - b[l].lower_m > required[worst] - b[worst].lower_m) worst = l;
      result[point] = L ? required[worst] - b[worst].lower_m : -1.0;
      if (!grad || !L) return;
      const Eigen::VectorXd g = gradient_of(state, b[worst]);  // only the worst link's: it alone is the constraint's
      for (const auto& [k, weight] : waypoints)
        if (k > 0 && k < m - 1)
          for (int a = 0; a < A; ++a) grad[static_cast<size_t>(point) * n + (k - 1) * A + a] = -weight * g[a];
    };
    int point = 0;
    for (int k = 1; k + 1 < m; ++k) emit(point++, waypoint(x, k), {{k, 1.0}});
    for (int k = 0; k + 1 < m; ++k) emit(point++, 0.5 * (waypoint(x, k) + waypoint(x, k + 1)), {{k, 0.5}, {k + 1, 0.5}});
    for (const auto& [k, u] : extra)
      emit(point++, (1 - u) * waypoint(x, k) + u * waypoint(x, k + 1), {{k, 1 - u}, {k + 1, u}});
  }
};

/// A part of a waypoint problem's active DOFs and the moving links that only they move: `dofs` index
/// WaypointProblem::active, `links` are figure links (in the order of WaypointProblem::moving).
struct DofPart {
  std::vector<int> dofs;
  std::vector<int> links;
};

/// The active DOFs of `p` split into parts that move disjoint sets of its moving links (a link joins the DOFs
/// that move it, by `bound`'s coefficients): Baxter's two arms are two parts; a figure whose moving base or
/// trunk moves every link is one. A DOF that moves none of the links is a part of its own. Parts in the order
/// of their first DOF. The smoother optimizes each part on its own (smoothing.cpp).
std::vector<DofPart> split_by_links(const WaypointProblem& p, const MotionBound& bound);

}  // namespace anthroplan
