// Serial-chain kinematics from a URDF (see arm_kinematics.h).
#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/util/format.h"

#include <urdf_parser/urdf_parser.h>

#include "urdf_chain.h"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace baxter_pivoting {
namespace {

std::string invalid(const std::string& what) { return "ArmKinematics: " + what; }

/// `link` and everything below it, rigid at zero joint positions, in the frame where `link` sits at
/// `frame_T_link`; links in `skip` (the chain) and their subtrees are left out.
void addSubtree(const urdf::Link& link, const Eigen::Isometry3d& frame_T_link, const std::vector<std::string>& skip,
                RigidBodyInertia* body) {
  *body = body->combined(linkInertia(link).transformed(frame_T_link));
  for (const auto& joint : link.child_joints) {
    if (std::find(skip.begin(), skip.end(), joint->child_link_name) != skip.end()) continue;
    for (const auto& child : link.child_links)
      if (child->name == joint->child_link_name)
        addSubtree(*child, frame_T_link * poseToEigen(joint->parent_to_joint_origin_transform), skip, body);
  }
}

}  // namespace

RigidBodyInertia RigidBodyInertia::transformed(const Eigen::Isometry3d& parent_T_frame) const {
  RigidBodyInertia out;
  out.mass = mass;
  out.com = parent_T_frame * com;
  out.inertia = parent_T_frame.linear() * inertia * parent_T_frame.linear().transpose();
  return out;
}

RigidBodyInertia RigidBodyInertia::combined(const RigidBodyInertia& other) const {
  const double m = mass + other.mass;
  if (!(m > 0.0)) return RigidBodyInertia{};
  RigidBodyInertia out;
  out.mass = m;
  out.com = (mass * com + other.mass * other.com) / m;
  // Each inertia moved from its own com to the common one: I + m (|d|^2 E - d d^T).
  auto shifted = [&out](const RigidBodyInertia& b) {
    const Eigen::Vector3d d = b.com - out.com;
    return Eigen::Matrix3d(b.inertia + b.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose()));
  };
  out.inertia = shifted(*this) + shifted(other);
  return out;
}

double RigidBodyInertia::inertiaAbout(const Eigen::Vector3d& point, const Eigen::Vector3d& axis) const {
  const Eigen::Vector3d d = com - point;
  const Eigen::Vector3d perpendicular = d - d.dot(axis) * axis;
  return axis.dot(inertia * axis) + mass * perpendicular.squaredNorm();
}

ArmKinematics ArmKinematics::fromUrdf(const std::string& urdf_xml, const std::string& base_link,
                                      const std::string& tip_link) {
  // The joints from the base down to the tip.
  const UrdfChain parsed = parseUrdfChain(urdf_xml, base_link, tip_link, "ArmKinematics");
  const urdf::ModelInterfaceSharedPtr& model = parsed.model;
  const std::vector<urdf::JointConstSharedPtr>& joints = parsed.joints;
  std::vector<std::string> chain_links{base_link};
  for (const auto& joint : joints) chain_links.push_back(joint->child_link_name);

  ArmKinematics chain;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed transforms not yet attached
  for (const auto& joint : joints) {
    pending = pending * poseToEigen(joint->parent_to_joint_origin_transform);
    if (joint->type == urdf::Joint::FIXED) continue;
    if (joint->type != urdf::Joint::REVOLUTE && joint->type != urdf::Joint::CONTINUOUS &&
        joint->type != urdf::Joint::PRISMATIC)
      throw std::invalid_argument(invalid("joint '" + joint->name + "' has an unsupported type"));
    Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    if (!(axis.norm() > 0.0)) throw std::invalid_argument(invalid("joint '" + joint->name + "' has a zero axis"));
    chain.segments_.push_back({pending, axis.normalized(), joint->type == urdf::Joint::PRISMATIC});
    pending = Eigen::Isometry3d::Identity();

    JointLimits lim{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    if (joint->limits) {
      if (joint->type != urdf::Joint::CONTINUOUS) {
        lim.lower = joint->limits->lower;
        lim.upper = joint->limits->upper;
        if (!(lim.lower <= lim.upper))
          throw std::invalid_argument(invalid("joint '" + joint->name + "' has lower limit > upper limit"));
      }
      if (joint->limits->velocity > 0.0) lim.velocity = joint->limits->velocity;
    }
    chain.joint_names_.push_back(joint->name);
    chain.limits_.push_back(lim);
    chain.efforts_.push_back(joint->limits && joint->limits->effort > 0.0 ? joint->limits->effort
                                                                          : std::numeric_limits<double>::infinity());
    chain.segment_inertias_.emplace_back();
  }
  chain.tip_offset_ = pending;

  // Second pass for the inertials: every chain link (and what hangs off it outside the chain)
  // belongs to the last movable joint above it, at the fixed transforms folded in since then.
  int segment = -1;
  Eigen::Isometry3d segment_T_link = Eigen::Isometry3d::Identity();
  for (const auto& joint : joints) {
    if (joint->type == urdf::Joint::FIXED) {
      segment_T_link = segment_T_link * poseToEigen(joint->parent_to_joint_origin_transform);
    } else {
      ++segment;
      segment_T_link = Eigen::Isometry3d::Identity();
    }
    if (segment < 0) continue;  // fixed links before the first joint do not move
    const urdf::LinkConstSharedPtr child = model->getLink(joint->child_link_name);
    addSubtree(*child, segment_T_link, chain_links, &chain.segment_inertias_[static_cast<std::size_t>(segment)]);
  }
  return chain;
}

void ArmKinematics::checkJointVector(const Eigen::VectorXd& q, const char* what) const {
  requireJointVector(q, dof(), "ArmKinematics", what);
}

void ArmKinematics::jointFrames(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>* frames,
                                Eigen::Isometry3d* tip) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (frames) frames->resize(segments_.size());
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const Segment& s = segments_[i];
    t = t * s.origin;
    if (frames) (*frames)[i] = t;
    if (s.prismatic) {
      t.translate(s.axis * q[i]);
    } else {
      t.rotate(Eigen::AngleAxisd(q[i], s.axis));
    }
  }
  *tip = t * tip_offset_;
}

