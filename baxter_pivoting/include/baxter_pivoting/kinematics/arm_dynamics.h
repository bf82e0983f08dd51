// Rigid-body inverse dynamics of one serial chain of a URDF (Baxter's arm: base -> <side>_gripper)
// from the links' <inertial> elements, by the recursive Newton-Euler algorithm. ROS-free; parsed
// with urdfdom like arm_kinematics.h, whose interface it leaves alone.
//
// What is modelled: every link rigidly carried by a chain joint (fixed children such as the hand,
// the gripper base, cameras, and off-chain joints such as the fingers taken at their zero position)
// is lumped into that joint's body with its URDF mass, centre of mass and inertia tensor. Torques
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
  /// Chain from base_link to tip_link; throws std::invalid_argument on an unparsable URDF, unknown
  /// links, a tip not below the base, or a joint type other than revolute/continuous/fixed in the chain.
  static ArmDynamics fromUrdf(const std::string& urdf_xml, const std::string& base_link, const std::string& tip_link);

  const std::vector<std::string>& jointNames() const { return joint_names_; }
  int dof() const { return static_cast<int>(joint_names_.size()); }
  /// Sum of the masses carried by the chain's joints, kg.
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
  /// Potential energy -sum m_i gravity . c_i (J); its gradient is gravityTorques (the tests check that).
  double potentialEnergy(const Eigen::VectorXd& q, const Eigen::Vector3d& gravity) const;
  /// base -> tip (the same frame as ArmKinematics::forward).
  Eigen::Isometry3d tipPose(const Eigen::VectorXd& q) const;

 private:
  struct Segment {
    Eigen::Isometry3d origin;  ///< previous joint's moving frame -> this joint's frame
    Eigen::Vector3d axis;      ///< unit, in this joint's frame
    RigidBodyInertia body;     ///< in this joint's moving frame: all it moves up to the next chain joint
  };
  void check(const Eigen::VectorXd& v, const char* what) const;
  /// Moving frames of every joint (after its motion), in base.
  std::vector<Eigen::Isometry3d> frames(const Eigen::VectorXd& q) const;

  std::vector<Segment> segments_;
  Eigen::Isometry3d tip_offset_ = Eigen::Isometry3d::Identity();
  std::vector<std::string> joint_names_;
};

}  // namespace baxter_pivoting
