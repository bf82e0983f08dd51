// The simulated Baxter node (see sim_baxter_ros.h).
#include "sim_baxter_ros.h"

#include <geometry_msgs/TransformStamped.h>
#include <sensor_msgs/JointState.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "baxter_pivoting/kinematics/urdf_joints.h"
#include "baxter_pivoting/ros/baxter_msgs.h"
#include "baxter_pivoting/ros/params.h"
#include "baxter_pivoting/sim/mujoco_world.h"
#include "baxter_pivoting/util/format.h"

namespace baxter_pivoting {

namespace {

// Monotonic seconds: command timeouts must not jump with the wall clock.
double monotonicNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Stroke of one electric-gripper finger joint at 100 % (rethink_electric_gripper.xacro).
constexpr double kFingerStroke = 0.020833;

// Baxter's head_pan limits (baxter_description 1.2.0) for a URDF without the joint.
constexpr double kHeadPanLimit = 1.3963;

geometry_msgs::TransformStamped toTransform(const Eigen::Isometry3d& t, const std::string& parent,
                                            const std::string& child, const ros::Time& stamp) {
  geometry_msgs::TransformStamped msg = tf2::eigenToTransform(t);
  msg.header.frame_id = parent;
  msg.header.stamp = stamp;
  msg.child_frame_id = child;
  return msg;
}

}  // namespace

SimBaxterNode::SimBaxterNode(ros::NodeHandle& nh, ros::NodeHandle& pnh) {
  ParamReader private_params(pnh);
  const SimBaxterSettings settings = loadSimBaxterSettings(private_params);
  private_params.refuseUnknownKeys();
  std::vector<SimLimb> limbs;
  std::unique_ptr<SimTool> tool;
  buildWorld(nh, pnh, settings, &limbs, &tool);
  const SimCameraConfig& camera = settings.camera;
  const Eigen::Isometry3d gripper_T_pivot = lookUpPivot(nh, settings.pivot_lookup_timeout);
  // A finger joint is reported only when the URDF has it (Rethink's static baxter.urdf has none).
  std::set<std::string> urdf_joints;
  try {
    urdf_joints = urdfJointNames(requireParam<std::string>(nh, "/robot_description"));
  } catch (const std::invalid_argument& e) {
    throw ParameterError("parameter /robot_description: " + std::string(e.what()));
  }
  for (std::size_t k = 0; k < limbs.size(); ++k) {
    Limb limb;
    limb.index = k;
    limb.side = limbs[k].side;
    const std::string finger = limb.side.substr(0, 1) + "_gripper_l_finger_joint";
    if (urdf_joints.count(finger)) limb.finger_joint = finger;
    limbs_.push_back(limb);
  }
  const std::size_t tool_limb = tool_side_ == "left" ? 0 : 1;
  if (settings.physics == WorldPhysics::kMujoco) {
    try {
      world_ = std::make_unique<MujocoWorld>(settings.mujoco, std::move(limbs), tool_limb,
                                             requireParam<std::string>(nh, "/robot_description"), base_frame_,
                                             gripper_T_pivot, settings.tool, settings.tool_start_angle,
                                             settings.start_enabled);
    } catch (const std::invalid_argument& e) {
      throw ParameterError("parameters " + pnh.resolveName("world") + ", /robot_description: " + e.what());
    }
  } else {
    try {
      world_ = std::make_unique<SimWorld>(std::move(limbs), tool_limb, std::move(tool), gripper_T_pivot,
                                          settings.start_enabled);
    } catch (const std::invalid_argument& e) {
      throw ParameterError(e.what());
    }
  }
  ROS_INFO("sim_baxter: world/physics %s", world_->physicsName().c_str());
  camera_ = std::make_unique<SimBaxterCamera>(nh, camera, gripper_T_pivot, [this] { return cameraSnapshot(); });
  // The head pans within the URDF's head_pan limits, and is reported only where the URDF has it.
  SimHeadConfig head = settings.head;
  const auto pan_limits = urdfJointLimits(requireParam<std::string>(nh, "/robot_description"), "head_pan");
  head.lower = pan_limits ? pan_limits->lower : -kHeadPanLimit;
  head.upper = pan_limits ? pan_limits->upper : kHeadPanLimit;
  head.start_pan = std::min(std::max(0.0, head.lower), head.upper);
  try {
    peripherals_ = std::make_unique<SimBaxterPeripherals>(nh, head, urdf_joints.count("head_pan") > 0);
  } catch (const std::invalid_argument& e) {
    throw ParameterError(std::string("parameter /robot_description (head_pan) or ") + pnh.resolveName("head") + ": " +
                         e.what());
  }
  // The camera's frame rides with the tool's gripper.
  static_tf_.sendTransform(
      toTransform(camera.gripper_T_camera, tool_side_ + "_gripper", camera.frame, ros::Time::now()));
  advertise(nh);
  // The arm models are fixed after start-up (copied); the joints are read under the world's lock.
  ik_ = std::make_unique<SimBaxterIk>(
      nh, base_frame_,
      std::vector<SimBaxterIk::Limb>{{world_->limb(0).side, *world_->limb(0).kinematics},
                                     {world_->limb(1).side, *world_->limb(1).kinematics}},
      [this](std::size_t k) {
        std::lock_guard<std::mutex> lock(mutex_);
        return world_->jointPositions(k);
      });
}

SimBaxterNode::~SimBaxterNode() {
  running_ = false;
  if (physics_thread_.joinable()) physics_thread_.join();
  camera_.reset();
}

void SimBaxterNode::buildWorld(ros::NodeHandle& nh, const ros::NodeHandle& pnh, const SimBaxterSettings& s,
                               std::vector<SimLimb>* limbs, std::unique_ptr<SimTool>* tool) {
  physics_rate_ = s.physics_rate;
  publish_rate_ = s.publish_rate;
  state_rate_ = s.state_rate;

  // Shared with the other nodes: which arm holds the tool, the frames, and the gripper's position
  // mapping (what the robot reports). Nothing of the tool's physics: that is world/*.
  tool_side_ = requireParam<std::string>(nh, "side");
  if (tool_side_ != "left" && tool_side_ != "right")
    throw ParameterError("parameter " + nh.resolveName("side") + " must be left or right (got " + tool_side_ + ")");
  base_frame_ = requireParam<std::string>(nh, "base_frame");
  pivot_frame_ = requireParam<std::string>(nh, "pivot_frame");
  SimGripperConfig gripper = s.gripper;
  gripper.metres_per_percent = loadMetresPerPercent(nh);

  try {
    *tool = std::make_unique<SimTool>(s.tool, s.friction, s.coupling, s.tool_start_angle);
  } catch (const std::invalid_argument& e) {
    throw ParameterError("parameter " + pnh.resolveName("world") + ": " + e.what());
  }

  // Arms from whatever /robot_description holds.
  const std::string urdf = requireParam<std::string>(nh, "/robot_description");
  SimArmConfig arm = s.arm;
  for (const std::string side : {"left", "right"}) {
    SimLimb limb;
    limb.side = side;
    try {
      limb.kinematics = std::make_unique<ArmKinematics>(ArmKinematics::fromUrdf(urdf, base_frame_, side + "_gripper"));
      limb.dynamics = std::make_unique<ArmDynamics>(ArmDynamics::fromUrdf(urdf, base_frame_, side + "_gripper"));
    } catch (const std::invalid_argument& e) {
      throw ParameterError("parameter /robot_description: " + std::string(e.what()));
    }
    if (limb.kinematics->dof() != 7)
      throw ParameterError("parameter /robot_description: the " + side + " arm has " +
                           formatNumber(limb.kinematics->dof()) + " joints, expected 7");
    arm.names = limb.kinematics->jointNames();
    arm.limits = limb.kinematics->limits();
    arm.seed = static_cast<unsigned>(s.seed) + (side == "left" ? 1 : 2);
    const std::vector<double>& q0 = s.start_positions.at(side);
    limb.arm = std::make_unique<SimArm>(arm, Eigen::Map<const Eigen::VectorXd>(q0.data(), 7));
    gripper.seed = static_cast<unsigned>(s.seed) + (side == "left" ? 3 : 4);
    try {
      limb.gripper = std::make_unique<SimGripper>(gripper);
    } catch (const std::invalid_argument& e) {
      throw ParameterError(std::string("parameters ") + pnh.resolveName("gripper") + ", " +
                           pnh.resolveName("world/gripper") + ": " + e.what());
    }
    limbs->push_back(std::move(limb));
  }
}

Eigen::Isometry3d SimBaxterNode::lookUpPivot(ros::NodeHandle& nh, double timeout) {
  // The pivot frame's one definition is launch/pivot_frames.launch (a static transform); wait for it.
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer, nh);
  const std::string gripper = tool_side_ + "_gripper";
  try {
    return tf2::transformToEigen(
        buffer.lookupTransform(gripper, pivot_frame_, ros::Time(0), ros::Duration(timeout)).transform);
  } catch (const tf2::TransformException& e) {
    throw ParameterError("no transform " + gripper + " -> " + pivot_frame_ + " within " + formatNumber(timeout) +
                         " s (is launch/pivot_frames.launch running?): " + e.what());
  }
}

