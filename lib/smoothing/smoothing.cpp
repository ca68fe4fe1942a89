#include "smoothing/smoothing.h"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "collision/motion_bound.h"
#include "smoothing/waypoint_problem.h"

namespace anthroplan {

namespace {

using Path = std::vector<Eigen::VectorXd>;

double objective_callback(unsigned n, const double* x, double* grad, void* data) {
  return static_cast<WaypointProblem*>(data)->objective(x, grad);
}

void constraint_callback(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  static_cast<WaypointProblem*>(data)->constraint_values(x, result, grad);
}

const char* nlopt_result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "success";
    case nlopt::STOPVAL_REACHED: return "stopval_reached";
    case nlopt::FTOL_REACHED: return "ftol_reached";
    case nlopt::XTOL_REACHED: return "xtol_reached";
    case nlopt::MAXEVAL_REACHED: return "maxeval_reached";
    case nlopt::MAXTIME_REACHED: return "maxtime_reached";
    default: return "failure";
  }
}

}  // namespace

const char* smoothing_method_name(SmoothingSettings::Method m) {
  switch (m) {
    case SmoothingSettings::Method::none: return "none";
    case SmoothingSettings::Method::shortcut: return "shortcut";
    case SmoothingSettings::Method::nlopt: return "nlopt";
  }
  return "none";
}

SmoothingSettings::Method parse_smoothing_method(const std::string& name) {
  if (name == "none") return SmoothingSettings::Method::none;
  if (name == "shortcut") return SmoothingSettings::Method::shortcut;
  if (name == "nlopt") return SmoothingSettings::Method::nlopt;
  throw std::invalid_argument("smoothing method must be none, shortcut or nlopt, not '" + name + "'");
}

// The gradient-based optimizer: CCSAQ, Svanberg's conservative convex separable approximations with
// quadratic terms (NLopt's MMA family). Against MMA on the shipped problems it took half the smoothing time on
// two_apertures, box_reach and human48_two_apertures, as much on the others, for paths as short and smooth.
constexpr int kCcsaInnerEvaluations = 20;
constexpr int kCcsaDualEvaluations = 1000;
// The dual solve's relative tolerance (NLopt's default, 1e-14, made the dual solve most of the smoothing time
// on two_apertures: 1.6 s against 0.6 s at 1e-8 with MMA, for paths as short and smooth within a few per cent).
constexpr double kCcsaDualTolerance = 1e-8;

