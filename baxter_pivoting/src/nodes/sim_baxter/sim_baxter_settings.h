// sim_baxter's private parameters (config/sim.yaml), read once at start-up through a ParamReader
// into the core's configuration types: the node then refuses keys nothing read, and the test
// sim_baxter_node_params.test checks the yaml against this loader. A missing or invalid parameter
// throws ParameterError naming it. `world/` is the simulated truth (tool, friction, coupling,
// gripper and arm errors), read by nothing but this node; the shared /pivot parameters the node
// also reads (side, frames, the gripper's position mapping) are not part of it.
#pragma once

#include <Eigen/Geometry>

#include <map>
#include <string>
#include <vector>

#include "baxter_pivoting/dynamics/pivot_dynamics.h"
#include "baxter_pivoting/sim/mujoco_world.h"
#include "baxter_pivoting/sim/physics_world.h"
#include "baxter_pivoting/sim/sim_arm.h"
#include "baxter_pivoting/sim/sim_gripper.h"
#include "baxter_pivoting/sim/sim_head.h"
#include "baxter_pivoting/sim/sim_tool.h"
#include "baxter_pivoting/tag/tag_renderer.h"

namespace baxter_pivoting {

class ParamReader;

/// The simulated tag camera (camera/*, tag/*).
struct SimCameraConfig {
  PinholeCamera camera;
  double rate = 30.0;
  std::string frame = "pivot_camera";
  Eigen::Isometry3d gripper_T_camera = Eigen::Isometry3d::Identity();
  int background = 128;
  double noise_sigma = 0.0;
  bool motion_blur = false;
  double exposure = 0.01;
  TagAppearance tag;
  double tag_offset = -0.034;  ///< m, the tag centre along the tool's x from its centre of mass (world/tool/tag_offset)
  unsigned seed = 1;
};

// Meanings and defaults: config/sim.yaml (none here).
struct SimBaxterSettings {
  double physics_rate = 0.0, publish_rate = 0.0, state_rate = 0.0;  ///< Hz
  int seed = 0;
  bool noise = true;
  bool start_enabled = true;
  double pivot_lookup_timeout = 0.0;  ///< s
  double tool_start_angle = 0.0;      ///< rad

  // The world (world/*).
  WorldPhysics physics = WorldPhysics::kAnalytic;  ///< world/physics
  MujocoWorldConfig mujoco;                        ///< world/mujoco/* (read whichever physics runs)
  ToolParameters tool;                 ///< world/tool
  FrictionParameters<double> friction;  ///< world/friction
  InertialCoupling coupling = InertialCoupling::kRigidBody;  ///< world/coupling
  /// gripper/* and world/gripper/* (finger_sigma 0 without noise); object_width = world/tool/d0.
  /// Left for the node: metres_per_percent (shared /pivot/gripper) and the seed.
  SimGripperConfig gripper;
  /// arm/* and world/arm/* (velocity_error_sigma 0 without noise). Left for the node: the joint
  /// names and limits (from /robot_description) and the seed.
  SimArmConfig arm;
  std::map<std::string, std::vector<double>> start_positions;  ///< arm/start_positions/{left,right}

  SimCameraConfig camera;  ///< camera/*, tag/*; seed = seed + 7
  /// head/*. Left for the node: the pan limits (the URDF's head_pan, where it has one).
  SimHeadConfig head;
};

/// Reads every key of config/sim.yaml through `p` (all required: the yaml holds the defaults),
/// each with its range here.
SimBaxterSettings loadSimBaxterSettings(ParamReader& p);

}  // namespace baxter_pivoting
