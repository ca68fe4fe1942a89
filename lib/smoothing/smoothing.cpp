#include "smoothing/smoothing.h"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "collision/motion_bound.h"
#include "core/parallel.h"
#include "planner/local_repair.h"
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

/// The objective plus a quadratic penalty on each constraint's shortfall beyond -margin (m), weighted by
/// `weight`: unconstrained, so that a start deep in collision moves out (the constrained solver from such a
/// start takes steps too small to leave). Gives up (nlopt::forced_stop) when, short of meeting every
/// constraint, the largest shortfall has not improved for `patience` evaluations, or is still more than
/// `hopeless_m` after `hopeless_after` evaluations.
struct PenaltyProblem {
  WaypointProblem* p;
  double weight, margin;
  int patience;
  int hopeless_after;
  double hopeless_m;
  std::vector<double> c, g;
  double best_shortfall = std::numeric_limits<double>::infinity();
  int since_best = 0;
};

double penalty_callback(unsigned n, const double* x, double* grad, void* data) {
  auto& pp = *static_cast<PenaltyProblem*>(data);
  const int m = pp.p->constraints();
  pp.c.resize(m);
  if (grad) pp.g.resize(static_cast<size_t>(m) * n);
  double f = pp.p->objective(x, grad);
  pp.p->constraint_values(x, pp.c.data(), grad ? pp.g.data() : nullptr);
  const double shortfall = *std::max_element(pp.c.begin(), pp.c.end());
  if (shortfall < pp.best_shortfall) {
    pp.best_shortfall = shortfall;
    pp.since_best = 0;
  } else if (pp.best_shortfall > 0 && ++pp.since_best >= pp.patience) {
    throw nlopt::forced_stop();
  }
  if (pp.p->evaluations >= pp.hopeless_after && pp.best_shortfall > pp.hopeless_m) throw nlopt::forced_stop();
  for (int i = 0; i < m; ++i) {
    const double over = pp.c[i] + pp.margin;
    if (over <= 0) continue;
    f += pp.weight * over * over;
    if (grad)
      for (unsigned j = 0; j < n; ++j) grad[j] += 2 * pp.weight * over * pp.g[static_cast<size_t>(i) * n + j];
  }
  return f;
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

/// Each constraint's tolerance (m): a shortfall this small counts as met.
constexpr double kConstraintTolerance = 1e-5;
/// A result short of a constraint by more than kFinalTolerance_m (and at most kDipFeasible_m) is pushed to
/// meet them all within it, by one more optimization of at most kRestoreEvaluations evaluations whose
/// tolerance is kFinalTolerance_m; kept when it gets there. (Optimized at that tolerance throughout, the paths
/// came out longer: box_reach 4.75 against 4.53 rad; without it, two_apertures ended 8 um short of 1 cm.)
constexpr double kFinalTolerance_m = 1e-7;
constexpr int kRestoreEvaluations = 20;
/// Dips between constraint points: looked for at fractions 1/kDipSamples of each segment, at most kDipRounds
/// times, each round's optimization allowed 1/kDipRoundShare of the first's evaluations, and only in a result
/// whose constraints fall short by kDipFeasible_m at most. (On the shipped problems at a 1 cm safety distance:
/// two_apertures 9.35 to 9.07 rad and from 5.2 to 10 mm, human48_two_apertures 3.94 to 3.44 rad and from 7.6 to
/// 12 mm, box_reach 4.86 to 4.53 rad. Generated human_aperture, whose hands stay 6-8 mm short of the
/// requirement, took four times as long with more points and did not come farther.)
constexpr int kDipSamples = 8;
constexpr int kDipRounds = 2;
constexpr int kDipRoundShare = 4;
constexpr double kDipFeasible_m = 1e-3;
/// A dip shallower than this is left (at 1e-5 m: more rounds on generated human_clutter 0000, the same least
/// clearances on the shipped and generated problems; docs/measurements.md).
constexpr double kDipDepth_m = 5e-4;
/// The straight start's penalty phase: the weight of a squared shortfall (per m^2, against an objective of
/// squared steps in rad^2), and the margin (m) it keeps beyond the required clearance.
constexpr double kPenaltyWeight = 1e4;
constexpr double kPenaltyMargin_m = 0.005;
constexpr int kPenaltyPatience = 30;
/// A penalty phase whose largest shortfall is still above kPenaltyHopeless_m after kPenaltyHopelessAfter
/// evaluations is given up: of 96 smoothings of the generated families' paths (ours with lazy cells, RRTConnect's
/// and PRM's, five problems a family), the seven straight starts taken were within 2.3 cm by then, and the 17
/// above 10 cm (bomb_clutter's straight motion through its furniture: still 18 to 45 cm short when the phase
/// ended, after up to 29 ms on the other core while the first start's optimization had ended) never were.
constexpr int kPenaltyHopelessAfter = 10;
constexpr double kPenaltyHopeless_m = 0.1;
constexpr double kStraightGiveUp_m = 0.01;
constexpr double kStraightObjectiveRatio = 10;
/// Local repairs of the shortcut path's segments that the certificate refutes, at most (each followed by the
/// certificate of the whole).
constexpr int kShortcutRepairs = 4;

/// The variables of `p` at the interior waypoints of `path` (as many points as p.P).
std::vector<double> variables_of(const WaypointProblem& p, const Path& path) {
  const int A = static_cast<int>(p.active.size());
  std::vector<double> x(p.vars());
  for (int k = 1; k + 1 < static_cast<int>(path.size()); ++k)
    for (int a = 0; a < A; ++a) x[(k - 1) * A + a] = path[k][p.active[a]];
  return x;
}

/// The objective of `p` (WaypointProblem::objective) at the interior waypoints of `path`, without counting
/// an evaluation.
double objective_of(WaypointProblem p, const Path& path) { return p.objective(variables_of(p, path).data(), nullptr); }

/// CCSA's inner loop and dual solve, bounded: with many active constraints an unbounded dual solve can take far
/// longer than every evaluation together (and the outer iterations recover what it leaves).
void bound_ccsa(nlopt::opt& opt) {
  opt.set_param("inner_maxeval", kCcsaInnerEvaluations);
  opt.set_param("dual_maxeval", kCcsaDualEvaluations);
  opt.set_param("dual_ftol_rel", kCcsaDualTolerance);
}

/// One NLopt run on `p` from x (within lo..hi) of at most `evaluations`, leaving in x the best point found (the
/// start when NLopt failed); returns NLopt's result name ("failure" when it threw).
std::string optimize_once(WaypointProblem& p, const SmoothingSettings& s, const std::vector<double>& lo,
                          const std::vector<double>& hi, std::vector<double>& x, int evaluations,
                          double tolerance_m = kConstraintTolerance) {
  nlopt::opt opt(s.algorithm == SmoothingSettings::Algorithm::gradient ? nlopt::LD_CCSAQ : nlopt::LN_COBYLA,
                 static_cast<unsigned>(x.size()));
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(objective_callback, &p);
  opt.add_inequality_mconstraint(constraint_callback, &p, std::vector<double>(p.constraints(), tolerance_m));
  opt.set_maxeval(evaluations);
  opt.set_xtol_rel(1e-5);
  opt.set_ftol_rel(1e-3);  // stop once an iteration gains less than 0.1%
  if (s.algorithm == SmoothingSettings::Algorithm::gradient) bound_ccsa(opt);
  else opt.set_initial_step(0.02);
  const std::vector<double> start = x;
  double objective = 0;
  try {
    return nlopt_result_name(opt.optimize(x, objective));
  } catch (const nlopt::roundoff_limited&) {
    return "roundoff_limited";
  } catch (const std::exception&) {
    x = start;  // keep the input waypoints
    return "failure";
  }
}

/// The largest constraint value of `p` at x (m; <= 0 where every constraint holds).
double largest_shortfall(const WaypointProblem& p, const std::vector<double>& x) {
  std::vector<double> shortfall(p.constraints());
  p.constraint_values(x.data(), shortfall.data(), nullptr);
  return *std::max_element(shortfall.begin(), shortfall.end());
}

/// The points between the constraint points where the path of x dips below what `p` requires: per segment the
/// worst of kDipSamples - 1 evenly spaced fractions (but the midpoint and the extra points already there), when
/// short by more than kDipDepth_m.
std::vector<std::pair<int, double>> dips(const WaypointProblem& p, const std::vector<double>& x) {
  std::vector<std::pair<int, double>> out;
  const int m = static_cast<int>(p.P.size());
  for (int k = 0; k + 1 < m; ++k) {
    const Eigen::VectorXd a = p.waypoint(x.data(), k), b = p.waypoint(x.data(), k + 1);
    double worst = kDipDepth_m;
    double at = -1;
    for (int j = 1; j < kDipSamples; ++j) {
      const double u = static_cast<double>(j) / kDipSamples;
      if (2 * j == kDipSamples) continue;  // the midpoint is a constraint point
      bool taken = false;
      for (const auto& [ek, eu] : p.extra) taken = taken || (ek == k && eu == u);
      if (taken) continue;
      const double shortfall = p.shortfall_at((1 - u) * a + u * b);
      if (shortfall > worst) {
        worst = shortfall;
        at = u;
      }
    }
    if (at > 0) out.emplace_back(k, at);
  }
  return out;
}

/// The NLopt stage on `p` from x (within lo..hi), leaving in x the best point found (the start when NLopt
/// failed); returns NLopt's result name ("failure" when it threw). The constraints hold at the waypoints and
/// the segments' midpoints; where the result dips below the requirement between them, the dips become
/// constraint points too and the optimization goes on from where it ended (a few rounds, with fewer
/// evaluations each).
std::string optimize_waypoints(WaypointProblem& p, const SmoothingSettings& s, const std::vector<double>& lo,
                               const std::vector<double>& hi, std::vector<double>& x) {
  std::string result = optimize_once(p, s, lo, hi, x, s.max_evaluations);
  for (int round = 0; round < kDipRounds && result != "failure"; ++round) {
    // Only a result that (nearly) meets every constraint is refined: where the requirement cannot be met at
    // the constraint points (a hand through a narrow aperture), more of them cost time and do not help.
    if (largest_shortfall(p, x) > kDipFeasible_m) break;
    const std::vector<std::pair<int, double>> found = dips(p, x);
    if (found.empty()) break;
    p.extra.insert(p.extra.end(), found.begin(), found.end());
    // A round that fails leaves x where the round before ended, and that round's result stands.
    const std::string refined = optimize_once(p, s, lo, hi, x, std::max(1, s.max_evaluations / kDipRoundShare));
    if (refined == "failure") break;
    result = refined;
  }
  if (result == "failure") return result;
  const double short_by = largest_shortfall(p, x);
  if (short_by > kFinalTolerance_m && short_by <= kDipFeasible_m) {
    std::vector<double> restored = x;
    if (optimize_once(p, s, lo, hi, restored, kRestoreEvaluations, kFinalTolerance_m) != "failure" &&
        largest_shortfall(p, restored) <= kFinalTolerance_m)
      x = std::move(restored);
  }
  return result;
}

ClearanceRequirements clearance_requirements(const CollisionWorld& world, const CollisionQuery& query,
                                             const Path& trajectory, double safety_m, double step, double cutoff_m) {
  ClearanceRequirements out;
  const size_t links = query.environment_links().size();
  FigureState state;
  std::vector<DistanceBound> bounds;
  auto least_over = [&](const Path& points, std::vector<double>& least) {
    least.assign(links, safety_m);
    for (const Eigen::VectorXd& q : points) {
      forward_kinematics(world.figure(), q, state);
      world.link_clearance_lower_bounds(state, query, cutoff_m, bounds);
      for (size_t l = 0; l < links; ++l) least[l] = std::min(least[l], bounds[l].lower_m);
    }
  };
  least_over(resample_path(trajectory, step), out.kept);
  std::vector<double> at_ends;
  least_over({trajectory.front(), trajectory.back()}, at_ends);
  const double ends = links ? *std::min_element(at_ends.begin(), at_ends.end()) : safety_m;
  for (double& k : out.kept) k -= 1e-6;
  out.required.resize(links);
  for (size_t l = 0; l < links; ++l) out.required[l] = std::max(out.kept[l], ends - 1e-6);
  return out;
}

std::vector<DofPart> split_by_links(const WaypointProblem& p, const MotionBound& bound) {
  const int A = static_cast<int>(p.active.size());
  std::vector<int> root(A);
  for (int a = 0; a < A; ++a) root[a] = a;
  auto find = [&](int a) {
    while (root[a] != a) a = root[a] = root[root[a]];
    return a;
  };
  const std::vector<int>& links = p.moving.environment_links();
  std::vector<int> link_dof(links.size(), -1);  // a DOF that moves the link
  for (size_t l = 0; l < links.size(); ++l)
    for (int a = 0; a < A; ++a) {
      if (!(bound.coefficients()(links[l], p.active[a]) > 0)) continue;
      if (link_dof[l] < 0) link_dof[l] = a;
      else root[find(a)] = find(link_dof[l]);
    }
  std::vector<int> part_of(A, -1);
  std::vector<DofPart> parts;
  for (int a = 0; a < A; ++a) {
    const int r = find(a);
    if (part_of[r] < 0) {
      part_of[r] = static_cast<int>(parts.size());
      parts.emplace_back();
    }
    parts[part_of[r]].dofs.push_back(a);
  }
  for (size_t l = 0; l < links.size(); ++l)
    if (link_dof[l] >= 0) parts[part_of[find(link_dof[l])]].links.push_back(links[l]);
  return parts;
}

namespace {

/// The values of `per_link` (one per environment link of `whole`, in its order) for the environment links of
/// `part`, in its order. @pre every link of `part` is one of `whole`'s.
std::vector<double> for_links(const std::vector<double>& per_link, const CollisionQuery& whole,
                              const CollisionQuery& part) {
  const std::vector<int>& all = whole.environment_links();
  std::vector<double> out;
  for (int link : part.environment_links())
    out.push_back(per_link[std::find(all.begin(), all.end(), link) - all.begin()]);
  return out;
}

/// `whole` restricted to the DOFs and links of `part` (its requirements those of its links).
WaypointProblem restricted(const WaypointProblem& whole, const DofPart& part) {
  WaypointProblem p;
  p.certifier = whole.certifier;
  p.moving = whole.certifier->world().make_query(part.links, {});
  p.P = whole.P;
  for (int a : part.dofs) p.active.push_back(whole.active[a]);
  p.required = for_links(whole.required, whole.moving, p.moving);
  p.cutoff = whole.cutoff;
  p.extra = whole.extra;
  return p;
}

/// The variables of a problem over all active DOFs (`all` of them) written from those of its part `dofs`
/// (`part_x`), waypoint by waypoint.
void scatter(const std::vector<int>& dofs, size_t all, const std::vector<double>& part_x, std::vector<double>& x) {
  const size_t interior = part_x.size() / std::max<size_t>(1, dofs.size());
  for (size_t k = 0; k < interior; ++k)
    for (size_t a = 0; a < dofs.size(); ++a) x[k * all + dofs[a]] = part_x[k * dofs.size() + a];
}

/// The part `dofs` of the variables x of a problem over `all` active DOFs.
std::vector<double> gather(const std::vector<int>& dofs, size_t all, const std::vector<double>& x) {
  const size_t interior = x.size() / std::max<size_t>(1, all);
  std::vector<double> out(interior * dofs.size());
  for (size_t k = 0; k < interior; ++k)
    for (size_t a = 0; a < dofs.size(); ++a) out[k * dofs.size() + a] = x[k * all + dofs[a]];
  return out;
}

}  // namespace

SmoothingResult smooth_trajectory(const PathCertifier& certifier, const Path& trajectory, const SmoothingSettings& s) {
  const auto t0 = std::chrono::steady_clock::now();
  SmoothingResult out;
  out.trajectory = trajectory;
  // With the certificates of p's segments (all free), the output's certificate, where each is continuous: a
  // segment proven so is free at each of its configurations, and the output's segments lie on p's.
  auto finish = [&](Path p, const std::vector<SegmentCertificate>& proven = {}) {
    out.trajectory = resample_path(p, s.max_point_step);
    bool continuous = p.size() >= 2 && proven.size() + 1 == p.size();
    for (const SegmentCertificate& c : proven) continuous = continuous && c.free && c.continuous;
    if (continuous) {
      TrajectoryCertificate c;
      c.certified = c.continuous = true;
      c.segments.assign(out.trajectory.size() - 1, SegmentCertificate{});
      out.certificate = std::move(c);
    }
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
  // Required of each link: clearance_requirements (smoothing.h).
  wp.cutoff = s.safety_distance_m + kClearanceReach_m;
  const ClearanceRequirements requirements =
      clearance_requirements(certifier.world(), wp.moving, trajectory, s.safety_distance_m, s.max_point_step, wp.cutoff);
  const std::vector<double>& kept = requirements.kept;
  wp.required = requirements.required;
  // Where those requirements cannot all be met (a hand through a narrow aperture), the optimizer may end short
  // of them: its result is kept when no link there comes nearer an obstacle than the input's least clearance
  // (`least`), and otherwise the optimization runs again requiring of each link only what it kept.
  const double least = kept.empty() ? 0.0 : *std::min_element(kept.begin(), kept.end());
  auto keeps_least = [&](const WaypointProblem& p, const std::vector<double>& x) {
    WaypointProblem check = p;
    check.required.assign(p.required.size(), least);
    return largest_shortfall(check, x) <= kConstraintTolerance;
  };
  // Two starts, optimized side by side (each deterministic on its own): the waypoints of the shortcut path,
  // and the straight motion from the first point to the last through as many waypoints, which mostly collides
  // and is first pushed out of collision. It escapes detours that the shortcut path's topology keeps (a base
  // that turns half round on its way past a ball).
  const int n = wp.vars();
  const int m = static_cast<int>(wp.P.size());
  WaypointProblem straight = wp;
  for (int k = 0; k < m; ++k) straight.P[k] = wp.P.front() + (wp.P.back() - wp.P.front()) * (static_cast<double>(k) / (m - 1));
  std::vector<double> lo(n), hi(n);
  for (int k = 1; k + 1 < m; ++k)
    for (size_t a = 0; a < wp.active.size(); ++a) {
      const int i = (k - 1) * static_cast<int>(wp.active.size()) + static_cast<int>(a);
      lo[i] = figure.lower(wp.active[a]);
      hi[i] = figure.upper(wp.active[a]);
    }
  // A problem's variables at its waypoints, within the limits plo..phi.
  auto clamped_start = [](const WaypointProblem& p, const std::vector<double>& plo, const std::vector<double>& phi) {
    std::vector<double> x = variables_of(p, p.P);
    for (size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], plo[i], phi[i]);
    return x;
  };
  std::vector<double> best = clamped_start(wp, lo, hi), straight_best = clamped_start(straight, lo, hi);
  std::string straight_result;
  auto straight_path = [&](const std::vector<double>& x) {
    Path v(m);
    for (int k = 0; k < m; ++k) v[k] = straight.waypoint(x.data(), k);
    return v;
  };
  // Whether the figure meets itself at a waypoint or segment midpoint of v. The optimizer sees the
  // environment alone: a straight start whose penalty phase ends so (the bomb robot's gripper through its
  // torso or tracks) stays so, and its segments then fail the certificate.
  const CollisionQuery self_only = certifier.world().make_query({}, certifier.query().self_pairs());
  auto self_collides = [&](const Path& v) {
    FigureState state;
    for (size_t k = 0; k + 1 < v.size(); ++k)
      for (const Eigen::VectorXd& q : {v[k + 1], Eigen::VectorXd(0.5 * (v[k] + v[k + 1]))}) {
        forward_kinematics(figure, q, state);
        if (certifier.world().in_collision(state, self_only)) return true;
      }
    return false;
  };
  // Where the active DOFs fall into parts that move disjoint sets of links (Baxter's two arms, a human's two
  // arms below a still trunk), the problem splits: its objective is a sum over DOFs, and a point's constraint
  // (its worst link's shortfall) holds exactly where each part's worst link's does. Each part is optimized on
  // its own, with the same feasible set and optimum: CCSA's dual solve, most of the smoothing time, costs
  // constraints times variables per evaluation, and the parts run on the cores side by side. Each part's two
  // starts are as above; the straight start is taken for all parts or for none.
  const std::vector<DofPart> split = split_by_links(wp, bound);
  const size_t A = wp.active.size();
  struct Part {
    DofPart dofs;
    WaypointProblem first, straight;
    std::vector<double> lo, hi, kept, first_x, straight_x;
    std::string first_result, straight_result;
    double first_objective = 0;  // at the shortcut path's waypoints
  };
  std::vector<Part> parts(split.size());
  for (size_t c = 0; c < split.size(); ++c) {
    Part& pt = parts[c];
    pt.dofs = split[c];
    pt.first = split.size() == 1 ? wp : restricted(wp, split[c]);
    pt.straight = pt.first;
    pt.straight.P = straight.P;
    pt.kept = split.size() == 1 ? kept : for_links(kept, wp.moving, pt.first.moving);
    pt.lo = gather(pt.dofs.dofs, A, lo);
    pt.hi = gather(pt.dofs.dofs, A, hi);
    pt.first_x = gather(pt.dofs.dofs, A, best);
    pt.straight_x = gather(pt.dofs.dofs, A, straight_best);
    pt.first_objective = objective_of(pt.first, pt.first.P);
  }
  // Tasks: every part's first start, then every part's straight start (dealt round-robin to the threads, so
  // that with two parts on two cores each core takes one part's two starts).
  parallel_for(2 * parts.size(), [&](size_t task) {
    Part& pt = parts[task % parts.size()];
    if (task < parts.size()) {
      pt.first_result = optimize_waypoints(pt.first, s, pt.lo, pt.hi, pt.first_x);
      if (!keeps_least(pt.first, pt.first_x) && pt.first.required != pt.kept) {
        pt.first.required = pt.kept;
        pt.first_x = clamped_start(pt.first, pt.lo, pt.hi);
        pt.first_result = optimize_waypoints(pt.first, s, pt.lo, pt.hi, pt.first_x);
      }
      return;
    }
    // Out of collision first (a penalty, unconstrained but for the limits), then as the first start. Given up
    // when the penalty phase stalls or ends short of the constraints by more than kStraightGiveUp_m, or at an
    // objective kStraightObjectiveRatio times that of the first start's waypoints or more. (On the shipped
    // problems the penalty phase ends at 2 to 5 times the first start's objective where the second phase
    // then goes on to a path as good or better, and at 30 times on human48_two_apertures, where the straight
    // motion went round the apertures' frames the long way.) The figure meeting itself is checked with the
    // other parts' DOFs on the straight motion.
    WaypointProblem& sp = pt.straight;
    PenaltyProblem pp{&sp, kPenaltyWeight, kPenaltyMargin_m, kPenaltyPatience, kPenaltyHopelessAfter,
                      kPenaltyHopeless_m, {}, {}};
    const bool gradient = s.algorithm == SmoothingSettings::Algorithm::gradient;
    nlopt::opt out_of_collision(gradient ? nlopt::LD_CCSAQ : nlopt::LN_COBYLA, static_cast<unsigned>(sp.vars()));
    if (gradient) bound_ccsa(out_of_collision);
    else out_of_collision.set_initial_step(0.02);
    out_of_collision.set_lower_bounds(pt.lo);
    out_of_collision.set_upper_bounds(pt.hi);
    out_of_collision.set_min_objective(penalty_callback, &pp);
    out_of_collision.set_maxeval(s.max_evaluations);
    out_of_collision.set_ftol_rel(1e-4);
    double f = 0;
    try {
      out_of_collision.optimize(pt.straight_x, f);
    } catch (const nlopt::roundoff_limited&) {
    } catch (const std::exception&) {  // forced_stop among them
      pt.straight_result = "failure";
      return;
    }
    std::vector<double> whole_x = straight_best;
    scatter(pt.dofs.dofs, A, pt.straight_x, whole_x);
    if (largest_shortfall(sp, pt.straight_x) > kStraightGiveUp_m ||
        objective_of(sp, straight_path(whole_x)) >= kStraightObjectiveRatio * pt.first_objective ||
        self_collides(straight_path(whole_x))) {
      pt.straight_result = "failure";
      return;
    }
    pt.straight_result = optimize_waypoints(sp, s, pt.lo, pt.hi, pt.straight_x);
  });
  out.evaluations = 0;
  bool straight_ok = true;
  for (const Part& pt : parts) {
    scatter(pt.dofs.dofs, A, pt.first_x, best);
    scatter(pt.dofs.dofs, A, pt.straight_x, straight_best);
    out.evaluations += pt.first.evaluations + pt.straight.evaluations;
    straight_ok = straight_ok && pt.straight_result != "failure" &&
                  largest_shortfall(pt.straight, pt.straight_x) <= kConstraintTolerance;
  }
  // NLopt's return code: the parts', one per part where they differ.
  auto results = [&](std::string Part::*which) {
    std::string joined = parts[0].*which;
    bool same = true;
    for (const Part& pt : parts) same = same && pt.*which == joined;
    if (!same)
      for (size_t c = 1; c < parts.size(); ++c) joined += "/" + parts[c].*which;
    return joined;
  };
  out.nlopt_result = results(&Part::first_result);
  straight_result = straight_ok ? results(&Part::straight_result) : "failure";

  // Re-certification: a segment that fails goes back to its unsmoothed form (its ends back to the input
  // waypoints, which the input's certified segments join), until every segment passes. By the certificate
  // itself (PathCertifier::segment), which the smoothed trajectory must pass afterwards, not the quicker
  // segment_free, which may miss a collision thinner than its grid: MotionBenchMaker easy 0004 with lazy
  // cells and seed 8 had two grippers' fingers meet between its points, and the whole smoothing was rejected.
  Path w(m);
  for (int k = 0; k < m; ++k) w[k] = wp.waypoint(best.data(), k);
  std::vector<char> reverted(m, 0), segment_ok(m - 1, 0);
  std::vector<SegmentCertificate> proven(m - 1);  // of the segments that passed, where segment() ran
  reverted.front() = reverted.back() = 1;
  for (bool changed = true; changed;) {
    changed = false;
    for (int k = 0; k + 1 < m; ++k) {
      if (segment_ok[k]) continue;
      const Eigen::VectorXd& a = reverted[k] ? wp.P[k] : w[k];
      const Eigen::VectorXd& b = reverted[k + 1] ? wp.P[k + 1] : w[k + 1];
      if (reverted[k] && reverted[k + 1]) {  // the shortcut path's segment: its certificate comes below
        segment_ok[k] = 1;
        proven[k].free = false;
        continue;
      }
      proven[k] = certifier.segment(a, b);
      if (proven[k].free) {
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
  // The shortcut path's segments were checked by segment_free, which proves nothing: certified here.
  bool all_continuous = true, all_free = true;
  for (int k = 0; k + 1 < m; ++k) {
    if (!proven[k].free) proven[k] = certifier.segment(result[k], result[k + 1]);
    all_free = all_free && proven[k].free;
    all_continuous = all_continuous && proven[k].free && proven[k].continuous;
  }

  // The straight start's waypoints, taken only when the optimizer ended where every constraint holds, at a
  // lower objective than the first start's path (both on as many waypoints), and every segment certifies
  // (by the certificate, as above; there is no unsmoothed form to go back to).
  if (straight_result != "failure") {
    const Path v = straight_path(straight_best);
    bool ok = objective_of(straight, v) < objective_of(wp, result);
    std::vector<SegmentCertificate> straight_proven;
    for (int k = 0; ok && k + 1 < m; ++k) {
      straight_proven.push_back(certifier.segment(v[k], v[k + 1]));
      ok = straight_proven.back().free;
    }
    if (ok) {
      out.straight_start = true;
      out.nlopt_result = straight_result;
      out.reverted_segments = 0;
      return finish(v, straight_proven);
    }
  }
  if (all_free) return finish(result, all_continuous ? proven : std::vector<SegmentCertificate>{});
  // A segment of the shortcut path that the certificate refutes (segment_free, which took the shortcut, may
  // miss a collision thinner than its grid: MotionBenchMaker easy 0001 with lazy cells and seed 8, a gripper's
  // finger through the other's) has no unsmoothed form to go back to. It is repaired as the planner repairs
  // its trajectories (planner/local_repair.h), and the whole certified again, a few times at most; where that
  // fails, the input is returned as it was. (Before, the smoothed path failed its certificate afterwards and the
  // planner's path was kept, "rejected".)
  Path repaired = resample_path(result, s.max_point_step);
  const std::vector<char> every_dof(static_cast<size_t>(figure.dof_count()), 1);
  Rng repair_rng(s.seed);
  for (int attempt = 0; attempt < kShortcutRepairs; ++attempt) {
    const TrajectoryCertificate c = certify_trajectory(certifier, repaired);
    if (c.certified) {
      out.repaired_segments = attempt;
      return finish(repaired, c.continuous ? c.segments : std::vector<SegmentCertificate>{});
    }
    if (!repair_segment(certifier, repaired, c.failed_segment, every_dof, RepairSettings{}, repair_rng)) break;
  }
  out.trajectory = trajectory;
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace anthroplan
