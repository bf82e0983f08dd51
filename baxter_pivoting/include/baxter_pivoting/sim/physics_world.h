// What the simulated Baxter node (sim_baxter) needs of the world behind it, whichever physics runs
// it (config/sim.yaml world/physics): today's analytic world (SimWorld, sim_world.h: the tool's
// Eq. 4 friction as an input) or MuJoCo's (MujocoWorld, mujoco_world.h: friction from the contact
// between the finger pads and a free tool). Both take Baxter's commands through the limbs' SimArm
// (joint controller modes, command timeout, limits) and SimGripper (EndEffectorCommand protocol,
// latency, speed, calibration, finger error); what the robot's state reads -- joints, efforts, the
// true finger separation, the tool -- comes from the world. ROS-free; no other node knows which
// world runs.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <memory>
#include <string>

#include "baxter_pivoting/kinematics/arm_dynamics.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"
#include "baxter_pivoting/sim/sim_arm.h"
#include "baxter_pivoting/sim/sim_gripper.h"

namespace baxter_pivoting {

/// One arm of the simulated robot with its gripper: the kinematics of /robot_description and
/// Baxter's controllers. In the analytic world the arm and the gripper are also the physics; in
/// MuJoCo's they give the references its servos track.
struct SimLimb {
  std::string side;                         ///< left | right
  std::unique_ptr<ArmKinematics> kinematics;
  std::unique_ptr<ArmDynamics> dynamics;    ///< optional: without it, efforts read 0 and TORQUE_MODE is refused
  std::unique_ptr<SimArm> arm;
  std::unique_ptr<SimGripper> gripper;
};

/// The tool's true state relative to the pivot frame, for the camera and the truth topic.
struct ToolSnapshot {
  double theta = 0.0, omega = 0.0;
  double radius = 0.0;  ///< m, r now: the pivot point to the centre of mass along the tool's x
};

/// The outcome of PhysicsWorld::regrasp (the answer of /pivot/sim/regrasp).
struct RegraspResult {
  bool success = false;
  std::string message;  ///< why it was refused, or what changed
  double radius = 0.0;  ///< m, r after the call (unchanged when refused)
};

/// The physics names config/sim.yaml's world/physics accepts.
enum class WorldPhysics { kAnalytic, kMujoco };
/// "analytic" | "mujoco"; throws std::invalid_argument naming `what` otherwise.
WorldPhysics parseWorldPhysics(const std::string& text, const std::string& what);

class PhysicsWorld {
 public:
  explicit PhysicsWorld(bool start_enabled) : enabled_(start_enabled) {}
  virtual ~PhysicsWorld() = default;
  // Movable (SimWorld is, as before); never copied. MujocoWorld, which owns MuJoCo's model and
  // data, declares its destructor and so is neither.
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;
  PhysicsWorld(PhysicsWorld&&) = default;
  PhysicsWorld& operator=(PhysicsWorld&&) = default;

  /// "analytic" | "mujoco".
  virtual std::string physicsName() const = 0;
  /// One step of length dt ending at `now` (s, monotonic): controllers, then the physics.
  virtual void step(double dt, double now) = 0;

  // ---- the robot's state (/robot/state, set_super_enable/reset/stop), the same in every world ----
  /// Returns false (nothing changes) when asked to enable while stopped: reset first, as on the robot.
  bool setEnabled(bool on) {
    if (on && stopped_) return false;
    enabled_ = on;
    return true;
  }
  /// Clears a stop; leaves the robot disabled, as Baxter's reset does.
  void reset() {
    stopped_ = false;
    enabled_ = false;
  }
  /// The e-stop: disabled and stopped until reset.
  void stop() {
    stopped_ = true;
    enabled_ = false;
  }
  bool enabled() const { return enabled_ && !stopped_; }
  bool stopped() const { return stopped_; }

  // ---- parts: Baxter's controllers (commands go to limb(k).arm and limb(k).gripper) ----
  virtual std::size_t limbCount() const = 0;
  virtual SimLimb& limb(std::size_t k) = 0;
  virtual const SimLimb& limb(std::size_t k) const = 0;
  virtual std::size_t toolLimb() const = 0;
  virtual const Eigen::Isometry3d& gripperTPivot() const = 0;

  // ---- what the robot's state and the truth topics read ----
  /// Joint angles and velocities of limb k now (chain order, ArmKinematics::jointNames()).
  virtual Eigen::VectorXd jointPositions(std::size_t k) const = 0;
  virtual Eigen::VectorXd jointVelocities(std::size_t k) const = 0;
  /// Joint torques of limb k now (N m, chain order).
  virtual Eigen::VectorXd jointEfforts(std::size_t k) const = 0;
  /// The wrench [force; torque] the held tool applies at limb k's tip (base frame, torque about the tip).
  virtual Eigen::Matrix<double, 6, 1> endpointWrench(std::size_t k) const = 0;
  /// Whether limb k's gripper squeezes something (only the tool's gripper can).
  virtual bool gripping(std::size_t k) const = 0;
  /// m, the true separation of the tool gripper's fingers where they touch the tool.
  virtual double fingerDistance() const = 0;
  /// N, the force limb k's pads press on what they hold (0 for a gripper that holds nothing).
  virtual double padForce(std::size_t k) const = 0;
  /// base -> pivot frame of the tool's gripper now.
  virtual Eigen::Isometry3d basePivot() const = 0;
  virtual ToolSnapshot snapshotTool() const = 0;
  /// Test hook: the tool at `theta` about the pivot axis, at rest in the fingers. Throws
  /// std::invalid_argument when not finite.
  virtual void setToolAngle(double theta) = 0;
  /// Test hook: re-grips the tool `shift` m further from its centre of mass (r becomes r + shift),
  /// as a person re-gripping it between goals would: the tool keeps its angle, stays in the grip and
  /// keeps its tag where it is on it; everything that depends on r follows. Refused (nothing
  /// changes) for a non-finite shift, an r the tool does not allow, or a tool turning in the grip.
  virtual RegraspResult regrasp(double shift) = 0;

 private:
  bool enabled_, stopped_ = false;
};

}  // namespace baxter_pivoting
