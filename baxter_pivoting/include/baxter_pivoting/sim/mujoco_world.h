// The MuJoCo world behind the simulated Baxter (config/sim.yaml world/physics: mujoco): both arms
// from /robot_description as MuJoCo bodies and hinges, the tool's gripper with two finger pads on
// slides, and the tool a free body squeezed between them. Nothing here decides how the tool turns:
// the pads' Coulomb friction (MuJoCo's elliptic cones, condim 4: sliding and torsional) does.
//  - Arms: Baxter's controllers (SimArm: position, velocity, raw position and torque modes, the
//    command timeout, the URDF's position/velocity limits, finite accelerations) give every joint
//    its reference (q, qd, qdd); a computed-torque servo with gravity compensation (M(q) (qdd_ref +
//    Kp e + Kd e_dot) + bias) tracks it, each torque clamped to the URDF's effort limit.
//  - Gripper: SimGripper's finger separation (latency, speed, calibration, finger offset and error)
//    is the target of each pad's position servo (stiffness k, damping ratio zeta, the finger's own
//    weight compensated), its force clamped to the grip force limit.
//  - Tool: the world's mass, inertia about the pivot axis, centre of mass at radius r and
//    thickness d0; its angle for the camera and the truth topic is its rotation about the pivot
//    axis relative to the pivot frame, from MuJoCo's state.
// Every setting is in MujocoWorldConfig (config/sim.yaml world/mujoco/*, docs/sim_baxter.md says why).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/sim/physics_world.h"

struct mjModel_;
struct mjData_;

namespace baxter_pivoting {

struct MujocoWorldConfig {
  double timestep = 0.0005;        ///< s, MuJoCo's step (the node's physics step is split into equal substeps no longer)
  int noslip_iterations = 3;       ///< NoSlip post-processing sweeps (0: off)
  std::string pad_shape = "sphere";  ///< sphere | box
  double pad_size = 0.004;         ///< m, sphere radius, or the box pad's half-edge in the tool's plane
  double pad_mass = 0.1;           ///< kg, each finger's moving mass on its slide
  double finger_stiffness = 33000.0;   ///< N/m, each finger's position servo
  double finger_damping_ratio = 0.8;   ///< of each finger's servo with its moving mass
  double grip_force_limit = 35.0;  ///< N, each finger servo's force clamp
  double sliding_friction = 1.0;   ///< Coulomb coefficient, pad on tool
  double torsional_friction = 0.0005;  ///< m, torque per normal force about the contact normal
  double contact_timeconst = 0.001;    ///< s, solref of the contact's normal direction (damping ratio 1)
  double friction_timeconst = 0.001;   ///< s, solreffriction of the friction directions (damping ratio 1)
  std::array<double, 3> solimp = {0.95, 0.99, 0.001};  ///< d0, d_width, width (m) of the contacts' impedance
  double armature = 0.1;           ///< kg m^2, every arm joint's reflected rotor inertia
  double arm_bandwidth = 20.0;     ///< Hz, natural frequency of the arm joints' tracking servo (critically damped)
  double tool_length = 0.25;       ///< m, the tool's box along its x (centred on the centre of mass)
  double tool_width = 0.02;        ///< m, the tool's box along its y (its thickness along the pivot axis is d0)

  void validate() const;  ///< throws std::invalid_argument naming the first bad value
};

class MujocoWorld : public PhysicsWorld {
 public:
  /// Builds the model from `urdf` (/robot_description: arms with inertials, limits; collision
  /// geometry is not needed and not used), adds the pads at gripper_T_pivot on the tool limb's
  /// <side>_gripper and the tool at angle theta0, and settles the grip. Each limb's arm and gripper
  /// are the controllers (their joints must be the URDF's). Throws std::invalid_argument on a bad
  /// configuration, a URDF MuJoCo cannot compile, or missing joints/frames.
  MujocoWorld(const MujocoWorldConfig& config, std::vector<SimLimb> limbs, std::size_t tool_limb,
              const std::string& urdf, const std::string& base_frame, const Eigen::Isometry3d& gripper_T_pivot,
              const ToolParameters& tool, double theta0, bool start_enabled);
  ~MujocoWorld() override;
  MujocoWorld(const MujocoWorld&) = delete;  // owns MuJoCo's model and data
  MujocoWorld& operator=(const MujocoWorld&) = delete;

