#pragma once
/// How far a link can move when the joints move: for each link L and DOF d a coefficient c[L][d] (metres per
/// radian, or metres per metre for prismatic DOFs) such that along any straight joint-space segment with
/// per-DOF changes |dq_d|, no point of L's collision polyhedra moves more than sum_d c[L][d] |dq_d|.
///
/// For a revolute joint, c is an upper bound of the distance from the joint's origin to any point of the
/// link over all configurations (the link lengths along the chain plus the link's bounding sphere; a
/// prismatic joint in between adds its travel); for a prismatic joint it is 1. A mimic joint adds to its
/// leader's DOF, scaled by |multiplier|. The bound holds for the whole segment, not just its ends: the speed
/// of a point is at most sum_d c[L][d] |dq_d/ds| at every instant of a constant-speed joint motion.
#include <Eigen/Core>
#include <vector>

#include "collision/collision_world.h"

namespace anthroplan {

class MotionBound {
 public:
  explicit MotionBound(const CollisionWorld& world);

  /// Per link, the largest displacement (m) of any point of it for joint changes |dq| (per DOF, absolute
  /// values), in any direction and along the world's vertical (base translations along x and y and the
  /// base yaw move nothing vertically); and per link pair, their largest displacement relative to each other
  /// (LinkMargins::pair_m: the bound above, counting only the joints below their common ancestor, measured
  /// in its frame). Links without geometry get 0. @pre abs_dq.size() == dof_count.
  void link_margins(const Eigen::VectorXd& abs_dq, LinkMargins& margins) const;

  /// link_margins for a change of 1 in each of `dofs` (and none in the others): a link those DOFs move has
  /// any_m > 0, a pair they move relative to each other pair_m > 0.
  LinkMargins moved_by(const std::vector<int>& dofs) const;

  /// The coefficient matrices: rows links, columns DOFs.
  const Eigen::MatrixXd& coefficients() const { return c_; }
  const Eigen::MatrixXd& vertical_coefficients() const { return cz_; }

 private:
  Eigen::MatrixXd c_, cz_;
  /// Per link, its moving joints' terms of c_ (the DOF and the coefficient), root first, concatenated:
  /// link l's from chain_offset_[l] to chain_offset_[l + 1]. chain_shared_[a * links + b]: how many leading
  /// terms links a and b share (the joints above both).
  /// c = turn * reach + shift, reach the link's (its bound's farthest point from the body's origin): a
  /// revolute joint's turn is its scale (1, or a mimic's |multiplier|) and its shift the scale times the chain's
  /// lengths (and prismatic travel) between the body and the joint; a prismatic joint's turn is 0, its shift
  /// its scale.
  struct ChainTerm {
    int joint, dof;
    double c, turn, shift;
  };
  std::vector<ChainTerm> chain_;
  std::vector<size_t> chain_offset_;  ///< links + 1 entries
  std::vector<size_t> below_offset_;  ///< where link l's suffix sums start in LinkMargins::below_m
  std::vector<uint8_t> chain_shared_;
};

}  // namespace anthroplan
