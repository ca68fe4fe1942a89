#include "model/kinematics.h"

#include <cmath>

#include "core/trig.h"

namespace anthroplan {

namespace {

/// R * Rot(axis, v) for a unit axis, given s = sin v and c = cos v; coordinate axes (the common case) mix two
/// columns only.
inline Eigen::Matrix3d rotate_about(const Eigen::Matrix3d& R, const Vec3& axis, double v, double s, double c) {
  Eigen::Matrix3d out;
  if (axis.x() == 0 && axis.y() == 0) {  // +-z
    const double sz = axis.z() > 0 ? s : -s;
    out.col(0) = c * R.col(0) + sz * R.col(1);
    out.col(1) = c * R.col(1) - sz * R.col(0);
    out.col(2) = R.col(2);
  } else if (axis.y() == 0 && axis.z() == 0) {  // +-x
    const double sx = axis.x() > 0 ? s : -s;
    out.col(0) = R.col(0);
    out.col(1) = c * R.col(1) + sx * R.col(2);
    out.col(2) = c * R.col(2) - sx * R.col(1);
  } else if (axis.x() == 0 && axis.z() == 0) {  // +-y
    const double sy = axis.y() > 0 ? s : -s;
    out.col(0) = c * R.col(0) - sy * R.col(2);
    out.col(1) = R.col(1);
    out.col(2) = c * R.col(2) + sy * R.col(0);
  } else {
    out = R * Eigen::AngleAxisd(v, axis).toRotationMatrix();  // (its own sin and cos)
  }
  return out;
}

}  // namespace

void forward_kinematics(const Figure& figure, const Eigen::VectorXd& q, FigureState& state) {
  const auto& joints = figure.joints();
  const size_t bodies = figure.bodies().size();
  const bool reuse = state.figure_id == figure.id() && state.X_WB.size() == bodies && state.joint_value.size() == joints.size();
  if (!reuse) {
    state.X_WB.assign(bodies, Pose::Identity());  // bodies without a moving joint stay at identity
    state.figure_id = 0;  // until posed whole
  }
  thread_local std::vector<double> value;
  thread_local std::vector<char> moved;  // per body: posed anew by this call
  value.assign(joints.size(), 0.0);
  moved.assign(bodies, reuse ? 0 : 1);
  for (size_t j = 0; j < joints.size(); ++j)
    if (joints[j].dof >= 0) value[j] = q[joints[j].dof];
  for (size_t j = 0; j < joints.size(); ++j) {
    if (joints[j].mimic_leader < 0) continue;
    // q_j = m * q_leader + offset, through a chain of mimics (acyclic: checked when loading).
    double m = 1.0, offset = 0.0;
    int k = static_cast<int>(j);
    while (joints[k].mimic_leader >= 0) {
      offset += m * joints[k].mimic_offset;
      m *= joints[k].mimic_multiplier;
      k = joints[k].mimic_leader;
    }
    value[j] = m * value[k] + offset;
  }
  // The sines and cosines the loop below needs, in a loop of their own: they do not depend on each other, so
  // the processor overlaps them (in the loop below each joint waits for its parent's pose).
  thread_local std::vector<double> sin_v, cos_v;
  sin_v.resize(joints.size());
  cos_v.resize(joints.size());
  for (size_t j = 0; j < joints.size(); ++j) {
    const double v = value[j];
    if (joints[j].type != JointType::prismatic && v != 0.0 && !(reuse && v == state.joint_value[j]))
      sin_cos(v, sin_v[j], cos_v[j]);
  }
  for (size_t j = 0; j < joints.size(); ++j) {
    const Joint& J = joints[j];
    const double v = value[j];
    // Unchanged: the same value below an unmoved parent gives the pose it has (NaN always recomputes).
    if (reuse && v == state.joint_value[j] && (J.parent_body < 0 || !moved[J.parent_body])) continue;
    moved[J.child_body] = 1;
    Pose& X_WC = state.X_WB[J.child_body];
    Eigen::Matrix3d R_WJ;
    Vec3 p_WJ;
    if (J.parent_body >= 0) {
      const Pose& X_WP = state.X_WB[J.parent_body];
      if (J.turns_frame) R_WJ.noalias() = X_WP.linear() * J.X_PJ.linear();
      else R_WJ = X_WP.linear();  // most URDF joints: no multiplication
      p_WJ.noalias() = X_WP.linear() * J.X_PJ.translation();
      p_WJ += X_WP.translation();
    } else {
      R_WJ = J.X_PJ.linear();
      p_WJ = J.X_PJ.translation();
    }
    if (J.type == JointType::prismatic) {
      X_WC.linear() = R_WJ;
      X_WC.translation() = p_WJ + R_WJ * (J.axis * v);
    } else {
      // At 0 the rotation is the identity (most of a figure's joints in most of a group's cells: no sin/cos).
      if (v == 0.0) {
        X_WC.linear() = R_WJ;
      } else {
        if (reuse && v == state.joint_value[j]) sin_cos(v, sin_v[j], cos_v[j]);  // only its parent moved
        X_WC.linear() = rotate_about(R_WJ, J.axis, v, sin_v[j], cos_v[j]);
      }
      X_WC.translation() = p_WJ;
    }
  }
  state.joint_value.assign(value.begin(), value.end());
  state.figure_id = figure.id();
}

Eigen::MatrixXd point_jacobian(const Figure& figure, const FigureState& state, int link, const Vec3& p_LQ) {
  const Vec3 p_WQ = link_pose(figure, state, link) * p_LQ;
  Eigen::MatrixXd Jac = Eigen::MatrixXd::Zero(3, figure.dof_count());
  const auto& joints = figure.joints();
  // Walk from the link's body to the world; a mimic joint adds to its leader's column.
  for (int body = figure.links()[link].body; body >= 0;) {
    const int j = figure.bodies()[body].parent_joint;
    if (j < 0) break;
    const Joint& J = joints[j];
    if (J.type != JointType::fixed) {
      int leader = j;
      double scale = 1.0;
      while (joints[leader].mimic_leader >= 0) {
        scale *= joints[leader].mimic_multiplier;
        leader = joints[leader].mimic_leader;
      }
      const int dof = joints[leader].dof;
      if (dof >= 0) {
        // The joint frame after its motion has the same axis direction and origin as before it.
        const Pose X_WP = J.parent_body >= 0 ? state.X_WB[J.parent_body] : Pose::Identity();
        const Pose X_WJ = X_WP * J.X_PJ;
        const Vec3 a_W = X_WJ.linear() * J.axis;
        if (J.type == JointType::prismatic) Jac.col(dof) += scale * a_W;
        else Jac.col(dof) += scale * a_W.cross(p_WQ - X_WJ.translation());
      }
    }
    body = J.parent_body;
  }
  return Jac;
}

}  // namespace anthroplan
