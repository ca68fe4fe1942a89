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

Eigen::VectorXd to_vector(const ob::State* s, int n) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  Eigen::VectorXd q(n);
  for (int i = 0; i < n; ++i) q[i] = v->values[i];
  return q;
}

class Validity : public ob::StateValidityChecker {
 public:
  Validity(const ob::SpaceInformationPtr& si, const CollisionWorld& world) : ob::StateValidityChecker(si), world_(world) {}
  bool isValid(const ob::State* s) const override {
    if (!si_->satisfiesBounds(s)) return false;
    thread_local FigureState state;
    forward_kinematics(world_.figure(), to_vector(s, world_.figure().dof_count()), state);
    return !world_.in_collision(state, world_.full_query());
  }

 private:
  const CollisionWorld& world_;
};

/// The figure's joint space with the collision world as validity checker and OMPL's own discrete motion
/// check, as MoveIt sets it up (a fraction of the space's extent); paths it accepts are certified afterwards.
ob::SpaceInformationPtr space_information(const CollisionWorld& world, double motion_check_fraction) {
  const Figure& f = world.figure();
  const int n = f.dof_count();
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (int d = 0; d < n; ++d) {
    bounds.setLow(d, f.lower(d));
    // OMPL needs a non-empty range; a DOF fixed by its limits keeps that value.
    bounds.setHigh(d, f.upper(d) > f.lower(d) ? f.upper(d) : f.lower(d) + 1e-9);
  }
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  si->setStateValidityChecker(std::make_shared<Validity>(si, world));
  si->setStateValidityCheckingResolution(motion_check_fraction);
  si->setup();
  return si;
}

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "RRTConnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "PRM") return std::make_shared<og::PRM>(si);
  if (name == "LazyPRM") return std::make_shared<og::LazyPRM>(si);
  if (name == "KPIECE1") return std::make_shared<og::KPIECE1>(si);
  if (name == "BiTRRT") return std::make_shared<og::BiTRRT>(si);
  if (name == "RRTstar") return std::make_shared<og::RRTstar>(si);
  std::string known;
  for (const auto& n : ompl_planner_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown OMPL planner '" + name + "' (expected one of " + known + ")");
}

}  // namespace

const std::vector<std::string>& ompl_planner_names() {
  static const std::vector<std::string> names{"RRTConnect", "PRM", "LazyPRM", "KPIECE1", "BiTRRT", "RRTstar"};
  return names;
}

PlanResult plan_with_ompl(const Problem& problem, const OmplSettings& settings, const CollisionWorld& world) {
  const auto t0 = Clock::now();
  const Figure& f = *problem.figure;
  const int n = f.dof_count();
  PlanResult r;
  r.planner = "ompl:" + settings.planner;
  static std::once_flag seeded;
  std::call_once(seeded, [&] {
    ompl::RNG::setSeed(settings.seed);
  });
  r.status = endpoint_status(problem, world);
  if (r.status != "no_path") {
    r.time_total_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  }
  const ob::SpaceInformationPtr si = space_information(world, settings.motion_check_fraction);
  const auto space = si->getStateSpace();
  const PathCertifier certifier(world, world.full_query(), settings.certify_step);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space), goal(space);
  for (int d = 0; d < n; ++d) {
    start[d] = problem.start[d];
    goal[d] = problem.goal[d];
  }
  pdef->setStartAndGoalStates(start, goal);
  ob::PlannerPtr planner = make_planner(settings.planner, si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(settings.time_limit_s));
  r.time_search_s = std::chrono::duration<double>(Clock::now() - t0).count();
  if (status == ob::PlannerStatus::EXACT_SOLUTION && pdef->hasExactSolution()) {
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    std::vector<Eigen::VectorXd> pts;
    for (size_t i = 0; i < path->getStateCount(); ++i) pts.push_back(to_vector(path->getState(i), n));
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
  if (r.status == "solved") r.metrics = measure_path(world, r.trajectory);
  r.collision_checks = world.checks();
  r.time_total_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

SmoothingResult simplify_with_ompl(const PathCertifier& certifier, const std::vector<Eigen::VectorXd>& trajectory,
                                   double point_step) {
  const auto t0 = Clock::now();
  const int n = certifier.world().figure().dof_count();
  // Motion checks at the certificate's step (a fraction of the extent), so that its shortcuts can pass it.
  double extent = 0;
  for (int d = 0; d < n; ++d)
    extent += std::pow(certifier.world().figure().upper(d) - certifier.world().figure().lower(d), 2);
  const ob::SpaceInformationPtr si =
      space_information(certifier.world(), certifier.discrete_step() / std::max(1e-9, std::sqrt(extent)));
  og::PathGeometric path(si);
  ob::ScopedState<> s(si->getStateSpace());
  for (const Eigen::VectorXd& q : trajectory) {
    for (int d = 0; d < n; ++d) s[d] = q[d];
    path.append(s.get());
  }
  og::PathSimplifier simplifier(si);
  simplifier.simplifyMax(path);
  std::vector<Eigen::VectorXd> pts;
  for (size_t i = 0; i < path.getStateCount(); ++i) pts.push_back(to_vector(path.getState(i), n));
  pts.front() = trajectory.front();
  pts.back() = trajectory.back();
  SmoothingResult out;
  out.trajectory = resample_path(pts, point_step);
  out.time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  return out;
}

}  // namespace anthroplan