void SimBaxterNode::advertise(ros::NodeHandle& nh) {
  joint_state_pub_ = nh.advertise<sensor_msgs::JointState>("/robot/joint_states", 10);
  robot_state_pub_ = nh.advertise<AssemblyState>("/robot/state", 1, true);
  true_angle_pub_ = nh.advertise<std_msgs::Float64>("sim/true_angle", 10);
  true_finger_pub_ = nh.advertise<std_msgs::Float64>("sim/true_finger_distance", 10);
  enable_sub_ = nh.subscribe("/robot/set_super_enable", 10, &SimBaxterNode::onEnable, this);
  reset_sub_ = nh.subscribe("/robot/set_super_reset", 10, &SimBaxterNode::onReset, this);
  stop_sub_ = nh.subscribe("/robot/set_super_stop", 10, &SimBaxterNode::onStop, this);
  publish_rate_sub_ = nh.subscribe("/robot/joint_state_publish_rate", 10, &SimBaxterNode::onPublishRate, this);
  set_angle_srv_ = nh.advertiseService("sim/set_tool_angle", &SimBaxterNode::onSetToolAngle, this);
  regrasp_srv_ = nh.advertiseService("sim/regrasp", &SimBaxterNode::onRegrasp, this);
  for (Limb& limb : limbs_) {
    Limb* l = &limb;
    const std::string arm = "/robot/limb/" + limb.side + "/";
    const std::string ee = "/robot/end_effector/" + limb.side + "_gripper/";
    limb.command_sub = nh.subscribe<JointCommand>(arm + "joint_command", 10,
                                                  [this, l](const JointCommand::ConstPtr& m) { onJointCommand(l, m); },
                                                  ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    limb.timeout_sub = nh.subscribe<std_msgs::Float64>(
        arm + "joint_command_timeout", 10, [this, l](const std_msgs::Float64::ConstPtr& m) { onCommandTimeout(l, m); });
    limb.speed_sub = nh.subscribe<std_msgs::Float64>(
        arm + "set_speed_ratio", 10, [this, l](const std_msgs::Float64::ConstPtr& m) { onSpeedRatio(l, m); });
    limb.suppress_gravity_sub = nh.subscribe<std_msgs::Empty>(
        arm + "suppress_gravity_compensation", 10,
        [this, l](const std_msgs::Empty::ConstPtr&) { onSuppressGravityCompensation(l); });
    limb.gripper_sub = nh.subscribe<EndEffectorCommand>(
        ee + "command", 10, [this, l](const EndEffectorCommand::ConstPtr& m) { onGripperCommand(l, m); });
    limb.endpoint_pub = nh.advertise<EndpointState>(arm + "endpoint_state", 10);
    limb.gripper_state_pub = nh.advertise<EndEffectorState>(ee + "state", 10);
    limb.gripper_properties_pub = nh.advertise<EndEffectorProperties>(ee + "properties", 1, true);
  }
}

void SimBaxterNode::start() {
  running_ = true;
  physics_thread_ = std::thread(&SimBaxterNode::physicsLoop, this);
  camera_->start();
}

// ---- physics ------------------------------------------------------------------------------------

void SimBaxterNode::physicsLoop() {
  using clock = std::chrono::steady_clock;
  const double dt = 1.0 / physics_rate_;
  const auto period = std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(dt));
  publish_every_ = std::max(1, static_cast<int>(std::lround(physics_rate_ / publish_rate_)));
  const int state_every = std::max(1, static_cast<int>(std::lround(physics_rate_ / state_rate_)));
  auto next = clock::now();
  for (long step = 0; running_ && ros::ok(); ++step) {
    next += period;
    std::this_thread::sleep_until(next);
    // Fixed steps keep the integration exact; after a long stall (a starved CPU) skip ahead rather
    // than replaying the stall in a burst.
    if (clock::now() - next > std::chrono::milliseconds(100)) {
      ROS_WARN_THROTTLE(5.0, "sim_baxter: physics fell behind real time; skipping ahead");
      next = clock::now();
    }
    Snapshot snap;
    const bool fast = step % publish_every_.load() == 0;
    const double now = monotonicNow();
    bool enabled = false;
    ros::Time stamp;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      world_->step(dt, now);
      // The state's time, taken with it (after the lock it would be late by any wait for the CPU).
      stamp = state_stamp_ = ros::Time::now();
      enabled = world_->enabled();
      if (fast) {
        for (std::size_t k = 0; k < world_->limbCount(); ++k) {
          const SimLimb& limb = world_->limb(k);
          snap.q.push_back(world_->jointPositions(k));
          snap.qd.push_back(world_->jointVelocities(k));
          snap.gripper_position.push_back(limb.gripper->position());
          snap.effort.push_back(world_->jointEfforts(k));
          snap.wrench.push_back(world_->endpointWrench(k));
        }
        snap.tool = world_->snapshotTool();
        snap.finger_distance = world_->fingerDistance();
      }
    }
    peripherals_->step(dt, now, enabled);
    if (fast) publishFast(snap, stamp);
    if (step % state_every == 0) publishSlow(stamp);
  }
}

