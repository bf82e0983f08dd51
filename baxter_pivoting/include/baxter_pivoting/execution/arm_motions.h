// The arm's moves between pivots, without ROS, on an ArmPort: a smooth joint move followed to its
// end (the return to the start pose, a move onto a target pose, a reach's approach), a hold and the grip. Every wait is a loop of command cycles that
// calls ArmPort::check(), so a cancel or a fault ends it within a cycle.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "baxter_pivoting/execution/arm_port.h"
#include "baxter_pivoting/execution/gripper_mapping.h"
#include "baxter_pivoting/execution/gripper_timing.h"
#include "baxter_pivoting/execution/joint_move.h"

namespace baxter_pivoting {

/// The tracking law of a move followed in velocity mode: the trajectory's velocity `v_ref` plus a
/// pull of kTrackingGain towards its position `q_ref`, at most kMaxTrackingPull per joint (the tool
/// is held by friction only: the arm must never lunge at a distant target).
Eigen::VectorXd trackingVelocity(const Eigen::VectorXd& q_ref, const Eigen::VectorXd& v_ref, const Eigen::VectorXd& q);
constexpr double kTrackingGain = 10.0;     ///< 1/s; a 10 ms old joint state leaves the loop well damped
constexpr double kMaxTrackingPull = 0.2;   ///< rad/s per joint
constexpr double kSettledSpeed = 0.05;     ///< rad/s per joint: a move's end counts as settled below it

struct ArmMotionSettings {
  double command_rate = 800.0;      ///< Hz of velocity commands (executor command_rate)
  double position_rate = 100.0;     ///< Hz of streamed position targets, as baxter_interface streams them
  double arrived_tolerance = 0.01;  ///< rad per joint: a settled move has arrived (start_pose_tolerance)
  double max_duration = 15.0;       ///< s a move may take (timeouts/reset)
  double position_speed_ratio = 0.6;
  bool velocity_mode = false;       ///< moves_in_velocity_mode
  double grip_percent = 0.0;        ///< gripper/grip_percent
  GripperMapping gripper;
  GripperTiming gripper_timing;
};

class ArmMotions {
 public:
  /// Called every cycle of a followed move with the joint state and the s since the move started.
  using OnCycle = std::function<void(const JointReading& joints, double t)>;

  ArmMotions(ArmPort& port, ArmMotionSettings settings);

  /// `move` followed: in velocity mode (`velocity`: trackingVelocity at the command rate) or in
  /// position mode (one waypoint per position_rate cycle), until `hand_over` s, or, when that is its
  /// duration or later, until the arm has settled at `to`. `what` names the move in aborts (past
  /// max_duration: SessionAborted with the largest joint error).
  void follow(const JointMove& move, double hand_over, const Eigen::VectorXd& to, bool velocity,
              const std::string& what, const OnCycle& on_cycle = {});
  /// A smooth joint move to `to` from where the arm is (per-joint `max_velocities`, rad/s), followed
  /// (in velocity mode with velocity_mode) until it settles there, then held in position mode.
  void moveTo(const Eigen::VectorXd& to, const std::vector<double>& max_velocities, double max_acceleration,
              const std::string& what, const OnCycle& on_cycle = {});
  /// Waits `seconds` holding the arm at `hold` in position mode (resent at 20 Hz).
  void holdFor(const Eigen::VectorXd& hold, double seconds);
  /// The fingers closed on the tool (grip_percent), and the wait for their travel from where they are.
  void grip();

  const ArmMotionSettings& settings() const { return settings_; }
  ArmPort& port() { return port_; }

 private:
  ArmPort& port_;
  ArmMotionSettings settings_;
};

}  // namespace baxter_pivoting
