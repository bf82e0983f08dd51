// The simulated Baxter's world, free of ROS: both limbs (joint controller, electric gripper and the
// kinematics of /robot_description), the robot's enable/stop state, and the tool held in one
// gripper, all stepped together at the physics rate. The tool feels the pivot frame's motion and
// the fingers of the moment; the camera renders from snapshotTool(). The node (sim_baxter_ros.cpp)
// only turns messages into calls on this class and its state into messages.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "baxter_pivoting/kinematics/arm_dynamics.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/sim/sim_arm.h"
#include "baxter_pivoting/sim/sim_gripper.h"
#include "baxter_pivoting/sim/sim_tool.h"

namespace baxter_pivoting {

/// One arm of the simulated robot with its gripper.
struct SimLimb {
  std::string side;                         ///< left | right
  std::unique_ptr<ArmKinematics> kinematics;
  std::unique_ptr<ArmDynamics> dynamics;    ///< optional: without it, efforts read 0 and TORQUE_MODE is refused
  std::unique_ptr<SimArm> arm;
  std::unique_ptr<SimGripper> gripper;
};

/// The tool's true state, for the camera and the truth topic.
struct ToolSnapshot {
  double theta = 0.0, omega = 0.0;
};

class SimWorld {
 public:
  /// Throws std::invalid_argument on no limbs, a limb without kinematics/arm/gripper, a joint count
  /// that differs between the arm and its kinematics, tool_limb out of range or no tool. Hands each
  /// arm its limb's dynamics (SimArm::attachDynamics, gravity (0, 0, -9.81) in base) for torque
  /// mode; do not replace a limb's dynamics afterwards.
  SimWorld(std::vector<SimLimb> limbs, std::size_t tool_limb, std::unique_ptr<SimTool> tool,
           const Eigen::Isometry3d& gripper_T_pivot, bool start_enabled);

  /// One physics step of length dt ending at `now` (s, monotonic): arms, grippers, then the tool.
  void step(double dt, double now);

  // ---- the robot's state (/robot/state, set_super_enable/reset/stop) ----
  /// Returns false (nothing changes) when asked to enable while stopped: reset first, as on the robot.
  bool setEnabled(bool on);
  /// Clears a stop; leaves the robot disabled, as Baxter's reset does.
  void reset();
  /// The e-stop: disabled and stopped until reset.
  void stop();
  bool enabled() const { return enabled_ && !stopped_; }
  bool stopped() const { return stopped_; }

  // ---- parts ----
  std::size_t limbCount() const { return limbs_.size(); }
  SimLimb& limb(std::size_t k) { return limbs_.at(k); }
  const SimLimb& limb(std::size_t k) const { return limbs_.at(k); }
  std::size_t toolLimb() const { return tool_limb_; }
  SimTool& tool() { return *tool_; }
  const SimTool& tool() const { return *tool_; }
  ToolSnapshot snapshotTool() const { return {tool_->theta(), tool_->omega()}; }
  const Eigen::Isometry3d& gripperTPivot() const { return gripper_T_pivot_; }

  /// Whether limb k's gripper holds something: only the tool's gripper has an object between its fingers.
  bool gripping(std::size_t k) const { return k == tool_limb_ && limbs_.at(k).gripper->gripping(); }
  /// base -> pivot frame of the tool's gripper now.
  Eigen::Isometry3d basePivot() const;

  /// Joint torques of limb k now (N m, chain order): gravity, the motion's inertial terms at the
  /// arm's current qd and qdd, and the held tool's weight (ArmDynamics); zeros without a dynamics model.
  Eigen::VectorXd jointEfforts(std::size_t k) const;
  /// The wrench [force; torque] that the held tool's weight applies at limb k's tip (base frame,
  /// torque about the tip origin); zeros for a limb that holds nothing or has no dynamics model.
  Eigen::Matrix<double, 6, 1> endpointWrench(std::size_t k) const;

 private:
  std::vector<SimLimb> limbs_;
  std::size_t tool_limb_;
  std::unique_ptr<SimTool> tool_;
  Eigen::Isometry3d gripper_T_pivot_;
  PivotMotionTracker tracker_;
  bool enabled_, stopped_ = false;
};

}  // namespace baxter_pivoting