CameraSnapshot SimBaxterNode::cameraSnapshot() {
  std::lock_guard<std::mutex> lock(mutex_);
  return {world_->snapshotTool(), state_stamp_.isZero() ? ros::Time::now() : state_stamp_};
}

// ---- publishing ---------------------------------------------------------------------------------
void SimBaxterNode::publishFast(const Snapshot& s, const ros::Time& stamp) {
  sensor_msgs::JointState js;
  js.header.stamp = stamp;
  for (std::size_t k = 0; k < limbs_.size(); ++k) {
    const Limb& limb = limbs_[k];
    const ArmKinematics& kinematics = *world_->limb(k).kinematics;  // immutable after start-up
    const auto& names = kinematics.jointNames();
    for (std::size_t i = 0; i < names.size(); ++i) {
      js.name.push_back(names[i]);
      js.position.push_back(s.q[k][i]);
      js.velocity.push_back(s.qd[k][i]);
      js.effort.push_back(s.effort[k][i]);
    }
    if (!limb.finger_joint.empty()) {
      js.name.push_back(limb.finger_joint);
      js.position.push_back(s.gripper_position[k] / 100.0 * kFingerStroke);
      js.velocity.push_back(0.0);
      js.effort.push_back(0.0);
    }

    EndpointState ep;
    ep.header.stamp = stamp;
    ep.header.frame_id = base_frame_;
    const Eigen::Isometry3d pose = kinematics.forward(s.q[k]);
    const Eigen::Matrix<double, 6, 1> twist = kinematics.jacobian(s.q[k]) * s.qd[k];
    ep.pose = tf2::toMsg(pose);
    ep.twist.linear.x = twist[0];
    ep.twist.linear.y = twist[1];
    ep.twist.linear.z = twist[2];
    ep.twist.angular.x = twist[3];
    ep.twist.angular.y = twist[4];
    ep.twist.angular.z = twist[5];
    ep.wrench.force.x = s.wrench[k][0];
    ep.wrench.force.y = s.wrench[k][1];
    ep.wrench.force.z = s.wrench[k][2];
    ep.wrench.torque.x = s.wrench[k][3];
    ep.wrench.torque.y = s.wrench[k][4];
    ep.wrench.torque.z = s.wrench[k][5];
    limb.endpoint_pub.publish(ep);
  }
  peripherals_->appendJointStates(&js);
  joint_state_pub_.publish(js);
  peripherals_->publishFast(stamp);

  std_msgs::Float64 angle;
  angle.data = s.tool.theta;
  true_angle_pub_.publish(angle);
  std_msgs::Float64 fingers;
  fingers.data = s.finger_distance;
  true_finger_pub_.publish(fingers);
  Eigen::Isometry3d pivot_T_tool = Eigen::Isometry3d::Identity();
  pivot_T_tool.rotate(Eigen::AngleAxisd(s.tool.theta, Eigen::Vector3d::UnitZ()));
  tf_.sendTransform(toTransform(pivot_T_tool, pivot_frame_, "sim_tool", stamp));

  std::lock_guard<std::mutex> lock(mutex_);
  for (Limb& limb : limbs_) {
    const SimGripper& g = *world_->limb(limb.index).gripper;
    EndEffectorState st;
    st.timestamp = stamp;
    st.id = g.id();
    st.enabled = world_->enabled() ? EndEffectorState::STATE_TRUE : EndEffectorState::STATE_FALSE;
    st.calibrated = g.calibrated() ? EndEffectorState::STATE_TRUE : EndEffectorState::STATE_FALSE;
    st.ready = g.ready() ? EndEffectorState::STATE_TRUE : EndEffectorState::STATE_FALSE;
    st.moving = g.moving() ? EndEffectorState::STATE_TRUE : EndEffectorState::STATE_FALSE;
    st.gripping = world_->gripping(limb.index) ? EndEffectorState::STATE_TRUE : EndEffectorState::STATE_FALSE;
    st.missed = EndEffectorState::STATE_FALSE;
    st.error = EndEffectorState::STATE_FALSE;
    st.reverse = EndEffectorState::STATE_FALSE;
    st.position = static_cast<float>(g.position());
    // What the pads feel, whatever the fingers were asked: the fingers are position servoed.
    st.force = static_cast<float>(gripForcePercent(world_->padForce(limb.index), g.config().full_scale_force));
    st.state = "{}";
    st.command = g.lastCommand();
    st.command_sender = g.lastSender();
    st.command_sequence = g.lastSequence();
    limb.gripper_state_pub.publish(st);
  }
}

