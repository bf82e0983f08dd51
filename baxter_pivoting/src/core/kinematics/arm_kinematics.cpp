// Serial-chain kinematics from a URDF (see arm_kinematics.h).
#include "baxter_pivoting/kinematics/arm_kinematics.h"

#include <urdf_parser/urdf_parser.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace baxter_pivoting {
namespace {

Eigen::Isometry3d toEigen(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

std::string invalid(const std::string& what) { return "ArmKinematics: " + what; }

}  // namespace

ArmKinematics ArmKinematics::fromUrdf(const std::string& urdf_xml, const std::string& base_link,
                                      const std::string& tip_link) {
  if (urdf_xml.empty()) throw std::invalid_argument(invalid("empty URDF"));
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model) throw std::invalid_argument(invalid("the URDF could not be parsed"));
  if (!model->getLink(base_link)) throw std::invalid_argument(invalid("no link '" + base_link + "' in the URDF"));
  urdf::LinkConstSharedPtr link = model->getLink(tip_link);
  if (!link) throw std::invalid_argument(invalid("no link '" + tip_link + "' in the URDF"));

  // Walk from the tip up to the base, collecting the joints; then build the chain base -> tip.
  std::vector<urdf::JointConstSharedPtr> joints;
  while (link->name != base_link) {
    if (!link->parent_joint || !link->getParent())
      throw std::invalid_argument(invalid("link '" + tip_link + "' is not below '" + base_link + "'"));
    joints.push_back(link->parent_joint);
    link = link->getParent();
  }
  std::reverse(joints.begin(), joints.end());

  ArmKinematics chain;
  Eigen::Isometry3d pending = Eigen::Isometry3d::Identity();  // fixed transforms not yet attached
  for (const auto& joint : joints) {
    pending = pending * toEigen(joint->parent_to_joint_origin_transform);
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
  }
  chain.tip_offset_ = pending;
  return chain;
}

void ArmKinematics::checkJointVector(const Eigen::VectorXd& q, const char* what) const {
  if (q.size() != dof()) {
    std::ostringstream os;
    os << "ArmKinematics: " << what << " has " << q.size() << " entries, the chain has " << dof() << " joints";
    throw std::invalid_argument(os.str());
  }
  if (!q.allFinite()) throw std::invalid_argument(std::string("ArmKinematics: ") + what + " is not finite");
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
    throw std::invalid_argument("ArmKinematics: damping must be finite and >= 0 (got " + std::to_string(damping) + ")");
  if (!std::isfinite(horizon) || horizon < 0.0)
    throw std::invalid_argument("ArmKinematics: horizon must be finite and >= 0 (got " + std::to_string(horizon) + ")");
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

Eigen::VectorXd ArmKinematics::clampToLimits(const Eigen::VectorXd& q) const {
  checkJointVector(q, "q");
  Eigen::VectorXd out = q;
  for (int i = 0; i < dof(); ++i) out[i] = std::min(std::max(out[i], limits_[i].lower), limits_[i].upper);
  return out;
}

}  // namespace baxter_pivoting
