// The arm and gripper as the pivot's motions drive them (arm_motions.h, pivot_stages.h), without
// ROS: the executor node implements this port on Baxter's topics (/robot/limb/<side>/joint_command,
// /robot/joint_states, the gripper's command), a gtest on the core SimWorld with a simulated clock.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <string>

#include "baxter_pivoting/execution/session_types.h"

namespace baxter_pivoting {

/// The latest complete joint state of the arm, chain order.
struct JointReading {
  Eigen::VectorXd position, velocity;  ///< rad, rad/s
  double stamp = 0.0;                  ///< s on ArmPort::clock() when it was measured
};

struct ArmPort {
  virtual ~ArmPort() = default;
  /// s on the arm's clock: the clock of the joint states' stamps and of the tool-angle samples.
  virtual double clock() = 0;
  /// Returns at `time` on clock() (at once when it has passed): the arm holds the last command meanwhile.
  virtual void sleepUntil(double time) = 0;
  /// Throws SessionCancelled on a cancel, SessionAborted on a fault (disabled robot, stale joint states).
  virtual void check() = 0;
  /// The latest joint state (throws SessionAborted when none is fresh).
  virtual JointReading joints() = 0;
  virtual void commandVelocities(const Eigen::VectorXd& qdot) = 0;
  virtual void commandPositions(const Eigen::VectorXd& q) = 0;
  /// Position-mode speed ratio (0..1) of the moves that follow.
  virtual void setPositionSpeedRatio(double ratio) = 0;
  /// The gripper's `go` to `percent` (0 closed .. 100 open).
  virtual void gripperGo(double percent) = 0;
  /// m between the fingers now, from the gripper's reported position.
  virtual double fingerDistance() = 0;
  /// The tool's angle in stage 1's cruise (cruiseAngle over the detected angles, times on clock()); NaN: none.
  virtual double cruiseAngle(double from, double fingers_from, double stop_at) = 0;
  /// Stages 1-3 entered (the action's feedback and the stage log).
  virtual void enterStage(PivotStage stage) = 0;
  virtual void note(LogLevel level, const std::string& line) = 0;
};

/// Command cycles at a fixed period on an ArmPort's clock, kept as ros::Rate keeps them: each sleep
/// ends a period after the last one ended, and after an overrun of more than a period (a stalled
/// loop) the cycles start again from now instead of firing the missed ones in a burst.
class CommandCycle {
 public:
  CommandCycle(ArmPort& port, double period) : port_(port), period_(period), next_(port.clock()) {}
  /// Sleeps until the next cycle, at most `until` on the port's clock.
  void sleep(double until = std::numeric_limits<double>::infinity()) {
    next_ += period_;
    const double now = port_.clock();
    if (now > next_ + period_) next_ = now;
    port_.sleepUntil(std::min(next_, until));
  }

 private:
  ArmPort& port_;
  double period_, next_;
};

}  // namespace baxter_pivoting