void SimBaxterNode::publishSlow(const ros::Time&) {
  AssemblyState state;
  std::lock_guard<std::mutex> lock(mutex_);
  state.ready = !world_->stopped();
  state.enabled = world_->enabled();
  state.stopped = world_->stopped();
  state.error = false;
  state.estop_button = AssemblyState::ESTOP_BUTTON_UNPRESSED;
  state.estop_source = world_->stopped() ? AssemblyState::ESTOP_SOURCE_USER : AssemblyState::ESTOP_SOURCE_NONE;
  robot_state_pub_.publish(state);
  for (Limb& limb : limbs_) {
    EndEffectorProperties p;
    p.id = world_->limb(limb.index).gripper->id();
    p.ui_type = EndEffectorProperties::ELECTRIC_GRIPPER;
    p.manufacturer = "Rethink Research Robot";
    p.product = "Electric Parallel Gripper";
    p.serial_number = "sim-" + limb.side;
    p.hardware_rev = "1";
    p.firmware_rev = "1";
    p.firmware_date = "2014/7/24 18:30:00";  // passes baxter_interface's firmware check
    p.has_calibration = true;
    p.controls_grip = true;
    p.senses_grip = true;
    p.reverses_grip = false;
    p.controls_force = true;
    p.senses_force = true;
    p.controls_position = true;
    p.senses_position = true;
    p.properties = "{}";
    limb.gripper_properties_pub.publish(p);
  }
  peripherals_->publishSlow(ros::Time::now());
}