std::vector<Eigen::Isometry3d> ArmKinematics::movingFrames(const Eigen::VectorXd& q) const {
  checkJointVector(q, "q");
  std::vector<Eigen::Isometry3d> frames;
  Eigen::Isometry3d tip;
  jointFrames(q, &frames, &tip);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (segments_[i].prismatic) {
      frames[i].translate(segments_[i].axis * q[static_cast<Eigen::Index>(i)]);
    } else {
      frames[i].rotate(Eigen::AngleAxisd(q[static_cast<Eigen::Index>(i)], segments_[i].axis));
    }
  }
  return frames;
}

Eigen::Isometry3d ArmKinematics::forward(const Eigen::VectorXd& q) const {
  checkJointVector(q, "q");
  Eigen::Isometry3d tip;
  jointFrames(q, nullptr, &tip);
  return tip;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> ArmKinematics::jacobianAt(const Eigen::VectorXd& q,
                                                                   const Eigen::Isometry3d& tip_T_point) const {
  checkJointVector(q, "q");
  std::vector<Eigen::Isometry3d> frames;
  Eigen::Isometry3d tip;
  jointFrames(q, &frames, &tip);
  const Eigen::Vector3d p = (tip * tip_T_point).translation();
  Eigen::Matrix<double, 6, Eigen::Dynamic> jac(6, dof());
  for (int i = 0; i < dof(); ++i) {
    const Eigen::Vector3d z = frames[i].linear() * segments_[i].axis;
    if (segments_[i].prismatic) {
      jac.col(i) << z, Eigen::Vector3d::Zero();
    } else {
      jac.col(i) << z.cross(p - frames[i].translation()), z;
    }
  }
  return jac;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> ArmKinematics::jacobian(const Eigen::VectorXd& q) const {
  return jacobianAt(q, Eigen::Isometry3d::Identity());
}

Eigen::VectorXd ArmKinematics::twistToJointVelocities(const Eigen::VectorXd& q, const Eigen::Matrix<double, 6, 1>& twist,
                                                      double damping, double horizon, double* scale) const {
  checkJointVector(q, "q");
  if (!twist.allFinite()) throw std::invalid_argument("ArmKinematics: twist is not finite");
  if (!std::isfinite(damping) || damping < 0.0)
    throw std::invalid_argument("ArmKinematics: damping must be finite and >= 0 (got " + formatNumber(damping) + ")");
  if (!std::isfinite(horizon) || horizon < 0.0)
    throw std::invalid_argument("ArmKinematics: horizon must be finite and >= 0 (got " + formatNumber(horizon) + ")");
  const Eigen::Matrix<double, 6, Eigen::Dynamic> jac = jacobian(q);
  // qd = J^T (J J^T + lambda^2 I)^-1 twist: exact for a feasible twist away from singularities
  // (lambda small), bounded near them.
  Eigen::Matrix<double, 6, 6> jjt = jac * jac.transpose();
  jjt.diagonal().array() += damping * damping;
  Eigen::VectorXd qd = jac.transpose() * jjt.ldlt().solve(twist);

  // One uniform factor keeps the direction of the twist: the tool's motion must not bend.
  double s = 1.0;
  for (int i = 0; i < dof(); ++i) {
    const double v = std::abs(qd[i]);
    if (v > limits_[i].velocity) s = std::min(s, limits_[i].velocity / v);
    if (horizon > 0.0 && qd[i] != 0.0) {
      const double room = qd[i] > 0.0 ? limits_[i].upper - q[i] : q[i] - limits_[i].lower;
      if (v * horizon > room) s = std::min(s, std::max(0.0, room) / (v * horizon));
    }
  }
  if (scale) *scale = s;
  return qd * s;
}

Eigen::VectorXd ArmKinematics::velocityLimitWeights() const {
  Eigen::VectorXd w(dof());
  for (int i = 0; i < dof(); ++i) w[i] = std::isfinite(limits_[i].velocity) ? limits_[i].velocity : 1.0;
  return w;
}

Eigen::VectorXd ArmKinematics::clampToLimits(const Eigen::VectorXd& q) const {
  checkJointVector(q, "q");
  Eigen::VectorXd out = q;
  for (int i = 0; i < dof(); ++i) out[i] = std::min(std::max(out[i], limits_[i].lower), limits_[i].upper);
  return out;
}

}  // namespace baxter_pivoting
