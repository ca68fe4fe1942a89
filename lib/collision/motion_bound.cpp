#include "collision/motion_bound.h"

#include <algorithm>
#include <cmath>

namespace anthroplan {

MotionBound::MotionBound(const CollisionWorld& world) {
  const Figure& figure = world.figure();
  const auto& joints = figure.joints();
  const auto& bodies = figure.bodies();
  c_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(figure.links().size()), figure.dof_count());
  cz_ = c_;
  // Base joints (at the root; their parents rotate only with base joints after them) that move points
  // horizontally only: translations with a horizontal world axis, rotations about a vertical one.
  FigureState neutral;
  forward_kinematics(figure, figure.neutral_configuration(), neutral);
  std::vector<char> horizontal(joints.size(), 0);
  for (size_t j = 0; j < joints.size(); ++j) {
    const Joint& J = joints[j];
    if (!J.is_base || J.type == JointType::fixed) continue;
    Eigen::Matrix3d R_WP = Eigen::Matrix3d::Identity();
    if (J.parent_body >= 0) R_WP = neutral.X_WB[J.parent_body].linear();
    const Vec3 a_W = R_WP * J.X_PJ.linear() * J.axis;
    horizontal[j] = J.type == JointType::prismatic ? std::abs(a_W.z()) < 1e-12 : a_W.head<2>().norm() < 1e-12;
  }
  // A prismatic joint's largest |value|: its limits, or for a mimic joint the range its leader's limits give it
  // (multiplier * leader + offset, whatever the follower's own limits say; kinematics does not clamp it).
  auto travel = [&](const Joint& J) {
    if (J.type != JointType::prismatic) return 0.0;
    double lo = J.lower, hi = J.upper;
    std::vector<const Joint*> mimics;  // J and the mimic joints it follows, J first
    for (const Joint* m = &J; m->mimic_leader >= 0; m = &joints[m->mimic_leader]) mimics.push_back(m);
    if (!mimics.empty()) {
      const Joint& leader = joints[mimics.back()->mimic_leader];
      lo = leader.lower;
      hi = leader.upper;
      for (auto m = mimics.rbegin(); m != mimics.rend(); ++m) {
        const double a = (*m)->mimic_multiplier * lo + (*m)->mimic_offset;
        const double b = (*m)->mimic_multiplier * hi + (*m)->mimic_offset;
        lo = std::min(a, b);
        hi = std::max(a, b);
      }
    }
    return std::max(std::abs(lo), std::abs(hi));
  };
  const size_t links = figure.links().size();
  chain_offset_.assign(1, 0);
  for (size_t l = 0; l < links; ++l) {
    if (!world.has_geometry(static_cast<int>(l))) {
      chain_offset_.push_back(chain_.size());
      continue;
    }
    const size_t first = chain_.size();
    const Sphere& bound_B = world.link_bound(static_cast<int>(l));
    // Body frames are joint frames after their joint's motion: a revolute joint's origin is its child
    // body's origin; a prismatic joint's origin is up to its travel away from it.
    const double link_reach = bound_B.center.norm() + bound_B.radius;
    double reach = link_reach;
    for (int body = figure.links()[l].body; body >= 0;) {
      const int j = bodies[body].parent_joint;
      if (j < 0) break;
      const Joint& J = joints[j];
      reach += travel(J);
      int leader = j;
      double scale = 1.0;
      while (joints[leader].mimic_leader >= 0) {
        scale *= std::abs(joints[leader].mimic_multiplier);
        leader = joints[leader].mimic_leader;
      }
      const int dof = joints[leader].dof;
      if (dof >= 0 && J.type != JointType::fixed) {
        const bool prismatic = J.type == JointType::prismatic;
        const double c = scale * (prismatic ? 1.0 : reach);
        c_(static_cast<Eigen::Index>(l), dof) += c;
        if (!horizontal[j]) cz_(static_cast<Eigen::Index>(l), dof) += c;
        chain_.push_back({j, dof, c, prismatic ? 0.0 : scale, prismatic ? scale : scale * (reach - link_reach)});
      }
      // Up to the parent body's origin (the parent's joint origin, within that joint's travel).
      reach += J.X_PJ.translation().norm();
      body = J.parent_body;
    }
    std::reverse(chain_.begin() + static_cast<std::ptrdiff_t>(first), chain_.end());  // root first
    chain_offset_.push_back(chain_.size());
  }
  // A link's suffix sums take one more entry than its terms (the last is 0).
  below_offset_.resize(links);
  for (size_t l = 0; l < links; ++l) below_offset_[l] = chain_offset_[l] + l;
  // The joints above both links of a pair are the leading terms their chains share (a tree: the chain from
  // the root to their common ancestor).
  chain_shared_.assign(links * links, 0);
  for (size_t a = 0; a < links; ++a)
    for (size_t b = 0; b < links; ++b) {
      size_t k = 0;
      while (chain_offset_[a] + k < chain_offset_[a + 1] && chain_offset_[b] + k < chain_offset_[b + 1] &&
             chain_[chain_offset_[a] + k].joint == chain_[chain_offset_[b] + k].joint)
        ++k;
      chain_shared_[a * links + b] = static_cast<uint8_t>(std::min<size_t>(k, 255));
    }
}

void MotionBound::link_margins(const Eigen::VectorXd& abs_dq, LinkMargins& margins) const {
  margins.any_m.resize(static_cast<size_t>(c_.rows()));
  margins.vertical_m.resize(static_cast<size_t>(c_.rows()));
  Eigen::Map<Eigen::VectorXd>(margins.any_m.data(), c_.rows()).noalias() = c_ * abs_dq;
  Eigen::Map<Eigen::VectorXd>(margins.vertical_m.data(), c_.rows()).noalias() = cz_ * abs_dq;
  // Suffix sums of each chain's terms, deepest joint first (sums of non-negative terms: no cancellation).
  const size_t links = below_offset_.size();
  margins.below_m.resize(chain_.size() + links);
  margins.below_turn.resize(chain_.size() + links);
  margins.below_shift_m.resize(chain_.size() + links);
  for (size_t l = 0; l < links; ++l) {
    double below = 0.0, turn = 0.0, shift = 0.0;
    const size_t n = chain_offset_[l + 1] - chain_offset_[l];
    const size_t at = below_offset_[l];
    margins.below_m[at + n] = margins.below_turn[at + n] = margins.below_shift_m[at + n] = 0.0;
    for (size_t k = n; k-- > 0;) {
      const ChainTerm& t = chain_[chain_offset_[l] + k];
      const double dq = abs_dq[t.dof];
      below += t.c * dq;
      turn += t.turn * dq;
      shift += t.shift * dq;
      margins.below_m[at + k] = below;
      margins.below_turn[at + k] = turn;
      margins.below_shift_m[at + k] = shift;
    }
  }
  margins.chain_offset = &below_offset_;
  margins.chain_shared = &chain_shared_;
}

LinkMargins MotionBound::moved_by(const std::vector<int>& dofs) const {
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(c_.cols());
  for (int d : dofs) unit[d] = 1.0;
  LinkMargins margins;
  link_margins(unit, margins);
  return margins;
}

}  // namespace anthroplan