// ---- callbacks ----------------------------------------------------------------------------------

void SimBaxterNode::onJointCommand(Limb* limb, const JointCommand::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  const std::string error = world_->limb(limb->index).arm->command(msg->mode, msg->names, msg->command, monotonicNow());
  if (!error.empty())
    ROS_ERROR_THROTTLE(1.0, "sim_baxter: /robot/limb/%s/joint_command dropped: %s", limb->side.c_str(), error.c_str());
}

void SimBaxterNode::onCommandTimeout(Limb* limb, const std_msgs::Float64::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!world_->limb(limb->index).arm->setCommandTimeout(msg->data))
    ROS_ERROR_THROTTLE(1.0, "sim_baxter: joint_command_timeout %f for %s dropped: must be finite and > 0", msg->data,
                       limb->side.c_str());
}

void SimBaxterNode::onSpeedRatio(Limb* limb, const std_msgs::Float64::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!world_->limb(limb->index).arm->setSpeedRatio(msg->data))
    ROS_ERROR_THROTTLE(1.0, "sim_baxter: set_speed_ratio %f for %s dropped: must be in [0, 1]", msg->data,
                       limb->side.c_str());
}

void SimBaxterNode::onSuppressGravityCompensation(Limb* limb) {
  // As on the robot: each message switches the compensation off for a short window (SimArmConfig::
  // gravity_suppress_window); only torque mode feels it.
  std::lock_guard<std::mutex> lock(mutex_);
  world_->limb(limb->index).arm->suppressGravityCompensation(monotonicNow());
}

