#include "baxter_arm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "baxter_pivoting/ros/baxter_msgs.h"
#include "std_msgs/Float64.h"

namespace baxter_pivoting {

namespace {
// % of the gripper's position within which it counts as at rest (its reports are float32 %).
constexpr double kRestTolerance = 0.05;
// The most rests kept between two takeGripperRests() calls.
constexpr std::size_t kMaxRests = 100;
}  // namespace

BaxterArm::BaxterArm(ros::NodeHandle& nh, const std::string& side, const std::vector<std::string>& joint_names,
                     double settle_time)
    : names_(joint_names),
      position_(Eigen::VectorXd::Zero(joint_names.size())),
      velocity_(Eigen::VectorXd::Zero(joint_names.size())),
      seen_(joint_names.size(), false),
      settle_watch_(settle_time, kRestTolerance) {
  const std::string gripper = "/robot/end_effector/" + side + "_gripper/";
  // tcp_nodelay and queue 1, as baxter_interface does: only the newest state matters.
  joint_sub_ = nh.subscribe("/robot/joint_states", 1, &BaxterArm::onJointStates, this,
                            ros::TransportHints().tcpNoDelay());
  state_sub_ = nh.subscribe("/robot/state", 1, &BaxterArm::onRobotState, this);
  gripper_state_sub_ = nh.subscribe(gripper + "state", 1, &BaxterArm::onGripperState, this);
  gripper_props_sub_ = nh.subscribe(gripper + "properties", 1, &BaxterArm::onGripperProperties, this);
  joint_pub_ = nh.advertise<JointCommand>("/robot/limb/" + side + "/joint_command", 1);
  gripper_pub_ = nh.advertise<EndEffectorCommand>(gripper + "command", 10);
  speed_ratio_pub_ = nh.advertise<std_msgs::Float64>("/robot/limb/" + side + "/set_speed_ratio", 1, true);
}

void BaxterArm::onJointStates(const sensor_msgs::JointState::ConstPtr& msg) {
  // The real robot mixes a 17-joint message with one-joint gripper messages: look up by name.
  std::lock_guard<std::mutex> lock(mutex_);
  bool touched = false;
  for (size_t i = 0; i < msg->name.size(); ++i) {
    const auto it = std::find(names_.begin(), names_.end(), msg->name[i]);
    if (it == names_.end()) continue;
    const size_t j = static_cast<size_t>(it - names_.begin());
    if (i < msg->position.size()) {
      position_[j] = msg->position[i];
      seen_[j] = true;
      touched = true;
    }
    velocity_[j] = i < msg->velocity.size() ? msg->velocity[i] : 0.0;
  }
  if (touched && std::all_of(seen_.begin(), seen_.end(), [](bool b) { return b; })) joints_stamp_ = ros::Time::now();
}

void BaxterArm::onRobotState(const AssemblyState::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  robot_state_ = *msg;
  have_robot_state_ = true;
}

void BaxterArm::onGripperState(const EndEffectorState::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  gripper_state_ = *msg;
  have_gripper_state_ = true;
  // The state's id is the one commands must carry (baxter_interface's hardware_id).
  gripper_id_ = msg->id;
  have_gripper_id_ = true;
  const double stamp = msg->timestamp.isZero() ? ros::Time::now().toSec() : msg->timestamp.toSec();
  const std::optional<ContactSample> rest =
      settle_watch_.add(stamp, msg->position, msg->force, msg->moving == EndEffectorState::STATE_TRUE);
  if (rest && rests_.size() < kMaxRests) rests_.push_back(*rest);
}

std::vector<ContactSample> BaxterArm::takeGripperRests() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<ContactSample> out;
  out.swap(rests_);
  return out;
}

void BaxterArm::onGripperProperties(const EndEffectorProperties::ConstPtr& msg) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!have_gripper_id_) {
    gripper_id_ = msg->id;
    have_gripper_id_ = true;
  }
}

BaxterArm::JointSnapshot BaxterArm::joints() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {position_, velocity_, joints_stamp_};
}

double BaxterArm::jointStateAge() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (joints_stamp_.isZero()) return std::numeric_limits<double>::infinity();
  return (ros::Time::now() - joints_stamp_).toSec();
}

