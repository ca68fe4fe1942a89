#include "collision/path_certificate.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <system_error>
#include <thread>
#include <unordered_map>
#include <utility>

namespace anthroplan {

namespace {

/// Runs `theirs` on a second thread and `mine` on this one, then joins; where no thread can be started,
/// runs both here, `theirs` first. For work whose result does not depend on how it is shared.
template <class Theirs, class Mine>
void run_beside(Theirs theirs, Mine mine) {
  std::thread helper;
  try {
    helper = std::thread(theirs);
  } catch (const std::system_error&) {
    theirs();
  }
  mine();
  if (helper.joinable()) helper.join();
}

}  // namespace

PathCertifier::PathCertifier(const CollisionWorld& world, const CollisionQuery& query, double discrete_step)
    : world_(world), query_(query), bound_(world), discrete_step_(discrete_step),
      threads_(static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))) {}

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
    // The clearance refinement (costly) only on pieces no longer than discrete_step: a longer piece that
    // the cheaper tiers cannot prove is halved instead. (MotionBenchMaker easy 1-100 and the shipped
    // problems: the same certificates, continuous or at the same step, as refining every piece; easy 0003's
    // certificate 45 M to 30 M instructions.)
    const double length = full_step * (u1 - u0);
    const bool refine = length <= discrete_step_;
    if (world_.clear_by(state, query_, margins, refine)) continue;
    if (world_.in_collision(state, query_)) {
      out.free = false;
      out.collision_at = mid;
      return out;
    }
    if (length <= discrete_step_ * kDiscreteFloor) {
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

bool PathCertifier::segment_free(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const CollisionQuery* only) const {
  const CollisionQuery& query = only ? *only : query_;
  const Eigen::VectorXd delta = b - a;
  const Eigen::VectorXd abs_delta = delta.cwiseAbs();
  const double full_step = abs_delta.maxCoeff();
  // Pieces halved from [0, 1] until no longer than discrete_step (where segment() starts refining the
  // clearance); the grid of their ends and midpoints (dyadic, so exact) holds every point it checks.
  double leaf = 1.0;
  while (full_step * leaf > discrete_step_) leaf *= 0.5;
  const double fine = 0.5 * leaf;
  // A piece of more grid points than this is first offered to the motion bound's cheaper tiers (sphere
  // covers, face planes: no clearance refinement, which costs more than the checks it saves); shorter pieces
  // are checked at every grid point. (Measured on the shipped problems' shortcuts and repairs.)
  constexpr double kGridPointsPerBound = 4;
  constexpr bool kRefine = false;
  // Breadth-first over the pieces, so that a colliding segment shows it at a coarse level: the verdict is
  // the same in any order (free exactly when every piece is). A piece's start but the segment's was the
  // middle of the piece it was split from, checked then: its grid points are checked from the next one on.
  // Each worker takes pieces from its own queue from `next` on, and stops at the first collision in its
  // queue (not at the other's: so that the checks made, which the world counts, do not depend on timing).
  using Pieces = std::vector<std::pair<double, double>>;
  auto work = [&](Pieces& queue, size_t next, size_t until, bool& collided) {
    FigureState state;
    LinkMargins margins;
    for (; next < queue.size() && next < until; ++next) {
      const auto [u0, u1] = queue[next];
      if ((u1 - u0) / fine > kGridPointsPerBound) {
        const double mid = 0.5 * (u0 + u1);
        bound_.link_margins(abs_delta * (0.5 * (u1 - u0)), margins);
        forward_kinematics(world_.figure(), a + mid * delta, state);
        if (world_.clear_by(state, query, margins, kRefine)) continue;
        if (world_.in_collision(state, query)) {
          collided = true;
          return next;
        }
        queue.emplace_back(u0, mid);
        queue.emplace_back(mid, u1);
        continue;
      }
      const int n = static_cast<int>(std::lround((u1 - u0) / fine));
      for (int k = u0 > 0 ? 1 : 0; k <= n; ++k) {
        forward_kinematics(world_.figure(), a + (u0 + k * fine) * delta, state);
        if (world_.in_collision(state, query)) {
          collided = true;
          return next;
        }
      }
    }
    return next;
  };
  Pieces queue{{0.0, 1.0}};
  // A long segment left unsettled after its first levels is split in two halves, one per thread (when there
  // are two cores): starting a thread costs about as much as a few checks.
  constexpr size_t kLevelsAlone = 15;          // pieces settled on this thread first (four levels)
  constexpr double kGridPointsPerThread = 64;  // what the second thread's share must hold at least
  bool collided = false;
  size_t next = work(queue, 0, kLevelsAlone, collided);
  if (collided) return false;
  Pieces rest(queue.begin() + static_cast<std::ptrdiff_t>(next), queue.end());
  double grid_points = 0;
  for (const auto& [u0, u1] : rest) grid_points += (u1 - u0) / fine;
  if (threads_ > 1 && rest.size() >= 2 && grid_points >= 2 * kGridPointsPerThread) {
    Pieces first(rest.begin(), rest.begin() + static_cast<std::ptrdiff_t>(rest.size() / 2));
    Pieces second(rest.begin() + static_cast<std::ptrdiff_t>(rest.size() / 2), rest.end());
    bool first_collided = false, second_collided = false;
    run_beside([&] { work(second, 0, SIZE_MAX, second_collided); }, [&] { work(first, 0, SIZE_MAX, first_collided); });
    return !first_collided && !second_collided;
  }
  work(rest, 0, SIZE_MAX, collided);
  return !collided;
}

TrajectoryCertificate certify_trajectory(const PathCertifier& certifier, const std::vector<Eigen::VectorXd>& points,
                                         const std::vector<SegmentCertificate>& proven) {
  TrajectoryCertificate out;
  out.certified = !points.empty();
  out.continuous = true;
  if (points.empty()) return out;
  // Segments are independent: two threads take alternate ones (where there are two cores and enough
  // segments), each in order, and skip those past the first collision found so far; the result is then
  // read off in order, as one thread would have: the first failing segment, and what the ones before it
  // say. The world's check count, too: the checks of segments past the first failing one are taken back.
  const size_t n = points.size() == 1 ? 1 : points.size() - 1;
  const size_t known = std::min(n, proven.size());
  std::vector<SegmentCertificate> segment(n);
  std::copy(proven.begin(), proven.begin() + static_cast<std::ptrdiff_t>(known), segment.begin());
  std::vector<uint64_t> checks(n, 0);
  size_t first_known_failure = n;
  for (size_t i = 0; i < known && first_known_failure == n; ++i)
    if (!segment[i].free) first_known_failure = i;
  std::atomic<size_t> first_failure{first_known_failure};
  auto work = [&](size_t from, size_t stride) {
    for (size_t i = from; i < n && i < first_failure.load(std::memory_order_relaxed); i += stride) {
      if (i < known) continue;
      const Eigen::VectorXd& a = points[i];
      const Eigen::VectorXd& b = points.size() == 1 ? points[i] : points[i + 1];
      const uint64_t before = CollisionWorld::thread_checks();
      segment[i] = certifier.segment(a, b);
      checks[i] = CollisionWorld::thread_checks() - before;
      if (!segment[i].free) {
        size_t seen = first_failure.load(std::memory_order_relaxed);
        while (i < seen && !first_failure.compare_exchange_weak(seen, i, std::memory_order_relaxed)) {
        }
        return;
      }
    }
  };
  // A second thread pays off once the trajectory holds a few hundred discrete steps (starting one costs
  // about as much as a few checks).
  constexpr double kStepsForTwoThreads = 256;
  double steps = 0;
  for (size_t i = known; i + 1 < points.size(); ++i)
    steps += (points[i + 1] - points[i]).cwiseAbs().maxCoeff() / certifier.discrete_step();
  if (std::thread::hardware_concurrency() > 1 && n >= 2 && steps >= kStepsForTwoThreads)
    run_beside([&] { work(1, 2); }, [&] { work(0, 2); });
  else
    work(0, 1);
  const size_t failed = first_failure.load();
  uint64_t ahead = 0;
  for (size_t i = failed + 1; i < n; ++i) ahead += checks[i];
  certifier.world().discount_checks(ahead);
  out.segments.reserve(std::min(n, failed));
  for (size_t i = 0; i < n; ++i) {
    const SegmentCertificate& s = segment[i];
    out.continuous = out.continuous && s.continuous;
    out.max_discrete_step = std::max(out.max_discrete_step, s.max_discrete_step);
    if (s.free) {
      out.segments.push_back(s);
      continue;
    }
    const Eigen::VectorXd& a = points[i];
    const Eigen::VectorXd& b = points.size() == 1 ? points[i] : points[i + 1];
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
  return out;
}

double path_length(const std::vector<Eigen::VectorXd>& path) {
  double length = 0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

size_t segment_pieces(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double step, bool euclidean) {
  const Eigen::VectorXd d = b - a;
  const double len = euclidean ? d.norm() : d.cwiseAbs().maxCoeff();
  return std::max<size_t>(1, static_cast<size_t>(std::ceil(len / step - 1e-12)));
}

std::vector<Eigen::VectorXd> resample_path(const std::vector<Eigen::VectorXd>& path, double step, bool euclidean) {
  if (path.empty()) return {};
  std::vector<Eigen::VectorXd> out{path.front()};
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::VectorXd d = path[i] - path[i - 1];
    const size_t pieces = segment_pieces(path[i - 1], path[i], step, euclidean);
    for (size_t k = 1; k <= pieces; ++k) out.push_back(path[i - 1] + d * (static_cast<double>(k) / pieces));
    out.back() = path[i];
  }
  return out;
}

namespace {

/// Per point of a path, each of the certifier's environment links' clearance lower bound
/// (CollisionWorld::link_clearance_lower_bounds) capped at keep_m, computed when first asked for. The caller
/// mirrors its edits of the path (points erased, points replaced), so that the bounds stay those of its points.
class PointClearances {
 public:
  PointClearances(const PathCertifier& certifier, size_t points, double keep_m)
      : certifier_(certifier), keep_m_(keep_m), at_(points) {}

  /// Per link, the least bound over p[i] .. p[j - 1], with p the path this mirrors.
  void least(const std::vector<Eigen::VectorXd>& p, int i, int j, std::vector<double>& out) {
    out.assign(certifier_.query().environment_links().size(), keep_m_);
    for (int k = i; k < j; ++k) {
      const std::vector<double>& b = at(p, k);
      for (size_t l = 0; l < out.size(); ++l) out[l] = std::min(out[l], b[l]);
    }
  }
  /// The bounds of point k of p (computed now when they were not yet).
  const std::vector<double>& at(const std::vector<Eigen::VectorXd>& p, int k) {
    if (at_[k].empty()) bounds(p[k], certifier_.query(), at_[k]);
    return at_[k];
  }
  /// Bounds of q for the links of `query` (a subset of the certifier's), in its order.
  void bounds(const Eigen::VectorXd& q, const CollisionQuery& query, std::vector<double>& out) const {
    thread_local FigureState state;
    thread_local std::vector<DistanceBound> b;
    forward_kinematics(certifier_.world().figure(), q, state);
    certifier_.world().link_clearance_lower_bounds(state, query, keep_m_, b);
    out.resize(b.size());
    for (size_t l = 0; l < b.size(); ++l) out[l] = std::min(keep_m_, b[l].lower_m);
  }
  void erase(int first, int last) { at_.erase(at_.begin() + first, at_.begin() + last); }
  std::vector<double>& operator[](int k) { return at_[k]; }

 private:
  const PathCertifier& certifier_;
  double keep_m_;
  std::vector<std::vector<double>> at_;
};

/// At every point q of `points` from index i to j - 1, each link's bound (PointClearances::bounds, for the links
/// of `query`, the certifier's link query.environment_links()[l] at index slot[l] of `before`) is at least its
/// value in `before` less 1e-9; stops at the first point where one is not. With `found`, the bounds of each
/// point are left there (as many as were computed).
bool keeps_clearance(const PointClearances& clearances, const std::vector<Eigen::VectorXd>& points, int i, int j,
                     const CollisionQuery& query, const std::vector<int>& slot, const std::vector<double>& before,
                     std::vector<std::vector<double>>* found = nullptr) {
  std::vector<double> b;
  for (int k = i; k < j; ++k) {
    clearances.bounds(points[k], query, b);
    for (size_t l = 0; l < b.size(); ++l)
      if (b[l] < before[slot[l]] - 1e-9) return false;
    if (found) found->push_back(b);
  }
  return true;
}

}  // namespace

int shortcut_path(const PathCertifier& certifier, std::vector<Eigen::VectorXd>& path, int tries, Rng& rng,
                  double keep_m) {
  int taken = 0;
  std::vector<double> old_least;
  PointClearances clearances(certifier, path.size(), keep_m);
  std::vector<int> every_slot(certifier.query().environment_links().size());
  for (size_t l = 0; l < every_slot.size(); ++l) every_slot[l] = static_cast<int>(l);
  // A segment's verdict depends on its two ends alone: each point keeps its number while it stays on the path,
  // and a pair of points drawn again is not checked again (the tries, and so the result, stay the same).
  std::vector<uint32_t> id(path.size());
  for (size_t k = 0; k < id.size(); ++k) id[k] = static_cast<uint32_t>(k);
  std::unordered_map<uint64_t, bool> segment_verdict;
  for (int t = 0; t < tries && path.size() > 2; ++t) {
    const int n = static_cast<int>(path.size());
    int i = static_cast<int>(rng.uniform() * n), j = static_cast<int>(rng.uniform() * n);
    if (i > j) std::swap(i, j);
    if (j - i < 2) continue;
    const uint64_t key = (static_cast<uint64_t>(id[i]) << 32) | id[j];
    const auto known = segment_verdict.find(key);
    const bool free = known != segment_verdict.end() ? known->second
                                                      : segment_verdict.emplace(key, certifier.segment_free(path[i], path[j])).first->second;
    if (!free) continue;
    if (keep_m > 0) {  // no link comes closer than keep_m where it was not already
      clearances.least(path, i + 1, j, old_least);
      const std::vector<Eigen::VectorXd> along = resample_path({path[i], path[j]}, kShortcutClearanceStep, true);
      if (!keeps_clearance(clearances, along, 1, static_cast<int>(along.size()) - 1, certifier.query(), every_slot,
                           old_least))
        continue;
    }
    path.erase(path.begin() + i + 1, path.begin() + j);
    clearances.erase(i + 1, j);
    id.erase(id.begin() + i + 1, id.begin() + j);
    ++taken;
  }
  return taken;
}

int partial_shortcut_path(const PathCertifier& certifier, std::vector<Eigen::VectorXd>& path, int tries, int window,
                          double keep_m, Rng& rng) {
  int taken = 0;
  if (path.size() < 3) return 0;
  const int dofs = static_cast<int>(path.front().size());
  std::vector<double> old_least;
  std::vector<Eigen::VectorXd> trial;
  PointClearances clearances(certifier, path.size(), keep_m);
  std::vector<std::vector<double>> trial_bounds;
  // The position of each link in the certifier's query, and per joint those of the links it moves.
  std::vector<int> slot_of(certifier.world().figure().links().size(), -1);
  for (size_t l = 0; l < certifier.query().environment_links().size(); ++l)
    slot_of[certifier.query().environment_links()[l]] = static_cast<int>(l);
  std::vector<std::vector<int>> moved_slots(dofs);
  // Per joint, the certifier's links it moves and the pairs it moves relative to each other (built when first
  // drawn). A trial changes only joint d, so a pair whose relative pose d does not change (d above their
  // common ancestor: the base joints, for every pair) moves along the trial's segments exactly as along the
  // path's, which are certified.
  std::vector<std::unique_ptr<CollisionQuery>> moved_by(dofs);
  auto moved_query = [&](int d) -> const CollisionQuery& {
    if (!moved_by[d]) {
      const LinkMargins by_d = certifier.bound().moved_by({d});
      std::vector<int> links;
      std::vector<std::pair<int, int>> pairs;
      for (int l : certifier.query().environment_links())
        if (by_d.any_m[l] > 0) links.push_back(l);
      for (const auto& [a, b] : certifier.query().self_pairs())
        if (by_d.pair_m(a, b) > 0) pairs.emplace_back(a, b);
      moved_by[d] = std::make_unique<CollisionQuery>(certifier.world().make_query(std::move(links), std::move(pairs)));
      for (int l : moved_by[d]->environment_links()) moved_slots[d].push_back(slot_of[l]);
    }
    return *moved_by[d];
  };
  for (int t = 0; t < tries; ++t) {
    const int n = static_cast<int>(path.size());
    int i = static_cast<int>(rng.uniform() * n), j = static_cast<int>(rng.uniform() * n);
    if (i > j) std::swap(i, j);
    j = std::min(j, i + window);
    const int d = static_cast<int>(rng.uniform() * dofs);
    if (j - i < 2) continue;
    // Arc length along the path between i and j, for the joint's new schedule.
    std::vector<double> s(j - i + 1, 0.0);
    for (int k = i + 1; k <= j; ++k) s[k - i] = s[k - i - 1] + (path[k] - path[k - 1]).norm();
    if (!(s.back() > 0)) continue;
    double old_length = 0, new_length = 0, moved = 0;
    trial.assign(path.begin() + i, path.begin() + j + 1);
    for (int k = i + 1; k < j; ++k) {
      const double v = path[i][d] + s[k - i] / s.back() * (path[j][d] - path[i][d]);
      moved = std::max(moved, std::abs(v - path[k][d]));
      trial[k - i][d] = v;
    }
    if (moved < 1e-9) continue;  // the joint already moves linearly there
    for (int k = 1; k < static_cast<int>(trial.size()); ++k) {
      old_length += (path[i + k] - path[i + k - 1]).norm();
      new_length += (trial[k] - trial[k - 1]).norm();
    }
    if (new_length >= old_length - 1e-9) continue;
    // Both must hold; the clearance at the trial's points is the cheaper to refute, so it goes first.
    const CollisionQuery& changed = moved_query(d);
    if (keep_m > 0) {  // no link comes closer than keep_m where it was not already
      // Only the links d moves: the others are where they were at the same points, whose bounds the old least
      // includes.
      clearances.least(path, i + 1, j, old_least);
      trial_bounds.clear();
      if (!keeps_clearance(clearances, trial, 1, j - i, changed, moved_slots[d], old_least, &trial_bounds)) continue;
    }
    bool free = true;
    for (int k = 1; k < static_cast<int>(trial.size()) && free; ++k)
      free = certifier.segment_free(trial[k - 1], trial[k], &changed);
    if (!free) continue;
    std::copy(trial.begin(), trial.end(), path.begin() + i);
    if (keep_m > 0)
      for (int k = 1; k < j - i; ++k) {
        std::vector<double>& b = clearances[i + k];
        for (size_t l = 0; l < moved_slots[d].size(); ++l) b[moved_slots[d][l]] = trial_bounds[k - 1][l];
      }
    ++taken;
  }
  return taken;
}

void drop_collinear_points(std::vector<Eigen::VectorXd>& path, double tolerance) {
  if (path.size() < 3) return;
  std::vector<Eigen::VectorXd> out{path.front()};
  for (size_t k = 1; k + 1 < path.size(); ++k) {
    const Eigen::VectorXd& a = out.back();
    const Eigen::VectorXd& c = path[k + 1];
    const Eigen::VectorXd ac = c - a;
    const double len2 = ac.squaredNorm();
    const double u = len2 > 0 ? std::clamp((path[k] - a).dot(ac) / len2, 0.0, 1.0) : 0.0;
    if ((a + u * ac - path[k]).norm() > tolerance) out.push_back(path[k]);
  }
  out.push_back(path.back());
  path = std::move(out);
}

}  // namespace anthroplan