void SimBaxterNode::onGripperCommand(Limb* limb, const EndEffectorCommand::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  GripperCommand cmd;
  cmd.id = msg->id;
  cmd.command = msg->command;
  cmd.args = msg->args;
  cmd.sender = msg->sender;
  cmd.sequence = msg->sequence;
  const GripperCommandResult r = world_->limb(limb->index).gripper->handle(cmd, monotonicNow());
  switch (r.status) {
    case GripperCommandStatus::kAccepted:
      break;
    case GripperCommandStatus::kIgnored:
      ROS_WARN_THROTTLE(1.0, "sim_baxter: %s_gripper: %s", limb->side.c_str(), r.message.c_str());
      break;
    case GripperCommandStatus::kRejected:
      ROS_ERROR_THROTTLE(1.0, "sim_baxter: %s_gripper command dropped: %s", limb->side.c_str(), r.message.c_str());
      break;
  }
}

void SimBaxterNode::onEnable(const std_msgs::Bool::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!world_->setEnabled(msg->data))
    ROS_WARN_THROTTLE(1.0, "sim_baxter: cannot enable while stopped; reset first (/robot/set_super_reset)");
}

void SimBaxterNode::onReset(const std_msgs::Empty::ConstPtr&) {
  std::lock_guard<std::mutex> lock(mutex_);
  world_->reset();  // as on the robot: reset clears errors and leaves it disabled
}

void SimBaxterNode::onStop(const std_msgs::Empty::ConstPtr&) {
  std::lock_guard<std::mutex> lock(mutex_);
  world_->stop();
}

void SimBaxterNode::onPublishRate(const std_msgs::UInt16::ConstPtr& msg) {
  // As on the robot (joint_velocity_wobbler raises it to 500 Hz): the joint_states/endpoint rate.
  if (msg->data < 1 || msg->data > physics_rate_) {
    ROS_ERROR_THROTTLE(1.0, "sim_baxter: joint_state_publish_rate %u Hz dropped: must be in [1, %.0f]", msg->data,
                       physics_rate_);
    return;
  }
  publish_every_ = std::max(1, static_cast<int>(std::lround(physics_rate_ / msg->data)));
}

bool SimBaxterNode::onSetToolAngle(SetToolAngle::Request& req, SetToolAngle::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!std::isfinite(req.angle)) {
    res.success = false;
    res.message = "angle must be finite";
    return true;
  }
  world_->setToolAngle(req.angle);
  res.success = true;
  res.message = "tool set to " + formatNumber(req.angle) + " rad, at rest";
  return true;
}

bool SimBaxterNode::onRegrasp(Regrasp::Request& req, Regrasp::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  const RegraspResult r = world_->regrasp(req.shift);
  res.success = r.success;
  res.message = r.message;
  res.radius = r.radius;
  if (r.success)
    ROS_INFO("sim_baxter: regrasp by %s m: %s", formatNumber(req.shift).c_str(), r.message.c_str());
  else
    ROS_WARN("sim_baxter: regrasp by %s m refused: %s", formatNumber(req.shift).c_str(), r.message.c_str());
  return true;
}

}  // namespace baxter_pivoting