bool BaxterArm::enabled(std::string* why) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!have_robot_state_) {
    if (why) *why = "no /robot/state received";
    return false;
  }
  if (robot_state_.stopped) {
    if (why) *why = "the robot is e-stopped (/robot/state.stopped)";
    return false;
  }
  if (!robot_state_.enabled) {
    if (why) *why = "the robot is disabled (/robot/state.enabled is false)";
    return false;
  }
  return true;
}

double BaxterArm::gripperPercent() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return have_gripper_state_ ? gripper_state_.position : std::numeric_limits<double>::quiet_NaN();
}

bool BaxterArm::gripperKnown() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return have_gripper_id_;
}

bool BaxterArm::gripperFlag(std::uint8_t EndEffectorState::*flag) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return have_gripper_state_ && gripper_state_.*flag == EndEffectorState::STATE_TRUE;
}

bool BaxterArm::gripperCalibrated() const { return gripperFlag(&EndEffectorState::calibrated); }

bool BaxterArm::gripperStateKnown() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return have_gripper_state_;
}

bool BaxterArm::gripperReady() const { return gripperFlag(&EndEffectorState::ready); }

bool BaxterArm::gripperError() const { return gripperFlag(&EndEffectorState::error); }

void BaxterArm::commandVelocities(const Eigen::VectorXd& qdot) { publishCommand(JointCommand::VELOCITY_MODE, qdot); }

void BaxterArm::commandPositions(const Eigen::VectorXd& q) { publishCommand(JointCommand::POSITION_MODE, q); }

void BaxterArm::publishCommand(int mode, const Eigen::VectorXd& values) {
  JointCommand cmd;
  cmd.mode = mode;
  cmd.names = names_;
  cmd.command.assign(values.data(), values.data() + values.size());
  joint_pub_.publish(cmd);
}

std::string BaxterArm::senderFor(const std::string& command) { return ros::this_node::getName() + "_" + command; }

uint32_t BaxterArm::sendGripper(const std::string& command, const std::string& args) {
  EndEffectorCommand cmd;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cmd.id = gripper_id_;
    gripper_sequence_ = (gripper_sequence_ + 1) & 0x7FFFFFFF;
    cmd.sequence = gripper_sequence_;
  }
  cmd.command = command;
  cmd.args = args;
  cmd.sender = senderFor(command);
  gripper_pub_.publish(cmd);
  return cmd.sequence;
}

void BaxterArm::gripperGo(double percent) {
  std::ostringstream args;
  args << "{\"position\": " << std::clamp(percent, 0.0, 100.0) << "}";
  {
    std::lock_guard<std::mutex> lock(mutex_);
    settle_watch_.commanded();  // a go to where the fingers are squeezes anew: a rest of its own
  }
  sendGripper(EndEffectorCommand::CMD_GO, args.str());
}

void BaxterArm::gripperConfigureVelocity(double percent) {
  std::ostringstream args;
  args << "{\"velocity\": " << std::clamp(percent, 1.0, 100.0) << "}";
  sendGripper(EndEffectorCommand::CMD_CONFIGURE, args.str());
}

uint32_t BaxterArm::gripperCalibrate() { return sendGripper(EndEffectorCommand::CMD_CALIBRATE, ""); }

void BaxterArm::gripperReset() { sendGripper(EndEffectorCommand::CMD_RESET, ""); }

bool BaxterArm::gripperHandled(const std::string& command, uint32_t sequence) const {
  // The state echoes the last command handled (command, command_sender, command_sequence).
  std::lock_guard<std::mutex> lock(mutex_);
  return have_gripper_state_ && gripper_state_.command_sender == senderFor(command) &&
         (gripper_state_.command_sequence == sequence || gripper_state_.command_sequence == 0);
}

bool BaxterArm::gripperCommandConnected() const { return gripper_pub_.getNumSubscribers() > 0; }

void BaxterArm::setPositionSpeedRatio(double ratio) {
  std_msgs::Float64 msg;
  msg.data = std::clamp(ratio, 0.0, 1.0);
  speed_ratio_pub_.publish(msg);
}

}  // namespace baxter_pivoting
