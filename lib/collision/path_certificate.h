#pragma once
/// Certificates for straight joint-space motions: a segment is collision-free when, at the midpoint of each
/// piece of it, every link keeps more clearance than the piece lets it move (motion_bound.h); pieces that
/// cannot be proven so are halved (those no longer than `discrete_step`, rad or m for base translations on
/// every DOF, with the clearance refined). A piece no longer than discrete_step * kDiscreteFloor that still
/// cannot be proven is checked at its ends and midpoint instead (a discrete check at that step). Answers
/// agree with the exact backend: a collision reported is an exact one.
///
/// The floor lies far below the step a replay checks at: with the discrete check at discrete_step itself,
/// two of the 2,116 solved records of the paper profile (a PRM path smoothed, a PathSimplifier path) held a
/// configuration between the certificate's checks, 4.8 and 3 mrad apart, that `anthroplan verify` found in
/// collision at a step of 0.01 (a gripper against the torso, a hand against a box).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "collision/collision_world.h"
#include "collision/motion_bound.h"
#include "core/rng.h"

namespace anthroplan {

/// The shortest piece halved further where the motion bound cannot prove it, as a fraction of discrete_step.
constexpr double kDiscreteFloor = 1.0 / 64;

struct SegmentCertificate {
  bool free = true;
  /// Every piece was proven by the motion bound (no discrete fallback).
  bool continuous = true;
  /// Largest joint step (max over DOFs) between configurations checked discretely; 0 when continuous.
  double max_discrete_step = 0.0;
  /// When not free: where along the segment (in [0, 1]) the colliding configuration lies.
  double collision_at = -1.0;
};

class PathCertifier {
 public:
  /// @pre `world` and `query` outlive the certifier.
  PathCertifier(const CollisionWorld& world, const CollisionQuery& query, double discrete_step);

  /// Certifies the straight segment from a to b (ends included).
  SegmentCertificate segment(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;

  /// segment(a, b).free, found faster where only the verdict is wanted (shortcuts, the local repair's tree
  /// edges): the grid of the ends and midpoints of pieces no longer than discrete_step, checked. A collision
  /// there is one that segment() finds (a piece it proves holds none; one it cannot prove it halves down to
  /// that grid and beyond); a collision thinner than the grid, which segment() may find between its points,
  /// it may not (callers that report a certificate certify with segment(): certify_trajectory). Long pieces
  /// are first offered to the motion bound's cheaper tiers.
  /// A long segment is checked on two threads where there are two cores (the verdict is the same).
  /// With `only`, the segment is checked for that query's links and pairs instead of the certifier's.
  bool segment_free(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const CollisionQuery* only = nullptr) const;

  const CollisionWorld& world() const { return world_; }
  const CollisionQuery& query() const { return query_; }
  double discrete_step() const { return discrete_step_; }
  const MotionBound& bound() const { return bound_; }

 private:
  const CollisionWorld& world_;
  const CollisionQuery& query_;
  MotionBound bound_;
  double discrete_step_;
  int threads_;  // for segment_free
};

struct TrajectoryCertificate {
  bool certified = false;
  bool continuous = false;        ///< every segment proven by the motion bound
  double max_discrete_step = 0.0; ///< over the segments; 0 when continuous
  int failed_segment = -1;        ///< first segment found in collision
  double collision_at = -1.0;     ///< where along it, in [0, 1]
  std::string contact;            ///< the colliding pair there, as CollisionWorld::describe says
  /// Each segment's certificate, in order, up to the first failing one (excluded): all when certified.
  std::vector<SegmentCertificate> segments;
};

/// Certifies consecutive points of a trajectory joined by straight joint-space segments, stopping at the
/// first collision. `proven` holds the certificates of its first segments, taken as they are (a segment's
/// certificate depends on its two ends alone: the caller passes those of an earlier certificate of the same
/// segments, e.g. before a repair that left them); the result is the one a check of every segment gives.
TrajectoryCertificate certify_trajectory(const PathCertifier& certifier, const std::vector<Eigen::VectorXd>& points,
                                         const std::vector<SegmentCertificate>& proven = {});

/// The joint-space length of a path of straight segments: the sum of the Euclidean norms of its steps (rad,
/// translations in m).
double path_length(const std::vector<Eigen::VectorXd>& path);

/// The fewest equal pieces, at least one, that cut the straight segment a -> b into pieces no longer than
/// `step`: in every joint (max norm), or with `euclidean`, in the joint-space norm.
size_t segment_pieces(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double step, bool euclidean = false);

/// The same straight segments split into equal pieces no longer than `step`: in every joint (max norm), or
/// with `euclidean`, in the joint-space norm. The motion is unchanged, so a certified path stays certified.
std::vector<Eigen::VectorXd> resample_path(const std::vector<Eigen::VectorXd>& path, double step, bool euclidean = false);

/// Random shortcuts (pairs of points drawn from `rng`, `tries` times) replacing the points between them by a
/// straight segment wherever the certifier proves it free and, with keep_m > 0, no link's clearance lower
/// bound at points of the new segment (every kShortcutClearanceStep rad) falls below the lesser of keep_m
/// and its least over the points replaced. Returns the number taken. Ends are kept.
constexpr double kShortcutClearanceStep = 0.05;
int shortcut_path(const PathCertifier& certifier, std::vector<Eigen::VectorXd>& path, int tries, Rng& rng,
                  double keep_m = 0.0);

/// Partial shortcuts (as OMPL's PathSimplifier::partialShortcutPath does, per joint): draws points i < j (at
/// most `window` apart) and one joint that moves between them, and moves that joint alone linearly, by arc
/// length, from its value at i to its value at j over the points between, the other joints unchanged. Kept
/// when every changed segment passes the certifier, the path gets shorter, and no link's clearance over the
/// changed points falls below the lesser of `keep_m` and what it was there (the links' clearance lower
/// bounds, CollisionWorld::link_clearance_lower_bounds; keep_m 0: not checked). A changed segment is checked
/// for the links that joint moves (and the pairs with one of them) only: the others make the motion of the
/// path's own segment there, which @pre the certifier passed (a path of certified segments, or of pieces of
/// them). Returns the number kept.
int partial_shortcut_path(const PathCertifier& certifier, std::vector<Eigen::VectorXd>& path, int tries, int window,
                          double keep_m, Rng& rng);

/// Drops interior points that lie on the straight segment of their neighbours (within `tolerance` in the
/// joint-space norm): the same motion with fewer corners.
void drop_collinear_points(std::vector<Eigen::VectorXd>& path, double tolerance = 1e-9);

}  // namespace anthroplan