SmoothingResult smooth_trajectory(const PathCertifier& certifier, const Path& trajectory, const SmoothingSettings& s) {
  const auto t0 = std::chrono::steady_clock::now();
  SmoothingResult out;
  out.trajectory = trajectory;
  auto finish = [&](Path p) {
    out.trajectory = resample_path(p, s.max_point_step);
    out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  Path ends = trajectory;
  drop_collinear_points(ends);
  // A straight path (every point on the segment from its start to its end, in order) is as short and as
  // smooth as a path can be: it is returned as it is.
  if (s.method == SmoothingSettings::Method::none || trajectory.size() < 3 || ends.size() == 2) {
    out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }
  Rng rng(s.seed);
  Path path = trajectory;
  out.shortcuts = shortcut_path(certifier, path, s.shortcut_tries, rng, s.safety_distance_m);
  if (s.partial_shortcut_tries > 0 && path.size() > 2) {
    path = resample_path(path, path_length(path) / std::max(2, s.partial_points), true);
    out.partial_shortcuts = partial_shortcut_path(certifier, path, s.partial_shortcut_tries, s.partial_window,
                                                  s.safety_distance_m, rng);
    drop_collinear_points(path);
    out.shortcuts += shortcut_path(certifier, path, s.shortcut_tries, rng, s.safety_distance_m);
  }
  if (s.method == SmoothingSettings::Method::shortcut) return finish(path);

  // Waypoints: the shortcut path with its segments split to about `waypoints` pieces in all.
  const double total = path_length(path);
  if (!(total > 0)) return finish(path);
  WaypointProblem wp;
  wp.certifier = &certifier;
  // Four waypoints per corner of the shortcut path at most: a path of few corners needs no more.
  const int pieces = std::max(2, std::min(s.waypoints, 4 * static_cast<int>(path.size() - 1)));
  wp.P = resample_path(path, total / pieces, true);
  const Figure& figure = certifier.world().figure();
  for (int d = 0; d < figure.dof_count(); ++d) {
    double lo = wp.P.front()[d], hi = lo;
    for (const auto& q : wp.P) {
      lo = std::min(lo, q[d]);
      hi = std::max(hi, q[d]);
    }
    if (hi - lo > 1e-9) wp.active.push_back(d);
  }
  if (wp.active.empty() || wp.P.size() < 3) return finish(path);
  const MotionBound bound(certifier.world());
  std::vector<int> moving_links;
  for (int l : certifier.world().full_query().environment_links()) {
    double c = 0;
    for (int d : wp.active) c += bound.coefficients()(l, d);
    if (c > 0) moving_links.push_back(l);
  }
  wp.moving = certifier.world().make_query(moving_links, {});
  // Required of each link: the safety distance, or its least clearance along the input where that was less
  // (the ends may lie closer than the safety distance; shortcuts may have cut closer: the optimization
  // restores it).
  const int m = static_cast<int>(wp.P.size());
  wp.cutoff = s.safety_distance_m + 0.05;
  wp.required.assign(moving_links.size(), s.safety_distance_m);
  std::vector<double> value;
  for (const auto& q : resample_path(trajectory, s.max_point_step)) {
    wp.clearances(q, value, nullptr);
    for (size_t l = 0; l < value.size(); ++l) wp.required[l] = std::min(wp.required[l], value[l]);
  }
  for (double& r : wp.required) r -= 1e-6;
  const int n = wp.vars();
  std::vector<double> x(n), lo(n), hi(n);
  for (int k = 1; k + 1 < m; ++k)
    for (size_t a = 0; a < wp.active.size(); ++a) {
      const int i = (k - 1) * static_cast<int>(wp.active.size()) + static_cast<int>(a);
      x[i] = wp.P[k][wp.active[a]];
      lo[i] = figure.lower(wp.active[a]);
      hi[i] = figure.upper(wp.active[a]);
      x[i] = std::clamp(x[i], lo[i], hi[i]);
    }
  nlopt::opt opt(s.algorithm == SmoothingSettings::Algorithm::gradient ? nlopt::LD_CCSAQ : nlopt::LN_COBYLA, n);
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(objective_callback, &wp);
  opt.add_inequality_mconstraint(constraint_callback, &wp, std::vector<double>(wp.constraints(), 1e-5));
  opt.set_maxeval(s.max_evaluations);
  opt.set_xtol_rel(1e-5);
  opt.set_ftol_rel(1e-3);  // stop once an iteration gains less than 0.1%
  // The inner loop and the dual solve, bounded: with many active constraints an unbounded dual solve can
  // take far longer than every evaluation together (and the outer iterations recover what it leaves).
  if (s.algorithm == SmoothingSettings::Algorithm::gradient) {
    opt.set_param("inner_maxeval", kCcsaInnerEvaluations);
    opt.set_param("dual_maxeval", kCcsaDualEvaluations);
    opt.set_param("dual_ftol_rel", kCcsaDualTolerance);
  }
  if (s.algorithm == SmoothingSettings::Algorithm::derivative_free) opt.set_initial_step(0.02);
  std::vector<double> best = x;
  double objective = 0;
  try {
    out.nlopt_result = nlopt_result_name(opt.optimize(x, objective));
    best = x;
  } catch (const nlopt::roundoff_limited&) {
    out.nlopt_result = "roundoff_limited";
    best = x;
  } catch (const std::exception&) {
    out.nlopt_result = "failure";  // keep the input waypoints
  }
  out.evaluations = wp.evaluations;

  // Re-certification: a segment that fails goes back to its unsmoothed form (its ends back to the input
  // waypoints, which the input's certified segments join), until every segment passes.
  Path w(m);
  for (int k = 0; k < m; ++k) w[k] = wp.waypoint(best.data(), k);
  std::vector<char> reverted(m, 0), segment_ok(m - 1, 0);
  reverted.front() = reverted.back() = 1;
  for (bool changed = true; changed;) {
    changed = false;
    for (int k = 0; k + 1 < m; ++k) {
      if (segment_ok[k]) continue;
      const Eigen::VectorXd& a = reverted[k] ? wp.P[k] : w[k];
      const Eigen::VectorXd& b = reverted[k + 1] ? wp.P[k + 1] : w[k + 1];
      if ((reverted[k] && reverted[k + 1]) || certifier.segment_free(a, b)) {
        segment_ok[k] = 1;
        continue;
      }
      ++out.reverted_segments;
      for (int e : {k, k + 1}) {
        if (reverted[e]) continue;
        reverted[e] = 1;
        if (e > 0) segment_ok[e - 1] = 0;
        if (e + 1 < m) segment_ok[e] = 0;
      }
      segment_ok[k] = 1;
      changed = true;
    }
  }
  Path result(m);
  for (int k = 0; k < m; ++k) result[k] = reverted[k] ? wp.P[k] : w[k];
  return finish(result);
}

}  // namespace anthroplan
