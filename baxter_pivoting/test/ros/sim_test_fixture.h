// Shared by the simulated Baxter's rostests: the latest Baxter state messages, bounded waits, and
// the arm kinematics from /robot_description (the same library the executor uses).
#pragma once

#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "baxter_pivoting/ros/baxter_msgs.h"
#include "baxter_pivoting/kinematics/arm_kinematics.h"

namespace baxter_pivoting {
namespace test {

class SimBaxterFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    side_ = "left";
    nh_.getParam("/pivot/side", side_);
    std::string urdf;
    ASSERT_TRUE(nh_.getParam("/robot_description", urdf));
    kinematics_ = std::make_unique<ArmKinematics>(ArmKinematics::fromUrdf(urdf, "base", side_ + "_gripper"));
    joints_sub_ = nh_.subscribe("/robot/joint_states", 50, &SimBaxterFixture::onJoints, this);
    endpoint_sub_ = nh_.subscribe("/robot/limb/" + side_ + "/endpoint_state", 50, &SimBaxterFixture::onEndpoint, this);
    gripper_sub_ = nh_.subscribe("/robot/end_effector/" + side_ + "_gripper/state", 50, &SimBaxterFixture::onGripper, this);
    robot_sub_ = nh_.subscribe("/robot/state", 5, &SimBaxterFixture::onRobot, this);
    angle_sub_ = nh_.subscribe("/pivot/sim/true_angle", 50, &SimBaxterFixture::onAngle, this);
    command_pub_ = nh_.advertise<JointCommand>("/robot/limb/" + side_ + "/joint_command", 10);
    gripper_pub_ = nh_.advertise<EndEffectorCommand>("/robot/end_effector/" + side_ + "_gripper/command", 10);
    ASSERT_TRUE(waitFor([&] { return have_joints_ && have_endpoint_ && have_gripper_ && have_robot_ && have_angle_; }, 20.0))
        << "no state from sim_baxter";
    ASSERT_TRUE(waitFor([&] { return command_pub_.getNumSubscribers() > 0 && gripper_pub_.getNumSubscribers() > 0; }, 5.0));
  }

  /// Spins (callbacks run on the AsyncSpinner) until pred() or timeout; returns pred().
  bool waitFor(const std::function<bool()>& pred, double timeout) {
    const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout);
    while (ros::ok() && ros::WallTime::now() < end) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (pred()) return true;
      }
      ros::WallDuration(0.005).sleep();
    }
    std::lock_guard<std::mutex> lock(mutex_);
    return pred();
  }
  void sleep(double s) { ros::WallDuration(s).sleep(); }

  /// This limb's joint angles / velocities from the latest /robot/joint_states, looked up by name.
  Eigen::VectorXd q() {
    std::lock_guard<std::mutex> lock(mutex_);
    return pick(joints_.position);
  }
  Eigen::VectorXd qd() {
    std::lock_guard<std::mutex> lock(mutex_);
    return pick(joints_.velocity);
  }
  EndEffectorState gripper() {
    std::lock_guard<std::mutex> lock(mutex_);
    return gripper_;
  }
  double trueAngle() {
    std::lock_guard<std::mutex> lock(mutex_);
    return angle_;
  }
  AssemblyState robot() {
    std::lock_guard<std::mutex> lock(mutex_);
    return robot_;
  }

  void sendVelocities(const Eigen::VectorXd& v) {
    JointCommand c;
    c.mode = JointCommand::VELOCITY_MODE;
    c.names = kinematics_->jointNames();
    c.command.assign(v.data(), v.data() + v.size());
    command_pub_.publish(c);
  }
  void sendGripper(const std::string& command, const std::string& args, std::uint32_t id = 0) {
    EndEffectorCommand c;
    c.id = id ? id : gripper().id;  // as baxter_interface: the id from the state topic
    c.command = command;
    c.args = args;
    c.sender = "sim_test";
    c.sequence = ++sequence_;
    gripper_pub_.publish(c);
  }

  ros::NodeHandle nh_;
  std::string side_;
  std::unique_ptr<ArmKinematics> kinematics_;
  ros::Publisher command_pub_, gripper_pub_;
  std::mutex mutex_;
  sensor_msgs::JointState joints_;
  std::map<double, Eigen::VectorXd> joints_by_stamp_, qd_by_stamp_;
  std::vector<EndpointState> endpoints_;
  EndEffectorState gripper_;
  AssemblyState robot_;
  double angle_ = 0.0;
  bool have_joints_ = false, have_endpoint_ = false, have_gripper_ = false, have_robot_ = false, have_angle_ = false;
  std::uint32_t sequence_ = 0;

 private:
  Eigen::VectorXd pick(const std::vector<double>& values) const {
    const auto& names = kinematics_->jointNames();
    Eigen::VectorXd out(names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
      const auto it = std::find(joints_.name.begin(), joints_.name.end(), names[i]);
      out[i] = it == joints_.name.end() ? NAN : values[it - joints_.name.begin()];
    }
    return out;
  }
  void onJoints(const sensor_msgs::JointState& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (std::find(m.name.begin(), m.name.end(), side_ + "_s0") == m.name.end()) return;  // gripper-only message
    joints_ = m;
    have_joints_ = true;
    joints_by_stamp_[m.header.stamp.toSec()] = pick(m.position);
    qd_by_stamp_[m.header.stamp.toSec()] = pick(m.velocity);
    if (joints_by_stamp_.size() > 2000) joints_by_stamp_.erase(joints_by_stamp_.begin());
    if (qd_by_stamp_.size() > 2000) qd_by_stamp_.erase(qd_by_stamp_.begin());
  }
  void onEndpoint(const EndpointState& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    have_endpoint_ = true;
    endpoints_.push_back(m);
    if (endpoints_.size() > 2000) endpoints_.erase(endpoints_.begin());
  }
  void onGripper(const EndEffectorState& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    gripper_ = m;
    have_gripper_ = true;
  }
  void onRobot(const AssemblyState& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    robot_ = m;
    have_robot_ = true;
  }
  void onAngle(const std_msgs::Float64& m) {
    std::lock_guard<std::mutex> lock(mutex_);
    angle_ = m.data;
    have_angle_ = true;
  }
  ros::Subscriber joints_sub_, endpoint_sub_, gripper_sub_, robot_sub_, angle_sub_;
};

/// main() of a rostest gtest node: callbacks on an AsyncSpinner while the tests wait.
inline int runTests(int argc, char** argv, const char* name) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, name);
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}

}  // namespace test
}  // namespace baxter_pivoting
