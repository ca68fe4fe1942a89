#include "baselines/ompl_planner.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/quotientspace/QRRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "collision/path_certificate.h"

namespace anthroplan {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;

/// How an OMPL state maps onto the figure's configuration: coordinate i is DOF dofs[i]; the other DOFs keep
/// their value in `fixed` (they move none of the links the level checks).
struct Coordinates {
  std::vector<int> dofs;
  Eigen::VectorXd fixed;

  Eigen::VectorXd configuration(const ob::State* s) const {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    Eigen::VectorXd q = fixed;
    for (size_t i = 0; i < dofs.size(); ++i) q[dofs[i]] = v->values[i];
    return q;
  }
  void set(const Eigen::VectorXd& q, ob::ScopedState<>& s) const {
    for (size_t i = 0; i < dofs.size(); ++i) s[static_cast<unsigned>(i)] = q[dofs[i]];
  }
};

/// All DOFs in the figure's order.
Coordinates all_dofs(const Figure& f) {
  Coordinates c;
  for (int d = 0; d < f.dof_count(); ++d) c.dofs.push_back(d);
  c.fixed = Eigen::VectorXd::Zero(f.dof_count());
  return c;
}

/// A state is valid within the bounds and free of collision for `query`; with `required` (per environment link
/// of the query, m), also when each link's clearance lower bound (link_clearance_lower_bounds at `cutoff_m`) is
/// at least what it requires.
class Validity : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, const CollisionWorld& world, Coordinates coords, CollisionQuery query,
           std::vector<double> required = {}, double cutoff_m = 0)
      : ob::StateValidityChecker(si), world_(world), coords_(std::move(coords)), query_(std::move(query)),
        required_(std::move(required)), cutoff_m_(cutoff_m) {}
  bool isValid(const ob::State* s) const override {
    if (!si_->satisfiesBounds(s)) return false;
    thread_local FigureState state;
    forward_kinematics(world_.figure(), coords_.configuration(s), state);
    if (world_.in_collision(state, query_)) return false;
    if (required_.empty()) return true;
    thread_local std::vector<DistanceBound> bounds;
    world_.link_clearance_lower_bounds(state, query_, cutoff_m_, bounds);
    for (size_t l = 0; l < required_.size(); ++l)
      if (bounds[l].lower_m < required_[l]) return false;
    return true;
  }

 private:
  const CollisionWorld& world_;
  const Coordinates coords_;
  const CollisionQuery query_;
  const std::vector<double> required_;
  const double cutoff_m_;
};

