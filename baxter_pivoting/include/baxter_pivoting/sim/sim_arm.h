// One simulated Baxter limb's joint controller: position and velocity modes addressed by joint
// name, Baxter's command timeout (a stale velocity command stops the arm and the limb falls back to
// holding position), URDF position and velocity limits, and finite joint accelerations, so that
// the arm stops the way a real one does rather than instantly. ROS-free; the node feeds it
// JointCommand fields and steps it at the physics rate.
#pragma once

#include <Eigen/Core>

#include <random>
#include <string>
#include <vector>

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

  /// Advances by dt at time `now`. Disabled: nothing moves, and the limb holds where it is.
  void step(double dt, double now, bool enabled);

  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qd() const { return qd_; }
  const Eigen::VectorXd& qdd() const { return qdd_; }
  int mode() const { return mode_; }
  bool velocityCommandStale(double now) const { return mode_ == kVelocityMode && now - last_command_ > config_.command_timeout; }
  double commandTimeout() const { return config_.command_timeout; }
  double velocityScale() const { return velocity_scale_; }
  const SimArmConfig& config() const { return config_; }

 private:
  void holdHere();

  SimArmConfig config_;
  std::mt19937 rng_;
  Eigen::VectorXd q_, qd_, qdd_;
  Eigen::VectorXd target_;       ///< position mode: joint targets; velocity mode: joint velocities
  int mode_ = kPositionMode;      ///< kPositionMode also for raw position mode (see raw_)
  bool raw_ = false;             ///< position targets from RAW_POSITION_MODE: no smoothing
  bool stopping_ = false;        ///< timed out: decelerating to rest before holding position
  double last_command_ = 0.0;
  double velocity_scale_ = 1.0;  ///< actuation error of the current velocity session
};

}  // namespace baxter_pivoting
