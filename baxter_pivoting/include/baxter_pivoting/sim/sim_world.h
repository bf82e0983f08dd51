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
#include "baxter_pivoting/sim/physics_world.h"
#include "baxter_pivoting/sim/sim_arm.h"
#include "baxter_pivoting/sim/sim_gripper.h"
#include "baxter_pivoting/sim/sim_tool.h"

namespace baxter_pivoting {

/// The analytic world (world/physics: analytic).
class SimWorld : public PhysicsWorld {
 public:
  /// Throws std::invalid_argument on no limbs, a limb without kinematics/arm/gripper, a joint count
  /// that differs between the arm and its kinematics, tool_limb out of range or no tool. Hands each
  /// arm its limb's dynamics (SimArm::attachDynamics, gravity (0, 0, -9.81) in base) for torque
  /// mode; do not replace a limb's dynamics afterwards.
  SimWorld(std::vector<SimLimb> limbs, std::size_t tool_limb, std::unique_ptr<SimTool> tool,
           const Eigen::Isometry3d& gripper_T_pivot, bool start_enabled);

  /// One physics step of length dt ending at `now` (s, monotonic): arms, grippers, then the tool.
  std::string physicsName() const override { return "analytic"; }
  void step(double dt, double now) override;

  // ---- parts ----
  std::size_t limbCount() const override { return limbs_.size(); }
  SimLimb& limb(std::size_t k) override { return limbs_.at(k); }
  const SimLimb& limb(std::size_t k) const override { return limbs_.at(k); }
  std::size_t toolLimb() const override { return tool_limb_; }
  SimTool& tool() { return *tool_; }
  const SimTool& tool() const { return *tool_; }
  ToolSnapshot snapshotTool() const override {
    return {tool_->theta(), tool_->omega(), tool_->model().tool.radius};
  }
  void setToolAngle(double theta) override { tool_->setAngle(theta); }
  RegraspResult regrasp(double shift) override;
  const Eigen::Isometry3d& gripperTPivot() const override { return gripper_T_pivot_; }

  /// Whether limb k's gripper holds something: only the tool's gripper has an object between its fingers.
  bool gripping(std::size_t k) const override { return k == tool_limb_ && limbs_.at(k).gripper->gripping(); }
  /// base -> pivot frame of the tool's gripper now.
  Eigen::Isometry3d basePivot() const override;
  double fingerDistance() const override { return limbs_[tool_limb_].gripper->fingerDistance(); }
  /// The tool's gripper: its compliant pads' force (SimGripper::padForce); the other holds nothing.
  double padForce(std::size_t k) const override {
    return k == tool_limb_ ? limbs_.at(k).gripper->padForce() : 0.0;
  }
  Eigen::VectorXd jointPositions(std::size_t k) const override { return limbs_.at(k).arm->q(); }
  Eigen::VectorXd jointVelocities(std::size_t k) const override { return limbs_.at(k).arm->qd(); }

  /// Joint torques of limb k now (N m, chain order): gravity, the motion's inertial terms at the
  /// arm's current qd and qdd, and the held tool's weight (ArmDynamics); zeros without a dynamics model.
  Eigen::VectorXd jointEfforts(std::size_t k) const override;
  /// The wrench [force; torque] that the held tool's weight applies at limb k's tip (base frame,
  /// torque about the tip origin); zeros for a limb that holds nothing or has no dynamics model.
  Eigen::Matrix<double, 6, 1> endpointWrench(std::size_t k) const override;

 private:
  std::vector<SimLimb> limbs_;
  std::size_t tool_limb_;
  std::unique_ptr<SimTool> tool_;
  Eigen::Isometry3d gripper_T_pivot_;
  PivotMotionTracker tracker_;
};

}  // namespace baxter_pivoting
