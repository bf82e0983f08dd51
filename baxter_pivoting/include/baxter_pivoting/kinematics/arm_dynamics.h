// Rigid-body inverse dynamics of one serial chain of a URDF (Baxter's arm: base -> <side>_gripper)
// from the links' <inertial> elements, by the recursive Newton-Euler algorithm. ROS-free; the chain,
// its frames and the body each joint moves are ArmKinematics' (one URDF walk for both), this class
// adds the dynamics. The one rigid-body dynamics of the package: joint_acceleration_limits.h reads
// its inertia matrix and gravity torques from here.
//
// What is modelled: every link rigidly carried by a chain joint (fixed children such as the hand,
// the gripper base, cameras, and off-chain joints such as the fingers taken at their zero position)
// is lumped into that joint's body with its URDF mass, centre of mass and inertia tensor
// (ArmKinematics::segmentInertias), plus an optional payload held at the tip. Joints are revolute,
// continuous or prismatic (tau is then a force along the axis, N). Torques
// are tau = M(q) qdd + C(q, qd) qd + g(q) - J^T w_load, where w_load is a wrench the environment
// (or a held object) applies at the tip. Not modelled: joint friction and damping, the series
// elastic actuators' springs, motor inertia, and the (optional) finger joints' own motion.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "baxter_pivoting/kinematics/arm_kinematics.h"

namespace baxter_pivoting {

class ArmDynamics {
 public:
  /// Chain from base_link to tip_link; throws std::invalid_argument like ArmKinematics::fromUrdf
  /// (unparsable URDF, unknown links, a tip not below the base, an unsupported joint type).
  static ArmDynamics fromUrdf(const std::string& urdf_xml, const std::string& base_link, const std::string& tip_link);
  /// The dynamics of an already parsed chain, its links carrying `tip_payload` too: a body rigidly
  /// held at the tip, expressed in the tip frame (mass 0, the default, for none).
  explicit ArmDynamics(ArmKinematics kinematics, const RigidBodyInertia& tip_payload = RigidBodyInertia{});

  const ArmKinematics& kinematics() const { return kinematics_; }
  const std::vector<std::string>& jointNames() const { return kinematics_.jointNames(); }
  int dof() const { return kinematics_.dof(); }
  /// Sum of the masses carried by the chain's joints (the tip payload included), kg.
  double carriedMass() const;

  /// Joint torques for positions q, velocities qd and accelerations qdd under `gravity` (m/s^2, base
  /// frame, e.g. (0, 0, -9.81)), with `tip_load` = [force; torque] that the environment applies to
  /// the tip, in the base frame, the torque about the tip origin. Throws std::invalid_argument on
  /// wrong sizes or non-finite input.
  Eigen::VectorXd inverseDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                  const Eigen::Vector3d& gravity,
                                  const Eigen::Matrix<double, 6, 1>& tip_load = Eigen::Matrix<double, 6, 1>::Zero()) const;
  /// The torques that hold the arm still: inverseDynamics(q, 0, 0, gravity).
  Eigen::VectorXd gravityTorques(const Eigen::VectorXd& q, const Eigen::Vector3d& gravity) const;
  /// Joint-space inertia matrix M(q) (kg m^2; kg for prismatic rows), column i the inverse dynamics
  /// of a unit acceleration of joint i without gravity or motion. Symmetric, dof x dof.
  Eigen::MatrixXd massMatrix(const Eigen::VectorXd& q) const;
  /// Potential energy -sum m_i gravity . c_i (J); its gradient is gravityTorques (the tests check that).
  double potentialEnergy(const Eigen::VectorXd& q, const Eigen::Vector3d& gravity) const;
  /// base -> tip (the same frame as ArmKinematics::forward).
  Eigen::Isometry3d tipPose(const Eigen::VectorXd& q) const;

 private:
  void check(const Eigen::VectorXd& v, const char* what) const;

  ArmKinematics kinematics_;
  /// Per joint, in its moving frame (ArmKinematics::movingFrames): all it moves up to the next chain
  /// joint, the last one with the tip payload.
  std::vector<RigidBodyInertia> bodies_;
};

}  // namespace baxter_pivoting