/// The joint space of `coords` with the collision world (restricted to `query`) as validity checker and
/// OMPL's own discrete motion check, as MoveIt sets it up (a fraction of the space's extent); paths it accepts
/// are certified afterwards.
ob::SpaceInformationPtr space_information(const CollisionWorld& world, const Coordinates& coords,
                                          const CollisionQuery& query, double motion_check_fraction,
                                          std::vector<double> required = {}, double cutoff_m = 0) {
  const Figure& f = world.figure();
  const unsigned n = static_cast<unsigned>(coords.dofs.size());
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (unsigned i = 0; i < n; ++i) {
    const int d = coords.dofs[i];
    bounds.setLow(i, f.lower(d));
    // OMPL needs a non-empty range; a DOF fixed by its limits keeps that value.
    bounds.setHigh(i, f.upper(d) > f.lower(d) ? f.upper(d) : f.lower(d) + 1e-9);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  si->setStateValidityChecker(std::make_shared<Validity>(si, world, coords, query, std::move(required), cutoff_m));
  si->setStateValidityCheckingResolution(motion_check_fraction);
  si->setup();
  return si;
}

ob::SpaceInformationPtr space_information(const CollisionWorld& world, double motion_check_fraction) {
  return space_information(world, all_dofs(world.figure()), world.full_query(), motion_check_fraction);
}
/// QRRT's level sequence from the figure's grouping: one level per branch in planning order (base and spine,
/// then right arm, left arm, head, legs by default), each the DOFs of all groups up to the end of that branch,
/// checking the links those DOFs place (and the links fixed to the world) against the environment and each
/// other. The last level is the whole figure with the full query. Coordinates follow the groups' order, so
/// that each level is a prefix of the next (OMPL's R^N -> R^M quotient keeps the first M coordinates).
struct QuotientLevels {
  std::vector<ob::SpaceInformationPtr> spaces;
  Coordinates full;  ///< the last level's coordinates
};

QuotientLevels quotient_levels(const Problem& problem, const GroupingSettings& grouping, const CollisionWorld& world,
                               double motion_check_fraction) {
  const Figure& f = world.figure();
  const std::vector<GroupSpec> groups = planning_groups(problem, grouping);
  std::vector<char> checked(f.links().size(), 0);
  for (size_t l = 0; l < f.links().size(); ++l) checked[l] = world.has_geometry(static_cast<int>(l));
  for (const GroupSpec& g : groups)
    for (int l : g.links) checked[l] = 0;  // a moving link joins at its group's level
  Coordinates coords;
  coords.fixed = problem.start;
  QuotientLevels levels;
  for (size_t k = 0; k < groups.size(); ++k) {
    for (int d : groups[k].dofs) coords.dofs.push_back(d);
    for (int l : groups[k].links) checked[l] = 1;
    const bool branch_ends = k + 1 == groups.size() || groups[k + 1].branch != groups[k].branch;
    if (!branch_ends || k + 1 == groups.size()) continue;
    std::vector<int> links;
    for (int l : world.full_query().environment_links())
      if (checked[l]) links.push_back(l);
    std::vector<std::pair<int, int>> pairs;
    for (const auto& [a, b] : world.full_query().self_pairs())
      if (checked[a] && checked[b]) pairs.emplace_back(a, b);
    levels.spaces.push_back(space_information(world, coords, world.make_query(links, pairs), motion_check_fraction));
  }
  if (static_cast<int>(coords.dofs.size()) != f.dof_count())
    throw std::logic_error("QRRT levels: the grouping does not cover every DOF");
  levels.full = coords;
  levels.spaces.push_back(space_information(world, coords, world.full_query(), motion_check_fraction));
  return levels;
}

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "RRTConnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "PRM") return std::make_shared<og::PRM>(si);
  if (name == "LazyPRM") return std::make_shared<og::LazyPRM>(si);
  if (name == "KPIECE1") return std::make_shared<og::KPIECE1>(si);
  if (name == "BiTRRT") return std::make_shared<og::BiTRRT>(si);
  if (name == "RRTstar") return std::make_shared<og::RRTstar>(si);
  // QRRT needs its level sequence: plan_with_ompl builds it.
  std::string known;
  for (const auto& n : ompl_planner_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown OMPL planner '" + name + "' (expected one of " + known + ")");
}

/// OMPL draws every RNG's seed from one process-wide generator: it is seeded once, by the first OMPL call of
/// the process (planner or simplifier), so that a process's OMPL runs repeat for a seed.
void seed_ompl_once(uint64_t seed) {
  static std::once_flag seeded;
  std::call_once(seeded, [&] { ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed)); });
}

}  // namespace

const std::vector<std::string>& ompl_planner_names() {
  static const std::vector<std::string> names{"RRTConnect", "PRM", "LazyPRM", "KPIECE1", "BiTRRT", "RRTstar",
                                                   "QRRT"};
  return names;
}