  std::string physicsName() const override { return "mujoco"; }
  void step(double dt, double now) override;

  std::size_t limbCount() const override { return limbs_.size(); }
  SimLimb& limb(std::size_t k) override { return limbs_.at(k); }
  const SimLimb& limb(std::size_t k) const override { return limbs_.at(k); }
  std::size_t toolLimb() const override { return tool_limb_; }
  const Eigen::Isometry3d& gripperTPivot() const override { return gripper_T_pivot_; }

  Eigen::VectorXd jointPositions(std::size_t k) const override;
  Eigen::VectorXd jointVelocities(std::size_t k) const override;
  Eigen::VectorXd jointEfforts(std::size_t k) const override;
  Eigen::Matrix<double, 6, 1> endpointWrench(std::size_t k) const override;
  bool gripping(std::size_t k) const override;
  double fingerDistance() const override;
  /// N, MuJoCo's contact normal force each pad presses on the tool (the mean of the two).
  double padForce(std::size_t k) const override;
  Eigen::Isometry3d basePivot() const override;
  ToolSnapshot snapshotTool() const override;
  void setToolAngle(double theta) override;
  /// Slides the free tool along its own x relative to the pads (the contact point moves along the
  /// tool), with the pads' squeeze and the tool's orientation kept; refused while the tool turns
  /// about the pivot axis or slips at the pads relative to them (faster than kRestRate, kRestSpeed)
  /// or when a pad would leave the tool's box (r + pad size >= world/mujoco/tool/length / 2, the
  /// constructor's check).
  RegraspResult regrasp(double shift) override;
  static constexpr double kRestRate = 0.01;    ///< rad/s about the pivot axis relative to the pads, at rest
  static constexpr double kRestSpeed = 0.001;  ///< m/s, the grip point's slip at rest

  // ---- for tests and the bench ----
  /// Stage 2 without stage 1: the tool given `omega` (rad/s) about the pivot axis relative to the
  /// fingers, where it is now (an instantaneous stop of the pivot, Eq. 7's hand-over).
  void kickTool(double omega);
  /// N, the sum of the pads' normal contact forces on the tool now.
  double gripForce() const;
  /// m, the tool's grip point (its frame origin) from the pivot point, in the pivot frame.
  Eigen::Vector3d toolOffset() const;
  /// s of simulated time so far.
  double simTime() const;
  const MujocoWorldConfig& config() const { return config_; }

 private:
  struct LimbJoints {
    std::vector<int> qpos, dof;   ///< MuJoCo addresses in chain order
    std::vector<double> effort;   ///< N m, the URDF's effort limits
    Eigen::VectorXd q_ref_prev;   ///< the reference at the last step's end (substeps interpolate)
    Eigen::VectorXd tau;          ///< the torques applied in the last substep
  };
  void build(const std::string& urdf, const std::string& base_frame, const ToolParameters& tool);
  void substep(double alpha, double h);
  Eigen::Isometry3d bodyPose(int body) const;  ///< in the base frame
  /// Rotation of the tool about the pivot axis relative to the pivot frame, wrapped to (-pi, pi].
  double wrappedAngle() const;
  /// The pivot frame's z (the finger-closing axis) in the world frame.
  Eigen::Vector3d pivotAxis() const;
  /// m, r now: the centre of mass along the tool's x from the pivot point (creep included).
  double toolRadius() const;
  /// The tool's angular velocity and the velocity of its material point at the pivot point, both
  /// relative to the pivot frame's rigid motion (world frame).
  void relativeToolVelocity(Eigen::Vector3d* omega, Eigen::Vector3d* slip) const;
  /// Gives the tool the pivot frame's rigid motion (at rest relative to the pads).
  void moveToolWithPivot();

  MujocoWorldConfig config_;
  std::vector<SimLimb> limbs_;
  std::size_t tool_limb_;
  Eigen::Isometry3d gripper_T_pivot_;
  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  std::vector<LimbJoints> joints_;
  int base_body_ = -1, pivot_body_ = -1, tool_body_ = -1, tool_qpos_ = -1, tool_dof_ = -1;
  int pad_geom_[2] = {-1, -1}, tool_geom_ = -1;
  int pad_qpos_[2] = {-1, -1}, pad_dof_[2] = {-1, -1};
  double theta_ = 0.0;  ///< unwrapped tool angle
};

}  // namespace baxter_pivoting
