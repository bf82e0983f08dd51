// One simulated Baxter limb's joint controller: position, velocity and torque modes addressed by
// joint name, Baxter's command timeout (a stale velocity or torque command stops the arm and the limb
// falls back to holding position), URDF position and velocity limits, and finite joint
// accelerations, so that the arm stops the way a real one does rather than instantly. Torque mode
// drives the joints through the arm's rigid-body dynamics (ArmDynamics, handed over by SimWorld)
// with the robot's gravity compensation, which suppressGravityCompensation() switches off for a
// while. ROS-free; the node feeds it JointCommand fields and steps it at the physics rate.
#pragma once

#include <Eigen/Core>

#include <limits>
#include <random>
#include <string>
#include <vector>

#include "baxter_pivoting/kinematics/arm_dynamics.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"

namespace baxter_pivoting {

struct SimArmConfig {
  std::vector<std::string> names;         ///< the limb's joints (ArmKinematics::jointNames())
  std::vector<JointLimits> limits;        ///< (ArmKinematics::limits())
  std::vector<double> max_acceleration;   ///< rad/s^2 per joint, > 0
  double command_timeout = 0.2;           ///< s, Baxter's default
  double speed_ratio = 0.3;               ///< position-mode speed, fraction of the velocity limit
  /// rad/s^2, the acceleration of position mode's own smoothed motion (Baxter's position mode
  /// interpolates to its targets; raw position mode and stops use the joints' max_acceleration).
  double position_acceleration = 4.0;
  double velocity_error_sigma = 0.0;      ///< std of the velocity scale error, drawn per velocity session
  /// N m s/rad, every joint's viscous damping in torque mode: the <dynamics damping="0.7"> of every
  /// arm joint in Baxter's URDF (urdf/baxter_arms.urdf, Rethink's baxter.urdf). A parameter because
  /// ArmKinematics does not parse <dynamics>.
  double joint_damping = 0.7;
  /// s, how long one suppress_gravity_compensation message switches the compensation off. Rethink
  /// asks for the messages at more than 5 Hz (wiki Gravity_Compensation), so one lasts 1/5 Hz: a
  /// stream at 5 Hz or faster keeps it off, and it is back within 0.2 s of the stream's end.
  double gravity_suppress_window = 0.2;
  unsigned seed = 1;

  void validate() const;  ///< throws std::invalid_argument naming the first bad value
};

/// JointCommand's mode constants (baxter_core_msgs).
enum JointCommandMode { kPositionMode = 1, kVelocityMode = 2, kTorqueMode = 3, kRawPositionMode = 4 };

class SimArm {
 public:
  SimArm(const SimArmConfig& config, const Eigen::VectorXd& q0);

  /// A JointCommand received at `now` (s, monotonic). Returns an empty string when accepted, else
  /// why it was dropped (nothing changes then).
  std::string command(int mode, const std::vector<std::string>& names, const std::vector<double>& values, double now);
  /// Baxter's joint_command_timeout; returns false (nothing changes) unless finite and > 0.
  bool setCommandTimeout(double seconds);
  /// set_speed_ratio, 0..1; returns false (nothing changes) when outside.
  bool setSpeedRatio(double ratio);
  /// The arm's rigid-body model for torque mode (not owned; it must outlive this arm) and gravity
  /// (m/s^2, base frame). Throws std::invalid_argument when its joints are not this arm's. Without
  /// one, TORQUE_MODE commands are refused.
  void attachDynamics(const ArmDynamics* dynamics, const Eigen::Vector3d& gravity);
  bool hasDynamics() const { return dynamics_ != nullptr; }
  /// A suppress_gravity_compensation message at `now`: no compensation until
  /// now + gravity_suppress_window (torque mode then sags under gravity).
  void suppressGravityCompensation(double now);
  bool gravityCompensated(double now) const { return now - last_suppress_ > config_.gravity_suppress_window; }

  /// Advances by dt at time `now`. Disabled: nothing moves, and the limb holds where it is.
  void step(double dt, double now, bool enabled);

  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qd() const { return qd_; }
  const Eigen::VectorXd& qdd() const { return qdd_; }
  int mode() const { return mode_; }
  bool velocityCommandStale(double now) const { return mode_ == kVelocityMode && now - last_command_ > config_.command_timeout; }
  bool torqueCommandStale(double now) const {
    return mode_ == kTorqueMode && now - last_command_ > config_.command_timeout;
  }
  /// Torque mode: the commanded joint torques (N m, clamped to the effort limits; 0 for joints not named).
  const Eigen::VectorXd& commandedTorques() const { return tau_; }
  double commandTimeout() const { return config_.command_timeout; }
  double velocityScale() const { return velocity_scale_; }
  const SimArmConfig& config() const { return config_; }

 private:
  /// The limb's index of each named joint; an empty string, or why the command is dropped.
  std::string jointIndices(const std::vector<std::string>& names, const std::vector<double>& values,
                           std::vector<int>* index) const;
  void takeTorques(const std::vector<int>& index, const std::vector<double>& values);
  void takeVelocities(const std::vector<int>& index, const std::vector<double>& values);
  void takePositions(const std::vector<int>& index, const std::vector<double>& values);
  /// rad/s^2 joint i may use this step, and the velocity it heads for (position, velocity, stop).
  double accelerationLimit(int i) const;
  double desiredVelocity(int i, double a_max, double dt) const;
  void holdHere();
  /// One torque-mode step: M(q) qdd = tau + tau_gc - C(q, qd) qd - g(q) - b qd, damping implicit.
  void stepTorque(double dt, double now);

  SimArmConfig config_;
  std::mt19937 rng_;
  Eigen::VectorXd q_, qd_, qdd_;
  Eigen::VectorXd target_;       ///< position mode: joint targets; velocity mode: joint velocities
  int mode_ = kPositionMode;      ///< kPositionMode also for raw position mode (see raw_)
  Eigen::VectorXd tau_;          ///< torque mode: commanded joint torques
  const ArmDynamics* dynamics_ = nullptr;
  Eigen::Vector3d gravity_ = Eigen::Vector3d::Zero();
  std::vector<double> efforts_;  ///< N m per joint (ArmKinematics::efforts()), from the dynamics
  double last_suppress_ = -std::numeric_limits<double>::infinity();
  bool raw_ = false;             ///< position targets from RAW_POSITION_MODE: no smoothing
  bool stopping_ = false;        ///< timed out (velocity or torque): decelerating to rest before holding position
  double last_command_ = 0.0;
  double velocity_scale_ = 1.0;  ///< actuation error of the current velocity session
};

}  // namespace baxter_pivoting
