// sim_baxter's private parameters (see sim_baxter_settings.h).
#include "sim_baxter_settings.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "baxter_pivoting/ros/params.h"
#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

namespace {

std::vector<double> finiteVector(ParamReader& p, const std::string& name, std::size_t n) {
  const auto v = p.require<std::vector<double>>(name);
  if (v.size() != n || !std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
    throw ParameterError("parameter " + p.resolve(name) + " must be " + formatNumber(n) + " finite numbers");
  return v;
}

Eigen::Isometry3d poseParam(ParamReader& p, const std::string& position, const std::string& orientation) {
  const auto t = finiteVector(p, position, 3);
  const auto q = p.require<std::vector<double>>(orientation);
  const Eigen::Quaterniond quat(q.size() == 4 ? q[3] : 0.0, q.size() == 4 ? q[0] : 0.0, q.size() == 4 ? q[1] : 0.0,
                                q.size() == 4 ? q[2] : 0.0);
  if (q.size() != 4 || !std::isfinite(quat.norm()) || std::abs(quat.norm() - 1.0) > 1e-3)
    throw ParameterError("parameter " + p.resolve(orientation) + " must be a unit quaternion [x, y, z, w]");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  pose.linear() = quat.normalized().toRotationMatrix();
  return pose;
}

SimCameraConfig loadCamera(ParamReader& p, unsigned seed) {
  SimCameraConfig c;
  c.rate = p.inRange("camera/rate", 0.1, 200.0);
  c.frame = p.require<std::string>("camera/frame");
  c.camera.width = p.intInRange("camera/width", 1, 8192);
  c.camera.height = p.intInRange("camera/height", 1, 8192);
  c.camera.fx = p.inRange("camera/fx", 1.0, 1e5);
  c.camera.fy = p.inRange("camera/fy", 1.0, 1e5);
  c.camera.cx = p.inRange("camera/cx", -1e5, 1e5);
  c.camera.cy = p.inRange("camera/cy", -1e5, 1e5);
  c.gripper_T_camera = poseParam(p, "camera/position", "camera/orientation");
  c.background = p.intInRange("camera/background", 0, 255);
  c.noise_sigma = p.inRange("camera/noise_sigma", 0.0, 100.0);
  c.motion_blur = p.require<bool>("camera/motion_blur");
  c.exposure = p.inRange("camera/exposure", 0.0, 1.0);
  c.tag.family = p.require<std::string>("tag/family");
  c.tag.id = p.require<int>("tag/id");
  c.tag.edge_size = p.inRange("tag/edge_size", 1e-4, 1.0);
  c.tag_offset = p.inRange("world/tool/tag_offset", -1.0, 1.0);
  c.seed = seed;
  return c;
}

MujocoWorldConfig loadMujoco(ParamReader& p) {
  MujocoWorldConfig m;
  m.timestep = p.inRange("world/mujoco/timestep", 1e-5, 0.01);
  m.noslip_iterations = p.intInRange("world/mujoco/noslip_iterations", 0, 1000);
  m.pad_shape = p.require<std::string>("world/mujoco/pad/shape");
  if (m.pad_shape != "sphere" && m.pad_shape != "box")
    throw ParameterError("parameter " + p.resolve("world/mujoco/pad/shape") + " must be sphere or box (got '" +
                         m.pad_shape + "')");
  m.pad_size = p.inRange("world/mujoco/pad/size", 1e-4, 0.05);
  m.pad_mass = p.inRange("world/mujoco/pad/mass", 1e-3, 10.0);
  m.finger_stiffness = p.inRange("world/mujoco/finger/stiffness", 1.0, 1e7);
  m.finger_damping_ratio = p.inRange("world/mujoco/finger/damping_ratio", 0.0, 10.0);
  m.grip_force_limit = p.inRange("world/mujoco/finger/force_limit", 0.0, 1e4);
  m.sliding_friction = p.inRange("world/mujoco/contact/sliding_friction", 0.0, 10.0);
  m.torsional_friction = p.inRange("world/mujoco/contact/torsional_friction", 0.0, 0.1);
  m.contact_timeconst = p.inRange("world/mujoco/contact/timeconst", 0.0, 1.0);
  m.friction_timeconst = p.inRange("world/mujoco/contact/friction_timeconst", 0.0, 1.0);
  const auto solimp = finiteVector(p, "world/mujoco/contact/solimp", 3);
  m.solimp = {solimp[0], solimp[1], solimp[2]};
  m.armature = p.inRange("world/mujoco/arm/armature", 0.0, 100.0);
  m.arm_bandwidth = p.inRange("world/mujoco/arm/bandwidth", 0.1, 200.0);
  m.tool_length = p.inRange("world/mujoco/tool/length", 1e-3, 5.0);
  m.tool_width = p.inRange("world/mujoco/tool/width", 1e-4, 1.0);
  try {
    m.validate();
  } catch (const std::invalid_argument& e) {
    throw ParameterError("parameters " + p.resolve("world/mujoco") + ": " + e.what());
  }
  return m;
}

}  // namespace

SimBaxterSettings loadSimBaxterSettings(ParamReader& p) {
  SimBaxterSettings s;
  s.physics_rate = p.inRange("physics_rate", 500.0, 10000.0);
  s.publish_rate = p.inRange("publish_rate", 1.0, s.physics_rate);
  s.state_rate = p.inRange("state_rate", 0.1, s.publish_rate);
  s.seed = p.require<int>("seed");
  s.noise = p.require<bool>("noise");
  s.start_enabled = p.require<bool>("start_enabled");
  s.pivot_lookup_timeout = p.inRange("pivot_lookup_timeout", 1e-3, 600.0);
  s.tool_start_angle = p.inRange("tool_start_angle", -M_PI, M_PI);

  // Which physics runs the world, and MuJoCo's settings (always read: the yaml is checked whole).
  try {
    s.physics = parseWorldPhysics(p.require<std::string>("world/physics"), "parameter " + p.resolve("world/physics"));
  } catch (const std::invalid_argument& e) {
    throw ParameterError(e.what());
  }
  s.mujoco = loadMujoco(p);

  // The true tool, its friction and how the pivot's motion drives it.
  s.tool.inertia = p.inRange("world/tool/inertia", 0.0, 1.0);
  s.tool.mass = p.inRange("world/tool/mass", 0.0, 10.0);
  s.tool.radius = p.inRange("world/tool/radius", 0.0, 2.0);
  s.tool.d0 = p.inRange("world/tool/d0", 0.0, 0.2);
  try {
    s.tool.validate();
  } catch (const std::invalid_argument& e) {
    throw ParameterError("parameter " + p.resolve("world/tool") + ": " + e.what());
  }
  s.friction = FrictionParameters<double>::withStaticOrXi(p.inRange("world/friction/mu", 0.0, 10.0),
                                                          p.inRange("world/friction/xi", 0.0, 1e4),
                                                          p.inRange("world/friction/static", 0.0, 1e4));
  try {
    s.coupling = parseInertialCoupling(p.require<std::string>("world/coupling"), "parameter " + p.resolve("world/coupling"));
  } catch (const std::invalid_argument& e) {
    throw ParameterError(e.what());
  }

  // The gripper: Baxter's behaviour, then the world's fingers.
  SimGripperConfig& g = s.gripper;
  g.hardware_id = static_cast<std::uint32_t>(p.inRange("gripper/hardware_id", 0, 4294967295.0));
  g.max_speed = p.inRange("gripper/max_speed", 1e-3, 1e6);
  g.latency = p.inRange("gripper/latency", 0.0, 10.0);
  g.calibration_time = p.inRange("gripper/calibration_time", 0.0, 60.0);
  g.start_calibrated = p.require<bool>("gripper/start_calibrated");
  g.start_position = p.inRange("gripper/start_position", 0.0, 100.0);
  g.finger_offset = p.inRange("world/gripper/finger_offset", -0.01, 0.01);
  const double finger_sigma = p.inRange("world/gripper/finger_sigma", 0.0, 0.01);
  g.finger_sigma = s.noise ? finger_sigma : 0.0;
  g.closed_distance = p.inRange("world/gripper/closed_distance", 0.0, 0.2);
  g.object_width = s.tool.d0;
  g.pad_stiffness = p.inRange("world/gripper/pad_stiffness", 1.0, 1e7);
  g.full_scale_force = p.inRange("world/gripper/full_scale_force", 0.1, 1e3);

  // The arms: Baxter's controller settings, then the world's joints.
  SimArmConfig& a = s.arm;
  a.command_timeout = p.inRange("arm/command_timeout", 1e-3, 1e3);
  a.speed_ratio = p.inRange("arm/speed_ratio", 0.0, 1.0);
  a.position_acceleration = p.inRange("arm/position_acceleration", 1e-3, 1e4);
  a.gravity_suppress_window = p.inRange("arm/gravity_suppress_window", 1e-3, 10.0);
  a.joint_damping = p.inRange("world/arm/joint_damping", 0.0, 100.0);
  const double velocity_error = p.inRange("world/arm/velocity_error_sigma", 0.0, 1.0);
  a.velocity_error_sigma = s.noise ? velocity_error : 0.0;
  a.max_acceleration = finiteVector(p, "world/arm/max_acceleration", 7);
  if (std::any_of(a.max_acceleration.begin(), a.max_acceleration.end(), [](double x) { return x <= 0.0; }))
    throw ParameterError("parameter " + p.resolve("world/arm/max_acceleration") + " must be > 0");
  for (const std::string side : {"left", "right"})
    s.start_positions[side] = finiteVector(p, "arm/start_positions/" + side, 7);

  s.camera = loadCamera(p, static_cast<unsigned>(s.seed) + 7);

  s.head.max_velocity = p.inRange("head/max_velocity", 1e-3, 100.0);
  s.head.max_acceleration = p.inRange("head/max_acceleration", 1e-3, 1e4);
  s.head.nod_duration = p.inRange("head/nod_duration", 1e-3, 60.0);
  return s;
}

}  // namespace baxter_pivoting
