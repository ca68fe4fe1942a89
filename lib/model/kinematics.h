#pragma once
/// Forward kinematics and Jacobians: free functions of a Figure and a FigureState scratch.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "model/figure.h"

namespace anthroplan {

/// Scratch written by forward_kinematics. Body poses in the world frame W.
struct FigureState {
  std::vector<Pose> X_WB;          ///< per body
  std::vector<double> joint_value; ///< per joint (mimic joints resolved; fixed joints 0)
  uint64_t figure_id = 0;          ///< the figure posed (Figure::id()), 0: none yet
};

/// Poses every body of `figure` at configuration q (size dof_count()). O(number of joints). When `state`
/// holds this figure's poses at another configuration, only the joints whose value changed, and those below
/// them, are recomputed (a grid's neighbouring cells differ in a few joints): the same poses, bit for bit.
/// @pre q.size() == figure.dof_count(). Values outside the limits are used as they are.
void forward_kinematics(const Figure& figure, const Eigen::VectorXd& q, FigureState& state);

/// The world pose of link `link`. @pre forward_kinematics was called on state.
inline Pose link_pose(const Figure& figure, const FigureState& state, int link) {
  const Link& L = figure.links()[link];
  return state.X_WB[L.body] * L.X_BL;
}

/// The 3 x dof_count() Jacobian d p_WQ / dq of a point Q fixed to `link`, given in the link frame as p_LQ.
/// Prismatic base translations contribute in metres per metre. @pre forward_kinematics was called on state.
Eigen::MatrixXd point_jacobian(const Figure& figure, const FigureState& state, int link, const Vec3& p_LQ);

}  // namespace anthroplan