PlanResult plan_with_ompl(const Problem& problem, const OmplSettings& settings, const CollisionWorld& world) {
  const auto t0 = Clock::now();
  const Figure& f = *problem.figure;
  PlanResult r;
  r.planner = "ompl:" + settings.planner;
  seed_ompl_once(settings.seed);
  r.status = endpoint_status(problem, world);
  if (r.status != "no_path") {
    r.time_total_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  }
  // Every planner but QRRT searches the figure's joint space in DOF order; QRRT its levels (groups' order).
  Coordinates coords = all_dofs(f);
  ob::SpaceInformationPtr si;
  ob::PlannerPtr planner;
  std::vector<ob::SpaceInformationPtr> levels;
  if (settings.planner == "QRRT") {
    QuotientLevels q = quotient_levels(problem, settings.grouping, world, settings.motion_check_fraction);
    coords = q.full;
    levels = q.spaces;
    si = levels.back();
    planner = std::make_shared<og::QRRT>(levels);
  } else {
    si = space_information(world, settings.motion_check_fraction);
    planner = make_planner(settings.planner, si);
  }
  const PathCertifier certifier(world, world.full_query(), settings.certify_step);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  coords.set(problem.start, start);
  coords.set(problem.goal, goal);
  pdef->setStartAndGoalStates(start, goal);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(settings.time_limit_s));
  r.time_search_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution()) {
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    std::vector<Eigen::VectorXd> pts;
    for (size_t i = 0; i < path->getStateCount(); ++i) pts.push_back(coords.configuration(path->getState(i)));
    pts.front() = problem.start;
    pts.back() = problem.goal;
    // Resampled on the same straight segments, so that no joint moves more than point_step between points.
    r.trajectory = resample_path(pts, settings.point_step);
    const auto tc = Clock::now();
    const TrajectoryCertificate c = certify_trajectory(certifier, r.trajectory);
    r.time_certify_s = std::chrono::duration<double>(Clock::now() - tc).count();
    r.certified = c.certified;
    r.certified_continuous = c.certified && c.continuous;
    r.certified_max_step = c.max_discrete_step;
    r.status = c.certified ? "solved" : "no_path";
    if (!c.certified) r.failure_reason = "trajectory failed certification (" + c.contact + ")";
  } else {
    r.status = status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::APPROXIMATE_SOLUTION ? "timeout" : "no_path";
    r.failure_reason = "OMPL " + settings.planner + ": " + status.asString();
    r.trajectory.clear();
  }
  // The time to a certified path; measuring it (metrics/path_metrics.h) is not part of planning.
  r.time_total_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (r.status == "solved") r.metrics = measure_path(world, r.trajectory);
  r.collision_checks = world.checks();
  return r;
}

SmoothingResult simplify_with_ompl(const PathCertifier& certifier, const std::vector<Eigen::VectorXd>& trajectory,
                                   double point_step, uint64_t seed, double keep_m) {
  const auto t0 = Clock::now();
  seed_ompl_once(seed);
  const int n = certifier.world().figure().dof_count();
  // Motion checks at the certificate's step (a fraction of the extent), so that its shortcuts can pass it.
  double extent = 0;
  for (int d = 0; d < n; ++d)
    extent += std::pow(certifier.world().figure().upper(d) - certifier.world().figure().lower(d), 2);
  const Coordinates coords = all_dofs(certifier.world().figure());
  const CollisionQuery& query = certifier.world().full_query();
  // With keep_m, each link keeps what the smoother requires of it at the least (clearance_requirements' kept,
  // keep_m the safety distance), measured as the smoother measures it. (Not the smoother's first requirement,
  // which pushes links the input ran nearer out to the ends' clearance: the simplifier cannot push, and
  // on two_apertures and human48_two_apertures, whose raw paths come within 1.4 and 3.6 mm, it then returned
  // the raw path or one the certificate refused.)
  const double cutoff_m = keep_m + kClearanceReach_m;
  std::vector<double> required;
  if (keep_m > 0)
    required = clearance_requirements(certifier.world(), query, trajectory, keep_m, point_step, cutoff_m).kept;
  const ob::SpaceInformationPtr si = space_information(certifier.world(), coords, query,
                                                       certifier.discrete_step() / std::max(1e-9, std::sqrt(extent)),
                                                       std::move(required), cutoff_m);
  og::PathGeometric path(si);
  ob::ScopedState<> s(si->getStateSpace());
  for (const Eigen::VectorXd& q : trajectory) {
    coords.set(q, s);
    path.append(s.get());
  }
  og::PathSimplifier simplifier(si);
  simplifier.simplifyMax(path);
  std::vector<Eigen::VectorXd> pts;
  for (size_t i = 0; i < path.getStateCount(); ++i) pts.push_back(coords.configuration(path.getState(i)));
  pts.front() = trajectory.front();
  pts.back() = trajectory.back();
  SmoothingResult out;
  // OMPL's repair step (random states near an invalid one) can lengthen a path: such a path is not kept.
  if (path_length(pts) > path_length(trajectory)) {
    out.trajectory = trajectory;
    out.nlopt_result = "longer_than_input";
  } else {
    out.trajectory = resample_path(pts, point_step);
  }
  out.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace anthroplan
