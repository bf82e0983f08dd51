// Stage 1's law without ROS: how the executor turns theta_dot_0 into joint velocities in every
// control cycle (Stage1Law: the fixed pivot-frame twist, or kEq7, which prescribes only Eq. 7 and the
// pivot plane), within the joints' limits, and the ramp time its limits give. The envelope
// (envelope_computation.h) runs the same law on the model (stage1_check.h), so that what the
// executor commands is what the table promised.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <limits>
#include <vector>

#include "baxter_pivoting/dynamics/release_model.h"
#include "baxter_pivoting/execution/stage1_profile.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"

namespace baxter_pivoting {

/// How stage 1 turns theta_dot_0 into joint velocities.
enum class Stage1Law {
  /// The executor's law today: the pivot point moves along r_perp and the gripper turns about the
  /// pivot axis by `rotation_fraction` of theta_dot_0 (a fixed six-dimensional twist).
  kFixedTwist,
  /// Only what Eq. 7 and the plane need: v . r_perp / r + omega_z = theta_dot_0, no velocity along
  /// the pivot axis, no tilt of the pivot plane (four equations). The pivot point's motion along
  /// the tool and the split between translation and rotation are left to the joints, shared by
  /// their velocity limits (weighted least norm; a joint that could not stop from its limit within
  /// max_stop_time is weighted by the speed it can stop from): a wrist flick uses w1 at any tool
  /// angle, the slow shoulder and elbow only as much as they must.
  kEq7,
};

/// The executor's stage-1 law and the limits it must respect (config/executor.yaml stage1/*,
/// kinematics/*; config/robot.yaml joint_acceleration_limits).
struct Stage1Settings {
  Stage1Law law = Stage1Law::kFixedTwist;
  double rotation_fraction = 0.15;  ///< kFixedTwist: of theta_dot_0 from turning the gripper about the pivot axis
  double damping = 0.005;           ///< damped least squares lambda
  double horizon = 0.1;             ///< s: a joint must not reach a position limit within it
  double cruise_time = 0.05;        ///< s at full speed before the stop
  double max_linear_acceleration = std::numeric_limits<double>::infinity();   ///< m/s^2, pivot point
  double max_angular_acceleration = std::numeric_limits<double>::infinity();  ///< rad/s^2, gripper
  std::vector<double> joint_accelerations;  ///< rad/s^2 per joint (empty: unlimited)
  double max_distance = std::numeric_limits<double>::infinity();  ///< m of pivot-point travel
  /// N m the grip may transmit to the tool during the ramp (J alpha + m r a . r_perp about the
  /// pivot); infinity: unlimited. Sets a ramp time like the two accelerations above, for any law.
  double max_grip_torque = std::numeric_limits<double>::infinity();
  double min_twist_scale = 1.0;     ///< fraction of the twist the joints must deliver at every instant
  double max_tracking_error = 0.02; ///< relative theta_dot_0 error at the stop (damping near singularities)
  /// s the stage-2 stop may take at the joint accelerations: Eq. 7 assumes an instantaneous stop,
  /// and while the arm decelerates friction already slows the released tool (by up to c / J ~ 95
  /// rad/s^2 at the firmest grip, so about 95 * t_stop / 2 rad/s are lost). Infinity: unlimited.
  double max_stop_time = std::numeric_limits<double>::infinity();
  double time_step = 0.002;         ///< s, integration of the simulated motion
  /// Throws std::invalid_argument naming the bad setting (dof: the chain's joint count).
  void validate(int dof) const;
};

/// Where stage 1 starts and what it moves.
struct Stage1Setup {
  Eigen::VectorXd start_pose;                                       ///< rad, chain order
  Eigen::Isometry3d tip_T_pivot = Eigen::Isometry3d::Identity();    ///< the pivot frame in the tip frame
  double tool_radius = 0.084;                                       ///< m, pivot to centre of mass
  double tool_mass = 0.024;                                         ///< kg (the grip torque)
  double tool_inertia = 0.000057248;                                ///< kg m^2 about the com
  /// How an instantaneous stop hands the pivot's velocity to the tool (dynamics/release_model.h):
  /// Eq. 7's v . r_perp / L + omega_g with L = couplingLength().
  InertialCoupling coupling = InertialCoupling::kEq7;
  Stage1Settings stage1;

  /// The lever L of `coupling` for this tool.
  double couplingLength() const;
};

/// The joint velocities stage 1 commands at q for `theta_dot0` (rad/s, sign = direction) with the
/// tool at `theta`, at `ramp_scale` in [0, 1] of the full speed (the ramp): the executor's call in
/// every control cycle. Scaled down uniformly (as ArmKinematics::twistToJointVelocities does) when
/// a joint's velocity or position limit would be passed; the fraction left in *scale.
Eigen::VectorXd stage1JointVelocities(const ArmKinematics& arm, const Eigen::VectorXd& q, const Stage1Setup& setup,
                                      double theta, double theta_dot0, double ramp_scale, double* scale);

/// The stage-1 ramp time (s) for `theta_dot0` from the joint velocities it needs at the start pose
/// and the settings' joint, pivot-point and grip limits (a cosine ramp peaks at pi/2 its mean).
double stage1RampTime(const ArmKinematics& arm, const Stage1Setup& setup, double theta, double theta_dot0);

/// The twist of the tip link's origin (what the arm's kinematics takes) that moves the pivot point
/// at `scale` times `velocity`. The velocity is the pivot point's in the pivot frame *as it turns
/// with the gripper*: Eq. 7 takes v . r_perp at the stop, and r_perp turns with the gripper's
/// rotation (omega_z), so a velocity fixed in the base frame would have lost cos(omega_z t) of it
/// by then (~3 % at 15 rad/s).
Eigen::Matrix<double, 6, 1> tipTwistForPivotVelocity(const Eigen::Isometry3d& base_T_tip, const Eigen::Isometry3d& tip_T_pivot,
                                                     const PivotPointVelocity& velocity, double scale);

/// The pivot frame's z axis in the base frame at q (for keeping the pivot plane horizontal).
Eigen::Vector3d pivotAxis(const ArmKinematics& arm, const Eigen::VectorXd& q, const Eigen::Isometry3d& tip_T_pivot);

}  // namespace baxter_pivoting
