// Joint-space inertia, gravity torques and acceleration budgets of a chain (see joint_acceleration_limits.h).
#include "baxter_pivoting/kinematics/joint_acceleration_limits.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace baxter_pivoting {
namespace {

/// Every body of the chain in the base frame, with the index of the joint that moves it last.
struct PlacedBody {
  RigidBodyInertia body;  ///< in the base frame
  int segment;
};

std::vector<PlacedBody> placedBodies(const ArmKinematics& arm, const std::vector<Eigen::Isometry3d>& frames,
                                     const RigidBodyInertia& tip_payload) {
  std::vector<PlacedBody> bodies;
  for (int i = 0; i < arm.dof(); ++i) {
    const RigidBodyInertia& b = arm.segmentInertias()[static_cast<std::size_t>(i)];
    if (b.mass > 0.0) bodies.push_back({b.transformed(frames[static_cast<std::size_t>(i)]), i});
  }
  if (tip_payload.mass > 0.0 && arm.dof() > 0)
    bodies.push_back({tip_payload.transformed(frames.back() * arm.tipOffset()), arm.dof() - 1});
  return bodies;
}

/// Columns 0..segment of the linear and angular Jacobians of a point moving with `segment`.
void bodyJacobian(const ArmKinematics& arm, const std::vector<Eigen::Isometry3d>& frames, const Eigen::Vector3d& point,
                  int segment, Eigen::Matrix<double, 3, Eigen::Dynamic>* jv, Eigen::Matrix<double, 3, Eigen::Dynamic>* jw) {
  jv->setZero(3, arm.dof());
  jw->setZero(3, arm.dof());
  for (int j = 0; j <= segment; ++j) {
    const Eigen::Isometry3d& f = frames[static_cast<std::size_t>(j)];
    const Eigen::Vector3d z = f.linear() * arm.jointAxis(j);
    if (arm.isPrismatic(j)) {
      jv->col(j) = z;
    } else {
      jv->col(j) = z.cross(point - f.translation());
      jw->col(j) = z;
    }
  }
}

}  // namespace

Eigen::MatrixXd jointSpaceInertia(const ArmKinematics& arm, const Eigen::VectorXd& q,
                                  const RigidBodyInertia& tip_payload) {
  const std::vector<Eigen::Isometry3d> frames = arm.movingFrames(q);
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(arm.dof(), arm.dof());
  Eigen::Matrix<double, 3, Eigen::Dynamic> jv, jw;
  for (const PlacedBody& p : placedBodies(arm, frames, tip_payload)) {
    bodyJacobian(arm, frames, p.body.com, p.segment, &jv, &jw);
    m += p.body.mass * jv.transpose() * jv + jw.transpose() * p.body.inertia * jw;
  }
  return m;
}

Eigen::VectorXd gravityTorques(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::Vector3d& gravity,
                               const RigidBodyInertia& tip_payload) {
  if (!gravity.allFinite()) throw std::invalid_argument("gravityTorques: gravity is not finite");
  const std::vector<Eigen::Isometry3d> frames = arm.movingFrames(q);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(arm.dof());
  Eigen::Matrix<double, 3, Eigen::Dynamic> jv, jw;
  // Virtual work: the joints hold -sum J_v^T m g.
  for (const PlacedBody& p : placedBodies(arm, frames, tip_payload)) {
    bodyJacobian(arm, frames, p.body.com, p.segment, &jv, &jw);
    tau -= jv.transpose() * (p.body.mass * gravity);
  }
  return tau;
}

std::vector<JointAccelerationBudget> jointAccelerationLimits(const ArmKinematics& arm, const Eigen::VectorXd& q,
                                                             const Eigen::Vector3d& gravity,
                                                             const RigidBodyInertia& tip_payload) {
  const Eigen::MatrixXd m = jointSpaceInertia(arm, q, tip_payload);
  const Eigen::VectorXd tau = gravityTorques(arm, q, gravity, tip_payload);
  std::vector<JointAccelerationBudget> out;
  for (int i = 0; i < arm.dof(); ++i) {
    JointAccelerationBudget b;
    b.joint = arm.jointNames()[static_cast<std::size_t>(i)];
    b.effort = arm.efforts()[static_cast<std::size_t>(i)];
    b.inertia = m(i, i);
    b.gravity_torque = tau[i];
    if (!std::isfinite(b.effort))
      throw std::invalid_argument("jointAccelerationLimits: joint '" + b.joint + "' has no effort limit in the URDF");
    if (!(b.inertia > 0.0))
      throw std::invalid_argument("jointAccelerationLimits: nothing with an <inertial> moves with joint '" + b.joint + "'");
    b.acceleration = std::max(0.0, b.effort - std::abs(b.gravity_torque)) / b.inertia;
    out.push_back(b);
  }
  return out;
}

RigidBodyInertia toolPayload(const Eigen::Isometry3d& tip_T_pivot, double theta, double mass, double radius,
                             double inertia) {
  if (!std::isfinite(theta) || !std::isfinite(mass) || !std::isfinite(radius) || !std::isfinite(inertia) || mass < 0.0 ||
      radius < 0.0 || inertia < 0.0)
    throw std::invalid_argument("toolPayload: theta, mass, radius and inertia must be finite, the last three >= 0");
  RigidBodyInertia tool;  // in the pivot frame: a slender body along (cos theta, sin theta, 0)
  tool.mass = mass;
  tool.com = Eigen::Vector3d(radius * std::cos(theta), radius * std::sin(theta), 0.0);
  const Eigen::Vector3d along(std::cos(theta), std::sin(theta), 0.0);
  // `inertia` about every axis across the tool, none about its length.
  tool.inertia = inertia * (Eigen::Matrix3d::Identity() - along * along.transpose());
  return tool.transformed(tip_T_pivot);
}

}  // namespace baxter_pivoting
